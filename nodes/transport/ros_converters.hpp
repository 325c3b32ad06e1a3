// Plain structs <-> ROS 1 messages (standard types where they fit, holdwatch_msgs otherwise).
// toMessage() throws std::invalid_argument on values ROS cannot carry (negative stamps,
// unequal forecast array lengths); fromMessage() throws on enum values out of range.
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>
#include <holdwatch_msgs/CargoForecast.h>
#include <holdwatch_msgs/CargoState.h>
#include <holdwatch_msgs/StabilityAck.h>
#include <holdwatch_msgs/StabilityWarning.h>
#include <holdwatch_msgs/Truth.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>

#include "nodes/messages.hpp"

namespace holdwatch::nodes::transport {

struct RosConverter {
  static ros::Time toMessage(msg::TimeNs t_ns);
  static msg::TimeNs fromMessage(const ros::Time& t);
  static std_msgs::Header toMessage(const msg::Header& m);
  static msg::Header fromMessage(const std_msgs::Header& m);

  static sensor_msgs::Imu toMessage(const msg::Imu& m);
  static msg::Imu fromMessage(const sensor_msgs::Imu& m);
  static sensor_msgs::FluidPressure toMessage(const msg::FluidPressure& m);
  static msg::FluidPressure fromMessage(const sensor_msgs::FluidPressure& m);
  static diagnostic_msgs::DiagnosticArray toMessage(const msg::DiagnosticArray& m);
  static msg::DiagnosticArray fromMessage(const diagnostic_msgs::DiagnosticArray& m);
  static rosgraph_msgs::Clock toMessage(const msg::Clock& m);
  static msg::Clock fromMessage(const rosgraph_msgs::Clock& m);
  static holdwatch_msgs::CargoState toMessage(const msg::CargoState& m);
  static msg::CargoState fromMessage(const holdwatch_msgs::CargoState& m);
  static holdwatch_msgs::CargoForecast toMessage(const msg::CargoForecast& m);
  static msg::CargoForecast fromMessage(const holdwatch_msgs::CargoForecast& m);
  static holdwatch_msgs::StabilityWarning toMessage(const msg::StabilityWarning& m);
  static msg::StabilityWarning fromMessage(const holdwatch_msgs::StabilityWarning& m);
  static holdwatch_msgs::StabilityAck toMessage(const msg::StabilityAck& m);
  static msg::StabilityAck fromMessage(const holdwatch_msgs::StabilityAck& m);
  static holdwatch_msgs::Truth toMessage(const msg::Truth& m);
  static msg::Truth fromMessage(const holdwatch_msgs::Truth& m);
};

}  // namespace holdwatch::nodes::transport
