#include "sample_messages.hpp"

#include <limits>
#include <string>

namespace holdwatch::test_support {

namespace {
// A value unique to (message index i, field number f).
double v(int i, int f) {
  return 1000.0 * i + f + 0.25;
}
std::vector<double> series(int i, int f, int n) {
  std::vector<double> out;
  for (int k = 0; k < n; ++k) out.push_back(v(i, f) + 0.001 * k);
  return out;
}
}  // namespace

template <>
m::Header sample<m::Header>(int i) {
  m::Header h;
  h.seq = static_cast<std::uint32_t>(100 + i);
  h.stamp_ns = 1700000000LL * 1000000000LL + 123456789LL + i;
  h.frame_id = "frame_" + std::to_string(i);
  return h;
}

template <>
m::Imu sample<m::Imu>(int i) {
  m::Imu x;
  x.header = sample<m::Header>(i);
  x.orientation = {v(i, 1), v(i, 2), v(i, 3), v(i, 4)};
  for (int k = 0; k < 9; ++k) {
    x.orientation_covariance_rad2[k] = v(i, 10 + k);
    x.angular_velocity_covariance_rad2_s2[k] = v(i, 20 + k);
    x.linear_acceleration_covariance_m2_s4[k] = v(i, 30 + k);
  }
  x.angular_velocity_rad_s = {v(i, 5), v(i, 6), v(i, 7)};
  x.linear_acceleration_m_s2 = {v(i, 8), v(i, 9), -9.81 - i};
  return x;
}

template <>
m::FluidPressure sample<m::FluidPressure>(int i) {
  return {sample<m::Header>(i), 101325.0 + v(i, 1), v(i, 2)};
}

template <>
m::DiagnosticArray sample<m::DiagnosticArray>(int i) {
  m::DiagnosticArray a;
  a.header = sample<m::Header>(i);
  for (int s = 0; s < i % 4; ++s) {
    m::DiagnosticStatus st;
    st.level = static_cast<m::DiagnosticLevel>(s % 4);
    st.name = "predictor/" + std::to_string(s);
    st.message = "status message " + std::to_string(i) + "." + std::to_string(s);
    st.hardware_id = "hw" + std::to_string(s);
    for (int k = 0; k < s + 1; ++k) {
      st.values.push_back({"key_" + std::to_string(k) + "_s", std::to_string(v(i, k))});
    }
    a.status.push_back(st);
  }
  return a;
}

template <>
m::Clock sample<m::Clock>(int i) {
  return {5000000000LL * i + 999999999LL};
}

template <>
m::CargoState sample<m::CargoState>(int i) {
  m::CargoState c;
  c.header = sample<m::Header>(i);
  c.hold_index = i % 7;
  c.liquefied_fraction = v(i, 1);
  c.mean_saturation = v(i, 2);
  c.cog_shift_y_m = v(i, 3);
  c.cog_shift_z_m = -v(i, 4);
  c.cargo_moment_nm = 1e6 * v(i, 5);
  c.liquefied_fraction_p10 = v(i, 7);
  c.liquefied_fraction_p50 = v(i, 8);
  c.liquefied_fraction_p90 = v(i, 9);
  c.cargo_moment_nm_p10 = -1e6 * v(i, 10);
  c.cargo_moment_nm_p50 = 1e6 * v(i, 11);
  c.cargo_moment_nm_p90 = 1e6 * v(i, 12);
  c.saturation_spread = v(i, 13);
  c.ensemble_members = 3 + 5 * i;
  c.pore_pressure_pa = series(i, 6, i % 5);
  c.model_health = static_cast<m::ModelHealth>(i % 3);
  return c;
}

template <>
m::CargoForecast sample<m::CargoForecast>(int i) {
  const int n = (i % 4) * 5;
  m::CargoForecast f;
  f.header = sample<m::Header>(i);
  f.horizon_s = 600.0 + i;
  f.times_s = series(i, 1, n);
  f.liquefied_fraction_p10 = series(i, 2, n);
  f.liquefied_fraction_p50 = series(i, 3, n);
  f.liquefied_fraction_p90 = series(i, 4, n);
  f.heeling_moment_nm_p10 = series(i, 5, n);
  f.heeling_moment_nm_p50 = series(i, 6, n);
  f.heeling_moment_nm_p90 = series(i, 7, n);
  f.heel_angle_rad_p10 = series(i, 8, n);
  f.heel_angle_rad_p50 = series(i, 9, n);
  f.heel_angle_rad_p90 = series(i, 10, n);
  f.residual_gz_area_mrad_p10 = series(i, 11, n);
  f.residual_gz_area_mrad_p50 = series(i, 12, n);
  f.residual_gz_area_mrad_p90 = series(i, 13, n);
  for (int k = 0; k < i % 3; ++k) {
    f.thresholds.push_back({"heel_angle_rad>0.2" + std::to_string(k), v(i, 20 + k), v(i, 30 + k),
                            v(i, 40 + k),
                            k == 0 ? std::numeric_limits<double>::infinity() : v(i, 50 + k)});
  }
  return f;
}

template <>
m::StabilityWarning sample<m::StabilityWarning>(int i) {
  m::StabilityWarning w;
  w.header = sample<m::Header>(i);
  w.priority = static_cast<m::AlertPriority>(1 + i % 3);
  w.state = static_cast<m::AlertState>(i % 5);
  w.alert_id = 3000 + i;
  w.instance = 1 + i % 9;
  w.revision = 10 + i;
  w.escalation_count = 20 + i;
  w.text = "Cargo liquefaction risk, hold " + std::to_string(i % 9);
  w.cause = "heel_angle_rad p50 forecast 0.25 > 0.209 in 120 s (i=" + std::to_string(i) + ")";
  w.time_to_breach_s = (i % 2) ? std::numeric_limits<double>::infinity() : v(i, 1);
  w.source_quantity = "heel_angle_rad";
  w.value = v(i, 2);
  w.threshold = v(i, 3);
  return w;
}

template <>
m::StabilityAck sample<m::StabilityAck>(int i) {
  m::StabilityAck a;
  a.header = sample<m::Header>(i);
  a.alert_id = 3000 + i;
  a.instance = 2 + i;
  a.command = static_cast<m::AckCommand>(1 + i % 4);
  return a;
}

template <>
m::Truth sample<m::Truth>(int i) {
  m::Truth t;
  t.header = sample<m::Header>(i);
  t.roll_rad = v(i, 1);
  t.heel_rad = -v(i, 2);
  for (int k = 0; k < i % 4; ++k) t.holds.push_back({k, v(i, 10 + k), 1e6 * v(i, 20 + k)});
  return t;
}

}  // namespace holdwatch::test_support
