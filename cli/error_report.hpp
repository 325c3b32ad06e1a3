// The error-against-run-time report (mission request 1): every fidelity level of the cargo model
// of one hold, on the same scene and the same measured roll, against the full-fidelity reference.
//
// Design note. The hold (S1 hold 3, the wet one) is driven by one roll record: the S1 ship's
// roll in its JONSWAP sea from the hull model with the cargo rigid (so every level sees exactly
// the same motion, and the comparison is of the cargo models, not of chaotic two-way feedback).
// DEM trajectories are chaotic, so no level is compared particle by particle: each level runs
// `seeds` differently seeded fills and the errors are of the ensemble-mean statistics, which are
// reproducible: the liquefied-fraction history (RMS over time of the mean), the times to 50 %
// and 90 % liquefied of the mean history, the mean and RMS of the cargo moment over the run
// (ship scale), and the static heel its final CoG shift would give the ship. The reference is
// the finest level with the same number of seeds. Wall time is the mean per seed; the real-time
// factor is simulated / wall seconds.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace holdwatch::cli {

struct FidelityLevel {
  std::string name;
  int particles = 64;
  double dt_of_limit = 0;  ///< step as a share of the stable limit; 0 = the automatic t_c/10 [-]
  int liquefaction_interval = 5;
  int seeds = 3;
  bool is_default = false;             ///< the predictor's default level
  scene::CoarseGrainingScales scales;  ///< the reduced bed's calibrated scales (1: none)
};

struct FidelityResult {
  FidelityLevel level;
  double dt = 0;                           ///< [s]
  double wall_seconds = 0;                 ///< per seed [s]
  double real_time_factor = 0;             ///< [-]
  double liquefied_rms_error = 0;          ///< [-]
  double t50 = -1, t90 = -1;               ///< of the mean history [s]; -1 not reached
  double t50_error = 0, t90_error = 0;     ///< [s] (horizon if one of the two does not reach it)
  double moment_mean = 0, moment_rms = 0;  ///< [N m]
  double moment_mean_error = 0, moment_rms_error = 0;  ///< relative [-]
  double heel = 0, heel_error = 0;                     ///< [rad]
  double combined_error = 0;  ///< the error the Pareto front is drawn on [-]
  bool pareto = false;
  std::vector<double> mean_liquefied;  ///< per output step
};

struct ErrorReportOptions {
  std::string scenes_dir;
  double duration = 240;              ///< simulated seconds per run
  double output_step = 1.0;           ///< [s]
  std::vector<FidelityLevel> levels;  ///< empty = the standard ladder; the first is the reference
  std::string coarse_graining_rule;   ///< the standard ladder's calibrated levels (empty: none)
};

/// The levels `bench error` compares; with a coarse-graining rule, its calibrated 64- and 32-disk
/// levels beside the uncalibrated ones.
std::vector<FidelityLevel> standard_ladder(const std::string& coarse_graining_rule = "");
std::vector<FidelityResult> error_report(const ErrorReportOptions& options);
/// Marks the levels no other level beats on both wall time and combined error.
void mark_pareto(std::vector<FidelityResult>& results);

int bench_command(const std::vector<std::string>& args);

}  // namespace holdwatch::cli
