#include "sim_core/hull/roll_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim_core/common/constants.hpp"
#include "sim_core/stability/criteria.hpp"

namespace holdwatch::hull {
namespace {

bool finite(double a, double b, double c) {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
}

}  // namespace

RollCoefficients coefficients_from_natural(const NaturalRollDef& d) {
  if (!(d.displacement > 0.0) || !(d.gm > 0.0) || !(d.natural_frequency > 0.0) ||
      !(d.damping_ratio >= 0.0) || !(d.quadratic_damping_ratio >= 0.0) ||
      !(d.added_inertia_ratio >= 0.0)) {
    throw std::invalid_argument(
        "NaturalRollDef: need displacement, gm, natural_frequency > 0 and ratios >= 0");
  }
  const double total =
      d.displacement * kGravity * d.gm / (d.natural_frequency * d.natural_frequency);
  RollCoefficients c;
  c.displacement = d.displacement;
  c.roll_inertia = total / (1.0 + d.added_inertia_ratio);
  c.added_inertia = total - c.roll_inertia;
  c.linear_damping = 2.0 * d.damping_ratio * d.natural_frequency * total;
  c.quadratic_damping = d.quadratic_damping_ratio * total;
  return c;
}

double natural_frequency(const RollCoefficients& c, double gm) {
  const double total = c.roll_inertia + c.added_inertia;
  if (!(gm > 0.0) || !(total > 0.0)) return 0.0;
  return std::sqrt(c.displacement * kGravity * gm / total);
}

double damping_ratio(const RollCoefficients& c, double gm) {
  const double wn = natural_frequency(c, gm);
  if (!(wn > 0.0)) return 0.0;
  return c.linear_damping / (2.0 * wn * (c.roll_inertia + c.added_inertia));
}

RollKinematics RollInterval::sample(double time) const {
  const double h = end.time - start.time;
  if (!(h > 0.0)) return end;
  const double s = std::clamp((time - start.time) / h, 0.0, 1.0);
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double s4 = s3 * s;
  const double s5 = s4 * s;
  const double p0 = start.roll;
  const double v0 = h * start.roll_rate;
  const double a0 = h * h * start.roll_accel;
  const double p1 = end.roll;
  const double v1 = h * end.roll_rate;
  const double a1 = h * h * end.roll_accel;
  const double p = (1 - 10 * s3 + 15 * s4 - 6 * s5) * p0 + (s - 6 * s3 + 8 * s4 - 3 * s5) * v0 +
                   (0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5) * a0 +
                   (0.5 * s3 - s4 + 0.5 * s5) * a1 + (-4 * s3 + 7 * s4 - 3 * s5) * v1 +
                   (10 * s3 - 15 * s4 + 6 * s5) * p1;
  const double dp = (-30 * s2 + 60 * s3 - 30 * s4) * p0 + (1 - 18 * s2 + 32 * s3 - 15 * s4) * v0 +
                    (s - 4.5 * s2 + 6 * s3 - 2.5 * s4) * a0 + (1.5 * s2 - 4 * s3 + 2.5 * s4) * a1 +
                    (-12 * s2 + 28 * s3 - 15 * s4) * v1 + (30 * s2 - 60 * s3 + 30 * s4) * p1;
  const double ddp = (-60 * s + 180 * s2 - 120 * s3) * p0 + (-36 * s + 96 * s2 - 60 * s3) * v0 +
                     (1 - 9 * s + 18 * s2 - 10 * s3) * a0 + (3 * s - 12 * s2 + 10 * s3) * a1 +
                     (-24 * s + 84 * s2 - 60 * s3) * v1 + (60 * s - 180 * s2 + 120 * s3) * p1;
  RollKinematics k;
  k.time = start.time + s * h;
  k.roll = p;
  k.roll_rate = dp / h;
  k.roll_accel = ddp / (h * h);
  k.sway_accel = start.sway_accel + s * (end.sway_accel - start.sway_accel);
  k.heave_accel = start.heave_accel + s * (end.heave_accel - start.heave_accel);
  return k;
}

RollModel::RollModel(const RollCoefficients& coefficients, const stability::GzCurve& gz,
                     const CargoCouplingHint& hint)
    : c_(coefficients), gz_(gz), hint_(hint) {
  if (!(c_.displacement > 0.0) || !(c_.roll_inertia + c_.added_inertia > 0.0) ||
      !(c_.linear_damping >= 0.0) || !(c_.quadratic_damping >= 0.0) || !(hint_.inertia >= 0.0) ||
      !std::isfinite(hint_.inertia) || !std::isfinite(hint_.stiffness) ||
      !std::isfinite(c_.cog_offset_y)) {
    throw std::invalid_argument(
        "RollModel: need displacement > 0, I44 + A44 > 0, damping >= 0, cargo inertia hint >= 0");
  }
  weight_ = c_.displacement * kGravity;
  // GZ(phi) + y_G cos phi on the positive side, its mirror image on the negative side.
  vanish_pos_ = stability::vanishing_angle_under_arm(gz_, -c_.cog_offset_y);
  vanish_neg_ = stability::vanishing_angle_under_arm(gz_, c_.cog_offset_y);
}

double RollModel::restoring_moment(double roll) const {
  return weight_ * (gz_.gz(roll) + c_.cog_offset_y * std::cos(roll));
}

double RollModel::acceleration(double roll, double roll_rate, double external_moment) const {
  const double damping =
      c_.linear_damping * roll_rate + c_.quadratic_damping * roll_rate * std::abs(roll_rate);
  return (external_moment - damping - restoring_moment(roll)) /
         (c_.roll_inertia + c_.added_inertia);
}

double RollModel::accel_with_hint(double roll, double roll_rate, double moment) const {
  const double damping =
      c_.linear_damping * roll_rate + c_.quadratic_damping * roll_rate * std::abs(roll_rate);
  return (moment - damping - restoring_moment(roll)) /
         (c_.roll_inertia + c_.added_inertia + hint_.inertia);
}

RollState RollModel::initial_state(double roll, double roll_rate, double time, double wave_moment,
                                   double cargo_moment) const {
  RollState s;
  s.time = time;
  s.roll = roll;
  s.roll_rate = roll_rate;
  s.roll_accel = acceleration(roll, roll_rate, wave_moment + cargo_moment);
  s.max_abs_roll = std::abs(roll);
  s.diverged = !finite(s.roll, s.roll_rate, s.roll_accel);
  return s;
}

RollKinematics RollModel::kinematics(const RollState& s) {
  RollKinematics k;
  k.time = s.time;
  k.roll = s.roll;
  k.roll_rate = s.roll_rate;
  k.roll_accel = s.roll_accel;
  return k;
}

RollInterval RollModel::step(RollState& s, double h, const WaveMomentSamples& wave,
                             double cargo_moment) const {
  RollInterval out;
  out.start = kinematics(s);
  if (s.diverged || !(h > 0.0) || !std::isfinite(h) || !finite(wave.start, wave.mid, wave.end) ||
      !std::isfinite(cargo_moment)) {
    s.diverged =
        s.diverged || !(h > 0.0 && std::isfinite(h) && finite(wave.start, wave.mid, wave.end) &&
                        std::isfinite(cargo_moment));
    out.end = out.start;
    return out;
  }
  // Held cargo moment plus the implicit share of its inertial reaction (see header).
  const double held = cargo_moment + hint_.inertia * s.roll_accel;
  const double p0 = s.roll;
  const double v0 = s.roll_rate;
  const double k = hint_.stiffness;
  const double k1p = v0;
  const double k1v = accel_with_hint(p0, v0, wave.start + held);
  const double p2 = p0 + 0.5 * h * k1p;
  const double k2p = v0 + 0.5 * h * k1v;
  const double k2v = accel_with_hint(p2, k2p, wave.mid + held + k * (p2 - p0));
  const double p3 = p0 + 0.5 * h * k2p;
  const double k3p = v0 + 0.5 * h * k2v;
  const double k3v = accel_with_hint(p3, k3p, wave.mid + held + k * (p3 - p0));
  const double p4 = p0 + h * k3p;
  const double k4p = v0 + h * k3v;
  const double k4v = accel_with_hint(p4, k4p, wave.end + held + k * (p4 - p0));
  const double p1 = p0 + h / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
  const double v1 = v0 + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  const double a1 = accel_with_hint(p1, v1, wave.end + held + k * (p1 - p0));
  if (!finite(p1, v1, a1)) {
    s.diverged = true;
    out.end = out.start;
    return out;
  }
  s.time += h;
  s.roll = p1;
  s.roll_rate = v1;
  s.roll_accel = a1;
  s.max_abs_roll = std::max(s.max_abs_roll, std::abs(p1));
  if (!s.capsized && (p1 > vanish_pos_ || -p1 > vanish_neg_)) {
    s.capsized = true;
    s.capsize_time = s.time;
    out.capsized_now = true;
  }
  out.end = kinematics(s);
  return out;
}

RollInterval RollModel::step(RollState& s, double h, const waves::BeamSeaRollExcitation* wave,
                             double cargo_moment) const {
  WaveMomentSamples m;
  if (wave != nullptr) {
    m.start = wave->moment(s.time);
    m.mid = wave->moment(s.time + 0.5 * h);
    m.end = wave->moment(s.time + h);
  }
  return step(s, h, m, cargo_moment);
}

}  // namespace holdwatch::hull
