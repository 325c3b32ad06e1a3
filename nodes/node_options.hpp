// Command line of the node executables (holdwatch_simulator_node, holdwatch_predictor_node),
// shared so that both mains stay a few lines: options, the transport they select, the app
// configurations they set, the in-process voyage, and a stop flag set by SIGINT/SIGTERM.
//
//   --transport inprocess|ros|lcm|dds   default inprocess (then the main runs the in-process
//                                       voyage: simulator and predictor in this one process)
//   --scene <file.yaml>                 required; --set key.path=value overrides scene keys
//   --lcm-url tcpq://127.0.0.1:<port>   LCM hub (default tcpq://127.0.0.1:7700); memq:// too
//   --dds-domain <id>                   Fast DDS domain (default 0); --dds-udp-only: no SHM;
//   --dds-profile <xml>                 a Fast DDS XML profile (loopback only)
//   --dds-security <dir>                DDS Security with the documents of
//                                       scripts/make_dds_security.sh; --dds-identity <name>
//                                       picks the certificate (default the node's role:
//                                       simulator, predictor, bridge)
//   --ros-master <uri>                  default $ROS_MASTER_URI, else http://127.0.0.1:11311
//   --real-time                         simulator: pace by the wall clock; --rate <x> sets the
//                                       speed-up (implies --real-time)
//   --duration <s>                      simulated time to run (default: the scene's)
//   --use-sim-time                      simulator: stamps are sim time and /clock is published;
//                                       predictor: its receive clock is /clock
//   --deterministic                     predictor: stamp-ordered deterministic mode (replay, tests)
//   --reliable-sensors                  IMU and pressure topics reliable (both nodes must agree)
//   --state-period <s>                  predictor: /cargo/<k>/state period (0: every IMU sample)
//   --idle-timeout <s>                  predictor: exit 2 after this long without input
//   --node-name <name>                  ROS node / DDS participant name (else roslaunch's
//                                       __name:=, else the node's own)
//   --wait-for-subscribers <n>          simulator: wait for n subscribers of /hull/imu and of
//                                       each pressure topic before the first sample
// Over ROS the same settings also come from the parameter server (nodes/node_parameters.hpp);
// a flag given here overrides its parameter.
#pragma once

#include <atomic>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "nodes/transport/transport.hpp"
#include "nodes/transport/transport_options.hpp"
#include "scene/scene.hpp"

namespace holdwatch::nodes {

struct SimulatorConfig;
struct PredictorAppConfig;

enum class NodeKind { kSimulator, kPredictor, kBridge };

struct NodeOptions {
  std::string transport = "inprocess";
  std::string scene_file;
  std::vector<scene::Override> overrides;
  transport::TransportOptions transport_options;
  bool real_time = false;
  double rate = 1.0;
  double duration_s = 0;
  bool use_sim_time = false;
  bool deterministic = false;
  bool reliable_sensors = false;
  double state_period_s = 1.0;
  double idle_timeout_s = 0;
  std::string node_name;
  int wait_for_subscribers = 0;
  std::set<std::string>
      given;  ///< options on the command line ("--rate"): their parameters are not read
};

/// Parses argv; throws std::invalid_argument with the reason (unknown option, missing value).
NodeOptions parse_node_options(int argc, char** argv, const std::string& default_node_name);
std::string node_usage(const std::string& program);

/// The scene the options name, with their overrides; throws std::invalid_argument when none is
/// named (by --scene or the parameter ~scene), SceneError for a bad one.
scene::Scene load_node_scene(const NodeOptions& o);

/// Set by SIGINT / SIGTERM once install_stop_handlers() ran.
const std::atomic<bool>& stop_requested();
void install_stop_handlers();

/// The transport the options name (ROS node / DDS participant named after the node).
std::unique_ptr<transport::Transport> make_node_transport(const NodeOptions& o);

/// What the simulator and predictor mains start from.
struct NodeStart {
  NodeOptions options;
  std::unique_ptr<transport::Transport> transport;  ///< none for --transport inprocess
  scene::Scene scene;
};

/// Parses argv; for a transport other than inprocess connects it and reads the node's
/// parameters through it (they may name the scene); loads the scene (a predictor's must have a
/// predictor component) and installs the stop handlers. Throws as the steps it runs.
NodeStart start_node(int argc, char** argv, NodeKind kind);

SimulatorConfig simulator_config(const NodeOptions& o);
PredictorAppConfig predictor_config(const NodeOptions& o);

/// --transport inprocess: the whole voyage in this process, each warning printed as published.
/// Returns the exit status (0).
int run_inprocess_voyage(const NodeStart& node, const PredictorAppConfig& predictor);

/// After a run: reliable writers (DDS) deliver what is in flight before the endpoint goes away.
void deliver_in_flight(transport::Transport& transport);

/// Runs main_body, printing any exception to stderr as "<program>: <what>" (exit status 1).
int guarded_main(const std::string& program, int argc, char** argv, int (*main_body)(int, char**));

}  // namespace holdwatch::nodes
