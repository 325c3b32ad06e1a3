// Large-angle GZ of a section: the wall-sided formula in its range, hand-derived box values at
// large heel, the angle of vanishing stability, a non-convex (twin-hull) section, and capsize in
// the roll model.
#include "sim_core/hull/hull_section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim_core/hull/roll_model.hpp"

namespace holdwatch::hull {
namespace {

using stability::deg_to_rad;

// The V6 box: 0.3 m x 0.3 m, keel 0.05 m below the roll axis, draft 0.05 m (A = 0.015 m^2).
constexpr double kB = 0.3;
constexpr double kD = 0.3;
constexpr double kKeel = -0.05;
constexpr double kArea = 0.015;

// Hand derivation, box heeled past bilge emergence and before deck-edge immersion: the
// submerged part is the right triangle at the starboard bilge with legs p (along the bottom)
// and q = p tan phi (up the side), p q / 2 = A, centroid (-B/2 + p/3, keel + q/3); with
// GZ = (z_B - z_G) sin phi - y_B cos phi:
//   GZ = (B/2 - p/3) cos phi - (KG - q/3) sin phi,  KG = z_G - keel.
double triangle_gz(double phi, double kg, double breadth = kB, double area = kArea) {
  const double p = std::sqrt(2.0 * area / std::tan(phi));
  const double q = std::sqrt(2.0 * area * std::tan(phi));
  return (0.5 * breadth - p / 3.0) * std::cos(phi) - (kg - q / 3.0) * std::sin(phi);
}

// A barge 0.6 m x 0.3 m at a draft of 0.05 m with G raised (deck cargo) so that GZ vanishes at
// 40 deg, in the triangle regime (p = 0.267 <= B, q = 0.224 <= D): from triangle_gz = 0,
// KG = (B/2 - p/3) / tan v + q/3 = 0.326 m. Beyond 90 deg GZ = D/2 - KG < 0 keeps it negative.
constexpr double kBargeB = 0.6;
constexpr double kBargeArea = 0.03;
double barge_kg(double v) {
  const double p = std::sqrt(2.0 * kBargeArea / std::tan(v));
  const double q = std::sqrt(2.0 * kBargeArea * std::tan(v));
  return (0.5 * kBargeB - p / 3.0) / std::tan(v) + q / 3.0;
}

TEST(HullSection, BoxUprightHydrostatics) {
  const HullSection box = HullSection::rectangle(kB, kD, kKeel);
  EXPECT_NEAR(box.area(), 0.09, 1e-15);
  const UprightHydrostatics u = box.upright(kArea);
  EXPECT_NEAR(u.waterline_z, 0.0, 1e-13);    // draft 0.05 m: the waterline at the roll axis
  EXPECT_NEAR(u.centroid_z, -0.025, 1e-13);  // KB = T / 2
  EXPECT_NEAR(u.bm, 0.15, 1e-12);            // B^2 / (12 T)
  EXPECT_NEAR(u.waterline_breadth, 0.3, 1e-13);
  EXPECT_NEAR(box.cog_z_for_gm(kArea, 0.0731), -0.025 + 0.15 - 0.0731, 1e-12);
}

TEST(HullSection, BoxMatchesTheWallSidedFormulaUntilBilgeEmergence) {
  const HullSection box = HullSection::rectangle(kB, kD, kKeel);
  const double gm = 0.0731;
  const double zg = box.cog_z_for_gm(kArea, gm);
  const stability::GzCurve c = box.gz_curve(kArea, zg);
  EXPECT_NEAR(c.gm(), gm, 1e-12);
  const double bilge = std::atan(2.0 * 0.05 / kB);  // 18.43 deg
  for (double deg = 0.5; deg < 18.4; deg += 0.5) {
    const double phi = deg_to_rad(deg);
    const double wall = std::sin(phi) * (gm + 0.5 * 0.15 * std::tan(phi) * std::tan(phi));
    EXPECT_NEAR(box.gz(phi, kArea, zg), wall, 1e-12) << deg;
    EXPECT_NEAR(c.gz(phi), wall, 1e-12) << deg;  // on the grid: 0.5 deg steps are grid points
  }
  // Past bilge emergence the formula overestimates: the triangle loses the wedge's lever.
  const double phi = bilge + deg_to_rad(10.0);
  EXPECT_LT(box.gz(phi, kArea, zg), std::sin(phi) * (gm + 0.075 * std::tan(phi) * std::tan(phi)));
}

TEST(HullSection, BoxLargeAnglesMatchHandDerivedValues) {
  const HullSection box = HullSection::rectangle(kB, kD, kKeel);
  const double kg = 0.1019;  // the V6 box (KB + BM - GM)
  const double zg = kKeel + kg;
  // Triangle regime (p <= B and q <= D at 30, 45 and 60 deg).
  for (double deg : {30.0, 45.0, 60.0}) {
    EXPECT_NEAR(box.gz(deg_to_rad(deg), kArea, zg), triangle_gz(deg_to_rad(deg), kg), 1e-12) << deg;
  }
  // At 45 deg the triangle's centroid lies on the bilge diagonal: GZ = (B/2 - KG) sin 45.
  EXPECT_NEAR(box.gz(deg_to_rad(45.0), kArea, zg), (0.15 - kg) * std::sqrt(0.5), 1e-12);
  // At 90 deg the box lies on its side, submerged to A / D over its full depth:
  // B = (-B/2 + A / (2 D), keel + D/2), so GZ = D/2 - KG = 0.0481 m.
  EXPECT_NEAR(box.gz(deg_to_rad(90.0), kArea, zg), 0.5 * kD - kg, 1e-12);
  // A square box looks the same every 90 deg: GZ - (D/2 - KG) sin phi has period 90 deg.
  for (double deg : {10.0, 30.0, 60.0, 80.0}) {
    const double a = deg_to_rad(deg);
    const double b = deg_to_rad(deg + 90.0);
    EXPECT_NEAR(box.gz(b, kArea, zg) - (0.5 * kD - kg) * std::sin(b),
                box.gz(a, kArea, zg) - (0.5 * kD - kg) * std::sin(a), 1e-12)
        << deg;
  }
  // A rectangle that is not square: GZ(90) = D/2 - KG still.
  const HullSection wide = HullSection::rectangle(0.5, 0.2, 0.0);
  EXPECT_NEAR(wide.gz(deg_to_rad(90.0), 0.02, 0.07), 0.1 - 0.07, 1e-12);
  // Upside down the symmetric section is again in equilibrium.
  EXPECT_NEAR(box.gz(kPi, kArea, zg), 0.0, 1e-12);
}

TEST(HullSection, BoxAngleOfVanishingStability) {
  const HullSection barge = HullSection::rectangle(kBargeB, 0.3, 0.0);
  const double v = deg_to_rad(40.0);
  const double kg = barge_kg(v);
  ASSERT_NEAR(triangle_gz(v, kg, kBargeB, kBargeArea), 0.0, 1e-15);
  for (double deg : {25.0, 35.0, 45.0}) {
    EXPECT_NEAR(barge.gz(deg_to_rad(deg), kBargeArea, kg),
                triangle_gz(deg_to_rad(deg), kg, kBargeB, kBargeArea), 1e-12)
        << deg;
  }
  const stability::GzCurve c = barge.gz_curve(kBargeArea, kg);
  EXPECT_NEAR(c.gm(), 0.025 + 0.6 - kg, 1e-12);  // KB + B^2 / (12 T) - KG
  EXPECT_NEAR(c.vanishing_angle(), v, deg_to_rad(0.01));
  EXPECT_LT(c.angle_of_max_gz(), v);
  for (double deg = 41.0; deg < 180.0; deg += 1.0) EXPECT_LT(c.gz(deg_to_rad(deg)), 0.0) << deg;
  EXPECT_NEAR(c.gz(deg_to_rad(90.0)), 0.15 - kg, 1e-12);
  const HullSection box = HullSection::rectangle(kB, kD, kKeel);
  // The V6 box (KG 0.1019 m, below half the depth) keeps a positive arm to 180 deg: for a
  // square box GZ = (D/2 - KG) sin phi + a form term of period 90 deg, and the positive first
  // term outweighs the form term's negative quarters. Upside down is unstable (GM' < 0).
  const stability::GzCurve v6 = box.gz_curve(kArea, kKeel + 0.1019);
  EXPECT_NEAR(v6.vanishing_angle(), kPi, 1e-12);
  double min_gz = 1.0;
  for (int i = 1; i < stability::kGridCount - 1; ++i) min_gz = std::min(min_gz, v6.samples()[i]);
  EXPECT_GT(min_gz, 0.0);
}

TEST(HullSection, TwinHullIsClippedExactly) {
  // Two legs 0.2 m wide under a bridge deck: non-convex, the waterline has two wet intervals.
  const HullSection twin({{-0.5, 0.0},
                          {-0.3, 0.0},
                          {-0.3, 0.2},
                          {0.3, 0.2},
                          {0.3, 0.0},
                          {0.5, 0.0},
                          {0.5, 0.4},
                          {-0.5, 0.4}});
  EXPECT_NEAR(twin.area(), 0.28, 1e-14);
  const double a = 0.06;  // draft 0.15 m
  const UprightHydrostatics u = twin.upright(a);
  EXPECT_NEAR(u.waterline_z, 0.15, 1e-13);
  EXPECT_NEAR(u.centroid_z, 0.075, 1e-13);
  const double inertia = 2.0 * (0.2 * 0.2 * 0.2 / 12.0 + 0.2 * 0.4 * 0.4);
  EXPECT_NEAR(u.bm, inertia / a, 1e-12);
  EXPECT_NEAR(u.waterline_breadth, 0.4, 1e-13);
  const double zg = 0.3;
  const double gm = u.centroid_z + u.bm - zg;
  // Wall-sided while the waterline stays on the four vertical walls (bridge reached at 9.46 deg).
  for (double deg = 1.0; deg <= 9.0; deg += 1.0) {
    const double phi = deg_to_rad(deg);
    const double wall = std::sin(phi) * (gm + 0.5 * u.bm * std::tan(phi) * std::tan(phi));
    EXPECT_NEAR(twin.gz(phi, a, zg), wall, 1e-12) << deg;
  }
  // On its side the starboard outer 0.15 m is wet over the full 0.4 m: z_B = 0.2.
  EXPECT_NEAR(twin.gz(deg_to_rad(90.0), a, zg), 0.2 - zg, 1e-12);
  // A waterline through both legs below the bridge: clipping bridges the gap along the
  // waterline with zero width, area and centroid stay those of the two wet legs.
  const SubmergedPart s = twin.below(0.0, 0.1);
  EXPECT_NEAR(s.area, 2.0 * 0.2 * 0.1, 1e-14);
  EXPECT_NEAR(s.centroid.y, 0.0, 1e-14);
  EXPECT_NEAR(s.centroid.z, 0.05, 1e-14);
}

TEST(HullSection, RefusesBadOutlinesAndAreas) {
  EXPECT_THROW(HullSection({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}}),
               std::invalid_argument);  // not symmetric
  EXPECT_THROW(HullSection({{-1.0, 0.0}, {1.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(HullSection({{-1.0, 0.0}, {1.0, 1.0}, {1.0, 0.0}, {-1.0, 1.0}}),
               std::invalid_argument);
  try {
    HullSection({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not symmetric"), std::string::npos) << e.what();
  }
  const HullSection box = HullSection::rectangle(kB, kD, kKeel);
  EXPECT_THROW(box.gz_curve(0.09, 0.0), std::invalid_argument);  // would sink
  EXPECT_THROW(box.gz_curve(0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(box.gz_curve(kArea, std::nan("")), std::invalid_argument);
  EXPECT_THROW(HullSection::rectangle(-1.0, 1.0, 0.0), std::invalid_argument);
}

TEST(HullSection, RollModelWithTheSectionCurveCapsizesPastTheVanishingAngle) {
  const HullSection barge = HullSection::rectangle(kBargeB, 0.3, 0.0);
  const stability::GzCurve c = barge.gz_curve(kBargeArea, barge_kg(deg_to_rad(40.0)));
  NaturalRollDef d;
  d.displacement = 30.0;
  d.gm = c.gm();
  d.natural_frequency = 4.0;
  d.damping_ratio = 0.05;
  const RollModel m(coefficients_from_natural(d), c);
  EXPECT_NEAR(m.vanishing_angle_positive(), c.vanishing_angle(), 1e-12);
  // Released at 35 deg it comes back; at 45 deg it goes over and the event is raised once.
  for (double deg : {35.0, 45.0}) {
    RollState s = m.initial_state(deg_to_rad(deg), 0.0);
    int events = 0;
    for (int i = 0; i < 4000; ++i) events += m.step(s, 1e-3, nullptr, 0.0).capsized_now ? 1 : 0;
    EXPECT_EQ(s.capsized, deg > 40.0) << deg;
    EXPECT_EQ(events, deg > 40.0 ? 1 : 0) << deg;
    EXPECT_TRUE(std::isfinite(s.roll));
    EXPECT_FALSE(s.diverged);
  }
}

}  // namespace
}  // namespace holdwatch::hull
