// Validation cases V1-V3 (validation.md) on the shipped scenes, with durations bounded for the
// suite; `holdwatch report v1|v2|v3` runs the full-length versions.
#include <gtest/gtest.h>

#include <cmath>

#include "cli/validation_reports.hpp"
#include "sim_core/common/constants.hpp"

namespace holdwatch::cli {
namespace {

const std::string kScenes = std::string(HOLDWATCH_SOURCE_DIR) + "/launch_configs/scenes";

TEST(Validation, V1ResolutionAndTimeStepGiveTheSameFluctuationForce) {
  const std::vector<V1Row> rows = v1_report(kScenes, 4.0);
  // A rigid load of 201.06 kg swayed at A = 0.3 m, f = 0.5 Hz: RMS force M A w^2 / sqrt(2).
  const double w = 2 * kPi * 0.5;
  const double rigid_rms = 201.06 * 0.3 * w * w / std::sqrt(2.0);
  int accepted = 0;
  for (const V1Row& r : rows) {
    if (r.refused) {
      // Only the steps LAMMPS found unstable are refused, each with the limit in the message.
      EXPECT_DOUBLE_EQ(r.dt, 1e-3) << r.scene;
      EXPECT_NE(r.particles, 256) << r.scene;
      EXPECT_NE(r.message.find("stability limit"), std::string::npos);
      continue;
    }
    ++accepted;
    // The source found force and CoG "nearly coincide" across resolutions and steps. Here the
    // RMS force agrees within 1 %; 5 % leaves room for the bed's chaotic detail.
    EXPECT_LT(std::abs(r.force_rms_difference), 0.05) << r.scene;
    EXPECT_LT(std::abs(r.cog_rms_difference), 0.01) << r.scene << ": 2 % of the container width";
    // The near-frictionless cargo (MC 44 %) still loads the walls with about the rigid inertia.
    EXPECT_NEAR(r.stats.wall_force_rms, rigid_rms, 0.1 * rigid_rms) << r.scene;
  }
  EXPECT_EQ(accepted, 5);
}

TEST(Validation, V2DryPileStaysAndWetPileFlowsOnA50DegreeIncline) {
  // Rows 0 (MC 24 %: mu 0.9, mu_r 0.6) and 11 (MC 49 %: mu 0.005, mu_r 0.02).
  const std::vector<V2Row> rows = v2_report(kScenes, {0, 11}, 15.0);
  ASSERT_EQ(rows.size(), 2u);
  // Low side is starboard (-y). The dry pile shifts by a few cm at most in a 0.5 m box...
  EXPECT_GT(rows[0].cog_shift_y, -0.03);
  // ...the wet one flows: its CoG moves towards the low side by a fifth of the width.
  EXPECT_LT(rows[1].cog_shift_y, -0.08);
}

TEST(Validation, V3ReposeAngleFallsAsMoistureRises) {
  const std::vector<V3Row> rows = v3_report(kScenes, {0.24, 0.37, 0.44}, 2.5);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_GT(rows[0].repose_angle_deg, 35.0);
  EXPECT_GT(rows[0].repose_angle_deg, rows[1].repose_angle_deg + 10.0);
  EXPECT_GT(rows[1].repose_angle_deg, rows[2].repose_angle_deg + 5.0);
  EXPECT_LT(rows[2].repose_angle_deg, 5.0) << "MC 44 %: mu 0.025, the pile slumps flat";
}

}  // namespace
}  // namespace holdwatch::cli
