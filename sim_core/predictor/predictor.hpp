// The liquefaction predictor's core (system.md "The predictor"): nowcast, assimilation,
// forecast and assessment for the monitored holds, free of any middleware. A node feeds it
// sensor samples and reads its outputs; the same object runs in-process, over ROS, LCM or DDS
// and under bag replay.
//
// Design notes
// * Nowcast: one reduced cargo model (coarse DEM + liquefaction) per monitored hold, integrated
//   in the hold frame and driven by the measured motion: roll, roll rate and roll acceleration
//   from the IMU through the motion filter (motion_filter.hpp: sensor noise differentiated into
//   roll acceleration shook the models into liquefying), interpolated between samples, and,
//   when the accelerometer is trusted, the uniform field -f (f the filtered specific force,
//   which already holds gravity and the sway/heave acceleration). advance() brings every hold
//   to the newest sample time.
// * Assimilation (nudging): each pore-pressure reading is compared with the model's pore
//   pressure at the sensor (mean over the particles within the sensor radius). In the
//   unsaturated range the difference is turned into a saturation difference through the slope of
//   the van Genuchten curve and relaxed with time constant tau: particles near the sensor take
//   the local correction, every particle of the hold takes the mean correction of its sensors
//   (the cargo-wide moisture error is the main uncertainty: a wrong declared moisture). The
//   accumulated cargo-wide correction is the online estimate of the initial-saturation error.
//   Only suction is compared with suction: a reading at or above atmospheric is a target of
//   zero suction, the model side leaves excess pore pressure out, and when either side is
//   saturated the correction stays local (a liquefied particle's excess near a sensor once
//   drained a whole hold's saturation and stalled its liquefaction).
//   The test starts with the moisture wrong by 3 points and checks that the liquefied fraction
//   converges.
// * Ensemble nowcast (ensemble.members > 1): each hold is M reduced models, each drawing a
//   cargo-wide moisture offset (no member wetter than saturated), a hardening scale and its own
//   fill; the draws are centred so the ensemble's mean starts at the declaration. Every analysis
//   interval a stochastic EnKF (ensemble_analysis.hpp) takes each trusted sensor's mean suction
//   target over the interval against each member's suction there, and updates two kinds of
//   state: the mean saturation of the unliquefied particles near each sensor (from that sensor
//   only) and of the whole cargo (from the suction-against-suction readings only, the rule of the
//   nudging). A member's increments go onto its particles: the local one near a sensor, the
//   cargo-wide one elsewhere. The nowcast published is the members' mean, with percentiles and
//   the saturation spread; a forecast member m starts from analysis member m, so the forecast's
//   probabilities carry the cargo state's uncertainty as well as the sea's. The measured list is
//   not (yet) an observation of the ensemble: it raises the heel alarm on its own.
// * Forecast: copies of the nowcast models run ahead over the horizon, each driven by a seeded
//   roll future of the identified roll model and coupled two-way through the heeling moment of
//   the cargo's shift since the start (not the wall moment: the measured roll already holds the
//   cargo's dynamic reaction, and a coarse model's contact noise would excite a roll the real
//   cargo does not); each member's heel is that of its shift averaged over one identified roll
//   period (a settled shift, not the sway within a cycle); percentiles over members and
//   threshold crossings (probability, time).
//   Members run on the executor the caller gives (member_executor.hpp; sim_core starts no
//   thread); results depend only on the state and the seeds.
// * Assessment: heeling arm from the cargo CoG shift of every monitored hold (ship scale),
//   static heel, residual area, IS Code on the current condition, Grain Code cargo-shift
//   criteria; alert rules over nowcast and forecast.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim_core/dem/cargo_model.hpp"
#include "sim_core/liquefaction/cargo_liquefaction.hpp"
#include "sim_core/predictor/alert_manager.hpp"
#include "sim_core/predictor/input_guard.hpp"
#include "sim_core/predictor/measured_list.hpp"
#include "sim_core/predictor/member_executor.hpp"
#include "sim_core/predictor/motion_filter.hpp"
#include "sim_core/predictor/roll_identification.hpp"
#include "sim_core/predictor/sensor_check.hpp"
#include "sim_core/stability/criteria.hpp"
#include "sim_core/stability/gz_curve.hpp"

namespace holdwatch::predictor {

struct SensorPlacement {
  int index = 0;        ///< sensor number j of /hold/<k>/pore_pressure/<j>
  double y = 0, z = 0;  ///< position in the hold section [m]
  double radius = 1.0;  ///< particles within this distance are averaged [m]
};

struct MonitoredHoldDef {
  int hold = 1;              ///< hold number k
  dem::CargoSceneDef model;  ///< reduced cargo model (motion ignored)
  liquefaction::CargoLiquefactionDef liquefaction;
  bool with_liquefaction = true;  ///< false: a dry cargo (no liquefaction state)
  double hold_length = 25;        ///< ship-scale length of the hold [m]
  std::vector<SensorPlacement> sensors;
};

struct ShipStabilityDef {
  stability::GzCurve gz;          ///< intact GZ of the loaded ship
  double displacement = 6.6e7;    ///< Delta [kg]
  double roll_inertia = 1e10;     ///< I44 + A44 of the loaded ship [kg m^2]
  double flooding_angle = 0.785;  ///< theta_f [rad]
  double deck_edge_angle = 0.31;  ///< [rad]
};

struct AssimilationDef {
  bool enabled = true;
  double time_constant = 30;  ///< nudging relaxation tau [s]
  double max_step = 0.02;     ///< largest saturation change per reading [-]
};

/// Ensemble nowcast (ensemble_analysis.hpp). One member: the single model, nudged
/// (AssimilationDef); more: every member draws what is uncertain and a stochastic EnKF updates
/// them all from the readings every analysis interval.
struct EnsembleDef {
  int members = 1;
  /// Standard deviation of each member's cargo-wide moisture content offset (wet basis) [-]:
  /// the declared moisture's uncertainty (sampling and oven-drying of a shipper's test).
  double moisture_sd = 0.01;
  /// Standard deviation of ln(hardening scale) of each member [-]: how far the coarse bed's
  /// compaction rate may be from the full bed's; analysed from the excess pore pressure. 0 by
  /// default: at 0.69 the analysed V4 twin liquefied 3 s later than without it and its error
  /// was the blind model's (predictor_test.cpp).
  double hardening_log_sd = 0;
  double analysis_interval = 10;  ///< time between analyses [s]
  /// Standard deviation of a reading's suction minus a member's at the sensor [Pa]: the
  /// transducer's noise and, mostly, what a coarse bed cannot represent around one point.
  double observation_error = 300;
  double prior_spread_relaxation = 0.5;  ///< RTPS alpha [-]
  std::uint64_t seed = 1;
};

struct ForecastDef {
  bool enabled = true;
  double horizon = 120;  ///< [s]
  double period = 30;    ///< time between forecast starts [s]
  int members = 8;
  int threads = 2;  ///< threads the node's executor runs members on (nodes/member_threads.hpp)
  std::uint64_t seed = 1;
  double output_step = 2.0;  ///< sampling of the forecast series [s]
  double shift_window =
      14.0;  ///< averaging of the cargo shift for the heel when no roll period is identified [s]
  double motion_memory = 120;        ///< measured sway/heave acceleration the members resample [s]
  double motion_block = 10;          ///< block length of that resampling [s]
  double liquefied_threshold = 0.5;  ///< liquefied fraction counted as "liquefied" [-]
  double heel_threshold = 0.2094;    ///< 12 deg [rad]
  double residual_area_threshold = 0.075;  ///< [m rad]
};

struct AlertThresholds {
  double onset_fraction = 0.05;            ///< caution: liquefaction has begun [-]
  double liquefied_fraction = 0.5;         ///< warning: hold liquefied [-]
  double forecast_probability = 0.5;       ///< warning: P(liquefied within horizon) [-]
  double heel_forecast_probability = 0.3;  ///< warning: P(heel > limit within horizon) [-]
  /// The heel forecast warning becomes an alarm once P(heel > limit within the horizon) is at
  /// least heel_alarm_probability and the members' median time to the limit is within
  /// heel_alarm_within [s] (<= 0: never): the heel itself goes from 5 deg to capsizing in seconds.
  double heel_alarm_probability = 0.5;
  double heel_alarm_within = 30;
  double heel_limit = 0.2094;        ///< alarm: static heel from cargo shift [rad] (12 deg)
  double residual_area_min = 0.075;  ///< alarm [m rad]
  double min_on_time = 5;            ///< [s]
  /// On-time of the forecast rules (9102, 9104) [s]: their value changes only when a forecast
  /// arrives (every forecast period), so a hold time filters nothing there and only delays.
  double forecast_min_on_time = 0;
  double min_off_time = 30;      ///< [s]
  double escalation_time = 300;  ///< [s]
};

struct PredictorDef {
  std::vector<MonitoredHoldDef> holds;
  ShipStabilityDef ship;
  RollIdentificationDef roll_identification;
  AssimilationDef assimilation;
  EnsembleDef ensemble;
  ForecastDef forecast;
  AlertThresholds alerts;
  ImuGuardDef imu_guard;
  PressureGuardDef pressure_guard;
  MotionFilterDef motion_filter;
  MeasuredListDef measured_list;
  SensorCheckDef sensor_check;
  bool use_accelerometer = true;
  double gravity = 9.81;
};

struct Percentiles {
  double p10 = 0, p50 = 0, p90 = 0;
};

/// Nowcast of one hold. The scalar fields are the ensemble mean (the single model's value when
/// the ensemble has one member); the percentiles and the spread say how far the members part.
struct HoldNowcast {
  int hold = 0;
  double time = 0;
  double liquefied_fraction = 0;            ///< [-]
  double mean_saturation = 0;               ///< [-]
  double cog_shift_y = 0, cog_shift_z = 0;  ///< from the settled state [m]
  double cargo_moment = 0;                  ///< wall moment about the roll axis, ship scale [N m]
  double cargo_mass = 0;                    ///< ship scale [kg]
  std::vector<double> sensor_pressure;      ///< model pore pressure at each sensor, gauge [Pa]
  double saturation_correction = 0;         ///< accumulated cargo-wide correction [-]
  bool healthy = true;
  int members = 1;                       ///< ensemble members of this hold's nowcast
  Percentiles liquefied_fraction_range;  ///< over the members [-]
  Percentiles cargo_moment_range;        ///< over the members, ship scale [N m]
  double saturation_spread = 0;          ///< standard deviation of the members' mean saturation [-]
};

struct Assessment {
  double heel = 0;    ///< static heel from the cargo shift [rad] (pi: none)
  int heel_side = 1;  ///< +1: the shift heels to positive roll (starboard down), -1: to port
  bool capsizes = false;
  double residual_area = 0;  ///< [m rad]
  stability::IsCodeResult is_code;
  stability::GrainCodeResult grain_code;
  double total_cargo_moment = 0;  ///< [N m]
  /// The IMU's mean roll over whole roll periods (measured_list.hpp), signed [rad].
  ListEstimate measured_list;
  /// Measured list minus the model's signed heel [rad] (0 while either is missing): what the
  /// model does not explain, i.e. the unmonitored holds' shift (taken as settled), wind,
  /// ballast, or the model's own error.
  double list_innovation = 0;
};

struct ThresholdCrossing {
  std::string name;        ///< e.g. "liquefied_fraction_hold_2", "heel", "residual_area"
  double probability = 0;  ///< share of members that cross within the horizon [-]
  Percentiles time;        ///< time to crossing over the crossing members [s from start]
};

struct ForecastResult {
  bool valid = false;
  double start_time = 0;  ///< nowcast time it started from [s]
  double horizon = 0;
  int members = 0;
  std::vector<double> times;                        ///< from start [s]
  std::vector<std::vector<Percentiles>> liquefied;  ///< [hold][time]
  /// Every finite member's liquefied fraction [hold][time][member] (for CRPS in the sweep).
  std::vector<std::vector<std::vector<double>>> member_liquefied;
  std::vector<Percentiles> cargo_moment;   ///< total [N m]
  std::vector<Percentiles> heel;           ///< [rad]
  std::vector<Percentiles> residual_area;  ///< [m rad]
  std::vector<ThresholdCrossing> crossings;
  double wall_seconds = 0;
  int diverged = 0;      ///< members gone non-finite, left out of the statistics
  std::string degraded;  ///< non-empty: the budget forced a smaller forecast, or members diverged
};

struct PredictorHealth {
  long imu_accepted = 0, imu_rejected = 0;
  InputIssue last_imu_issue = InputIssue::kNone;
  std::vector<int> lost_sensors;  ///< hold * 100 + index of sensors lost now
  std::vector<int> stuck_sensors;
  std::vector<int> suspect_sensors;  ///< disagreeing with their hold (sensor_check.hpp)
  long sensor_suspicions = 0;        ///< times any sensor was found suspect
  /// (hold * 100 + index, mean innovation [Pa]) of every sensor, reading minus model.
  std::vector<std::pair<int, double>> sensor_innovation;
  ListEstimate measured_list;
  double list_innovation = 0;  ///< [rad], see Assessment
  bool roll_model_valid = false;
  double natural_frequency = 0, damping_ratio = 0;
  double nowcast_lag = 0;  ///< newest IMU stamp minus nowcast time [s]
  int forecast_members = 0;
  std::string degraded;
};

class Predictor {
 public:
  /// Builds and settles every hold's reduced model. Throws std::invalid_argument when a hold
  /// definition is inconsistent.
  explicit Predictor(const PredictorDef& def);
  /// Deep copy (every hold's model with its liquefaction state, guards, alerts, roll model): a
  /// snapshot a forecast can run on in another thread while the original keeps advancing.
  Predictor(const Predictor& other) = default;
  Predictor& operator=(const Predictor&) = delete;

  /// One IMU sample; `now` is the receive clock [s]. Bad input is rejected and counted.
  GuardResult on_imu(const ImuInput& sample, double now);
  /// One pore-pressure reading (absolute [Pa]) of sensor `index` in hold `hold`.
  GuardResult on_pressure(int hold, int index, double stamp, double pressure, double now);
  /// Brings the nowcast to the newest accepted IMU time. Cheap when nothing new arrived.
  void advance();
  /// Evaluates alert rules at time t (nowcast and the latest forecast).
  void assess(double t);
  /// Runs a forecast from the current nowcast now (synchronously; the caller decides the
  /// thread, and the executor the threads its members run on). `members` <= 0 uses the
  /// definition's count.
  ForecastResult forecast(int members = 0, const MemberExecutor& executor = run_members_in_turn);
  /// Forecast due at time t (period elapsed since the last start)?
  bool forecast_due(double t) const;
  void take_forecast(const ForecastResult& f);

  double time() const { return time_; }
  const std::vector<HoldNowcast>& nowcast() const { return nowcast_; }
  const Assessment& assessment() const { return assessment_; }
  const ForecastResult& latest_forecast() const { return forecast_; }
  AlertManager& alerts() { return alerts_; }
  const AlertManager& alerts() const { return alerts_; }
  PredictorHealth health(double now) const;
  const PredictorDef& def() const { return def_; }
  const RollIdentifier& roll_identifier() const { return roll_id_; }
  /// The first ensemble member of hold i (the only one with a single-member ensemble).
  const dem::CargoModel& hold_model(std::size_t i) const { return *holds_[i].members[0].model; }

 private:
  struct Member {
    Member() = default;
    Member(Member&&) = default;
    Member& operator=(Member&&) = default;
    Member(const Member& o)
        : model(o.model ? std::make_unique<dem::CargoModel>(*o.model) : nullptr),
          cog0(o.cog0),
          correction(o.correction) {}
    std::unique_ptr<dem::CargoModel> model;
    Vec2 cog0;
    double correction = 0;     ///< accumulated cargo-wide saturation change [-]
    double log_hardening = 0;  ///< ln(K_G^p / the declared K_G^p), drawn and then analysed [-]
  };
  struct HoldRuntime {
    std::vector<Member> members;
    double scale = 1;  ///< hold length / section thickness
    std::vector<PressureGuard> guards;
    SensorCheck check;
    // The trusted readings' suction targets since the last analysis, per sensor.
    std::vector<double> target_sum;
    std::vector<double> gauge_sum;  ///< and their gauge pressures (excess included) [Pa]
    std::vector<int> target_count;
    double last_analysis = -1e300;
    long analyses = 0;
  };
  struct ImuKnot {
    double t = 0, roll = 0, rate = 0, acceleration = 0;
    Vec2 specific_force{0, 9.81};
    bool has_accel = false;
  };
  dem::HoldKinematics kinematics_at(double t) const;
  void record_axis_acceleration(const ImuKnot& k);
  void update_nowcast();
  Assessment assess_moment(double total_moment, double weighted_dy, double weighted_dz,
                           double mass) const;
  double model_sensor_pressure(const dem::CargoModel& m, const SensorPlacement& s) const;
  /// The unliquefied particles near a sensor, in one walk over the disks: their mean matrix
  /// suction (the nearest one's when none is in range), gauge [Pa] <= 0, and their mean
  /// saturation (count 0: none in range).
  struct NearSensor {
    double suction = 0;
    double saturation = 0;
    int count = 0;
  };
  NearSensor model_near_sensor(const dem::CargoModel& m, const SensorPlacement& s) const;
  /// Moves a single model's saturation near sensor s towards the reading's suction target
  /// (gauge [Pa] <= 0), given the model's state near it.
  void nudge(std::size_t hold, const SensorPlacement& s, double target, const NearSensor& near,
             double dt);
  /// The ensemble's analysis of hold `hold` from the readings gathered since the last one.
  void analyse(std::size_t hold);
  void add_alert_rules();
  void update_measured_list();
  std::vector<std::string> sensor_names(std::size_t hold) const;

  PredictorDef def_;
  std::vector<HoldRuntime> holds_;
  std::vector<HoldNowcast> nowcast_;
  Assessment assessment_;
  ForecastResult forecast_;
  double last_forecast_start_ = -1e300;
  AlertManager alerts_;
  ImuGuard imu_guard_;
  MotionFilter motion_filter_;
  RollIdentifier roll_id_;
  MeasuredList measured_list_;
  ImuKnot prev_, last_;
  int knots_ = 0;
  // Roll-axis acceleration (world frame, gravity removed) from the filtered specific force,
  // sampled on the roll identification's step: the forecast members' sway and heave.
  std::vector<Vec2> axis_acceleration_;
  std::size_t axis_next_ = 0;
  double axis_next_time_ = -1e300;
  double time_ = 0;
  double last_pressure_time_ = 0;
  // Alert rule indices.
  std::vector<int> rule_onset_, rule_liquefied_, rule_forecast_;
  int rule_heel_ = -1, rule_residual_ = -1, rule_is_code_ = -1, rule_heel_forecast_ = -1;
  std::vector<int> rule_sensor_lost_, rule_sensor_suspect_;
};

}  // namespace holdwatch::predictor
