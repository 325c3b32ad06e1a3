// The node executables' settings from the middleware's parameter server (ROS 1): the ROS way to
// configure a node (rosparam set, a launch file's <param>s), under the command line: a flag
// given overrides its parameter, and a parameter fills in what the flags left out. Read once,
// before the scene is loaded (the run's scene, pacing and QoS are fixed), then kept by the
// transport across a roscore restart (nodes/transport/parameters.hpp). Transports without a
// parameter server: the command line alone.
//
//   parameter              type               as the flag                nodes
//   ~scene                 string             --scene                    all
//   ~set                   list of strings    --set, each key.path=value all (the flags' come
//                          (or one string)                                after: they win)
//   ~holds                 list of integers   --set predictor.holds=[..] predictor, bridge
//   ~duration              number >= 0 [s]    --duration                 all
//   ~reliable_sensors      boolean            --reliable-sensors         all
//   /use_sim_time          boolean            --use-sim-time             all
//   ~real_time             boolean            --real-time                simulator
//   ~rate                  number > 0 [-]     --rate (implies real time) simulator
//   ~wait_for_subscribers  integer >= 0       --wait-for-subscribers     simulator
//   ~deterministic         boolean            --deterministic            predictor
//   ~state_period          number >= 0 [s]    --state-period             predictor
//   ~idle_timeout          number >= 0 [s]    --idle-timeout             predictor, bridge
// The bridge node's own parameters: nodes/mains/holdwatch_bridge_node.cpp. A boolean flag can
// only switch a setting on; without the flag the parameter decides. A value of the wrong type
// or out of range is refused at start with the parameter's full name, the value and the reason.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "nodes/node_options.hpp"
#include "nodes/transport/parameters.hpp"
#include "nodes/transport/transport.hpp"

namespace holdwatch::nodes {

/// Typed reads of one node's parameters. Each throws std::invalid_argument
/// "parameter /<node>/<name>: needs <what>, got <value> (<type>)" for a value of another type or
/// out of range; nullopt when the parameter is not set. Integers are accepted as numbers.
class ParameterReader {
 public:
  explicit ParameterReader(transport::ParameterServer& server) : server_(server) {}

  /// The parameter's full name, for messages.
  std::string resolve(const std::string& name) const { return server_.resolve(name); }

  /// The value as it is, of any type.
  std::optional<transport::ParamValue> value(const std::string& name);
  std::optional<bool> boolean(const std::string& name);
  /// A finite number >= min (> min when !inclusive).
  std::optional<double> number(const std::string& name, double min, bool inclusive = true);
  std::optional<long> integer(const std::string& name, long min);
  /// A non-empty string.
  std::optional<std::string> text(const std::string& name);
  /// A list of strings; one string is a list of one.
  std::optional<std::vector<std::string>> texts(const std::string& name);
  /// A non-empty list of integers >= min.
  std::optional<std::vector<long>> integers(const std::string& name, long min);

  /// Throws the error above for `name`.
  [[noreturn]] void fail(const std::string& name, const std::string& needs,
                         const transport::ParamValue& got) const;
  /// Asks the server to keep every parameter read so far, set or not (after a restart of the
  /// server: put back, or reported when changed).
  void keep();

 private:
  transport::ParameterServer& server_;
  std::vector<std::string> read_;
};

/// Fills `o` from the parameters of `kind` wherever the command line (o.given) left a setting;
/// the parameter of a flag that was given is not read.
void read_node_parameters(ParameterReader& reader, NodeKind kind, NodeOptions& o);
/// The same from the transport's parameter server, then keep(); nothing without a server.
void read_node_parameters(transport::Transport& transport, NodeKind kind, NodeOptions& o);

}  // namespace holdwatch::nodes
