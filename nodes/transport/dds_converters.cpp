#include "nodes/transport/dds_converters.hpp"

#include <algorithm>

#include "nodes/transport/convert_common.hpp"

namespace holdwatch::nodes::transport {

namespace gm = dds_types::geometry_msgs;
namespace dm = dds_types::diagnostic_msgs;
namespace hm = dds_types::holdwatch_msgs;

namespace {
gm::Vector3 to_dds(const msg::Vector3& v) {
  gm::Vector3 r;
  r.x(v.x);
  r.y(v.y);
  r.z(v.z);
  return r;
}
msg::Vector3 from_dds(const gm::Vector3& v) {
  return {v.x(), v.y(), v.z()};
}
}  // namespace

dds_types::std_msgs::Time DdsConverter::to_message(msg::TimeNs t_ns) {
  const auto t = convert::split_stamp(t_ns);
  dds_types::std_msgs::Time r;
  r.sec(t.sec);
  r.nsec(t.nsec);
  return r;
}
msg::TimeNs DdsConverter::from_message(const dds_types::std_msgs::Time& t) {
  return convert::join_stamp(t.sec(), t.nsec());
}

dds_types::std_msgs::Header DdsConverter::to_message(const msg::Header& m) {
  dds_types::std_msgs::Header r;
  r.seq(m.seq);
  r.stamp(to_message(m.stamp_ns));
  r.frame_id(m.frame_id);
  return r;
}
msg::Header DdsConverter::from_message(const dds_types::std_msgs::Header& m) {
  return {m.seq(), from_message(m.stamp()), m.frame_id()};
}

dds_types::sensor_msgs::Imu DdsConverter::to_message(const msg::Imu& m) {
  dds_types::sensor_msgs::Imu r;
  r.header(to_message(m.header));
  gm::Quaternion q;
  q.x(m.orientation.x);
  q.y(m.orientation.y);
  q.z(m.orientation.z);
  q.w(m.orientation.w);
  r.orientation(q);
  r.orientation_covariance(m.orientation_covariance_rad2);
  r.angular_velocity(to_dds(m.angular_velocity_rad_s));
  r.angular_velocity_covariance(m.angular_velocity_covariance_rad2_s2);
  r.linear_acceleration(to_dds(m.linear_acceleration_m_s2));
  r.linear_acceleration_covariance(m.linear_acceleration_covariance_m2_s4);
  return r;
}
msg::Imu DdsConverter::from_message(const dds_types::sensor_msgs::Imu& m) {
  msg::Imu r;
  r.header = from_message(m.header());
  const auto& q = m.orientation();
  r.orientation = {q.x(), q.y(), q.z(), q.w()};
  r.orientation_covariance_rad2 = m.orientation_covariance();
  r.angular_velocity_rad_s = from_dds(m.angular_velocity());
  r.angular_velocity_covariance_rad2_s2 = m.angular_velocity_covariance();
  r.linear_acceleration_m_s2 = from_dds(m.linear_acceleration());
  r.linear_acceleration_covariance_m2_s4 = m.linear_acceleration_covariance();
  return r;
}

dds_types::sensor_msgs::FluidPressure DdsConverter::to_message(const msg::FluidPressure& m) {
  dds_types::sensor_msgs::FluidPressure r;
  r.header(to_message(m.header));
  r.fluid_pressure(m.fluid_pressure_pa);
  r.variance(m.variance_pa2);
  return r;
}
msg::FluidPressure DdsConverter::from_message(const dds_types::sensor_msgs::FluidPressure& m) {
  return {from_message(m.header()), m.fluid_pressure(), m.variance()};
}

dm::DiagnosticArray DdsConverter::to_message(const msg::DiagnosticArray& m) {
  dm::DiagnosticArray r;
  r.header(to_message(m.header));
  for (const auto& s : m.status) {
    dm::DiagnosticStatus ds;
    ds.level(static_cast<std::int8_t>(s.level));
    ds.name(s.name);
    ds.message(s.message);
    ds.hardware_id(s.hardware_id);
    for (const auto& kv : s.values) {
      dm::KeyValue dkv;
      dkv.key(kv.key);
      dkv.value(kv.value);
      ds.values().push_back(dkv);
    }
    r.status().push_back(ds);
  }
  return r;
}
msg::DiagnosticArray DdsConverter::from_message(const dm::DiagnosticArray& m) {
  msg::DiagnosticArray r;
  r.header = from_message(m.header());
  for (const auto& s : m.status()) {
    msg::DiagnosticStatus ps;
    ps.level = convert::level_from_wire(s.level());
    ps.name = s.name();
    ps.message = s.message();
    ps.hardware_id = s.hardware_id();
    for (const auto& kv : s.values()) ps.values.push_back({kv.key(), kv.value()});
    r.status.push_back(std::move(ps));
  }
  return r;
}

dds_types::rosgraph_msgs::Clock DdsConverter::to_message(const msg::Clock& m) {
  dds_types::rosgraph_msgs::Clock r;
  r.clock(to_message(m.clock_ns));
  return r;
}
msg::Clock DdsConverter::from_message(const dds_types::rosgraph_msgs::Clock& m) {
  return {from_message(m.clock())};
}

hm::CargoState DdsConverter::to_message(const msg::CargoState& m) {
  hm::CargoState r;
  r.header(to_message(m.header));
  r.hold_index(m.hold_index);
  r.liquefied_fraction(m.liquefied_fraction);
  r.mean_saturation(m.mean_saturation);
  r.cog_shift_y(m.cog_shift_y_m);
  r.cog_shift_z(m.cog_shift_z_m);
  r.cargo_moment(m.cargo_moment_nm);
  r.liquefied_fraction_p10(m.liquefied_fraction_p10);
  r.liquefied_fraction_p50(m.liquefied_fraction_p50);
  r.liquefied_fraction_p90(m.liquefied_fraction_p90);
  r.cargo_moment_p10(m.cargo_moment_nm_p10);
  r.cargo_moment_p50(m.cargo_moment_nm_p50);
  r.cargo_moment_p90(m.cargo_moment_nm_p90);
  r.saturation_spread(m.saturation_spread);
  r.ensemble_members(m.ensemble_members);
  r.pore_pressure(m.pore_pressure_pa);
  r.model_health(static_cast<std::uint8_t>(m.model_health));
  return r;
}
msg::CargoState DdsConverter::from_message(const hm::CargoState& m) {
  msg::CargoState r;
  r.header = from_message(m.header());
  r.hold_index = m.hold_index();
  r.liquefied_fraction = m.liquefied_fraction();
  r.mean_saturation = m.mean_saturation();
  r.cog_shift_y_m = m.cog_shift_y();
  r.cog_shift_z_m = m.cog_shift_z();
  r.cargo_moment_nm = m.cargo_moment();
  r.liquefied_fraction_p10 = m.liquefied_fraction_p10();
  r.liquefied_fraction_p50 = m.liquefied_fraction_p50();
  r.liquefied_fraction_p90 = m.liquefied_fraction_p90();
  r.cargo_moment_nm_p10 = m.cargo_moment_p10();
  r.cargo_moment_nm_p50 = m.cargo_moment_p50();
  r.cargo_moment_nm_p90 = m.cargo_moment_p90();
  r.saturation_spread = m.saturation_spread();
  r.ensemble_members = m.ensemble_members();
  r.pore_pressure_pa = m.pore_pressure();
  r.model_health = convert::health_from_wire(m.model_health());
  return r;
}

hm::CargoForecast DdsConverter::to_message(const msg::CargoForecast& m) {
  convert::check_forecast_lengths(m);
  hm::CargoForecast r;
  r.header(to_message(m.header));
  r.horizon(m.horizon_s);
  r.times(m.times_s);
  r.liquefied_fraction_p10(m.liquefied_fraction_p10);
  r.liquefied_fraction_p50(m.liquefied_fraction_p50);
  r.liquefied_fraction_p90(m.liquefied_fraction_p90);
  r.heeling_moment_p10(m.heeling_moment_nm_p10);
  r.heeling_moment_p50(m.heeling_moment_nm_p50);
  r.heeling_moment_p90(m.heeling_moment_nm_p90);
  r.heel_angle_p10(m.heel_angle_rad_p10);
  r.heel_angle_p50(m.heel_angle_rad_p50);
  r.heel_angle_p90(m.heel_angle_rad_p90);
  r.residual_gz_area_p10(m.residual_gz_area_mrad_p10);
  r.residual_gz_area_p50(m.residual_gz_area_mrad_p50);
  r.residual_gz_area_p90(m.residual_gz_area_mrad_p90);
  for (const auto& t : m.thresholds) {
    hm::ThresholdForecast dt;
    dt.name(t.name);
    dt.probability(t.probability);
    dt.time_to_crossing_p10(t.time_to_crossing_s_p10);
    dt.time_to_crossing_p50(t.time_to_crossing_s_p50);
    dt.time_to_crossing_p90(t.time_to_crossing_s_p90);
    r.thresholds().push_back(dt);
  }
  return r;
}
msg::CargoForecast DdsConverter::from_message(const hm::CargoForecast& m) {
  msg::CargoForecast r;
  r.header = from_message(m.header());
  r.horizon_s = m.horizon();
  r.times_s = m.times();
  r.liquefied_fraction_p10 = m.liquefied_fraction_p10();
  r.liquefied_fraction_p50 = m.liquefied_fraction_p50();
  r.liquefied_fraction_p90 = m.liquefied_fraction_p90();
  r.heeling_moment_nm_p10 = m.heeling_moment_p10();
  r.heeling_moment_nm_p50 = m.heeling_moment_p50();
  r.heeling_moment_nm_p90 = m.heeling_moment_p90();
  r.heel_angle_rad_p10 = m.heel_angle_p10();
  r.heel_angle_rad_p50 = m.heel_angle_p50();
  r.heel_angle_rad_p90 = m.heel_angle_p90();
  r.residual_gz_area_mrad_p10 = m.residual_gz_area_p10();
  r.residual_gz_area_mrad_p50 = m.residual_gz_area_p50();
  r.residual_gz_area_mrad_p90 = m.residual_gz_area_p90();
  for (const auto& t : m.thresholds()) {
    r.thresholds.push_back({t.name(), t.probability(), t.time_to_crossing_p10(),
                            t.time_to_crossing_p50(), t.time_to_crossing_p90()});
  }
  return r;
}

hm::StabilityWarning DdsConverter::to_message(const msg::StabilityWarning& m) {
  hm::StabilityWarning r;
  r.header(to_message(m.header));
  r.priority(static_cast<std::uint8_t>(m.priority));
  r.state(static_cast<std::uint8_t>(m.state));
  r.alert_id(m.alert_id);
  r.instance(m.instance);
  r.revision(m.revision);
  r.escalation_count(m.escalation_count);
  r.text(m.text);
  r.cause(m.cause);
  r.time_to_breach(m.time_to_breach_s);
  r.source_quantity(m.source_quantity);
  r.value(m.value);
  r.threshold(m.threshold);
  return r;
}
msg::StabilityWarning DdsConverter::from_message(const hm::StabilityWarning& m) {
  msg::StabilityWarning r;
  r.header = from_message(m.header());
  r.priority = convert::priority_from_wire(m.priority());
  r.state = convert::state_from_wire(m.state());
  r.alert_id = m.alert_id();
  r.instance = m.instance();
  r.revision = m.revision();
  r.escalation_count = m.escalation_count();
  r.text = m.text();
  r.cause = m.cause();
  r.time_to_breach_s = m.time_to_breach();
  r.source_quantity = m.source_quantity();
  r.value = m.value();
  r.threshold = m.threshold();
  return r;
}

hm::StabilityAck DdsConverter::to_message(const msg::StabilityAck& m) {
  hm::StabilityAck r;
  r.header(to_message(m.header));
  r.alert_id(m.alert_id);
  r.instance(m.instance);
  r.command(static_cast<std::uint8_t>(m.command));
  return r;
}
msg::StabilityAck DdsConverter::from_message(const hm::StabilityAck& m) {
  msg::StabilityAck r;
  r.header = from_message(m.header());
  r.alert_id = m.alert_id();
  r.instance = m.instance();
  r.command = convert::command_from_wire(m.command());
  return r;
}

hm::Truth DdsConverter::to_message(const msg::Truth& m) {
  hm::Truth r;
  r.header(to_message(m.header));
  r.roll(m.roll_rad);
  r.heel(m.heel_rad);
  for (const auto& h : m.holds) {
    hm::HoldTruth dh;
    dh.hold_index(h.hold_index);
    dh.liquefied_fraction(h.liquefied_fraction);
    dh.cargo_moment(h.cargo_moment_nm);
    r.holds().push_back(dh);
  }
  return r;
}
msg::Truth DdsConverter::from_message(const hm::Truth& m) {
  msg::Truth r;
  r.header = from_message(m.header());
  r.roll_rad = m.roll();
  r.heel_rad = m.heel();
  for (const auto& h : m.holds()) {
    r.holds.push_back({h.hold_index(), h.liquefied_fraction(), h.cargo_moment()});
  }
  return r;
}

}  // namespace holdwatch::nodes::transport
