// The predictor node: PredictorApp on the transport named by --transport (see
// nodes/node_options.hpp; over ROS also the parameters of nodes/node_parameters.hpp). With
// --transport inprocess it runs the whole in-process voyage.
#include <cstdio>

#include "nodes/node_options.hpp"
#include "nodes/predictor_app.hpp"
#include "nodes/voyage.hpp"

namespace hn = holdwatch::nodes;

static int predictor_main(int argc, char** argv) {
  hn::NodeStart node = hn::start_node(argc, argv, hn::NodeKind::kPredictor);
  const hn::PredictorAppConfig config = hn::predictor_config(node.options);
  if (!node.transport) return hn::run_inprocess_voyage(node, config);
  hn::PredictorApp app(*node.transport, *node.scene.predictor, config);
  const int status = app.run(&hn::stop_requested(), node.options.idle_timeout_s);
  hn::deliver_in_flight(*node.transport);
  std::fprintf(stderr, "holdwatch_predictor: %s\n", app.summary().c_str());
  return status;
}

int main(int argc, char** argv) {
  return hn::guarded_main("holdwatch_predictor_node", argc, argv, predictor_main);
}
