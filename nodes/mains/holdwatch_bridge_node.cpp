// The bridge node: BridgeApp (nodes/bridge/bridge_app.hpp) on the transport named by
// --transport. Common options: nodes/node_options.hpp (--scene names the monitored holds;
// --duration: seconds of the bridge's clock to run; --idle-timeout: exit 2 after this long
// without a warning; --use-sim-time: the clock is /clock); the bridge's own:
// nodes/bridge/bridge_options.hpp (--bridge <addr:port> is required). With --transport inprocess
// it runs the whole in-process voyage with the bridge on its bus.
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "nodes/bridge/bridge_options.hpp"
#include "nodes/node_options.hpp"
#include "nodes/voyage.hpp"

namespace hb = holdwatch::bridge;
namespace hn = holdwatch::nodes;

static int bridge_main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") throw std::invalid_argument(hn::node_usage(argv[0]) + hb::bridge_usage());
  }
  hb::BridgeOptions bo;
  std::vector<std::string> rest = hb::take_bridge_options(args, &bo);
  if (!bo.enabled) {
    throw std::invalid_argument("--bridge <addr:port> is required (where the sentences go)\n" + hn::node_usage(argv[0]) +
                                hb::bridge_usage());
  }
  rest.insert(rest.begin(), argv[0]);
  std::vector<char*> rest_argv;
  for (std::string& s : rest) rest_argv.push_back(s.data());
  const hn::NodeOptions o = hn::parse_node_options(static_cast<int>(rest_argv.size()), rest_argv.data(), "holdwatch_bridge");
  const holdwatch::scene::Scene scene = holdwatch::scene::load_scene(o.scene_file, o.overrides);
  if (!scene.predictor) throw std::invalid_argument(o.scene_file + ": the scene has no predictor component (no holds to report)");
  for (const auto& h : scene.predictor->holds) bo.config.holds.push_back(h.hold);
  bo.config.use_sim_time = o.use_sim_time;
  bo.config.sensor_qos = o.reliable_sensors ? hn::transport::Qos::kReliable : hn::transport::Qos::kSensorData;
  hn::install_stop_handlers();
  const std::string to = bo.config.destination.address + ":" + std::to_string(bo.config.destination.port);
  if (o.transport == "inprocess") {
    auto bridge = std::make_shared<hb::InProcessBridge>(bo.config);
    hn::VoyageConfig vc{o.duration_s, 0.1, o.real_time, o.rate, {}, {}};
    vc.attach = [bridge](const std::shared_ptr<hn::transport::InProcessBus>& bus) { return bridge->attach(bus); };
    std::fprintf(stderr, "holdwatch_bridge: in-process voyage, IEC 61162-450 datagrams to %s\n", to.c_str());
    hn::run_voyage(scene, vc, [](const auto& w) { std::printf("%s\n", hn::describe(w).c_str()); });
    if (bridge->app()) std::fprintf(stderr, "holdwatch_bridge: %s\n", hb::summary(bridge->app()->stats()).c_str());
    return 0;
  }
  auto transport = hn::make_node_transport(o);
  hb::BridgeApp app(*transport, bo.config);
  std::fprintf(stderr, "holdwatch_bridge: %s transport, IEC 61162-450 datagrams to %s, ACN/HRM %s\n",
               o.transport.c_str(), to.c_str(),
               app.listen_port() > 0 ? ("on UDP port " + std::to_string(app.listen_port())).c_str() : "not received");
  const int status = app.run(&hn::stop_requested(), o.duration_s, o.idle_timeout_s);
  // Reliable writers (DDS) deliver what is in flight (an acknowledgement) before the endpoint goes.
  transport->spinFor(std::chrono::milliseconds(500));
  std::fprintf(stderr, "holdwatch_bridge: %s\n", hb::summary(app.stats()).c_str());
  if (!app.stats().last_problem.empty()) std::fprintf(stderr, "holdwatch_bridge: last problem: %s\n", app.stats().last_problem.c_str());
  return status;
}

int main(int argc, char** argv) {
  return hn::guarded_main("holdwatch_bridge_node", argc, argv, bridge_main);
}
