// Plain structs <-> ROS 1 messages (standard types where they fit, holdwatch_msgs otherwise):
// the shared mapping of message_converter.hpp over the genmsg types. ROS has no length fields.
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

#include "nodes/transport/message_converter.hpp"

namespace holdwatch::nodes::transport {

/// The ROS 1 type of each message (the traits of Converter).
struct RosWire : NoLengthFields {
  using Time = ros::Time;
  using Header = std_msgs::Header;
  using Imu = sensor_msgs::Imu;
  using FluidPressure = sensor_msgs::FluidPressure;
  using DiagnosticArray = diagnostic_msgs::DiagnosticArray;
  using Clock = rosgraph_msgs::Clock;
  using CargoState = holdwatch_msgs::CargoState;
  using CargoForecast = holdwatch_msgs::CargoForecast;
  using StabilityWarning = holdwatch_msgs::StabilityWarning;
  using StabilityAck = holdwatch_msgs::StabilityAck;
  using Truth = holdwatch_msgs::Truth;
};

using RosConverter = Converter<RosWire>;
extern template struct Converter<RosWire>;  // instantiated once, in ros_converters.cpp

}  // namespace holdwatch::nodes::transport
