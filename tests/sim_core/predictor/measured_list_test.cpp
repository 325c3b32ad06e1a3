// The measured list: the mean roll over whole roll periods recovers a list under a regular and
// an irregular roll, needs its window covered, and starts afresh when time goes back.
#include "sim_core/predictor/measured_list.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim_core/common/constants.hpp"
#include "sim_core/common/random.hpp"

namespace holdwatch::predictor {
namespace {

TEST(MeasuredList, TwoRollPeriodsOfARegularRollAverageToTheList) {
  MeasuredList list;
  const double wn = 0.45, list_angle = 7 * kDegree, amplitude = 20 * kDegree;
  double t = 0;
  for (; t < 100; t += 0.01) list.add(t, list_angle + amplitude * std::sin(wn * t + 0.3));
  const double window = list.window_for(wn);
  EXPECT_NEAR(window, 2 * 2 * kPi / wn, 0.01);
  const ListEstimate e = list.estimate(window);
  ASSERT_TRUE(e.valid);
  // Bins of 0.5 s cut the window to a whole number of bins: at most a quarter bin of a 20 deg
  // swing is left over.
  EXPECT_NEAR(e.list, list_angle, 0.25 * kDegree);
  EXPECT_GT(e.samples, 2700);
  EXPECT_NEAR(list.window_for(0.0), MeasuredListDef{}.fallback_window, 1e-12);
}

TEST(MeasuredList, AnIrregularRollScattersItsMeanAsTheNarrowBandEstimateSays) {
  // A lightly damped oscillator driven by white noise (zeta 0.1, w_n 0.45 rad/s) about a list.
  const double wn = 0.45, zeta = 0.1, dt = 0.01, list_angle = -5 * kDegree;
  Random rng(11);
  MeasuredList list;
  double phi = 0, rate = 0, sum_sq = 0, err_sq = 0;
  double n = 0, estimates = 0;
  const double window = list.window_for(wn);
  for (long k = 0; k < 400000; ++k) {
    const double t = static_cast<double>(k) * dt;
    rate += dt * (0.02 / std::sqrt(dt) * rng.normal() - 2 * zeta * wn * rate - wn * wn * phi);
    phi += dt * rate;
    list.add(t, list_angle + phi);
    if (t > 200) {
      sum_sq += phi * phi;
      ++n;
    }
    if (t > 200 && k % 3000 == 0) {
      const ListEstimate e = list.estimate(window);
      ASSERT_TRUE(e.valid);
      err_sq += (e.list - list_angle) * (e.list - list_angle);
      ++estimates;
    }
  }
  const double sigma = std::sqrt(sum_sq / n), scatter = std::sqrt(err_sq / estimates);
  const double predicted = sigma * std::sqrt(4 * zeta / (wn * window));
  std::printf("roll std %.2f deg, mean over %.0f s scatters %.2f deg (narrow band: %.2f)\n",
              sigma / kDegree, window, scatter / kDegree, predicted / kDegree);
  EXPECT_GT(sigma, 3 * kDegree) << "a roll worth averaging";
  EXPECT_LT(scatter, 1.6 * predicted);
  EXPECT_GT(scatter, 0.5 * predicted);
}

TEST(MeasuredList, AGapInTheImuLeavesTheWindowUncoveredAndNoEstimate) {
  MeasuredList list;
  double t = 0;
  for (; t < 40; t += 0.01) list.add(t, 0.1);
  ASSERT_TRUE(list.estimate(30).valid);
  EXPECT_NEAR(list.estimate(30).list, 0.1, 1e-12);
  // 10 s without samples: a third of a 30 s window is empty.
  for (t = 50; t < 52; t += 0.01) list.add(t, 0.1);
  EXPECT_FALSE(list.estimate(30).valid);
  // A gap longer than the whole ring: nothing old is left.
  for (t = 500; t < 510; t += 0.01) list.add(t, 0.2);
  EXPECT_FALSE(list.estimate(30).valid);
  for (; t < 540; t += 0.01) list.add(t, 0.2);
  ASSERT_TRUE(list.estimate(30).valid);
  EXPECT_NEAR(list.estimate(30).list, 0.2, 1e-12);
}

TEST(MeasuredList, TimeGoingBackStartsAfreshAndNonFiniteSamplesAreIgnored) {
  MeasuredList list;
  for (double t = 100; t < 140; t += 0.01) list.add(t, 0.3);
  list.add(120, std::nan(""));
  EXPECT_NEAR(list.estimate(30).list, 0.3, 1e-12);
  for (double t = 0; t < 10; t += 0.01) list.add(t, -0.1);
  EXPECT_FALSE(list.estimate(30).valid) << "a new time line has 10 s of a 30 s window";
  for (double t = 10; t < 35; t += 0.01) list.add(t, -0.1);
  ASSERT_TRUE(list.estimate(30).valid);
  EXPECT_NEAR(list.estimate(30).list, -0.1, 1e-12);
}

TEST(MeasuredList, AnInconsistentDefinitionIsRefused) {
  MeasuredListDef d;
  d.bin = 0;
  EXPECT_THROW(MeasuredList{d}, std::invalid_argument);
  d = {};
  d.min_coverage = 1.5;
  EXPECT_THROW(MeasuredList{d}, std::invalid_argument);
}

}  // namespace
}  // namespace holdwatch::predictor
