// One converter layer for the transports whose generated message types are plain structs with
// public fields of the same names: ROS 1 (genmsg) and LCM (lcm-gen). Converter<Wire> holds the
// field-by-field mapping of every message of nodes/messages.hpp to its generated type and back,
// written once; a transport says only what differs, in a small traits struct (RosWire in
// ros_converters.hpp, LcmWire in lcm_converters.hpp):
//   * which generated type carries each message: Wire::Time, Wire::Header, Wire::Imu, ...;
//     element types of arrays (DiagnosticStatus, ThresholdForecast, ...) are read off the
//     generated vectors;
//   * length fields: Wire::set_lengths(w) once w is filled, Wire::check_lengths(w) before w is
//     read (LCM carries an n_<array> field next to each array; ROS has none: no-ops);
//   * Wire::kForecastArraysShareOneLength: a received forecast must have percentile arrays as
//     long as times (LCM encodes every one of them by n_times).
// The fields that carry the same value on both sides are listed once per message for both
// directions (fields::*: copy(plain_field, wire_field) with ToWire or FromWire); Converter adds
// what differs by direction: headers and stamps, enums (sent as their number, checked on the way
// back with the checks and messages of convert_common.hpp), nested arrays and length fields.
// Integer widths and signedness differ (ROS uint32 seq and stamps, LCM int32 with the same bits):
// a value is cast to the generated field's own type.
//
// to_message() throws std::invalid_argument on values the wire cannot carry (negative stamps,
// unequal forecast array lengths); from_message() throws on enum values out of range, bad
// nanoseconds and length fields that disagree with their arrays.
//
// Fast DDS is not folded in: fastddsgen generates classes with private members behind accessor
// functions (w.hold_index(v), w.hold_index()), not fields, so one mapping for both styles would
// need a macro or a hand-written view of every message listing each field again. Its converter
// (dds_converters.cpp) keeps its own mapping and shares the checks of convert_common.hpp.
#pragma once

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <type_traits>
#include <utility>

#include "nodes/messages.hpp"
#include "nodes/transport/convert_common.hpp"

namespace holdwatch::nodes::transport {

/// Length hooks of a wire format without length fields (derive, or bring in with `using`).
struct NoLengthFields {
  static constexpr bool kForecastArraysShareOneLength = false;
  template <class WireMessage>
  static void set_lengths(WireMessage&) {}
  template <class WireMessage>
  static void check_lengths(const WireMessage&) {}
};

template <class Wire>
struct Converter {
  static typename Wire::Time to_message(msg::TimeNs t_ns);
  static msg::TimeNs from_message(const typename Wire::Time& t);
  static typename Wire::Header to_message(const msg::Header& m);
  static msg::Header from_message(const typename Wire::Header& m);

  static typename Wire::Imu to_message(const msg::Imu& m);
  static msg::Imu from_message(const typename Wire::Imu& m);
  static typename Wire::FluidPressure to_message(const msg::FluidPressure& m);
  static msg::FluidPressure from_message(const typename Wire::FluidPressure& m);
  static typename Wire::DiagnosticArray to_message(const msg::DiagnosticArray& m);
  static msg::DiagnosticArray from_message(const typename Wire::DiagnosticArray& m);
  static typename Wire::Clock to_message(const msg::Clock& m);
  static msg::Clock from_message(const typename Wire::Clock& m);
  static typename Wire::CargoState to_message(const msg::CargoState& m);
  static msg::CargoState from_message(const typename Wire::CargoState& m);
  static typename Wire::CargoForecast to_message(const msg::CargoForecast& m);
  static msg::CargoForecast from_message(const typename Wire::CargoForecast& m);
  static typename Wire::StabilityWarning to_message(const msg::StabilityWarning& m);
  static msg::StabilityWarning from_message(const typename Wire::StabilityWarning& m);
  static typename Wire::StabilityAck to_message(const msg::StabilityAck& m);
  static msg::StabilityAck from_message(const typename Wire::StabilityAck& m);
  static typename Wire::Truth to_message(const msg::Truth& m);
  static msg::Truth from_message(const typename Wire::Truth& m);
};

namespace convert {

template <class Vector>
using element_t = typename Vector::value_type;

// Assigns a plain field to a wire field or back. Fixed-size arrays (covariances: std::array in
// the plain struct, boost::array on ROS, double[9] on LCM) are copied element by element.
template <class To, class From>
void assign(To& to, const From& from) {
  if constexpr (std::is_assignable_v<To&, const From&>) {
    to = from;
  } else {
    std::copy(std::begin(from), std::end(from), std::begin(to));
  }
}

struct ToWire {
  template <class PlainField, class WireField>
  void operator()(const PlainField& plain, WireField& wire) const {
    assign(wire, plain);
  }
};
struct FromWire {
  template <class PlainField, class WireField>
  void operator()(PlainField& plain, const WireField& wire) const {
    assign(plain, wire);
  }
};

}  // namespace convert

// The plain <-> wire field pairs of each message, for either direction: Copy is convert::ToWire
// (Plain const) or convert::FromWire (WireMessage const).
namespace fields {

template <class Copy, class Plain, class WireMessage>
void vector3(Copy copy, Plain& p, WireMessage& w) {
  copy(p.x, w.x);
  copy(p.y, w.y);
  copy(p.z, w.z);
}

template <class Copy, class Plain, class WireMessage>
void imu(Copy copy, Plain& p, WireMessage& w) {
  copy(p.orientation.x, w.orientation.x);
  copy(p.orientation.y, w.orientation.y);
  copy(p.orientation.z, w.orientation.z);
  copy(p.orientation.w, w.orientation.w);
  copy(p.orientation_covariance_rad2, w.orientation_covariance);
  vector3(copy, p.angular_velocity_rad_s, w.angular_velocity);
  copy(p.angular_velocity_covariance_rad2_s2, w.angular_velocity_covariance);
  vector3(copy, p.linear_acceleration_m_s2, w.linear_acceleration);
  copy(p.linear_acceleration_covariance_m2_s4, w.linear_acceleration_covariance);
}

template <class Copy, class Plain, class WireMessage>
void fluid_pressure(Copy copy, Plain& p, WireMessage& w) {
  copy(p.fluid_pressure_pa, w.fluid_pressure);
  copy(p.variance_pa2, w.variance);
}

template <class Copy, class Plain, class WireMessage>
void key_value(Copy copy, Plain& p, WireMessage& w) {
  copy(p.key, w.key);
  copy(p.value, w.value);
}

template <class Copy, class Plain, class WireMessage>
void diagnostic_status(Copy copy, Plain& p, WireMessage& w) {
  copy(p.name, w.name);
  copy(p.message, w.message);
  copy(p.hardware_id, w.hardware_id);
}

template <class Copy, class Plain, class WireMessage>
void cargo_state(Copy copy, Plain& p, WireMessage& w) {
  copy(p.hold_index, w.hold_index);
  copy(p.liquefied_fraction, w.liquefied_fraction);
  copy(p.mean_saturation, w.mean_saturation);
  copy(p.cog_shift_y_m, w.cog_shift_y);
  copy(p.cog_shift_z_m, w.cog_shift_z);
  copy(p.cargo_moment_nm, w.cargo_moment);
  copy(p.liquefied_fraction_p10, w.liquefied_fraction_p10);
  copy(p.liquefied_fraction_p50, w.liquefied_fraction_p50);
  copy(p.liquefied_fraction_p90, w.liquefied_fraction_p90);
  copy(p.cargo_moment_nm_p10, w.cargo_moment_p10);
  copy(p.cargo_moment_nm_p50, w.cargo_moment_p50);
  copy(p.cargo_moment_nm_p90, w.cargo_moment_p90);
  copy(p.saturation_spread, w.saturation_spread);
  copy(p.ensemble_members, w.ensemble_members);
  copy(p.pore_pressure_pa, w.pore_pressure);
}

template <class Copy, class Plain, class WireMessage>
void threshold_forecast(Copy copy, Plain& p, WireMessage& w) {
  copy(p.name, w.name);
  copy(p.probability, w.probability);
  copy(p.time_to_crossing_s_p10, w.time_to_crossing_p10);
  copy(p.time_to_crossing_s_p50, w.time_to_crossing_p50);
  copy(p.time_to_crossing_s_p90, w.time_to_crossing_p90);
}

template <class Copy, class Plain, class WireMessage>
void cargo_forecast(Copy copy, Plain& p, WireMessage& w) {
  copy(p.horizon_s, w.horizon);
  copy(p.times_s, w.times);
  copy(p.liquefied_fraction_p10, w.liquefied_fraction_p10);
  copy(p.liquefied_fraction_p50, w.liquefied_fraction_p50);
  copy(p.liquefied_fraction_p90, w.liquefied_fraction_p90);
  copy(p.heeling_moment_nm_p10, w.heeling_moment_p10);
  copy(p.heeling_moment_nm_p50, w.heeling_moment_p50);
  copy(p.heeling_moment_nm_p90, w.heeling_moment_p90);
  copy(p.heel_angle_rad_p10, w.heel_angle_p10);
  copy(p.heel_angle_rad_p50, w.heel_angle_p50);
  copy(p.heel_angle_rad_p90, w.heel_angle_p90);
  copy(p.residual_gz_area_mrad_p10, w.residual_gz_area_p10);
  copy(p.residual_gz_area_mrad_p50, w.residual_gz_area_p50);
  copy(p.residual_gz_area_mrad_p90, w.residual_gz_area_p90);
}

template <class Copy, class Plain, class WireMessage>
void stability_warning(Copy copy, Plain& p, WireMessage& w) {
  copy(p.alert_id, w.alert_id);
  copy(p.instance, w.instance);
  copy(p.revision, w.revision);
  copy(p.escalation_count, w.escalation_count);
  copy(p.text, w.text);
  copy(p.cause, w.cause);
  copy(p.time_to_breach_s, w.time_to_breach);
  copy(p.source_quantity, w.source_quantity);
  copy(p.value, w.value);
  copy(p.threshold, w.threshold);
}

template <class Copy, class Plain, class WireMessage>
void stability_ack(Copy copy, Plain& p, WireMessage& w) {
  copy(p.alert_id, w.alert_id);
  copy(p.instance, w.instance);
}

template <class Copy, class Plain, class WireMessage>
void hold_truth(Copy copy, Plain& p, WireMessage& w) {
  copy(p.hold_index, w.hold_index);
  copy(p.liquefied_fraction, w.liquefied_fraction);
  copy(p.cargo_moment_nm, w.cargo_moment);
}

template <class Copy, class Plain, class WireMessage>
void truth(Copy copy, Plain& p, WireMessage& w) {
  copy(p.roll_rad, w.roll);
  copy(p.heel_rad, w.heel);
}

}  // namespace fields

template <class Wire>
typename Wire::Time Converter<Wire>::to_message(msg::TimeNs t_ns) {
  const auto t = convert::split_stamp(t_ns);
  typename Wire::Time r;
  r.sec = static_cast<decltype(r.sec)>(t.sec);
  r.nsec = static_cast<decltype(r.nsec)>(t.nsec);
  return r;
}
template <class Wire>
msg::TimeNs Converter<Wire>::from_message(const typename Wire::Time& t) {
  return convert::join_stamp(static_cast<std::uint32_t>(t.sec), static_cast<std::uint32_t>(t.nsec));
}

template <class Wire>
typename Wire::Header Converter<Wire>::to_message(const msg::Header& m) {
  typename Wire::Header r;
  r.seq = static_cast<decltype(r.seq)>(m.seq);
  r.stamp = to_message(m.stamp_ns);
  r.frame_id = m.frame_id;
  return r;
}
template <class Wire>
msg::Header Converter<Wire>::from_message(const typename Wire::Header& m) {
  return {static_cast<std::uint32_t>(m.seq), from_message(m.stamp), m.frame_id};
}

template <class Wire>
typename Wire::Imu Converter<Wire>::to_message(const msg::Imu& m) {
  typename Wire::Imu r;
  r.header = to_message(m.header);
  fields::imu(convert::ToWire{}, m, r);
  return r;
}
template <class Wire>
msg::Imu Converter<Wire>::from_message(const typename Wire::Imu& m) {
  msg::Imu r;
  r.header = from_message(m.header);
  fields::imu(convert::FromWire{}, r, m);
  return r;
}

template <class Wire>
typename Wire::FluidPressure Converter<Wire>::to_message(const msg::FluidPressure& m) {
  typename Wire::FluidPressure r;
  r.header = to_message(m.header);
  fields::fluid_pressure(convert::ToWire{}, m, r);
  return r;
}
template <class Wire>
msg::FluidPressure Converter<Wire>::from_message(const typename Wire::FluidPressure& m) {
  msg::FluidPressure r;
  r.header = from_message(m.header);
  fields::fluid_pressure(convert::FromWire{}, r, m);
  return r;
}

template <class Wire>
typename Wire::DiagnosticArray Converter<Wire>::to_message(const msg::DiagnosticArray& m) {
  typename Wire::DiagnosticArray r;
  r.header = to_message(m.header);
  for (const auto& s : m.status) {
    convert::element_t<decltype(r.status)> ws;
    ws.level = static_cast<decltype(ws.level)>(s.level);
    fields::diagnostic_status(convert::ToWire{}, s, ws);
    for (const auto& kv : s.values) {
      convert::element_t<decltype(ws.values)> wkv;
      fields::key_value(convert::ToWire{}, kv, wkv);
      ws.values.push_back(wkv);
    }
    Wire::set_lengths(ws);
    r.status.push_back(ws);
  }
  Wire::set_lengths(r);
  return r;
}
template <class Wire>
msg::DiagnosticArray Converter<Wire>::from_message(const typename Wire::DiagnosticArray& m) {
  Wire::check_lengths(m);
  msg::DiagnosticArray r;
  r.header = from_message(m.header);
  for (const auto& s : m.status) {
    Wire::check_lengths(s);
    msg::DiagnosticStatus ps;
    ps.level = convert::level_from_wire(s.level);
    fields::diagnostic_status(convert::FromWire{}, ps, s);
    for (const auto& kv : s.values) {
      msg::KeyValue pkv;
      fields::key_value(convert::FromWire{}, pkv, kv);
      ps.values.push_back(std::move(pkv));
    }
    r.status.push_back(std::move(ps));
  }
  return r;
}

template <class Wire>
typename Wire::Clock Converter<Wire>::to_message(const msg::Clock& m) {
  typename Wire::Clock r;
  r.clock = to_message(m.clock_ns);
  return r;
}
template <class Wire>
msg::Clock Converter<Wire>::from_message(const typename Wire::Clock& m) {
  return {from_message(m.clock)};
}

template <class Wire>
typename Wire::CargoState Converter<Wire>::to_message(const msg::CargoState& m) {
  typename Wire::CargoState r;
  r.header = to_message(m.header);
  fields::cargo_state(convert::ToWire{}, m, r);
  r.model_health = static_cast<decltype(r.model_health)>(m.model_health);
  Wire::set_lengths(r);
  return r;
}
template <class Wire>
msg::CargoState Converter<Wire>::from_message(const typename Wire::CargoState& m) {
  Wire::check_lengths(m);
  msg::CargoState r;
  r.header = from_message(m.header);
  fields::cargo_state(convert::FromWire{}, r, m);
  r.model_health = convert::health_from_wire(m.model_health);
  return r;
}

template <class Wire>
typename Wire::CargoForecast Converter<Wire>::to_message(const msg::CargoForecast& m) {
  convert::check_forecast_lengths(m);
  typename Wire::CargoForecast r;
  r.header = to_message(m.header);
  fields::cargo_forecast(convert::ToWire{}, m, r);
  for (const auto& t : m.thresholds) {
    convert::element_t<decltype(r.thresholds)> wt;
    fields::threshold_forecast(convert::ToWire{}, t, wt);
    r.thresholds.push_back(wt);
  }
  Wire::set_lengths(r);
  return r;
}
template <class Wire>
msg::CargoForecast Converter<Wire>::from_message(const typename Wire::CargoForecast& m) {
  Wire::check_lengths(m);
  msg::CargoForecast r;
  r.header = from_message(m.header);
  fields::cargo_forecast(convert::FromWire{}, r, m);
  for (const auto& t : m.thresholds) {
    msg::ThresholdForecast pt;
    fields::threshold_forecast(convert::FromWire{}, pt, t);
    r.thresholds.push_back(std::move(pt));
  }
  if constexpr (Wire::kForecastArraysShareOneLength) convert::check_forecast_lengths(r);
  return r;
}

template <class Wire>
typename Wire::StabilityWarning Converter<Wire>::to_message(const msg::StabilityWarning& m) {
  typename Wire::StabilityWarning r;
  r.header = to_message(m.header);
  r.priority = static_cast<decltype(r.priority)>(m.priority);
  r.state = static_cast<decltype(r.state)>(m.state);
  fields::stability_warning(convert::ToWire{}, m, r);
  return r;
}
template <class Wire>
msg::StabilityWarning Converter<Wire>::from_message(const typename Wire::StabilityWarning& m) {
  msg::StabilityWarning r;
  r.header = from_message(m.header);
  r.priority = convert::priority_from_wire(m.priority);
  r.state = convert::state_from_wire(m.state);
  fields::stability_warning(convert::FromWire{}, r, m);
  return r;
}

template <class Wire>
typename Wire::StabilityAck Converter<Wire>::to_message(const msg::StabilityAck& m) {
  typename Wire::StabilityAck r;
  r.header = to_message(m.header);
  fields::stability_ack(convert::ToWire{}, m, r);
  r.command = static_cast<decltype(r.command)>(m.command);
  return r;
}
template <class Wire>
msg::StabilityAck Converter<Wire>::from_message(const typename Wire::StabilityAck& m) {
  msg::StabilityAck r;
  r.header = from_message(m.header);
  fields::stability_ack(convert::FromWire{}, r, m);
  r.command = convert::command_from_wire(m.command);
  return r;
}

template <class Wire>
typename Wire::Truth Converter<Wire>::to_message(const msg::Truth& m) {
  typename Wire::Truth r;
  r.header = to_message(m.header);
  fields::truth(convert::ToWire{}, m, r);
  for (const auto& h : m.holds) {
    convert::element_t<decltype(r.holds)> wh;
    fields::hold_truth(convert::ToWire{}, h, wh);
    r.holds.push_back(wh);
  }
  Wire::set_lengths(r);
  return r;
}
template <class Wire>
msg::Truth Converter<Wire>::from_message(const typename Wire::Truth& m) {
  Wire::check_lengths(m);
  msg::Truth r;
  r.header = from_message(m.header);
  fields::truth(convert::FromWire{}, r, m);
  for (const auto& h : m.holds) {
    msg::HoldTruth ph;
    fields::hold_truth(convert::FromWire{}, ph, h);
    r.holds.push_back(ph);
  }
  return r;
}

}  // namespace holdwatch::nodes::transport
