#include "sim_core/hull/roll_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim_core/common/constants.hpp"
#include "sim_core/hull/supramax.hpp"
#include "sim_core/waves/roll_excitation.hpp"

namespace holdwatch::hull {
namespace {

using stability::deg_to_rad;
using stability::GzCurve;

// GZ = GM phi exactly for |phi| < 90 deg (a linear restoring model).
GzCurve linear_gz(double gm) {
  return GzCurve::from_table({0.0, 0.5 * kPi}, {0.0, gm * 0.5 * kPi}, gm);
}

// Validation V6 box: I44 + A44 = 0.236 kg m^2, w_n = 6.75 rad/s.
RollCoefficients v6_box(double zeta, double gm) {
  NaturalRollDef d;
  d.natural_frequency = 6.75;
  d.gm = gm;
  d.displacement = 0.236 * 6.75 * 6.75 / (kGravity * gm);
  d.damping_ratio = zeta;
  return coefficients_from_natural(d);
}

TEST(RollCoefficients, NaturalFormRoundTrip) {
  NaturalRollDef d;
  d.displacement = 6.6e7;
  d.gm = 2.65;
  d.natural_frequency = 0.45;
  d.damping_ratio = 0.05;
  d.quadratic_damping_ratio = 0.2;
  d.added_inertia_ratio = 0.25;
  const RollCoefficients c = coefficients_from_natural(d);
  EXPECT_NEAR(natural_frequency(c, d.gm), 0.45, 1e-12);
  EXPECT_NEAR(damping_ratio(c, d.gm), 0.05, 1e-12);
  EXPECT_NEAR(c.added_inertia / c.roll_inertia, 0.25, 1e-12);
  EXPECT_NEAR(c.quadratic_damping / (c.roll_inertia + c.added_inertia), 0.2, 1e-12);
  EXPECT_NEAR(v6_box(0.0, 0.01).roll_inertia, 0.236, 1e-12);
  d.gm = -1.0;
  EXPECT_THROW(coefficients_from_natural(d), std::invalid_argument);
}

// P6: free decay of the linear model from 15 deg against the damped oscillator.
TEST(RollModel, FreeDecayMatchesDampedOscillator) {
  const double zeta = 0.05;
  const double gm = 0.01;
  const RollModel m(v6_box(zeta, gm), linear_gz(gm));
  const double wn = 6.75;
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  const double p0 = deg_to_rad(15.0);
  RollState s = m.initial_state(p0, 0.0);
  const double h = 0.002;
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {  // 10 s, ~11 periods
    m.step(s, h, WaveMomentSamples{}, 0.0);
    const double t = s.time;
    const double exact = p0 * std::exp(-zeta * wn * t) *
                         (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
    worst = std::max(worst, std::abs(s.roll - exact));
  }
  EXPECT_LT(worst, 1e-7);
  EXPECT_FALSE(s.capsized);
}

// P6: the steady forced response to regular beam waves of constant slope peaks at w_n.
TEST(RollModel, ForcedResponsePeaksAtNaturalFrequency) {
  const double zeta = 0.05;
  const double gm = 2.0;
  RollCoefficients c;
  c.displacement = 1.0e7;
  c.roll_inertia = 1.0e7 * kGravity * gm;  // w_n = 1 rad/s
  c.linear_damping = 2.0 * zeta * 1.0 * c.roll_inertia;
  const RollModel m(c, linear_gz(gm));
  const double slope = 0.02;  // a k [rad]
  double best_w = 0.0;
  double best_amp = 0.0;
  for (double w = 0.80; w <= 1.201; w += 0.01) {
    waves::RegularWaveDef def;
    def.omega = w;
    def.amplitude = slope / waves::wave_number(w, waves::kDeepWater);
    const waves::WaveField f = waves::WaveField::regular(def);
    const waves::BeamSeaRollExcitation ex(f, c.displacement, gm, 1.0);
    RollState s = m.initial_state(0.0, 0.0);
    const double period = 2 * kPi / w;
    const double h = period / 40.0;
    double amp = 0.0;
    for (int i = 0; i < 40 * 80; ++i) {  // 80 periods; the transient decays as exp(-0.05 t)
      m.step(s, h, &ex, 0.0);
      if (i >= 40 * 70) amp = std::max(amp, std::abs(s.roll));
    }
    if (amp > best_amp) {
      best_amp = amp;
      best_w = w;
    }
  }
  EXPECT_NEAR(best_w, 1.0, 0.011);
  // Dynamic amplification 1 / (2 zeta sqrt(1 - zeta^2)) of the static response (= slope).
  EXPECT_NEAR(best_amp / slope, 1.0 / (2 * zeta * std::sqrt(1 - zeta * zeta)), 0.2);
}

TEST(RollModel, ZeroDampingConservesEnergy) {
  const ShipData ship = supramax_s1();
  RollCoefficients c = roll_coefficients(ship);
  c.linear_damping = 0.0;
  c.quadratic_damping = 0.0;
  const GzCurve gz = gz_curve(ship);
  const RollModel m(c, gz);
  const double inertia = c.roll_inertia + c.added_inertia;
  const double weight = c.displacement * kGravity;
  auto energy = [&](const RollState& s) {
    return 0.5 * inertia * s.roll_rate * s.roll_rate + weight * gz.area(0.0, std::abs(s.roll));
  };
  RollState s = m.initial_state(deg_to_rad(30.0), 0.0);
  const double e0 = energy(s);
  for (int i = 0; i < 20000; ++i) m.step(s, 0.05, WaveMomentSamples{}, 0.0);  // 1000 s
  EXPECT_NEAR(energy(s) / e0, 1.0, 1e-4);
  EXPECT_NEAR(s.max_abs_roll, deg_to_rad(30.0), deg_to_rad(0.05));
  EXPECT_FALSE(s.capsized);
}

TEST(RollModel, CapsizeIsReportedAndFinite) {
  const ShipData ship = supramax_s1();
  const RollModel m(roll_coefficients(ship), gz_curve(ship));
  EXPECT_NEAR(m.vanishing_angle_positive(), deg_to_rad(65.0), deg_to_rad(0.5));
  RollState s = m.initial_state(0.0, 0.6);  // a violent push: 0.6 rad/s
  int events = 0;
  for (int i = 0; i < 40000; ++i) {
    const RollInterval iv = m.step(s, 0.05, WaveMomentSamples{}, 0.0);
    events += iv.capsized_now ? 1 : 0;
  }
  EXPECT_TRUE(s.capsized);
  EXPECT_EQ(events, 1);
  EXPECT_GT(s.capsize_time, 0.0);
  EXPECT_FALSE(s.diverged);
  EXPECT_TRUE(std::isfinite(s.roll) && std::isfinite(s.roll_rate) && std::isfinite(s.roll_accel));
  // It ends upside down (GZ(180 deg) = 0 is the stable inverted equilibrium).
  EXPECT_NEAR(std::cos(s.roll), -1.0, 0.01);
}

TEST(RollModel, UnstableTableCapsizesFromSmallHeel) {
  RollCoefficients c;
  c.displacement = 1.0e7;
  c.roll_inertia = 1.0e9;
  c.linear_damping = 1.0e8;
  const GzCurve negative =
      GzCurve::from_table({0.0, deg_to_rad(45.0), deg_to_rad(90.0)}, {0.0, -0.5, -1.0});
  const RollModel m(c, negative);
  EXPECT_EQ(m.vanishing_angle_positive(), 0.0);
  RollState s = m.initial_state(0.01, 0.0);
  for (int i = 0; i < 5000; ++i) m.step(s, 0.1, WaveMomentSamples{}, 0.0);
  EXPECT_TRUE(s.capsized);
  EXPECT_TRUE(std::isfinite(s.roll));
}

TEST(RollModel, HugeMomentAndBadInputAreReportedNotThrown) {
  const ShipData ship = supramax_s1();
  const RollModel m(roll_coefficients(ship), gz_curve(ship));
  RollState s = m.initial_state(0.0, 0.0);
  for (int i = 0; i < 200; ++i) m.step(s, 0.05, WaveMomentSamples{}, 1.0e20);
  EXPECT_TRUE(s.capsized || s.diverged);
  EXPECT_TRUE(std::isfinite(s.roll) && std::isfinite(s.roll_rate) && std::isfinite(s.roll_accel));

  RollState t = m.initial_state(0.1, 0.0);
  const RollState before = t;
  m.step(t, 0.05, WaveMomentSamples{}, std::nan(""));
  EXPECT_TRUE(t.diverged);
  EXPECT_EQ(t.roll, before.roll);
  m.step(t, 0.05, WaveMomentSamples{}, 0.0);  // frozen once diverged
  EXPECT_EQ(t.time, before.time);
}

TEST(RollInterval, HermiteMatchesEndsAndIsSmooth) {
  const ShipData ship = supramax_s1();
  const RollModel m(roll_coefficients(ship), gz_curve(ship));
  RollState s = m.initial_state(deg_to_rad(10.0), 0.02);
  const RollInterval iv = m.step(s, 0.5, WaveMomentSamples{1e7, 2e7, 3e7}, 0.0);
  for (const auto& [t, ref] :
       {std::pair{iv.start.time, iv.start}, std::pair{iv.end.time, iv.end}}) {
    const RollKinematics k = iv.sample(t);
    EXPECT_NEAR(k.roll, ref.roll, 1e-14);
    EXPECT_NEAR(k.roll_rate, ref.roll_rate, 1e-13);
    EXPECT_NEAR(k.roll_accel, ref.roll_accel, 1e-12);
  }
  // Rate is the derivative of roll inside the interval.
  const double tm = 0.3;
  const double e = 1e-6;
  EXPECT_NEAR(iv.sample(tm).roll_rate, (iv.sample(tm + e).roll - iv.sample(tm - e).roll) / (2 * e),
              1e-8);
  EXPECT_NEAR(iv.sample(tm).roll_accel,
              (iv.sample(tm + e).roll_rate - iv.sample(tm - e).roll_rate) / (2 * e), 1e-7);
}

}  // namespace
}  // namespace holdwatch::hull
