// The coarse-graining calibration (analysis/coarse_graining.hpp): a short fit runs end to end,
// its searches stay in their range, the same fit on one thread or two gives the same bits, and
// the rule it writes is what a scene naming it loads.
#include "analysis/coarse_graining.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace holdwatch::analysis {
namespace {

const std::string kScene =
    std::string(HOLDWATCH_SOURCE_DIR) + "/launch_configs/scenes/s1_supramax_liquefaction.yaml";

CoarseGrainingOptions short_fit(int threads) {
  CoarseGrainingOptions o;
  o.scene_file = kScene;
  o.hold = 3;
  o.conditions = {{"hs5", {{"waves.significant_height_m", "5.0"}}}};
  o.calibration_seeds = {1};
  o.verification_seeds = {424242};
  o.particle_counts = {32};
  o.fills = 1;
  o.duration = 30;
  o.scale_low = 0.5;
  o.scale_high = 2;
  o.refinements = 1;
  o.passes = 1;
  o.threads = threads;
  return o;
}

void expect_finite(const CoarseGrainingError& e) {
  EXPECT_TRUE(std::isfinite(e.liquefied_rms) && e.liquefied_rms >= 0);
  EXPECT_TRUE(std::isfinite(e.t50_error) && e.t50_error >= 0);
  EXPECT_TRUE(std::isfinite(e.moment_sd_ratio) && e.moment_sd_ratio > 0);
  EXPECT_TRUE(std::isfinite(e.shift_moment_ratio) && e.shift_moment_ratio > 0);
}

TEST(CoarseGraining, AShortFitRunsAndTheRuleItWritesIsWhatASceneLoads) {
  const CoarseGrainingOptions o = short_fit(2);
  const CoarseGrainingCalibration c = calibrate_coarse_graining(o);
  EXPECT_EQ(c.full_particle_count, 256);
  ASSERT_EQ(c.counts.size(), 1u);
  const CountCalibration& k = c.counts.front();
  EXPECT_DOUBLE_EQ(k.radius_ratio, std::sqrt(8.0));
  for (double s : {k.scales.hardening, k.scales.friction}) {
    EXPECT_GE(s, o.scale_low);
    EXPECT_LE(s, o.scale_high);
  }
  // The grid (0.5, 1, 2) and one golden-section step's two points, each search.
  EXPECT_EQ(k.friction_tried.size(), 5u);
  EXPECT_EQ(k.hardening_tried.size(), 5u);
  for (const CoarseGrainingError& e : {k.calibration_uncalibrated, k.calibration_calibrated,
                                       k.verification_uncalibrated, k.verification_calibrated}) {
    expect_finite(e);
  }
  // The hardening search keeps the best point it saw.
  for (const auto& [scale, loss] : k.hardening_tried) {
    EXPECT_GE(loss, k.calibration_calibrated.liquefied_rms - 1e-12) << scale;
  }

  const CoarseGrainingCalibration one_thread = calibrate_coarse_graining(short_fit(1));
  EXPECT_EQ(one_thread.counts.front().scales.hardening, k.scales.hardening);
  EXPECT_EQ(one_thread.counts.front().scales.friction, k.scales.friction);
  EXPECT_EQ(one_thread.counts.front().verification_calibrated.liquefied_rms,
            k.verification_calibrated.liquefied_rms);

  namespace fs = std::filesystem;
  const fs::path rule = fs::temp_directory_path() /
                        ("holdwatch_coarse_graining_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(rule) << coarse_graining_rule_yaml(c, o, "holdwatch calibrate (test)");
  const scene::Scene plain = scene::load_scene(kScene);
  const scene::Scene ruled = scene::load_scene(
      kScene, {scene::parse_override("predictor.model.coarse_graining=" + rule.string()),
               scene::parse_override("predictor.model.particle_count=32")});
  fs::remove(rule);
  for (const predictor::MonitoredHoldDef& h : ruled.predictor->holds) {
    EXPECT_NEAR(h.liquefaction.ubcsand.k_g_p,
                plain.liquefaction->ubcsand.k_g_p * k.scales.hardening,
                1e-3 * plain.liquefaction->ubcsand.k_g_p * k.scales.hardening);
    EXPECT_NEAR(h.liquefaction.contact_friction_scale, k.scales.friction, 1e-3 * k.scales.friction);
  }
}

TEST(CoarseGraining, OptionsThatCannotRunAreRefused) {
  CoarseGrainingOptions o = short_fit(1);
  o.calibration_seeds.clear();
  EXPECT_THROW(calibrate_coarse_graining(o), std::invalid_argument);
  o = short_fit(1);
  o.particle_counts = {512};
  EXPECT_THROW(calibrate_coarse_graining(o), std::invalid_argument) << "more disks than the bed";
  o = short_fit(1);
  o.hold = 2;
  EXPECT_THROW(calibrate_coarse_graining(o), std::invalid_argument) << "hold 2 is not monitored";
  o = short_fit(1);
  o.scale_high = o.scale_low;
  EXPECT_THROW(calibrate_coarse_graining(o), std::invalid_argument);
}

}  // namespace
}  // namespace holdwatch::analysis
