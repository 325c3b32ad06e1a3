#include "nodes/node_options.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

#include "nodes/node_parameters.hpp"
#include "nodes/predictor_app.hpp"
#include "nodes/simulator_app.hpp"
#include "nodes/transport/transport_factory.hpp"
#include "nodes/voyage.hpp"

namespace holdwatch::nodes {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) {
  g_stop.store(true);
}

double to_number(const std::string& option, const std::string& value) {
  try {
    std::size_t used = 0;
    const double v = std::stod(value, &used);
    if (used == value.size()) return v;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(option + " needs a number, got '" + value + "'");
}

}  // namespace

std::string node_usage(const std::string& program) {
  return "usage: " + program +
         " --scene <file.yaml> [--transport inprocess|ros|lcm|dds] [--set key=value]...\n"
         "  [--lcm-url tcpq://127.0.0.1:<port>] [--dds-domain <id>] [--dds-udp-only] "
         "[--dds-profile <xml>]\n"
         "  [--dds-security <dir> [--dds-identity <name>]]\n"
         "  [--ros-master <uri>] [--real-time] [--rate <x>] [--duration <s>] [--use-sim-time]\n"
         "  [--deterministic] [--reliable-sensors] [--state-period <s>] [--idle-timeout <s>] "
         "[--node-name <name>]\n"
         "  [--wait-for-subscribers <n>]\n";
}

NodeOptions parse_node_options(int argc, char** argv, const std::string& default_node_name) {
  NodeOptions o;
  o.node_name = default_node_name;
  std::string launch_name;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    // ROS remappings and special names added by roslaunch (__name:=..., __log:=..., a:=b) are
    // for ros::init, not for us; the node's name is, since its private parameters live under it.
    if (a.find(":=") != std::string::npos) {
      if (a.rfind("__name:=", 0) == 0) launch_name = a.substr(8);
      continue;
    }
    if (a.rfind("--", 0) == 0) o.given.insert(a);
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--transport") {
      o.transport = value();
    } else if (a == "--scene") {
      o.scene_file = value();
    } else if (a == "--set") {
      o.overrides.push_back(scene::parse_override(value()));
    } else if (a == "--lcm-url") {
      o.transport_options.lcm.url = value();
    } else if (a == "--dds-domain") {
      o.transport_options.dds.domain_id = static_cast<int>(to_number(a, value()));
    } else if (a == "--dds-udp-only") {
      o.transport_options.dds.shared_memory = false;
    } else if (a == "--dds-profile") {
      o.transport_options.dds.profile_file = value();
    } else if (a == "--dds-security") {
      o.transport_options.dds.security.directory = value();
    } else if (a == "--dds-identity") {
      o.transport_options.dds.security.identity = value();
    } else if (a == "--ros-master") {
      o.transport_options.ros.master_uri = value();
    } else if (a == "--real-time") {
      o.real_time = true;
    } else if (a == "--rate") {
      o.rate = to_number(a, value());
      o.real_time = true;
      if (!(o.rate > 0)) throw std::invalid_argument("--rate must be > 0");
    } else if (a == "--duration") {
      o.duration_s = to_number(a, value());
    } else if (a == "--use-sim-time") {
      o.use_sim_time = true;
    } else if (a == "--deterministic") {
      o.deterministic = true;
    } else if (a == "--reliable-sensors") {
      o.reliable_sensors = true;
    } else if (a == "--state-period") {
      o.state_period_s = to_number(a, value());
    } else if (a == "--idle-timeout") {
      o.idle_timeout_s = to_number(a, value());
    } else if (a == "--wait-for-subscribers") {
      o.wait_for_subscribers = static_cast<int>(to_number(a, value()));
    } else if (a == "--node-name") {
      o.node_name = value();
    } else if (a == "--help" || a == "-h") {
      throw std::invalid_argument(node_usage(argv[0]));
    } else {
      throw std::invalid_argument("unknown option '" + a + "'\n" + node_usage(argv[0]));
    }
  }
  if (!launch_name.empty() && !o.given.count("--node-name")) o.node_name = launch_name;
  o.transport_options.ros.node_name = o.node_name;
  o.transport_options.dds.participant_name = o.node_name;
  // The DDS Security identity is the node's role (holdwatch_predictor: predictor), whatever its
  // node name: the permissions grant by role.
  const std::string prefix = "holdwatch_";
  if (o.transport_options.dds.security.identity.empty()) {
    o.transport_options.dds.security.identity = default_node_name.rfind(prefix, 0) == 0
                                                    ? default_node_name.substr(prefix.size())
                                                    : default_node_name;
  }
  return o;
}

scene::Scene load_node_scene(const NodeOptions& o) {
  if (o.scene_file.empty()) {
    throw std::invalid_argument(
        "--scene <file.yaml> is required (over ROS: or the parameter ~scene)");
  }
  return scene::load_scene(o.scene_file, o.overrides);
}

const std::atomic<bool>& stop_requested() {
  return g_stop;
}

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

std::unique_ptr<transport::Transport> make_node_transport(const NodeOptions& o) {
  return transport::makeTransport(o.transport, o.transport_options);
}

NodeStart start_node(int argc, char** argv, NodeKind kind) {
  const char* name = kind == NodeKind::kSimulator   ? "holdwatch_simulator"
                     : kind == NodeKind::kPredictor ? "holdwatch_predictor"
                                                    : "holdwatch_bridge";
  NodeOptions o = parse_node_options(argc, argv, name);
  // The parameters (read through the transport) may name the scene: connect first.
  std::unique_ptr<transport::Transport> t;
  if (o.transport != "inprocess") {
    t = make_node_transport(o);
    read_node_parameters(*t, kind, o);
  }
  scene::Scene scene = load_node_scene(o);
  if (kind == NodeKind::kPredictor && !scene.predictor)
    throw std::invalid_argument(o.scene_file + ": the scene has no predictor component");
  install_stop_handlers();
  return NodeStart{std::move(o), std::move(t), std::move(scene)};
}

SimulatorConfig simulator_config(const NodeOptions& o) {
  SimulatorConfig c;
  c.duration_s = o.duration_s;
  c.real_time = o.real_time;
  c.rate = o.rate;
  c.node_name = o.node_name;
  c.wait_for_subscribers = o.wait_for_subscribers;
  c.sensor_qos = o.reliable_sensors ? transport::Qos::kReliable : transport::Qos::kSensorData;
  // Live without sim time: stamps are Unix time from the start of the run.
  if (o.real_time && !o.use_sim_time) {
    c.stamp_origin_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                            std::chrono::system_clock::now().time_since_epoch())
                            .count();
  }
  return c;
}

PredictorAppConfig predictor_config(const NodeOptions& o) {
  PredictorAppConfig c;
  c.deterministic = o.deterministic;
  c.use_sim_time = o.use_sim_time;
  c.duration_s = o.duration_s;
  c.state_period_s = o.state_period_s;
  c.node_name = o.node_name;
  c.sensor_qos = o.reliable_sensors ? transport::Qos::kReliable : transport::Qos::kSensorData;
  return c;
}

int run_inprocess_voyage(const NodeStart& node, const PredictorAppConfig& predictor) {
  const NodeOptions& o = node.options;
  run_voyage(node.scene, VoyageConfig{o.duration_s, 0.1, o.real_time, o.rate, predictor, {}},
             [](const auto& w) { std::printf("%s\n", describe(w).c_str()); });
  return 0;
}

void deliver_in_flight(transport::Transport& transport) {
  transport.spinFor(std::chrono::milliseconds(500));
}

int guarded_main(const std::string& program, int argc, char** argv, int (*main_body)(int, char**)) {
  try {
    return main_body(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace holdwatch::nodes
