#include "nodes/transport/lcm_converters.hpp"

#include <algorithm>
#include <stdexcept>

#include "nodes/transport/convert_common.hpp"

namespace holdwatch::nodes::transport {

namespace {
holdwatch_lcm::Vector3 toLcm(const msg::Vector3& v) {
  holdwatch_lcm::Vector3 r;
  r.x = v.x;
  r.y = v.y;
  r.z = v.z;
  return r;
}
msg::Vector3 fromLcm(const holdwatch_lcm::Vector3& v) {
  return {v.x, v.y, v.z};
}

template <class A>
void copyCov(const A& from, double (&to)[9]) {
  std::copy(from.begin(), from.end(), to);
}
template <class A>
void copyCov(const double (&from)[9], A& to) {
  std::copy(from, from + 9, to.begin());
}
// A decoded LCM message has length fields and vectors in step; check anyway, cheaply.
template <class V>
void checkLength(const V& v, std::int32_t n, const char* what) {
  if (n < 0 || v.size() != static_cast<std::size_t>(n)) {
    throw std::invalid_argument(std::string("LCM ") + what + ": length field disagrees");
  }
}
}  // namespace

holdwatch_lcm::Time LcmConverter::toMessage(msg::TimeNs t_ns) {
  const auto t = convert::splitStamp(t_ns);
  holdwatch_lcm::Time r;
  r.sec = static_cast<std::int32_t>(t.sec);
  r.nsec = static_cast<std::int32_t>(t.nsec);
  return r;
}
msg::TimeNs LcmConverter::fromMessage(const holdwatch_lcm::Time& t) {
  return convert::joinStamp(static_cast<std::uint32_t>(t.sec), static_cast<std::uint32_t>(t.nsec));
}

holdwatch_lcm::Header LcmConverter::toMessage(const msg::Header& m) {
  holdwatch_lcm::Header r;
  r.seq = static_cast<std::int32_t>(m.seq);
  r.stamp = toMessage(m.stamp_ns);
  r.frame_id = m.frame_id;
  return r;
}
msg::Header LcmConverter::fromMessage(const holdwatch_lcm::Header& m) {
  return {static_cast<std::uint32_t>(m.seq), fromMessage(m.stamp), m.frame_id};
}

holdwatch_lcm::Imu LcmConverter::toMessage(const msg::Imu& m) {
  holdwatch_lcm::Imu r;
  r.header = toMessage(m.header);
  r.orientation.x = m.orientation.x;
  r.orientation.y = m.orientation.y;
  r.orientation.z = m.orientation.z;
  r.orientation.w = m.orientation.w;
  copyCov(m.orientation_covariance_rad2, r.orientation_covariance);
  r.angular_velocity = toLcm(m.angular_velocity_rad_s);
  copyCov(m.angular_velocity_covariance_rad2_s2, r.angular_velocity_covariance);
  r.linear_acceleration = toLcm(m.linear_acceleration_m_s2);
  copyCov(m.linear_acceleration_covariance_m2_s4, r.linear_acceleration_covariance);
  return r;
}
msg::Imu LcmConverter::fromMessage(const holdwatch_lcm::Imu& m) {
  msg::Imu r;
  r.header = fromMessage(m.header);
  r.orientation = {m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w};
  copyCov(m.orientation_covariance, r.orientation_covariance_rad2);
  r.angular_velocity_rad_s = fromLcm(m.angular_velocity);
  copyCov(m.angular_velocity_covariance, r.angular_velocity_covariance_rad2_s2);
  r.linear_acceleration_m_s2 = fromLcm(m.linear_acceleration);
  copyCov(m.linear_acceleration_covariance, r.linear_acceleration_covariance_m2_s4);
  return r;
}

holdwatch_lcm::FluidPressure LcmConverter::toMessage(const msg::FluidPressure& m) {
  holdwatch_lcm::FluidPressure r;
  r.header = toMessage(m.header);
  r.fluid_pressure = m.fluid_pressure_pa;
  r.variance = m.variance_pa2;
  return r;
}
msg::FluidPressure LcmConverter::fromMessage(const holdwatch_lcm::FluidPressure& m) {
  return {fromMessage(m.header), m.fluid_pressure, m.variance};
}

holdwatch_lcm::DiagnosticArray LcmConverter::toMessage(const msg::DiagnosticArray& m) {
  holdwatch_lcm::DiagnosticArray r;
  r.header = toMessage(m.header);
  for (const auto& s : m.status) {
    holdwatch_lcm::DiagnosticStatus ls;
    ls.level = static_cast<std::int8_t>(s.level);
    ls.name = s.name;
    ls.message = s.message;
    ls.hardware_id = s.hardware_id;
    for (const auto& kv : s.values) {
      holdwatch_lcm::KeyValue lkv;
      lkv.key = kv.key;
      lkv.value = kv.value;
      ls.values.push_back(lkv);
    }
    ls.n_values = convert::wireLength(ls.values.size());
    r.status.push_back(ls);
  }
  r.n_status = convert::wireLength(r.status.size());
  return r;
}
msg::DiagnosticArray LcmConverter::fromMessage(const holdwatch_lcm::DiagnosticArray& m) {
  checkLength(m.status, m.n_status, "DiagnosticArray.status");
  msg::DiagnosticArray r;
  r.header = fromMessage(m.header);
  for (const auto& s : m.status) {
    checkLength(s.values, s.n_values, "DiagnosticStatus.values");
    msg::DiagnosticStatus ps;
    ps.level = convert::levelFromWire(s.level);
    ps.name = s.name;
    ps.message = s.message;
    ps.hardware_id = s.hardware_id;
    for (const auto& kv : s.values) ps.values.push_back({kv.key, kv.value});
    r.status.push_back(std::move(ps));
  }
  return r;
}

holdwatch_lcm::Clock LcmConverter::toMessage(const msg::Clock& m) {
  holdwatch_lcm::Clock r;
  r.clock = toMessage(m.clock_ns);
  return r;
}
msg::Clock LcmConverter::fromMessage(const holdwatch_lcm::Clock& m) {
  return {fromMessage(m.clock)};
}

holdwatch_lcm::CargoState LcmConverter::toMessage(const msg::CargoState& m) {
  holdwatch_lcm::CargoState r;
  r.header = toMessage(m.header);
  r.hold_index = m.hold_index;
  r.liquefied_fraction = m.liquefied_fraction;
  r.mean_saturation = m.mean_saturation;
  r.cog_shift_y = m.cog_shift_y_m;
  r.cog_shift_z = m.cog_shift_z_m;
  r.cargo_moment = m.cargo_moment_nm;
  r.liquefied_fraction_p10 = m.liquefied_fraction_p10;
  r.liquefied_fraction_p50 = m.liquefied_fraction_p50;
  r.liquefied_fraction_p90 = m.liquefied_fraction_p90;
  r.cargo_moment_p10 = m.cargo_moment_nm_p10;
  r.cargo_moment_p50 = m.cargo_moment_nm_p50;
  r.cargo_moment_p90 = m.cargo_moment_nm_p90;
  r.saturation_spread = m.saturation_spread;
  r.ensemble_members = m.ensemble_members;
  r.pore_pressure = m.pore_pressure_pa;
  r.n_pore_pressure = convert::wireLength(r.pore_pressure.size());
  r.model_health = static_cast<std::uint8_t>(m.model_health);
  return r;
}
msg::CargoState LcmConverter::fromMessage(const holdwatch_lcm::CargoState& m) {
  checkLength(m.pore_pressure, m.n_pore_pressure, "CargoState.pore_pressure");
  msg::CargoState r;
  r.header = fromMessage(m.header);
  r.hold_index = m.hold_index;
  r.liquefied_fraction = m.liquefied_fraction;
  r.mean_saturation = m.mean_saturation;
  r.cog_shift_y_m = m.cog_shift_y;
  r.cog_shift_z_m = m.cog_shift_z;
  r.cargo_moment_nm = m.cargo_moment;
  r.liquefied_fraction_p10 = m.liquefied_fraction_p10;
  r.liquefied_fraction_p50 = m.liquefied_fraction_p50;
  r.liquefied_fraction_p90 = m.liquefied_fraction_p90;
  r.cargo_moment_nm_p10 = m.cargo_moment_p10;
  r.cargo_moment_nm_p50 = m.cargo_moment_p50;
  r.cargo_moment_nm_p90 = m.cargo_moment_p90;
  r.saturation_spread = m.saturation_spread;
  r.ensemble_members = m.ensemble_members;
  r.pore_pressure_pa = m.pore_pressure;
  r.model_health = convert::healthFromWire(m.model_health);
  return r;
}

holdwatch_lcm::CargoForecast LcmConverter::toMessage(const msg::CargoForecast& m) {
  convert::checkForecastLengths(m);
  holdwatch_lcm::CargoForecast r;
  r.header = toMessage(m.header);
  r.horizon = m.horizon_s;
  r.n_times = convert::wireLength(m.times_s.size());
  r.times = m.times_s;
  r.liquefied_fraction_p10 = m.liquefied_fraction_p10;
  r.liquefied_fraction_p50 = m.liquefied_fraction_p50;
  r.liquefied_fraction_p90 = m.liquefied_fraction_p90;
  r.heeling_moment_p10 = m.heeling_moment_nm_p10;
  r.heeling_moment_p50 = m.heeling_moment_nm_p50;
  r.heeling_moment_p90 = m.heeling_moment_nm_p90;
  r.heel_angle_p10 = m.heel_angle_rad_p10;
  r.heel_angle_p50 = m.heel_angle_rad_p50;
  r.heel_angle_p90 = m.heel_angle_rad_p90;
  r.residual_gz_area_p10 = m.residual_gz_area_mrad_p10;
  r.residual_gz_area_p50 = m.residual_gz_area_mrad_p50;
  r.residual_gz_area_p90 = m.residual_gz_area_mrad_p90;
  for (const auto& t : m.thresholds) {
    holdwatch_lcm::ThresholdForecast lt;
    lt.name = t.name;
    lt.probability = t.probability;
    lt.time_to_crossing_p10 = t.time_to_crossing_s_p10;
    lt.time_to_crossing_p50 = t.time_to_crossing_s_p50;
    lt.time_to_crossing_p90 = t.time_to_crossing_s_p90;
    r.thresholds.push_back(lt);
  }
  r.n_thresholds = convert::wireLength(r.thresholds.size());
  return r;
}
msg::CargoForecast LcmConverter::fromMessage(const holdwatch_lcm::CargoForecast& m) {
  checkLength(m.times, m.n_times, "CargoForecast.times");
  checkLength(m.thresholds, m.n_thresholds, "CargoForecast.thresholds");
  msg::CargoForecast r;
  r.header = fromMessage(m.header);
  r.horizon_s = m.horizon;
  r.times_s = m.times;
  r.liquefied_fraction_p10 = m.liquefied_fraction_p10;
  r.liquefied_fraction_p50 = m.liquefied_fraction_p50;
  r.liquefied_fraction_p90 = m.liquefied_fraction_p90;
  r.heeling_moment_nm_p10 = m.heeling_moment_p10;
  r.heeling_moment_nm_p50 = m.heeling_moment_p50;
  r.heeling_moment_nm_p90 = m.heeling_moment_p90;
  r.heel_angle_rad_p10 = m.heel_angle_p10;
  r.heel_angle_rad_p50 = m.heel_angle_p50;
  r.heel_angle_rad_p90 = m.heel_angle_p90;
  r.residual_gz_area_mrad_p10 = m.residual_gz_area_p10;
  r.residual_gz_area_mrad_p50 = m.residual_gz_area_p50;
  r.residual_gz_area_mrad_p90 = m.residual_gz_area_p90;
  for (const auto& t : m.thresholds) {
    r.thresholds.push_back({t.name, t.probability, t.time_to_crossing_p10, t.time_to_crossing_p50,
                            t.time_to_crossing_p90});
  }
  convert::checkForecastLengths(r);
  return r;
}

holdwatch_lcm::StabilityWarning LcmConverter::toMessage(const msg::StabilityWarning& m) {
  holdwatch_lcm::StabilityWarning r;
  r.header = toMessage(m.header);
  r.priority = static_cast<std::uint8_t>(m.priority);
  r.state = static_cast<std::uint8_t>(m.state);
  r.alert_id = m.alert_id;
  r.instance = m.instance;
  r.revision = m.revision;
  r.escalation_count = m.escalation_count;
  r.text = m.text;
  r.cause = m.cause;
  r.time_to_breach = m.time_to_breach_s;
  r.source_quantity = m.source_quantity;
  r.value = m.value;
  r.threshold = m.threshold;
  return r;
}
msg::StabilityWarning LcmConverter::fromMessage(const holdwatch_lcm::StabilityWarning& m) {
  msg::StabilityWarning r;
  r.header = fromMessage(m.header);
  r.priority = convert::priorityFromWire(m.priority);
  r.state = convert::stateFromWire(m.state);
  r.alert_id = m.alert_id;
  r.instance = m.instance;
  r.revision = m.revision;
  r.escalation_count = m.escalation_count;
  r.text = m.text;
  r.cause = m.cause;
  r.time_to_breach_s = m.time_to_breach;
  r.source_quantity = m.source_quantity;
  r.value = m.value;
  r.threshold = m.threshold;
  return r;
}

holdwatch_lcm::StabilityAck LcmConverter::toMessage(const msg::StabilityAck& m) {
  holdwatch_lcm::StabilityAck r;
  r.header = toMessage(m.header);
  r.alert_id = m.alert_id;
  r.instance = m.instance;
  r.command = static_cast<std::uint8_t>(m.command);
  return r;
}
msg::StabilityAck LcmConverter::fromMessage(const holdwatch_lcm::StabilityAck& m) {
  msg::StabilityAck r;
  r.header = fromMessage(m.header);
  r.alert_id = m.alert_id;
  r.instance = m.instance;
  r.command = convert::commandFromWire(m.command);
  return r;
}

holdwatch_lcm::Truth LcmConverter::toMessage(const msg::Truth& m) {
  holdwatch_lcm::Truth r;
  r.header = toMessage(m.header);
  r.roll = m.roll_rad;
  r.heel = m.heel_rad;
  for (const auto& h : m.holds) {
    holdwatch_lcm::HoldTruth lh;
    lh.hold_index = h.hold_index;
    lh.liquefied_fraction = h.liquefied_fraction;
    lh.cargo_moment = h.cargo_moment_nm;
    r.holds.push_back(lh);
  }
  r.n_holds = convert::wireLength(r.holds.size());
  return r;
}
msg::Truth LcmConverter::fromMessage(const holdwatch_lcm::Truth& m) {
  checkLength(m.holds, m.n_holds, "Truth.holds");
  msg::Truth r;
  r.header = fromMessage(m.header);
  r.roll_rad = m.roll;
  r.heel_rad = m.heel;
  for (const auto& h : m.holds)
    r.holds.push_back({h.hold_index, h.liquefied_fraction, h.cargo_moment});
  return r;
}

}  // namespace holdwatch::nodes::transport
