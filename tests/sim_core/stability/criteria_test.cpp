#include "sim_core/stability/criteria.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace holdwatch::stability {
namespace {

GzCurve sine_curve(double gm) {
  return GzCurve::wall_sided(gm, 0.0, deg_to_rad(80.0));
}

TEST(IsCode, SineCurveValues) {
  // GZ = GM sin phi, GM = 0.5: area 0-30 = 0.5 (1 - cos 30) = 0.06699, 0-40 = 0.11698,
  // 30-40 = 0.04999, GZ(max >= 30) = 0.5 at 90 deg, max at 90 deg.
  const IsCodeResult r = assess_is_code(sine_curve(0.5));
  EXPECT_NEAR(r.area_0_30.value, 0.5 * (1 - std::cos(deg_to_rad(30.0))), 1e-6);
  EXPECT_NEAR(r.area_0_40.value, 0.5 * (1 - std::cos(deg_to_rad(40.0))), 1e-6);
  EXPECT_NEAR(r.area_30_40.value, 0.5 * (std::cos(deg_to_rad(30.0)) - std::cos(deg_to_rad(40.0))),
              1e-6);
  EXPECT_NEAR(r.gz_30_or_more.value, 0.5, 1e-9);
  EXPECT_NEAR(r.angle_of_max_gz.value, deg_to_rad(90.0), 1e-9);
  EXPECT_DOUBLE_EQ(r.gm0.value, 0.5);
  EXPECT_DOUBLE_EQ(r.area_0_30.limit, 0.055);
  EXPECT_DOUBLE_EQ(r.area_0_40.limit, 0.090);
  EXPECT_DOUBLE_EQ(r.area_30_40.limit, 0.030);
  EXPECT_DOUBLE_EQ(r.gz_30_or_more.limit, 0.20);
  EXPECT_NEAR(r.angle_of_max_gz.limit, deg_to_rad(25.0), 1e-15);
  EXPECT_DOUBLE_EQ(r.gm0.limit, 0.15);
  EXPECT_TRUE(r.all_pass);
}

TEST(IsCode, FailCases) {
  // Small GM: every area and GM0 fails.
  const IsCodeResult weak = assess_is_code(sine_curve(0.1));
  EXPECT_FALSE(weak.area_0_30.pass);
  EXPECT_FALSE(weak.area_0_40.pass);
  EXPECT_FALSE(weak.gm0.pass);
  EXPECT_FALSE(weak.gz_30_or_more.pass);
  EXPECT_FALSE(weak.all_pass);
  // Early peak at 20 deg fails the angle criterion only.
  const GzCurve early = GzCurve::from_table(
      {0.0, deg_to_rad(20.0), deg_to_rad(60.0), deg_to_rad(80.0)}, {0.0, 0.8, 0.5, 0.0}, 2.5);
  const IsCodeResult e = assess_is_code(early);
  EXPECT_FALSE(e.angle_of_max_gz.pass);
  EXPECT_TRUE(e.area_0_30.pass && e.area_0_40.pass && e.area_30_40.pass && e.gz_30_or_more.pass &&
              e.gm0.pass);
  EXPECT_FALSE(e.all_pass);
  // A flooding angle below 30 deg leaves no 30-40 area.
  const IsCodeResult f = assess_is_code(sine_curve(0.5), deg_to_rad(25.0));
  EXPECT_EQ(f.area_30_40.value, 0.0);
  EXPECT_NEAR(f.area_0_40.value, 0.5 * (1 - std::cos(deg_to_rad(25.0))), 1e-6);
  EXPECT_FALSE(f.all_pass);
}

TEST(HeelingArm, CargoShiftSignAndCosine) {
  // 5000 t shifted 1 m to starboard on a 50 000 t ship: lambda_0 = 0.1 m.
  const HeelingArm a = HeelingArm::from_cargo_shift(5.0e6, -1.0, 0.0, 5.0e7);
  EXPECT_NEAR(a.arm(0.0), 0.1, 1e-12);
  EXPECT_NEAR(a.arm(deg_to_rad(40.0)), 0.1 * std::cos(deg_to_rad(40.0)), 1e-6);
  const HeelingArm port = HeelingArm::from_cargo_shift(5.0e6, 1.0, 0.0, 5.0e7);
  EXPECT_NEAR(port.arm(0.0), -0.1, 1e-12);
  EXPECT_NEAR(port.toward_positive().arm(0.3), a.arm(0.3), 1e-12);
  EXPECT_NEAR(heeling_arm_from_moment(4.905e6, 5.0e6), 0.1, 1e-12);
  const HeelingArm t = HeelingArm::from_moment_table({0.0, 0.5}, {1.0e6, 2.0e6}, 1.0e6 / kGravity);
  EXPECT_NEAR(t.arm(0.25), 1.5, 1e-9);
  EXPECT_NEAR(t.arm(1.0), 2.0, 1e-12);  // held beyond the table
}

TEST(StaticHeel, CosineArmOnSineCurveIsArctan) {
  const GzCurve c = sine_curve(1.2);
  const StaticHeel h = static_heel_angle(c, HeelingArm::cosine(0.15));
  ASSERT_TRUE(h.found);
  EXPECT_NEAR(h.angle, std::atan(0.15 / 1.2), 1e-5);
}

// Grain Code example worked by hand: GZ = 1.0 sin phi (GM 1.0 m), VHM 1600 m^4, SF 1.25 m^3/t,
// Delta 16 000 t: lambda_0 = 1600 / (1.25 * 16000) = 0.080 m, lambda_40 = 0.064 m.
// Heel: sin phi = 0.08 - 0.016 phi / 0.698132 (Newton from 0.07) -> phi = 0.078286 rad
// = 4.485 deg. GZ - lambda grows up to 90 deg, so the area ends at 40 deg:
// residual = (cos phi - cos 40) - 0.08 (0.698132 - phi) + 0.011459 (0.698132^2 - phi^2)
//          = 0.230893 - 0.049588 + 0.005515 = 0.186820 m rad.
TEST(GrainCode, HandComputedExample) {
  const GzCurve c = sine_curve(1.0);
  const HeelingArm arm = HeelingArm::grain_code(1600.0, 1.25e-3, 1.6e7);
  EXPECT_NEAR(arm.arm(0.0), 0.080, 1e-12);
  EXPECT_NEAR(arm.arm(deg_to_rad(40.0)), 0.064, 1e-9);
  const GrainCodeResult r = assess_grain_code(c, arm);
  EXPECT_NEAR(r.heel_angle.value, 0.078286, 2e-5);
  EXPECT_NEAR(r.heel_angle.limit, deg_to_rad(12.0), 1e-15);
  EXPECT_NEAR(r.residual_end_angle, deg_to_rad(40.0), 1e-12);
  EXPECT_NEAR(r.residual_area.value, 0.186820, 2e-5);
  EXPECT_DOUBLE_EQ(r.residual_area.limit, 0.075);
  EXPECT_DOUBLE_EQ(r.gm0.value, 1.0);
  EXPECT_DOUBLE_EQ(r.gm0.limit, 0.30);
  EXPECT_TRUE(r.all_pass);
  // Same ship, flooding at 30 deg: the area stops there.
  const GrainCodeResult f = assess_grain_code(c, arm, deg_to_rad(30.0));
  EXPECT_NEAR(f.residual_end_angle, deg_to_rad(30.0), 1e-12);
  EXPECT_LT(f.residual_area.value, r.residual_area.value);
}

TEST(GrainCode, FailuresAndCapsize) {
  const GzCurve c = sine_curve(1.0);
  // lambda_0 = 0.3 m: heel 15.9 deg > 12 deg.
  const GrainCodeResult big = assess_grain_code(c, HeelingArm::grain_code(6000.0, 1.25e-3, 1.6e7));
  EXPECT_FALSE(big.heel_angle.pass);
  EXPECT_FALSE(big.all_pass);
  // The deck-edge angle lowers the heel limit.
  const HeelingArm small = HeelingArm::grain_code(1600.0, 1.25e-3, 1.6e7);
  EXPECT_FALSE(assess_grain_code(c, small, kPi, deg_to_rad(4.0)).heel_angle.pass);
  // Low GM fails the GM criterion.
  EXPECT_FALSE(assess_grain_code(sine_curve(0.25), HeelingArm::constant(0.01)).gm0.pass);
  // An arm above GZ everywhere: capsize, reported, finite.
  const GrainCodeResult cap = assess_grain_code(c, HeelingArm::constant(2.0));
  EXPECT_TRUE(cap.capsizes);
  EXPECT_FALSE(cap.all_pass);
  EXPECT_DOUBLE_EQ(cap.heel_angle.value, kPi);
  EXPECT_EQ(cap.residual_area.value, 0.0);
  // Angle of maximum difference limits the area: a curve peaking at 25 deg.
  const GzCurve peaked =
      GzCurve::from_table({0.0, deg_to_rad(25.0), deg_to_rad(60.0)}, {0.0, 0.6, 0.0});
  const GrainCodeResult p = assess_grain_code(peaked, HeelingArm::constant(0.05));
  EXPECT_NEAR(p.residual_end_angle, deg_to_rad(25.0), 1e-9);
}

}  // namespace
}  // namespace holdwatch::stability

namespace holdwatch::stability {
namespace {

TEST(GrainCode, NonFiniteArmIsACapsizeNotACrash) {
  // A diverged cargo state: its CoG at -inf (arm -inf sin phi, NaN at 0 deg) or NaN.
  const GzCurve c = sine_curve(1.0);
  const double inf = std::numeric_limits<double>::infinity();
  for (const HeelingArm& arm : {HeelingArm::from_cargo_shift(1e6, 0.0, -inf, 1e7),
                                HeelingArm::from_cargo_shift(1e6, inf, 0.0, 1e7),
                                HeelingArm::from_cargo_shift(1e6, std::nan(""), 0.0, 1e7)}) {
    const StaticHeel h = static_heel_angle(c, arm);
    EXPECT_FALSE(h.found);
    EXPECT_EQ(h.angle, kPi);
    const ResidualArea r = residual_area(c, arm);
    EXPECT_EQ(r.area, 0.0);
    const GrainCodeResult g = assess_grain_code(c, arm);
    EXPECT_TRUE(g.capsizes);
    EXPECT_FALSE(g.all_pass);
    EXPECT_TRUE(std::isfinite(g.residual_area.value));
  }
}

TEST(VanishingAngleUnderArm, FollowsTheRangeOfStabilityTheShipIsIn) {
  // No arm: the same as the curve's own angle for a single positive range, loll included.
  const GzCurve plain = GzCurve::from_table(
      {0.0, deg_to_rad(30.0), deg_to_rad(60.0), deg_to_rad(90.0)}, {0.0, 0.3, 0.0, -0.2});
  EXPECT_NEAR(vanishing_angle_under_arm(plain, 0.0), deg_to_rad(60.0), 1e-9);
  const GzCurve loll = GzCurve::wall_sided(-0.2, 6.0, deg_to_rad(60.0));
  EXPECT_NEAR(vanishing_angle_under_arm(loll, 0.0), loll.vanishing_angle(), 1e-12);
  // A cosine arm: the range shrinks from both ends, GZ - lambda is 0 at its upper end.
  const double v = vanishing_angle_under_arm(plain, 0.1);
  EXPECT_GT(v, deg_to_rad(30.0));
  EXPECT_LT(v, deg_to_rad(60.0));
  EXPECT_NEAR(plain.gz(v) - 0.1 * std::cos(v), 0.0, 1e-4);
  // Two positive ranges: the first one counts (the curve's own angle ends the larger one).
  const GzCurve humps =
      GzCurve::from_table({0.0, deg_to_rad(20.0), deg_to_rad(40.0), deg_to_rad(60.0),
                           deg_to_rad(100.0), deg_to_rad(150.0)},
                          {0.0, 0.02, -0.01, -0.01, 0.05, 0.02});
  EXPECT_NEAR(vanishing_angle_under_arm(humps, 0.0), deg_to_rad(20.0 + 20.0 * 0.02 / 0.03), 1e-9);
  EXPECT_NEAR(humps.vanishing_angle(), kPi, 1e-12);
  // A shifted cargo whose arm exceeds GZ up to 153 deg, positive again toward 180 deg
  // (lambda(pi) = -transverse): no equilibrium short of the beam ends, the limit is 90 deg.
  const GzCurve low = GzCurve::wall_sided(0.0814, 0.0, deg_to_rad(40.0));
  EXPECT_EQ(vanishing_angle_under_arm(low, 0.0847, 0.247), 0.5 * kPi);
  // No positive part at all: 0.
  const GzCurve negative = GzCurve::from_table({0.0, deg_to_rad(90.0)}, {0.0, -1.0});
  EXPECT_EQ(vanishing_angle_under_arm(negative, 0.0), 0.0);
}

}  // namespace
}  // namespace holdwatch::stability
