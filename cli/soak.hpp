// Soak: a long in-process voyage as fast as possible (simulator + predictor on one in-process bus,
// the predictor deterministic, as in nodes/voyage.hpp) that keeps nothing per message, sampling
// resident memory and the bookkeeping as it goes, then checking that nothing drifted: every
// sensor message the simulator published reached the predictor and was accepted, rejected or
// dropped with a count; the model time follows the simulated time; /cargo/<k>/state kept its
// period to the end; no queue or buffer is left holding anything; and the last warning on the
// bus for every alert is the alert manager's current state, active ones still repeated.
// `holdwatch bench soak --hours 24` runs the long version; the test suite a short one.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cli/commands.hpp"
#include "scene/scene.hpp"

namespace holdwatch::cli {

/// The process's resident set size [kB] (/proc/self/status); 0 where it cannot be read.
long resident_kb();

struct SoakSample {
  double sim_time = 0;  ///< [s]
  double wall_s = 0;    ///< since the voyage started [s]
  long rss_kb = 0;
  std::uint64_t imu_published = 0, imu_received = 0;
  std::uint64_t pressure_published = 0, pressure_received = 0;
  std::uint64_t states = 0, warnings = 0, forecasts = 0;
  std::size_t buffered = 0;  ///< predictor reorder buffer [inputs]
  double model_time = 0;     ///< predictor [s]
};

struct SoakCheck {
  std::string name;
  bool ok = false;
  std::string detail;
};

struct SoakResult {
  std::vector<SoakSample> samples;
  std::vector<SoakCheck> checks;
  std::vector<std::string> active_warnings;  ///< describe() of every active alert at the end
  double duration_s = 0, wall_s = 0;
  long rss_growth_kb = 0;  ///< last sample minus the sample at a quarter of the run
  bool capsized = false;
  bool all_ok() const;
};

/// Runs `scene` (dynamic hull, sensors, predictor) for duration_s of simulated time, sampling
/// every sample_interval_s of it (the sample is printed when `print`). rss_tolerance_kb: the
/// allowed growth of resident memory from a quarter of the run to its end.
SoakResult run_soak(const scene::Scene& scene, double duration_s, double sample_interval_s,
                    long rss_tolerance_kb, bool print);

/// `holdwatch bench soak [--scene FILE] [--hours H] [--sample-minutes M] [--set k=v]...`:
/// default T1 for 24 h; exit status 0 when every check passes, 4 otherwise.
int bench_soak_command(const Args& args);

}  // namespace holdwatch::cli
