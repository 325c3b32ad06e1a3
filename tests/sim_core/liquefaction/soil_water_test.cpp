#include "sim_core/liquefaction/soil_water.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim_core/common/constants.hpp"

namespace holdwatch::liquefaction {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SoilWaterParams residual_params() {
  SoilWaterParams p;  // physics.md §2.4 defaults with a non-zero residual saturation
  p.s_res = 0.1;
  p.s_sat = 0.95;
  return p;
}

TEST(SoilWater, DefaultsAreThoseOfPhysicsSpec) {
  const SoilWaterParams p;
  EXPECT_DOUBLE_EQ(p.g_a, 0.5);
  EXPECT_DOUBLE_EQ(p.g_n, 1.23);
  EXPECT_DOUBLE_EQ(p.g_c, -0.624);
  EXPECT_DOUBLE_EQ(p.s_sat, 1.0);
  EXPECT_DOUBLE_EQ(p.s_res, 0.0);
  EXPECT_NO_THROW(validate(p));
}

// P7: S(ψ(S)) = S on (S_res, S_sat) wherever ψ is not clamped at ψ_max.
TEST(SoilWater, P7RoundTrip) {
  for (const SoilWaterParams& p : {SoilWaterParams{}, residual_params()}) {
    const double span = p.s_sat - p.s_res;
    // Log sweep towards the dry end, linear sweep across, and the last digits below S_sat.
    for (double se = 1e-3; se < 1.0; se *= 1.05) {
      const double s = p.s_res + span * se;
      EXPECT_NEAR(saturation_from_suction(p, suction_from_saturation(p, s)), s, 1e-12 * span)
          << "S_e " << se;
    }
    for (int i = 1; i < 1000; ++i) {
      const double s = p.s_res + span * i / 1000.0;
      EXPECT_NEAR(saturation_from_suction(p, suction_from_saturation(p, s)), s, 1e-12 * span);
    }
    for (double gap = 1e-3; gap > 1e-15; gap *= 0.1) {
      const double s = p.s_sat - span * gap;
      const double psi = suction_from_saturation(p, s);
      EXPECT_GT(psi, 0.0) << "gap " << gap;
      EXPECT_NEAR(saturation_from_suction(p, psi), s, 4e-16) << "gap " << gap;
    }
  }
}

TEST(SoilWater, P7ClampsAtBothEndsAreFinite) {
  const SoilWaterParams p;
  // Wet end: zero suction at and above S_sat, and ψ -> 0 continuously as S -> S_sat.
  EXPECT_EQ(suction_from_saturation(p, 1.0), 0.0);
  EXPECT_EQ(suction_from_saturation(p, 1.3), 0.0);
  EXPECT_EQ(suction_from_saturation(p, kInf), 0.0);
  EXPECT_LT(suction_from_saturation(p, 1.0 - 1e-12), 1e-6);
  EXPECT_EQ(pore_water_pressure(p, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(saturation_from_suction(p, 0.0), 1.0);
  // Dry end: ψ_max at and below S_res + S_e(ψ_max), never infinite.
  const double s_at_max = saturation_from_suction(p, p.max_suction_head);
  EXPECT_GT(s_at_max, 1e-4);
  EXPECT_LT(s_at_max, 1e-3);
  for (double s : {0.0, 1e-6, 0.5 * s_at_max, -1.0, -kInf}) {
    EXPECT_DOUBLE_EQ(suction_from_saturation(p, s), p.max_suction_head) << s;
  }
  EXPECT_NEAR(suction_from_saturation(p, s_at_max * (1.0 + 1e-9)), p.max_suction_head,
              1e-3 * p.max_suction_head);
  EXPECT_TRUE(std::isfinite(pore_water_pressure(p, 0.0)));
  EXPECT_TRUE(std::isfinite(suction_stress(p, 1e-6)));
  EXPECT_DOUBLE_EQ(saturation_from_suction(p, kInf), 0.0);
  EXPECT_THROW(suction_from_saturation(p, std::nan("")), std::invalid_argument);
  EXPECT_THROW(saturation_from_suction(p, std::nan("")), std::invalid_argument);
}

TEST(SoilWater, SuctionFallsMonotonicallyAsSaturationRises) {
  const SoilWaterParams p;
  double previous = suction_from_saturation(p, 0.0);
  for (int i = 1; i <= 10000; ++i) {
    const double psi = suction_from_saturation(p, i / 10000.0);
    ASSERT_LE(psi, previous) << i;
    previous = psi;
  }
}

TEST(SoilWater, KnownPointAndPressureSign) {
  const SoilWaterParams p;
  // S = 0.5: ψ = (0.5^(1/-0.624) - 1)^(1/1.23) / 0.5 = 3.56625 m.
  EXPECT_NEAR(suction_from_saturation(p, 0.5), 3.566252, 1e-6);
  EXPECT_NEAR(pore_water_pressure(p, 0.5), -kWaterDensity * kGravity * 3.566252, 1e-2);
  // Bishop with χ = S_e: σ' = net + S_e ρ_w g ψ.
  EXPECT_NEAR(bishop_effective_stress(p, 1000.0, 0.5),
              1000.0 + 0.5 * kWaterDensity * kGravity * 3.566252, 1e-2);
  EXPECT_DOUBLE_EQ(bishop_effective_stress(p, 1000.0, 1.0), 1000.0);
}

TEST(SoilWater, MoistureSaturationRoundTrip) {
  constexpr double kGs = 2.65;
  for (double e : {0.4, 0.7, 1.0, 1.5}) {
    for (double s = 0.0; s <= 1.0; s += 0.05) {
      const double mc = moisture_from_saturation(s, kGs, e);
      EXPECT_NEAR(saturation_from_moisture(mc, kGs, e), s, 1e-12);
    }
  }
  // Porosity 0.5 -> e = 1; MC 0.2 -> w = 0.25 -> S = 0.25 * 2.65 / 1.
  EXPECT_DOUBLE_EQ(void_ratio_from_porosity(0.5), 1.0);
  EXPECT_DOUBLE_EQ(porosity_from_void_ratio(1.0), 0.5);
  EXPECT_DOUBLE_EQ(water_ratio_from_moisture(0.2), 0.25);
  EXPECT_DOUBLE_EQ(saturation_from_moisture(0.2, kGs, 1.0), 0.6625);
  EXPECT_THROW(water_ratio_from_moisture(1.0), std::invalid_argument);
  EXPECT_THROW(saturation_from_moisture(0.2, kGs, 0.0), std::invalid_argument);
}

TEST(SoilWater, ValidateRefusesInconsistentParameters) {
  SoilWaterParams p;
  p.g_c = 0.5;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = SoilWaterParams{};
  p.s_res = 1.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = SoilWaterParams{};
  p.g_a = std::nan("");
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
}  // namespace holdwatch::liquefaction
