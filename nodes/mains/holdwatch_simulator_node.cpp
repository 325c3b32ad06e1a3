// The wave/hull simulator node: SimulatorApp on the transport named by --transport (see
// nodes/node_options.hpp; over ROS also the parameters of nodes/node_parameters.hpp). With
// --transport inprocess it runs the whole in-process voyage.
#include <cstdio>

#include "nodes/node_options.hpp"
#include "nodes/simulator_app.hpp"
#include "nodes/voyage.hpp"

namespace hn = holdwatch::nodes;

static int simulator_main(int argc, char** argv) {
  hn::NodeStart node = hn::start_node(argc, argv, hn::NodeKind::kSimulator);
  // In process the predictor runs with its defaults (deterministic, as the voyage forces).
  if (!node.transport) return hn::run_inprocess_voyage(node, hn::PredictorAppConfig{});
  hn::SimulatorApp app(*node.transport, node.scene, hn::simulator_config(node.options));
  const int status = app.run(&hn::stop_requested());
  hn::deliver_in_flight(*node.transport);
  std::fprintf(stderr, "holdwatch_simulator: %s\n", app.summary().c_str());
  return status;
}

int main(int argc, char** argv) {
  return hn::guarded_main("holdwatch_simulator_node", argc, argv, simulator_main);
}
