// Checks shared by the converters of every transport: time splitting and enum ranges.
// Everything here throws std::invalid_argument on values the wire formats cannot carry.
#pragma once

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "nodes/messages.hpp"

namespace holdwatch::nodes::transport::convert {

struct SecNsec {
  std::uint32_t sec;   // [s]
  std::uint32_t nsec;  // [ns] 0..999999999
};

inline SecNsec split_stamp(msg::TimeNs t_ns) {
  constexpr std::int64_t kNs = 1000000000;
  if (t_ns < 0 || t_ns / kNs > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("stamp " + std::to_string(t_ns) +
                                " ns is outside the range of (uint32 sec, nsec) time");
  }
  return {static_cast<std::uint32_t>(t_ns / kNs), static_cast<std::uint32_t>(t_ns % kNs)};
}

inline msg::TimeNs join_stamp(std::uint32_t sec, std::uint32_t nsec) {
  if (nsec > 999999999u) throw std::invalid_argument("time nsec field above 999999999");
  return static_cast<msg::TimeNs>(sec) * 1000000000 + static_cast<msg::TimeNs>(nsec);
}

template <class E>
E enum_from_wire(int value, int lo, int hi, const char* what) {
  if (value < lo || value > hi) {
    throw std::invalid_argument(std::string(what) + " value " + std::to_string(value) +
                                " out of range " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  return static_cast<E>(value);
}

inline msg::DiagnosticLevel level_from_wire(int v) {
  return enum_from_wire<msg::DiagnosticLevel>(v, 0, 3, "DiagnosticStatus.level");
}
inline msg::ModelHealth health_from_wire(int v) {
  return enum_from_wire<msg::ModelHealth>(v, 0, 2, "CargoState.model_health");
}
inline msg::AlertPriority priority_from_wire(int v) {
  return enum_from_wire<msg::AlertPriority>(v, 1, 3, "StabilityWarning.priority");
}
inline msg::AlertState state_from_wire(int v) {
  return enum_from_wire<msg::AlertState>(v, 0, 4, "StabilityWarning.state");
}
inline msg::AckCommand command_from_wire(int v) {
  return enum_from_wire<msg::AckCommand>(v, 1, 4, "StabilityAck.command");
}

// Wire formats that share one length for the forecast arrays (LCM) need equal lengths.
inline void check_forecast_lengths(const msg::CargoForecast& f) {
  const std::size_t n = f.times_s.size();
  for (const auto* v :
       {&f.liquefied_fraction_p10, &f.liquefied_fraction_p50, &f.liquefied_fraction_p90,
        &f.heeling_moment_nm_p10, &f.heeling_moment_nm_p50, &f.heeling_moment_nm_p90,
        &f.heel_angle_rad_p10, &f.heel_angle_rad_p50, &f.heel_angle_rad_p90,
        &f.residual_gz_area_mrad_p10, &f.residual_gz_area_mrad_p50, &f.residual_gz_area_mrad_p90}) {
    if (v->size() != n) {
      throw std::invalid_argument(
          "CargoForecast: every percentile array needs times_s.size() = " + std::to_string(n) +
          " entries, one has " + std::to_string(v->size()));
    }
  }
}

// Containers on the wire count with int32.
inline std::int32_t wire_length(std::size_t n) {
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("array too long for the wire format");
  }
  return static_cast<std::int32_t>(n);
}

}  // namespace holdwatch::nodes::transport::convert
