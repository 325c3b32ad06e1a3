#include "sim_core/stability/gz_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace holdwatch::stability {
namespace {

TEST(GzCurve, WallSidedKnownValues) {
  const GzCurve c = GzCurve::wall_sided(1.0, 5.0, deg_to_rad(40.0));
  // sin 20 (1 + 2.5 tan^2 20) = 0.455290 (hand computed)
  EXPECT_NEAR(c.gz(deg_to_rad(20.0)), 0.455290, 1e-5);
  for (double deg : {3.0, 11.0, 27.0, 39.0}) {
    const double p = deg_to_rad(deg);
    EXPECT_NEAR(c.gz(p), std::sin(p) * (1.0 + 2.5 * std::tan(p) * std::tan(p)), 2e-5) << deg;
  }
  // Beyond the cap tan^2 is held: finite, returns to 0 at 180 deg.
  const double t40 = std::tan(deg_to_rad(40.0));
  EXPECT_NEAR(c.gz(deg_to_rad(60.0)), std::sin(deg_to_rad(60.0)) * (1.0 + 2.5 * t40 * t40), 2e-5);
  EXPECT_NEAR(c.gz(deg_to_rad(90.0)), 1.0 + 2.5 * t40 * t40, 1e-9);
  EXPECT_NEAR(c.gz(kPi), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.gm(), 1.0);
  EXPECT_THROW(GzCurve::wall_sided(1.0, 1.0, deg_to_rad(90.0)), std::invalid_argument);
}

TEST(GzCurve, WallSidedAngleOfLoll) {
  // GM < 0: equilibrium where GM + BM tan^2 / 2 = 0.
  const GzCurve c = GzCurve::wall_sided(-0.2, 6.0, deg_to_rad(60.0));
  const double loll = std::atan(std::sqrt(2.0 * 0.2 / 6.0));
  EXPECT_NEAR(c.gz(loll), 0.0, 1e-5);
  EXPECT_LT(c.gz(0.5 * loll), 0.0);
  EXPECT_GT(c.gz(1.5 * loll), 0.0);
}

TEST(GzCurve, TableInterpolationSymmetryAndExtension) {
  const GzCurve c = GzCurve::from_table({0.0, deg_to_rad(10.0), deg_to_rad(20.0), deg_to_rad(30.0)},
                                        {0.0, 0.2, 0.5, 0.4});
  EXPECT_NEAR(c.gz(deg_to_rad(15.0)), 0.35, 1e-12);
  EXPECT_NEAR(c.gz(deg_to_rad(-15.0)), -0.35, 1e-12);         // odd
  EXPECT_NEAR(c.gz(deg_to_rad(15.0) + 2 * kPi), 0.35, 1e-9);  // periodic
  EXPECT_NEAR(c.gz(deg_to_rad(-15.0) - 4 * kPi), -0.35, 1e-9);
  // Past the table: straight line to GZ(180) = 0.
  EXPECT_NEAR(c.gz(deg_to_rad(105.0)), 0.4 * 75.0 / 150.0, 1e-12);
  EXPECT_NEAR(c.gz(deg_to_rad(190.0)), -c.gz(deg_to_rad(170.0)), 1e-12);
  EXPECT_NEAR(c.gm(), 0.2 / deg_to_rad(10.0), 1e-12);  // first-segment slope
  EXPECT_NEAR(c.max_gz(), 0.5, 1e-12);
  EXPECT_NEAR(c.angle_of_max_gz(), deg_to_rad(20.0), 1e-12);
  EXPECT_NEAR(c.vanishing_angle(), kPi, 1e-12);
  // A table starting above 0 gets (0, 0) prepended; GZ(0) != 0 is refused.
  EXPECT_NEAR(GzCurve::from_table({deg_to_rad(10.0)}, {0.2}).gz(deg_to_rad(5.0)), 0.1, 1e-12);
  EXPECT_THROW(GzCurve::from_table({0.0, 0.1}, {0.1, 0.2}), std::invalid_argument);
  EXPECT_THROW(GzCurve::from_table({0.2, 0.1}, {0.1, 0.2}), std::invalid_argument);
  EXPECT_THROW(GzCurve::from_table({0.0, NAN}, {0.0, 0.2}), std::invalid_argument);
}

TEST(GzCurve, NegativeRange) {
  // Positive to 50 deg, negative beyond: vanishing at 50 deg.
  const GzCurve c = GzCurve::from_table({0.0, deg_to_rad(25.0), deg_to_rad(50.0), deg_to_rad(90.0)},
                                        {0.0, 0.5, 0.0, -1.0});
  EXPECT_NEAR(c.vanishing_angle(), deg_to_rad(50.0), 1e-9);
  EXPECT_LT(c.gz(deg_to_rad(120.0)), 0.0);  // stays negative on the way to 180 deg
  // No positive range at all.
  const GzCurve u = GzCurve::from_table({0.0, deg_to_rad(30.0)}, {0.0, -0.3});
  EXPECT_EQ(u.vanishing_angle(), 0.0);
  EXPECT_LT(u.gm(), 0.0);
}

TEST(GzCurve, AreaMatchesAnalyticIntegral) {
  const double gm = 1.3;
  const GzCurve c = GzCurve::wall_sided(gm, 0.0, deg_to_rad(80.0));  // GZ = GM sin phi
  for (double deg : {10.0, 30.0, 40.0, 57.3, 90.0, 180.0}) {
    const double p = deg_to_rad(deg);
    // Trapezoids on the 0.25 deg grid: error h^2/12 of the integral of GZ'' (< 2e-6 relative).
    EXPECT_NEAR(c.area(0.0, p), gm * (1.0 - std::cos(p)), 2e-6 * gm * (1.0 - std::cos(p))) << deg;
  }
  EXPECT_NEAR(c.area(deg_to_rad(30.0), deg_to_rad(40.0)),
              gm * (std::cos(deg_to_rad(30.0)) - std::cos(deg_to_rad(40.0))), 2e-6);
  // Wall-sided: integral of sin (GM + BM tan^2 / 2) = GM (1 - cos) + BM/2 (1/cos + cos - 2).
  const GzCurve w = GzCurve::wall_sided(0.8, 4.0, deg_to_rad(45.0));
  const double p = deg_to_rad(35.0);
  EXPECT_NEAR(w.area(0.0, p),
              0.8 * (1.0 - std::cos(p)) + 2.0 * (1.0 / std::cos(p) + std::cos(p) - 2.0), 1e-5);
}

TEST(GzCurve, KgShift) {
  const GzCurve c = GzCurve::wall_sided(2.0, 3.0, deg_to_rad(30.0));
  const GzCurve s = c.with_kg_shift(0.5);
  EXPECT_NEAR(s.gm(), 1.5, 1e-12);
  EXPECT_NEAR(s.gz(0.4), c.gz(0.4) - 0.5 * std::sin(0.4), 1e-4);
  EXPECT_NEAR(s.with_kg_shift(-0.5).gz(0.7), c.gz(0.7), 1e-12);
}

}  // namespace
}  // namespace holdwatch::stability
