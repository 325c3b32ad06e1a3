// The scores a sweep judges the warnings by (../shared/docs/verification.md), and the record of
// one voyage they are computed from.
//
// Definitions (every figure of `sweep report` follows these; docs/sweep.md shows them in use)
// * Population: the runs of one seed set (calibration or verification) and sea-state band (all,
//   or a WMO band of the run's Hs). A failed run is counted as failed and contributes nothing
//   else; voyage hours are the simulated hours of the runs that ran.
// * Live latency: every forecast takes effect (is published, and its alerts are raised) at its
//   start time plus the matrix's latency model (default: half the forecast period, the budget a
//   live node gives a forecast before it shrinks the next one; the measured compute times are
//   reported beside the scores, never in them, so that the scores are the same on any machine).
//   Lead times, false alerts and probabilities all use the time it took effect.
// * Truth crossings: a hold's liquefied fraction >= the scene's alert threshold (0.5), the onset
//   fraction for the onset caution, and the static heel from the cargo shift >= the heel limit
//   (12°) or a capsize; first crossing, interpolated (analysis/voyage_evaluation.hpp).
// * False alert: an alert episode judged at the priority it reached (caution, warning, alarm;
//   an escalated warning is judged as an alarm from its alarm time) whose truth threshold is not
//   crossed within the forecast horizon after that time: 9101 against the hold's onset, 9102 and
//   9103 the hold's liquefied fraction, 9104-9107 the heel. An episode whose horizon runs past
//   the end of an uncrossed voyage is "unconfirmed", counted apart, never as false. Sensor
//   cautions (9201 a sensor lost, 9202 a sensor suspect) are counted per 100 h but not judged.
//   `false_<priority>s_per_100h` = false episodes / voyage hours x 100;
//   `voyages_with_false_<priority>` counts runs with any.
// * Lead time = truth crossing - the first alert still standing at the crossing (liquefaction:
//   9102/9103 of the hold at warning priority or above; stability: 9104-9107 at alarm priority).
//   One event per monitored hold that crossed, one per run whose heel crossed. An event with no
//   such alert before the crossing is missed. p5/p50/p95 are nearest-rank percentiles over all
//   events, a missed event counting as -infinity (so a p5 that lands on a missed event is
//   reported as missed: null in JSON).
// * Probabilities: each forecast with a known outcome (its horizon inside the voyage, or the
//   event already happened) gives one (p, o) pair per monitored hold for "liquefies within the
//   horizon" (o = 1 when the hold's crossing is at or before start + horizon) and one for "heel
//   beyond the limit within the horizon". Brier BS, climatology ō(1-ō), BSS = 1 - BS/BS_clim
//   (null when every outcome is the same), 10-bin reliability (bins with < 20 forecasts marked).
// * CRPS of the liquefied fraction at +30/+60/+120 s: the ensemble estimator
//   E|X - y| - ½ E|X - X'| over the members, per (forecast, hold) whose lead time is inside the
//   voyage, averaged.
// * Nowcast: per 60 s window of voyage time, over every published state of every monitored hold,
//   the liquefied-fraction RMS against the truth; for the monitored holds' total cargo moment the
//   RMS error over the truth's RMS and the mean error over the truth's RMS (bias).
// * Aggregation is a pure function of the result files: the same results give the same bytes.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/voyage_evaluation.hpp"
#include "analysis/voyage_matrix.hpp"
#include "nodes/voyage.hpp"
#include "sim_core/predictor/predictor.hpp"

namespace holdwatch::analysis {

constexpr std::array<double, 3> kCrpsLeads{30.0, 60.0, 120.0};  ///< [s]

struct ForecastRecord {
  double start_s = 0, effect_s = 0;  ///< [s] data time it started from and took effect
  double compute_s = 0;              ///< measured wall time of its computation [s] (not scored)
  std::vector<double> p_liquefy;     ///< per monitored hold (in monitored order)
  double p_heel = 0;
  /// [monitored hold][lead] the members' liquefied fraction at start + kCrpsLeads[lead]
  std::vector<std::array<std::vector<double>, 3>> members_at_lead;
  std::vector<std::array<double, 3>> truth_at_lead;  ///< NaN: past the voyage's end
};

/// Sums of one nowcast window of one run (window = floor(t / 60 s)).
struct WindowSums {
  int index = 0;
  long liquefied_samples = 0;
  double liquefied_sq = 0;
  long moment_samples = 0;
  double moment_error_sq = 0, moment_truth_sq = 0, moment_error = 0;  ///< [N m]^2, [N m]
  /// Adds another window's sums (the index stays).
  WindowSums& operator+=(const WindowSums& w) {
    liquefied_samples += w.liquefied_samples;
    liquefied_sq += w.liquefied_sq;
    moment_samples += w.moment_samples;
    moment_error_sq += w.moment_error_sq;
    moment_truth_sq += w.moment_truth_sq;
    moment_error += w.moment_error;
    return *this;
  }
};

/// A window's (or several summed windows') nowcast scores; NaN where there is nothing to divide by.
struct WindowScores {
  double liquefied_rms = 0, moment_relative_rms = 0, moment_relative_bias = 0;
};
WindowScores window_scores(const WindowSums& w);

struct RunRecord {
  std::string id, group;
  SeedSet set = SeedSet::kCalibration;
  long seed = 0;
  double hs_m = 0, tp_s = 0;
  std::vector<std::pair<std::string, std::string>> labels;
  bool ok = false;
  std::string reason;  ///< why it failed
  std::string commit;
  std::uint64_t scene_hash = 0;  ///< text_hash of the scene it ran
  double duration_s = 0, simulated_s = 0;
  bool capsized = false;
  double wall_s = 0, voyage_wall_s = 0;  ///< measured (not scored)
  std::vector<int> monitored;
  double horizon_s = 0, latency_s = 0, window_s = 60;
  std::map<int, double> truth_liquefied,
      truth_onset;  ///< monitored hold -> crossing [s], NaN never
  double truth_heel = kNotCrossed;
  std::vector<AlertEpisode> alerts;
  std::vector<ForecastRecord> forecasts;
  std::vector<WindowSums> windows;
};

/// Runs the voyage of `spec` (its scene text) and records it; never throws: a refused scene, an
/// exception or a non-finite state gives ok = false with the reason. `series_csv`, when given,
/// receives the voyage's time series (voyage_series_csv) of a run that ran; `picture_csvs` the
/// files its picture is drawn from (analysis/voyage_picture.hpp).
RunRecord run_and_record(const RunSpec& spec, const MatrixDef& matrix, const std::string& commit,
                         std::string* series_csv = nullptr,
                         std::vector<std::pair<std::string, std::string>>* picture_csvs = nullptr);

/// The latency the matrix's model gives a forecast of this scene [s].
double forecast_latency(const MatrixDef& matrix, const predictor::PredictorDef& def);

/// JSON text of a record (doubles written to round-trip exactly) and back. from_json throws
/// std::runtime_error naming `file` and the field on a malformed record.
std::string to_json(const RunRecord& r);
RunRecord record_from_json(const std::string& text, const std::string& file);

/// One population's scores: name -> value (NaN: undefined, written as null).
using ScoreMap = std::map<std::string, double>;

struct ReliabilityBin {
  int forecasts = 0;
  double mean_probability = 0, observed_frequency = 0;
};

struct PopulationScores {
  ScoreMap scores;
  std::map<std::string, double> false_per_100h_by_alert;  ///< "alarm/9104" -> rate
  std::array<ReliabilityBin, 10> reliability_liquefy{}, reliability_heel{};
  std::vector<double> liquefaction_leads, heel_leads;  ///< sorted; -inf missed
  std::vector<WindowSums> windows;                     ///< summed over runs, by index
};

struct SweepScores {
  /// set ("verification", "calibration") -> band ("all", "wmo0-4", "wmo5", ...) -> scores
  std::map<std::string, std::map<std::string, PopulationScores>> sets;
  std::vector<std::string> missing;                         ///< runs of the plan with no result
  std::vector<std::pair<std::string, std::string>> failed;  ///< id, reason
};

/// The WMO sea-state band of a significant wave height.
std::string sea_band(double hs_m);

/// Every score of every population.
SweepScores score_records(const std::vector<RunRecord>& records);

/// What a fleet manager would look at in one run, by the scores' own rules: "false alarm",
/// "false warning", "liquefaction missed" (no warning standing before a hold's truth crossed:
/// late or absent), "heel alarm missed"; empty for a run that did well or failed.
std::vector<std::string> run_findings(const RunRecord& r);

/// The scores a gate may name.
const std::vector<std::string>& gate_score_names();

}  // namespace holdwatch::analysis
