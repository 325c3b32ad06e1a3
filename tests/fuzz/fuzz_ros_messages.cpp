// ROS 1 deserialization of every holdwatch topic type as the bag reader does it: the bounds
// check by the message definition (wire_check.hpp), roscpp's deserializer, then the converter
// to the plain message. The first byte picks the type, the rest is the serialized message.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "nodes/transport/wire_check.hpp"
#include "nodes/transport/ros_converters.hpp"

namespace {

namespace tr = holdwatch::nodes::transport;

template <class Ros>
void decode(const std::uint8_t* data, std::size_t size) {
  const std::string problem = holdwatch::nodes::transport::rosWireProblem(
      ros::message_traits::datatype<Ros>(), ros::message_traits::definition<Ros>(), data, size);
  if (!problem.empty()) return;
  Ros m;
  // roscpp's stream API takes a non-const buffer; it only reads from it.
  ros::serialization::IStream in(const_cast<std::uint8_t*>(data), static_cast<std::uint32_t>(size));
  try {
    ros::serialization::deserialize(in, m);
  } catch (const ros::serialization::StreamOverrunException&) {
    // The check passed, so roscpp must not run out of bytes.
    __builtin_trap();
  }
  try {
    tr::RosConverter::fromMessage(m);
  } catch (const std::invalid_argument&) {
    // A value the plain message cannot hold (an enum out of range, a bad time): refused.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > (1u << 20)) return 0;
  const std::uint8_t* p = data + 1;
  const std::size_t n = size - 1;
  switch (data[0] % 9) {
    case 0: decode<sensor_msgs::Imu>(p, n); break;
    case 1: decode<sensor_msgs::FluidPressure>(p, n); break;
    case 2: decode<diagnostic_msgs::DiagnosticArray>(p, n); break;
    case 3: decode<rosgraph_msgs::Clock>(p, n); break;
    case 4: decode<holdwatch_msgs::CargoState>(p, n); break;
    case 5: decode<holdwatch_msgs::CargoForecast>(p, n); break;
    case 6: decode<holdwatch_msgs::StabilityWarning>(p, n); break;
    case 7: decode<holdwatch_msgs::StabilityAck>(p, n); break;
    default: decode<holdwatch_msgs::Truth>(p, n); break;
  }
  return 0;
}
