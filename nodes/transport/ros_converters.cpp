#include "nodes/transport/ros_converters.hpp"

#include <algorithm>

#include "nodes/transport/convert_common.hpp"

namespace holdwatch::nodes::transport {

namespace {
geometry_msgs::Vector3 toRos(const msg::Vector3& v) {
  geometry_msgs::Vector3 r;
  r.x = v.x;
  r.y = v.y;
  r.z = v.z;
  return r;
}
msg::Vector3 fromRos(const geometry_msgs::Vector3& v) {
  return {v.x, v.y, v.z};
}

template <class A, class B>
void copyArray(const A& from, B& to) {
  std::copy(from.begin(), from.end(), to.begin());
}
}  // namespace

ros::Time RosConverter::toMessage(msg::TimeNs t_ns) {
  const auto t = convert::splitStamp(t_ns);
  return ros::Time(t.sec, t.nsec);
}
msg::TimeNs RosConverter::fromMessage(const ros::Time& t) {
  return convert::joinStamp(t.sec, t.nsec);
}

std_msgs::Header RosConverter::toMessage(const msg::Header& m) {
  std_msgs::Header r;
  r.seq = m.seq;
  r.stamp = toMessage(m.stamp_ns);
  r.frame_id = m.frame_id;
  return r;
}
msg::Header RosConverter::fromMessage(const std_msgs::Header& m) {
  return {m.seq, fromMessage(m.stamp), m.frame_id};
}

sensor_msgs::Imu RosConverter::toMessage(const msg::Imu& m) {
  sensor_msgs::Imu r;
  r.header = toMessage(m.header);
  r.orientation.x = m.orientation.x;
  r.orientation.y = m.orientation.y;
  r.orientation.z = m.orientation.z;
  r.orientation.w = m.orientation.w;
  copyArray(m.orientation_covariance_rad2, r.orientation_covariance);
  r.angular_velocity = toRos(m.angular_velocity_rad_s);
  copyArray(m.angular_velocity_covariance_rad2_s2, r.angular_velocity_covariance);
  r.linear_acceleration = toRos(m.linear_acceleration_m_s2);
  copyArray(m.linear_acceleration_covariance_m2_s4, r.linear_acceleration_covariance);
  return r;
}
msg::Imu RosConverter::fromMessage(const sensor_msgs::Imu& m) {
  msg::Imu r;
  r.header = fromMessage(m.header);
  r.orientation = {m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w};
  copyArray(m.orientation_covariance, r.orientation_covariance_rad2);
  r.angular_velocity_rad_s = fromRos(m.angular_velocity);
  copyArray(m.angular_velocity_covariance, r.angular_velocity_covariance_rad2_s2);
  r.linear_acceleration_m_s2 = fromRos(m.linear_acceleration);
  copyArray(m.linear_acceleration_covariance, r.linear_acceleration_covariance_m2_s4);
  return r;
}

sensor_msgs::FluidPressure RosConverter::toMessage(const msg::FluidPressure& m) {
  sensor_msgs::FluidPressure r;
  r.header = toMessage(m.header);
  r.fluid_pressure = m.fluid_pressure_pa;
  r.variance = m.variance_pa2;
  return r;
}
msg::FluidPressure RosConverter::fromMessage(const sensor_msgs::FluidPressure& m) {
  return {fromMessage(m.header), m.fluid_pressure, m.variance};
}

diagnostic_msgs::DiagnosticArray RosConverter::toMessage(const msg::DiagnosticArray& m) {
  diagnostic_msgs::DiagnosticArray r;
  r.header = toMessage(m.header);
  for (const auto& s : m.status) {
    diagnostic_msgs::DiagnosticStatus rs;
    rs.level = static_cast<std::int8_t>(s.level);
    rs.name = s.name;
    rs.message = s.message;
    rs.hardware_id = s.hardware_id;
    for (const auto& kv : s.values) {
      diagnostic_msgs::KeyValue rkv;
      rkv.key = kv.key;
      rkv.value = kv.value;
      rs.values.push_back(rkv);
    }
    r.status.push_back(rs);
  }
  return r;
}
msg::DiagnosticArray RosConverter::fromMessage(const diagnostic_msgs::DiagnosticArray& m) {
  msg::DiagnosticArray r;
  r.header = fromMessage(m.header);
  for (const auto& s : m.status) {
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

rosgraph_msgs::Clock RosConverter::toMessage(const msg::Clock& m) {
  rosgraph_msgs::Clock r;
  r.clock = toMessage(m.clock_ns);
  return r;
}
msg::Clock RosConverter::fromMessage(const rosgraph_msgs::Clock& m) {
  return {fromMessage(m.clock)};
}

holdwatch_msgs::CargoState RosConverter::toMessage(const msg::CargoState& m) {
  holdwatch_msgs::CargoState r;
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
  r.model_health = static_cast<std::uint8_t>(m.model_health);
  return r;
}
msg::CargoState RosConverter::fromMessage(const holdwatch_msgs::CargoState& m) {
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

holdwatch_msgs::CargoForecast RosConverter::toMessage(const msg::CargoForecast& m) {
  convert::checkForecastLengths(m);
  holdwatch_msgs::CargoForecast r;
  r.header = toMessage(m.header);
  r.horizon = m.horizon_s;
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
    holdwatch_msgs::ThresholdForecast rt;
    rt.name = t.name;
    rt.probability = t.probability;
    rt.time_to_crossing_p10 = t.time_to_crossing_s_p10;
    rt.time_to_crossing_p50 = t.time_to_crossing_s_p50;
    rt.time_to_crossing_p90 = t.time_to_crossing_s_p90;
    r.thresholds.push_back(rt);
  }
  return r;
}
msg::CargoForecast RosConverter::fromMessage(const holdwatch_msgs::CargoForecast& m) {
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
  return r;
}

holdwatch_msgs::StabilityWarning RosConverter::toMessage(const msg::StabilityWarning& m) {
  holdwatch_msgs::StabilityWarning r;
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
msg::StabilityWarning RosConverter::fromMessage(const holdwatch_msgs::StabilityWarning& m) {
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

holdwatch_msgs::StabilityAck RosConverter::toMessage(const msg::StabilityAck& m) {
  holdwatch_msgs::StabilityAck r;
  r.header = toMessage(m.header);
  r.alert_id = m.alert_id;
  r.instance = m.instance;
  r.command = static_cast<std::uint8_t>(m.command);
  return r;
}
msg::StabilityAck RosConverter::fromMessage(const holdwatch_msgs::StabilityAck& m) {
  msg::StabilityAck r;
  r.header = fromMessage(m.header);
  r.alert_id = m.alert_id;
  r.instance = m.instance;
  r.command = convert::commandFromWire(m.command);
  return r;
}

holdwatch_msgs::Truth RosConverter::toMessage(const msg::Truth& m) {
  holdwatch_msgs::Truth r;
  r.header = toMessage(m.header);
  r.roll = m.roll_rad;
  r.heel = m.heel_rad;
  for (const auto& h : m.holds) {
    holdwatch_msgs::HoldTruth rh;
    rh.hold_index = h.hold_index;
    rh.liquefied_fraction = h.liquefied_fraction;
    rh.cargo_moment = h.cargo_moment_nm;
    r.holds.push_back(rh);
  }
  return r;
}
msg::Truth RosConverter::fromMessage(const holdwatch_msgs::Truth& m) {
  msg::Truth r;
  r.header = fromMessage(m.header);
  r.roll_rad = m.roll;
  r.heel_rad = m.heel;
  for (const auto& h : m.holds)
    r.holds.push_back({h.hold_index, h.liquefied_fraction, h.cargo_moment});
  return r;
}

}  // namespace holdwatch::nodes::transport
