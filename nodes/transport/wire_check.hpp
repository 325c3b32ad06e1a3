// Bounds checks of serialized messages before a middleware's generated code decodes them.
//
// roscpp's and lcm-gen's decoders size every variable-length array from a count read off the
// wire and allocate it before they look at how many bytes follow: a damaged count in a 100-byte
// message makes them allocate (and zero) gigabytes. These checks walk the bytes by the message
// definition instead, without allocating per element, and refuse a count that the remaining
// bytes cannot hold (each element takes at least its minimum encoded size, and at least one
// byte), a string or field running past the end, and a negative LCM dimension. A message that
// passes decodes with allocations bounded by a small multiple of its size.
//
// The definitions are the middleware's own: for ROS the full definition text of the type
// (ros::message_traits::definition, the type's fields first, then "MSG: pkg/Type" sections),
// for LCM the holdwatch .lcm files (msgs/lcm/, compiled in). No middleware headers here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace holdwatch::nodes::transport {

// Empty when `data` is a ROS 1 serialization of `type` ("pkg/Name") that stays inside its
// `size` bytes, else the reason, naming the field ("status[2].values: 4294967295 elements of
// diagnostic_msgs/KeyValue need at least ... bytes, 31 are left"). Throws std::invalid_argument
// for a definition it cannot parse.
std::string rosWireProblem(const std::string& type, const std::string& definition,
                           const std::uint8_t* data, std::size_t size);

// The same for an LCM encoding of holdwatch_lcm type `type` ("DiagnosticArray"), starting with
// its 8-byte fingerprint (not checked here).
std::string lcmWireProblem(const std::string& type, const std::uint8_t* data, std::size_t size);

}  // namespace holdwatch::nodes::transport
