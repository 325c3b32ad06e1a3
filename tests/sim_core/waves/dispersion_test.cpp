#include "sim_core/waves/dispersion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim_core/common/constants.hpp"

namespace holdwatch::waves {
namespace {

TEST(Dispersion, DeepWaterIsOmegaSquaredOverG) {
  for (double w : {0.2, 0.6, 1.0, 3.0}) {
    EXPECT_DOUBLE_EQ(wave_number(w, kDeepWater), w * w / kGravity);
    EXPECT_DOUBLE_EQ(wave_number(w, 0.0), w * w / kGravity);  // depth <= 0 means deep
    EXPECT_NEAR(wave_number(w, 1e4), w * w / kGravity, 1e-12);
  }
}

TEST(Dispersion, ShallowWaterLimitIsNonDispersive) {
  const double h = 2.0;
  const double w = 0.01;  // k h ~ 0.005
  const double ks = w / std::sqrt(kGravity * h);
  // Series of x tanh x = y for small x: k = k_s (1 + (k_s h)^2 / 6 + ...).
  EXPECT_NEAR(wave_number(w, h), ks * (1.0 + ks * ks * h * h / 6.0), 1e-9 * ks);
}

TEST(Dispersion, SatisfiesTheRelationEverywhere) {
  for (double h : {0.05, 0.5, 5.0, 30.0, 200.0, 5000.0}) {
    for (double w = 0.005; w < 20.0; w *= 1.3) {
      const double k = wave_number(w, h);
      ASSERT_GT(k, 0.0);
      EXPECT_NEAR(kGravity * k * std::tanh(k * h), w * w, 1e-12 * w * w) << "h " << h << " w " << w;
      EXPECT_NEAR(angular_frequency(k, h), w, 1e-12 * w);
      // Finite depth is never shorter than deep water at the same frequency.
      EXPECT_GE(k, w * w / kGravity * (1.0 - 1e-14));
    }
  }
}

TEST(Dispersion, AgreesWithHuntsPadeApproximation) {
  // Hunt (1979): (kh)^2 = y^2 + y / (1 + 0.6522 y + 0.4622 y^2 + 0.0864 y^4 + 0.0675 y^5),
  // y = w^2 h / g, accurate to 0.1 %. T = 10 s in 20 m gives L = 121.2 m.
  for (double h : {2.0, 20.0, 80.0}) {
    const double w = 2.0 * kPi / 10.0;
    const double y = w * w * h / kGravity;
    const double kh = std::sqrt(y * y + y / (1 + 0.6522 * y + 0.4622 * y * y +
                                             0.0864 * std::pow(y, 4) + 0.0675 * std::pow(y, 5)));
    EXPECT_NEAR(wave_number(w, h) * h / kh, 1.0, 1e-3) << h;
  }
  EXPECT_NEAR(2.0 * kPi / wave_number(2.0 * kPi / 10.0, 20.0), 121.2, 0.1);
}

TEST(Dispersion, NonPositiveFrequencyGivesZero) {
  EXPECT_EQ(wave_number(0.0, 10.0), 0.0);
  EXPECT_EQ(wave_number(-1.0, 10.0), 0.0);
  EXPECT_EQ(phase_speed(0.0, 10.0), 0.0);
  EXPECT_NEAR(phase_speed(1.0, kDeepWater), kGravity, 1e-12);
}

}  // namespace
}  // namespace holdwatch::waves
