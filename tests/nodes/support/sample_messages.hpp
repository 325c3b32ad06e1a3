// Deterministic sample messages with a distinct value in every field (so that a swapped field
// cannot round-trip), used by the converter tests, the pub/sub tests and transport_peer.
// sample<T>(0) has empty arrays; sample<T>(i > 0) fills them with i-dependent lengths.
#pragma once

#include "nodes/messages.hpp"

namespace holdwatch::test_support {

namespace m = holdwatch::nodes::msg;

template <class T>
T sample(int i);

template <>
m::Header sample<m::Header>(int i);
template <>
m::Imu sample<m::Imu>(int i);
template <>
m::FluidPressure sample<m::FluidPressure>(int i);
template <>
m::DiagnosticArray sample<m::DiagnosticArray>(int i);
template <>
m::Clock sample<m::Clock>(int i);
template <>
m::CargoState sample<m::CargoState>(int i);
template <>
m::CargoForecast sample<m::CargoForecast>(int i);
template <>
m::StabilityWarning sample<m::StabilityWarning>(int i);
template <>
m::StabilityAck sample<m::StabilityAck>(int i);
template <>
m::Truth sample<m::Truth>(int i);

}  // namespace holdwatch::test_support
