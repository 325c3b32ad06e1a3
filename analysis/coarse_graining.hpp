// Calibrated coarse graining: the predictor's reduced bed against the simulator's full bed.
//
// Design note. The predictor models a hold with a few large disks (predictor_schema.cpp keeps the
// mass, the modulus and every intensive parameter and lets the radius grow). Such a bed responds
// otherwise than the full one in two ways the product needs: it compacts, so liquefies, at
// another rate, and its CoG shifts by another amount in the same roll (with 64 disks in S1's
// wet hold, 2-4 times the full bed's shift moment; few large disks interlock less than many
// small ones, so the bulk's resistance to the roll is not the contacts' alone). Two scales
// correct them, each fitted to its own target, as DEM parameters are calibrated against bulk
// tests (Coetzee, "Review: Calibration of the discrete element method", Powder Technol. 310,
// 2017): the contact friction scale (multiplying both friction laws, physics.md 2.6) brings
// the RMS weight moment of the CoG shift to the full bed's, and the hardening scale (K_G^p of
// UBCSAND, the compaction rate) the liquefied-fraction history, by turns, each search at the
// other's latest value. `holdwatch calibrate` drives the full bed and the reduced beds with the
// same roll (the ship in its sea with the cargo rigid, as the error report does, so the
// comparison is of the cargo models and not of chaotic two-way feedback), averages each over
// differently seeded fills, and averages the errors over the sea states and the calibration sea
// seeds. The verification sea seeds are only scored, never fitted on.
//
// The rule is written against the radius ratio r_reduced / r_full = sqrt(n_full / n_reduced),
// the quantity coarse graining is described by (Thakur, Ooi and Ahmadian, "Scaling of discrete
// element model parameters for cohesionless and cohesive solid", Powder Technol. 293, 2016): a
// hold of another size needs another particle count for the same ratio. The fit is made on one
// hold section (the scene's), so carrying it to a hold of another shape is an assumption the
// rule file states.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "sim_core/dem/cargo_scene.hpp"
#include "sim_core/liquefaction/cargo_liquefaction.hpp"

namespace holdwatch::analysis {

/// A roll record: time [s] and roll angle [rad].
struct RollRecord {
  std::vector<double> time, roll;
};

/// The scene's ship rolling in its sea with the cargo rigid (hull model only, fixed step).
RollRecord rigid_cargo_roll(const scene::Scene& scene, double duration, double step = 0.02);

/// A bed's response to a roll record, averaged over differently seeded fills.
struct BedRun {
  std::vector<double> liquefied;  ///< mean liquefied fraction at each output step [-]
  double moment_mean = 0;         ///< of the cargo (wall) moment over the run, ship scale [N m]
  double moment_rms = 0;          ///< [N m]
  double moment_sd = 0;           ///< its standard deviation over the run: the dynamic part [N m]
  /// RMS over the run of the weight moment of the CoG's shift from the settled bed, m g dy: the
  /// moment the heel assessment takes (ship scale) [N m].
  double shift_moment_rms = 0;
  double cog_shift_y = 0, cog_shift_z = 0;  ///< mean final CoG shift [m]
  double mass = 0;                          ///< cargo mass over the hold's length [kg]
  double wall_seconds = 0;                  ///< per fill [s]
  double dt = 0;                            ///< DEM step [s]
};

/// Runs `fills` beds (fill seeds 1000, 1001, ...) of `bed` with `liquefaction` on `roll`, output
/// every `output_step` over `duration`; moments scaled to a hold of `hold_length`.
BedRun run_bed(const dem::CargoSceneDef& bed,
               const liquefaction::CargoLiquefactionDef& liquefaction, const RollRecord& roll,
               double duration, double output_step, int fills, double hold_length);

/// A sea state or loading the fit is made over (overrides of the scene).
struct CalibrationCondition {
  std::string label;
  std::vector<scene::Override> set;
};

struct CoarseGrainingOptions {
  std::string scene_file;  ///< a scene with a predictor (its truth is the simulator's hold)
  int hold = 3;            ///< 1-based hold the fit is made on (a monitored, liquefying one)
  std::vector<CalibrationCondition> conditions;
  std::vector<std::uint64_t> calibration_seeds;   ///< waves.seed values fitted on
  std::vector<std::uint64_t> verification_seeds;  ///< waves.seed values only scored
  std::vector<int> particle_counts{32, 64};
  int fills = 3;
  double duration = 240;    ///< simulated seconds a run [s]
  double output_step = 1;   ///< [s]
  double scale_low = 0.25;  ///< search range of both scales [-]
  double scale_high = 16;
  int refinements = 5;  ///< golden-section steps after the grid (factor 2) search
  int passes = 2;       ///< rounds of the two searches, each at the other's latest value
  int threads = 2;
};

/// A level's errors against the full bed over a set of voyages.
struct CoarseGrainingError {
  double liquefied_rms = 0;  ///< mean over voyages of the RMS over time [-]
  double t50_error = 0;      ///< mean |t50 - t50_full| [s] (duration when one never gets there)
  /// Geometric mean over voyages of the ratio to the full bed's of the wall moment's standard
  /// deviation [-]. (Not of its mean or RMS: a settled fill of a few large disks lies off the
  /// centreline by tenths of a metre, so the absolute moment is mostly that fill's static offset,
  /// which the heel assessment, working from the shift, does not see.)
  double moment_sd_ratio = 0;
  double shift_moment_ratio = 0;  ///< geometric mean ratio of shift_moment_rms to the full's [-]
};

/// The two calibrated scales of a reduced bed (1: the simulator's values).
using Scales = scene::CoarseGrainingScales;

struct CountCalibration {
  int particle_count = 0;
  double radius_ratio = 0;  ///< r_reduced / r_full [-]
  Scales scales;            ///< fitted
  /// (scale, calibration loss) in search order, of each search
  std::vector<std::pair<double, double>> friction_tried, hardening_tried;
  CoarseGrainingError calibration_uncalibrated, calibration_calibrated;
  CoarseGrainingError verification_uncalibrated, verification_calibrated;
};

struct CoarseGrainingCalibration {
  std::string hold_name;
  int full_particle_count = 0;
  double full_radius = 0;  ///< mean disk radius of the full bed [m]
  std::vector<CountCalibration> counts;
  double wall_seconds = 0;
};

/// The fit. Throws std::invalid_argument on options that cannot be run (no calibration seeds, a
/// hold the scene's predictor does not monitor, a count above the full bed's).
CoarseGrainingCalibration calibrate_coarse_graining(const CoarseGrainingOptions& options);

/// The rule file scenes name in `predictor.model.coarse_graining`, with what it was fitted on.
std::string coarse_graining_rule_yaml(const CoarseGrainingCalibration& calibration,
                                      const CoarseGrainingOptions& options,
                                      const std::string& command_line);

}  // namespace holdwatch::analysis
