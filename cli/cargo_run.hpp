// Runs a cargo scene from t = 0 to its duration, sampling observables every output interval
// and particle snapshots every snapshot interval. Shared by `holdwatch run`, the tests and the
// benchmarks so that all three exercise the same loop.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim_core/dem/cargo_model.hpp"

namespace holdwatch::cli {

struct TimeSeriesRow {
  dem::HoldKinematics motion;
  dem::CargoObservables cargo;
};

struct CargoRunResult {
  std::vector<TimeSeriesRow> rows;
  long steps = 0;
  double wall_seconds = 0;        ///< time stepping only, without the fill and settle [s]
  double setup_seconds = 0;       ///< fill + settle [s]
  std::string failure;            ///< non-empty when the run stopped on a non-finite state
};

struct CargoRunOptions {
  bool progress = false;  ///< print progress on stderr
  /// Called at each snapshot time with the model (after the step).
  std::function<void(const dem::CargoModel&, int index)> on_snapshot;
};

/// Throws std::invalid_argument when the model cannot be built from the scene.
CargoRunResult run_cargo(const dem::CargoSceneDef& scene, const CargoRunOptions& options = {});

/// Column names with units of the time-series CSV.
const std::vector<std::string>& time_series_columns();
void write_time_series_csv(const std::string& path, const std::vector<TimeSeriesRow>& rows);
void write_snapshot_csv(const std::string& path, const dem::CargoModel& model);

}  // namespace holdwatch::cli
