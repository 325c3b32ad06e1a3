// The predictor core on the V4 container (model scale, fast): assimilation corrects a wrong
// initial moisture, the forecast is well formed and deterministic, bad input is refused without
// harm, a dry cargo raises nothing.
#include "sim_core/predictor/predictor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "sim_core/common/constants.hpp"
#include "sim_core/common/random.hpp"
#include "sim_core/liquefaction/cargo_liquefaction.hpp"
#include "sim_core/predictor/alert_codes.hpp"
#include "tests/support/dem_scenes.hpp"

namespace holdwatch::predictor {
namespace {

constexpr double kAtm = 101325.0;

PredictorDef v4_predictor(double initial_saturation, bool liquefaction = true) {
  PredictorDef def;
  MonitoredHoldDef h;
  h.hold = 1;
  h.model = testing::v4_scene();
  h.model.motion = {};
  h.liquefaction = testing::v4_liquefaction_def();
  h.liquefaction.initial_saturation = initial_saturation;
  h.with_liquefaction = liquefaction;
  h.hold_length = 1.0;
  h.sensors = {{0, -0.15, 0.05, 0.06}, {1, 0.15, 0.05, 0.06}};
  def.holds = {h};
  def.ship.gz = stability::GzCurve::wall_sided(0.05, 0.1);
  def.ship.displacement = 2000;
  def.ship.roll_inertia = 50;
  def.roll_identification.step = 0.05;
  def.roll_identification.memory = 20;
  def.roll_identification.min_history = 5;
  def.forecast.horizon = 4;
  def.forecast.output_step = 1;
  def.forecast.members = 4;
  def.alerts.min_on_time = 0.5;
  def.alerts.min_off_time = 2;
  return def;
}

ImuInput imu_at(double t, const dem::HoldKinematics& k) {
  ImuInput s;
  s.stamp = t;
  s.frame_id = "imu_link";
  s.roll = k.roll;
  s.roll_rate = k.roll_rate;
  // Specific force R^T (a_O - g) at the roll axis.
  const double c = std::cos(k.roll), sn = std::sin(k.roll);
  const double fy = k.origin_acceleration.y, fz = k.origin_acceleration.z + 9.81;
  s.accel_y = c * fy + sn * fz;
  s.accel_z = -sn * fy + c * fz;
  return s;
}

// Mean pore pressure of the truth's particles around a sensor.
double truth_pressure(const dem::CargoModel& m, const SensorPlacement& s) {
  const auto* liq = liquefaction::liquefaction_of(m);
  const dem::ParticleArrays& p = m.particles();
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::hypot(p.y[i] - s.y, p.z[i] - s.z) <= s.radius) {
      sum += liq->pore_pressure(i);
      ++n;
    }
  }
  return n ? sum / n : 0.0;
}

// Runs the V4 truth and a predictor side by side for `seconds`; returns the largest difference
// of liquefied fraction over the last `tail` seconds.
struct TwinRun {
  double final_truth = 0, final_predicted = 0, worst_tail_error = 0, correction = 0;
  double mean_error = 0;  ///< mean |liquefied fraction error| over the whole run [-]
  double t50_truth = -1, t50_predicted = -1;  ///< time to 50 % liquefied [s]
  /// Cargo-wide saturation correction when the truth reaches 5 % liquefied: the estimate of the
  /// initial-saturation error while the bed is still unsaturated. Later the suction of the
  /// remaining unliquefied particles (the driest) says less about the initial moisture.
  double correction_at_onset = 0;
  bool onset = false;
  std::vector<int> suspect;   ///< sensors suspect at the end (hold * 100 + index)
  double largest_spread = 0;  ///< of the members' mean saturation [-]
  bool ordered = true;        ///< p10 <= p50 <= p90 of the nowcast's every sample
};
// A transducer fault: what sensor `index` adds to its reading at time t [Pa].
using SensorFault = std::function<double(int index, double t)>;

TwinRun twin(double predictor_saturation, bool assimilate, double seconds, double tail,
             const SensorFault& fault = nullptr,
             const std::function<void(PredictorDef&)>& adjust = nullptr) {
  dem::CargoSceneDef truth_scene = testing::v4_scene();
  truth_scene.fill.seed = 99;  // a different fill from the predictor's: the truth is not the model
  dem::CargoModel truth(truth_scene);
  liquefaction::attach_liquefaction(truth, testing::v4_liquefaction_def());
  PredictorDef def = v4_predictor(predictor_saturation);
  def.assimilation.enabled = assimilate;
  def.assimilation.time_constant = 5;
  def.forecast.enabled = false;
  if (adjust) adjust(def);
  Predictor p(def);
  TwinRun r;
  long samples = 0;
  const long per_imu = std::lround(0.01 / truth.dt());
  long step = 0;
  while (truth.time() < seconds) {
    truth.step();
    if (++step % per_imu) continue;
    const double t = truth.time();
    p.on_imu(imu_at(t, truth.kinematics()), t);
    p.advance();
    if (step % (per_imu * 25) == 0) {
      for (const SensorPlacement& s : def.holds[0].sensors) {
        const double error = fault ? fault(s.index, t) : 0.0;
        p.on_pressure(1, s.index, t, kAtm + truth_pressure(truth, s) + error, t);
      }
    }
    const double lt = liquefaction::liquefaction_of(truth)->summary().liquefied_fraction;
    const HoldNowcast& n = p.nowcast()[0];
    const double lp = n.liquefied_fraction;
    r.largest_spread = std::max(r.largest_spread, n.saturation_spread);
    r.ordered = r.ordered && n.liquefied_fraction_range.p10 <= n.liquefied_fraction_range.p50 &&
                n.liquefied_fraction_range.p50 <= n.liquefied_fraction_range.p90 &&
                n.cargo_moment_range.p10 <= n.cargo_moment_range.p50 &&
                n.cargo_moment_range.p50 <= n.cargo_moment_range.p90;
    r.mean_error += std::abs(lt - lp);
    ++samples;
    if (r.t50_truth < 0 && lt >= 0.5) r.t50_truth = t;
    if (!r.onset && lt >= 0.05) {
      r.onset = true;
      r.correction_at_onset = p.nowcast()[0].saturation_correction;
    }
    if (r.t50_predicted < 0 && lp >= 0.5) r.t50_predicted = t;
    if (t > seconds - tail) r.worst_tail_error = std::max(r.worst_tail_error, std::abs(lt - lp));
  }
  r.mean_error /= static_cast<double>(std::max(1L, samples));
  r.final_truth = liquefaction::liquefaction_of(truth)->summary().liquefied_fraction;
  r.final_predicted = p.nowcast()[0].liquefied_fraction;
  r.correction = p.nowcast()[0].saturation_correction;
  const PredictorHealth health = p.health(p.time());
  r.suspect = health.suspect_sensors;
  return r;
}

void report(const char* label, const TwinRun& blind, const TwinRun& nudged) {
  std::printf(
      "%s: t50 truth %.1f s, blind %.1f s, nudged %.1f s; mean |error| blind %.3f, nudged %.3f; "
      "final truth %.3f blind %.3f nudged %.3f; saturation correction %+.3f at the truth's onset, "
      "%+.3f at the end\n",
      label, nudged.t50_truth, blind.t50_predicted, nudged.t50_predicted, blind.mean_error,
      nudged.mean_error, nudged.final_truth, blind.final_predicted, nudged.final_predicted,
      nudged.correction_at_onset, nudged.correction);
}

TEST(Predictor, AssimilationCorrectsAMoistureThreePointsTooLow) {
  // MC 0.47 instead of 0.50 at e = 1: S = 0.443 instead of 0.5. Without assimilation the
  // predictor liquefies late; with it, it follows the truth.
  const TwinRun blind = twin(0.443, false, 36, 4);
  const TwinRun nudged = twin(0.443, true, 36, 4);
  report("MC -3 points", blind, nudged);
  ASSERT_TRUE(nudged.onset);
  EXPECT_GT(nudged.correction_at_onset, 0.02) << "the estimate of the saturation error moves up";
  EXPECT_LT(nudged.mean_error, blind.mean_error);
  ASSERT_GT(nudged.t50_truth, 0);
  ASSERT_GT(nudged.t50_predicted, 0);
  EXPECT_LT(std::abs(nudged.t50_predicted - nudged.t50_truth),
            std::abs(blind.t50_predicted - blind.t50_truth) + 1e-9);
  EXPECT_LT(nudged.worst_tail_error, 0.2);
}

TEST(Predictor, AssimilationCorrectsAMoistureThreePointsTooHigh) {
  const TwinRun blind = twin(0.564, false, 36, 4);
  const TwinRun nudged = twin(0.564, true, 36, 4);
  report("MC +3 points", blind, nudged);
  ASSERT_TRUE(nudged.onset);
  EXPECT_LT(nudged.correction_at_onset, -0.02) << "the estimate of the saturation error moves down";
  // Too wet by 3 points, the blind model can already be within a few hundredths of the truth
  // (0.020 in one run): below 0.03 the difference is the fill-to-fill scatter of a chaotic bed,
  // so the nudged model must be no worse than that or than the blind one.
  EXPECT_LT(nudged.mean_error, std::max(blind.mean_error, 0.03));
  EXPECT_LT(nudged.worst_tail_error, 0.2);
}

// The ensemble nowcast (8 members drawing moisture and fill; an EnKF analysis every second, the
// V4 container's time scale as the nudging's 5 s) starts with the moisture wrong by 3 points as
// the nudged model does, and must correct it. With the hardening scale drawn as well (and
// analysed from the excess pore pressure; 4 members) it must stay finite and ordered; its error
// is printed (8 members: 0.076 in one run, the blind model's: why the default draws none).
TEST(Predictor, TheEnsembleAnalysisCorrectsAMoistureThreePointsTooLow) {
  const auto ensemble = [](PredictorDef& d) {
    d.ensemble.members = 8;
    d.ensemble.analysis_interval = 1;
  };
  const TwinRun blind = twin(0.443, false, 36, 4);
  const TwinRun analysed = twin(0.443, true, 36, 4, nullptr, ensemble);
  report("MC -3 points, ensemble of 8", blind, analysed);
  std::printf("largest saturation spread %.4f\n", analysed.largest_spread);
  ASSERT_TRUE(analysed.onset);
  EXPECT_GT(analysed.correction_at_onset, 0.02) << "the members' mean correction moves up";
  EXPECT_LT(analysed.mean_error, blind.mean_error);
  EXPECT_LT(analysed.worst_tail_error, 0.2);
  EXPECT_GT(analysed.largest_spread, 0.005) << "the members disagree";
  EXPECT_TRUE(analysed.ordered);
  const TwinRun hardening = twin(0.443, true, 36, 4, nullptr, [&](PredictorDef& d) {
    ensemble(d);
    d.ensemble.members = 4;
    d.ensemble.hardening_log_sd = 0.69;
  });
  report("MC -3 points, ensemble of 4 drawing the hardening scale", blind, hardening);
  EXPECT_TRUE(hardening.ordered);
  EXPECT_TRUE(std::isfinite(hardening.mean_error));
  EXPECT_GT(hardening.t50_predicted, 0) << "it liquefies";
}

// A randomly rolling container (linear oscillator driven by noise) for the forecast tests.
void feed_random_roll(Predictor& p, double seconds, double& t, Random& rng, double& phi,
                      double& rate, double list = 0, double excitation = 3.0) {
  const double wn = 2 * 3.14159265 * 0.8, zeta = 0.08, dt = 0.002;
  const int per_sample = 5;
  long k = 0;
  const double t_end = t + seconds;
  while (t < t_end) {
    const double acc =
        excitation / std::sqrt(dt) * rng.normal() - 2 * zeta * wn * rate - wn * wn * phi;
    rate += dt * acc;
    phi += dt * rate;
    t += dt;
    if (++k % per_sample == 0) {
      dem::HoldKinematics kin;
      kin.roll = list + phi;
      kin.roll_rate = rate;
      p.on_imu(imu_at(t, kin), t);
      p.advance();
    }
  }
}

TEST(Predictor, ForecastIsWellFormedDeterministicAndLeavesTheNowcastAlone) {
  Predictor p(v4_predictor(0.5));
  Random rng(3);
  double t = 0, phi = 0, rate = 0;
  feed_random_roll(p, 12, t, rng, phi, rate);
  ASSERT_TRUE(p.roll_identifier().estimate().valid);
  EXPECT_NEAR(p.roll_identifier().estimate().natural_frequency, 2 * 3.14159265 * 0.8, 1.0);
  const std::uint64_t before = testing::state_hash(p.hold_model(0));
  const ForecastResult a = p.forecast();
  const ForecastResult b = p.forecast();
  EXPECT_EQ(testing::state_hash(p.hold_model(0)), before) << "members run on copies";
  ASSERT_TRUE(a.valid);
  EXPECT_EQ(a.members, 4);
  ASSERT_EQ(a.times.size(), 5u);
  ASSERT_EQ(a.liquefied.size(), 1u);
  for (std::size_t k = 0; k < a.times.size(); ++k) {
    const Percentiles& q = a.liquefied[0][k];
    EXPECT_LE(q.p10, q.p50);
    EXPECT_LE(q.p50, q.p90);
    EXPECT_EQ(q.p50, b.liquefied[0][k].p50) << "same seeds, same forecast";
    EXPECT_EQ(a.heel[k].p50, b.heel[k].p50);
    if (k > 0) {
      EXPECT_GE(a.liquefied[0][k].p50, a.liquefied[0][k - 1].p50 - 1e-12);
    }
  }
  for (const ThresholdCrossing& c : a.crossings) {
    EXPECT_GE(c.probability, 0.0);
    EXPECT_LE(c.probability, 1.0);
  }
  EXPECT_GT(a.wall_seconds, 0.0);
}

// Forecast member m starts from analysis member m: at the forecast's start its percentiles are
// the nowcast ensemble's own.
TEST(Predictor, ForecastMembersStartFromTheAnalysisMembers) {
  PredictorDef def = v4_predictor(0.5);
  def.ensemble.members = 4;
  Predictor p(def);
  EXPECT_EQ(p.nowcast()[0].members, 4);
  Random rng(3);
  double t = 0, phi = 0, rate = 0;
  feed_random_roll(p, 12, t, rng, phi, rate);
  ASSERT_TRUE(p.roll_identifier().estimate().valid);
  const ForecastResult f = p.forecast();
  ASSERT_TRUE(f.valid);
  const HoldNowcast& n = p.nowcast()[0];
  EXPECT_LT(n.cargo_moment_range.p10, n.cargo_moment_range.p90) << "the members part";
  EXPECT_DOUBLE_EQ(f.cargo_moment[0].p10, n.cargo_moment_range.p10);
  EXPECT_DOUBLE_EQ(f.cargo_moment[0].p50, n.cargo_moment_range.p50);
  EXPECT_DOUBLE_EQ(f.cargo_moment[0].p90, n.cargo_moment_range.p90);
  EXPECT_DOUBLE_EQ(f.liquefied[0][0].p50, n.liquefied_fraction_range.p50);
}

// The forecast from a nowcast must liquefy at the rate the nowcast goes on to liquefy at under
// the same kind of sea. (The roll futures once rolled at ~40 % of the measured roll: the
// identifier's weighted variance was started from zero, and the forecast liquefied S1's wet hold
// at a third of the nowcast's rate.) The nowcast goes on with three sea seeds; the forecast's
// median increase over the horizon must lie within the spread those three give, widened by
// half the mean increase (the DEM bed is chaotic, one realisation is not the mean).
TEST(Predictor, ForecastLiquefiesAtTheRateTheNowcastGoesOnAt) {
  PredictorDef def = v4_predictor(0.5);
  def.roll_identification.step = 0.2;  // 6 knots a roll period, as the default 1 s on a ship
  def.forecast.horizon = 6;
  def.forecast.members = 8;
  Predictor p(def);
  Random rng(11);
  double t = 0, phi = 0, rate = 0;
  feed_random_roll(p, 8, t, rng, phi, rate);
  ASSERT_TRUE(p.roll_identifier().estimate().valid);
  const double start = p.nowcast()[0].liquefied_fraction;
  ASSERT_LT(start, 0.6) << "the bed must still have room to liquefy";
  const ForecastResult f = p.forecast();
  ASSERT_TRUE(f.valid);
  const double forecast_rise = f.liquefied[0].back().p50 - start;
  double lo = 1e9, hi = -1e9, mean = 0;
  for (int seed = 0; seed < 3; ++seed) {
    Predictor q(p);
    Random sea(100 + seed);
    double tq = t, phq = phi, rq = rate;
    feed_random_roll(q, def.forecast.horizon, tq, sea, phq, rq);
    const double rise = q.nowcast()[0].liquefied_fraction - start;
    lo = std::min(lo, rise);
    hi = std::max(hi, rise);
    mean += rise / 3;
  }
  std::printf(
      "liquefied at the start %.3f; rise over %.0f s: forecast p50 %.3f (p10 %.3f, p90 %.3f), "
      "nowcast "
      "continued %.3f..%.3f (mean %.3f)\n",
      start, def.forecast.horizon, forecast_rise, f.liquefied[0].back().p10 - start,
      f.liquefied[0].back().p90 - start, lo, hi, mean);
  ASSERT_GT(mean, 0.05) << "the continued nowcast must liquefy measurably";
  EXPECT_GT(forecast_rise, lo - 0.5 * mean);
  EXPECT_LT(forecast_rise, hi + 0.5 * mean);
}

TEST(Predictor, BadInputIsRefusedAndTheStateStaysFinite) {
  Predictor p(v4_predictor(0.5));
  Random rng(5);
  double t = 0, phi = 0, rate = 0;
  feed_random_roll(p, 2, t, rng, phi, rate);
  ImuInput bad;
  bad.stamp = t + 0.01;
  bad.frame_id = "imu_link";
  bad.roll = std::nan("");
  EXPECT_EQ(p.on_imu(bad, t).verdict, InputVerdict::kRejected);
  bad.roll = 25.0;  // degrees sent as radians
  EXPECT_EQ(p.on_imu(bad, t).issue, InputIssue::kImplausible);
  EXPECT_EQ(p.on_pressure(1, 0, t, std::nan(""), t).verdict, InputVerdict::kRejected);
  EXPECT_EQ(p.on_pressure(7, 0, t, kAtm, t).verdict, InputVerdict::kRejected) << "no such hold";
  feed_random_roll(p, 1, t, rng, phi, rate);
  p.assess(t);
  const HoldNowcast& n = p.nowcast()[0];
  EXPECT_TRUE(n.healthy);
  EXPECT_TRUE(std::isfinite(n.liquefied_fraction));
  EXPECT_TRUE(std::isfinite(p.assessment().heel));
  const PredictorHealth h = p.health(t);
  EXPECT_GE(h.imu_rejected, 2);
  EXPECT_EQ(h.lost_sensors.size(), 0u);
  // No pressure for longer than lost_after: both sensors lost, a caution each.
  for (int k = 0; k < 12; ++k) {
    feed_random_roll(p, 1, t, rng, phi, rate);
    p.assess(t);
  }
  EXPECT_EQ(p.health(t).lost_sensors.size(), 2u);
  int lost = 0;
  for (const Alert& a : p.alerts().active()) lost += a.id == "sensor_lost";
  EXPECT_EQ(lost, 2);
}

TEST(Predictor, DryCargoInCalmMotionRaisesNoLiquefactionAlert) {
  Predictor p(v4_predictor(0.5, false));
  Random rng(8);
  double t = 0, phi = 0, rate = 0;
  for (int k = 0; k < 10; ++k) {
    feed_random_roll(p, 1, t, rng, phi, rate);
    for (int s = 0; s < 2; ++s) p.on_pressure(1, s, t, kAtm - 20000, t);
    p.assess(t);
  }
  for (const Alert& a : p.alerts().active()) {
    EXPECT_NE(a.id.rfind("liquef", 0), 0u) << a.id << ": " << a.text;
    EXPECT_NE(a.id, "cargo_liquefied");
  }
  EXPECT_EQ(p.nowcast()[0].liquefied_fraction, 0.0);
}

std::optional<Alert> active_alert(const Predictor& p, AlertCode c) {
  for (const Alert& a : p.alerts().active()) {
    if (a.code == code(c)) return a;
  }
  return std::nullopt;
}

// Excitation of a roll of about 3 deg standard deviation (the forecast tests' is about 27 deg,
// whose mean over two periods would scatter by about 4 deg).
constexpr double kModerateRoll = 0.3;

TEST(Predictor, AMeasuredListBeyondTheLimitRaisesTheHeelAlarmWhateverTheModelSays) {
  // A dry hold whose model cannot explain a 15 deg list: wind, an unmonitored hold's shift, or
  // cargo the model missed. The IMU's mean roll raises the heel alarm on its own.
  Predictor p(v4_predictor(0.5, false));
  Random rng(21);
  double t = 0, phi = 0, rate = 0;
  const double list = -15 * kDegree;
  for (int k = 0; k < 12; ++k) {
    feed_random_roll(p, 1, t, rng, phi, rate, list, kModerateRoll);
    p.assess(t);
  }
  const Assessment& a = p.assessment();
  ASSERT_TRUE(a.measured_list.valid);
  EXPECT_NEAR(a.measured_list.list, list, 1.5 * kDegree);
  EXPECT_LT(a.heel, 5 * kDegree) << "the model's own heel stays small";
  const std::optional<Alert> heel = active_alert(p, AlertCode::kHeelFromCargoShift);
  ASSERT_TRUE(heel.has_value());
  EXPECT_EQ(heel->priority, AlertPriority::kAlarm);
  EXPECT_NE(heel->cause.find("measured list"), std::string::npos) << heel->cause;
  EXPECT_NE(heel->cause.find("port"), std::string::npos) << heel->cause;
  const PredictorHealth h = p.health(t);
  EXPECT_NEAR(h.list_innovation, a.measured_list.list - a.heel_side * a.heel, 1e-12);
  EXPECT_LT(h.list_innovation, -10 * kDegree);
}

TEST(Predictor, AMeasuredListWithinTheLimitRaisesNothingAndShowsAsTheInnovation) {
  Predictor p(v4_predictor(0.5, false));
  Random rng(22);
  double t = 0, phi = 0, rate = 0;
  const double list = 4 * kDegree;
  for (int k = 0; k < 12; ++k) {
    feed_random_roll(p, 1, t, rng, phi, rate, list, kModerateRoll);
    p.assess(t);
  }
  EXPECT_FALSE(active_alert(p, AlertCode::kHeelFromCargoShift).has_value());
  const PredictorHealth h = p.health(t);
  ASSERT_TRUE(h.measured_list.valid);
  EXPECT_NEAR(h.measured_list.list, list, 1.5 * kDegree);
  EXPECT_NEAR(h.list_innovation,
              h.measured_list.list - p.assessment().heel_side * p.assessment().heel, 1e-12);
  // Switched off, the list is neither estimated nor used.
  PredictorDef off = v4_predictor(0.5, false);
  off.measured_list.enabled = false;
  Predictor q(off);
  t = 0;
  for (int k = 0; k < 4; ++k) {
    feed_random_roll(q, 1, t, rng, phi, rate, -20 * kDegree, kModerateRoll);
    q.assess(t);
  }
  EXPECT_FALSE(q.health(t).measured_list.valid);
  EXPECT_FALSE(active_alert(q, AlertCode::kHeelFromCargoShift).has_value());
}

TEST(Predictor, ADriftingOrOffsetTransducerIsLeftOutAndTheNowcastStaysNearItsFaultFreeError) {
  // The V4 container's time scales: the twin nudges with a 5 s time constant, so the check
  // averages over 3 s; its fault-free sensors differ by more than S1's (up to about 1.5 kPa as the
  // bed liquefies near one before the other, against 183 Pa), so the limit is 2.5 kPa.
  const auto v4_check = [](PredictorDef& d) {
    d.sensor_check.window = 3;
    d.sensor_check.suspect_innovation = 2500;
    d.sensor_check.suspect_after = 3;
    d.sensor_check.agree_after = 10;
  };
  const auto drift = [](int index, double t) { return index == 0 && t > 6 ? 1000 * (t - 6) : 0.0; };
  const TwinRun clean = twin(0.5, true, 36, 4, nullptr, v4_check);
  const TwinRun checked = twin(0.5, true, 36, 4, drift, v4_check);
  const TwinRun unchecked = twin(0.5, true, 36, 4, drift, [&](PredictorDef& d) {
    v4_check(d);
    d.sensor_check.enabled = false;
  });
  std::printf("mean |error| fault-free %.3f, drift checked %.3f, drift unchecked %.3f\n",
              clean.mean_error, checked.mean_error, unchecked.mean_error);
  EXPECT_TRUE(clean.suspect.empty());
  EXPECT_EQ(checked.suspect, std::vector<int>{100});
  EXPECT_LT(checked.mean_error, clean.mean_error + 0.05);
  EXPECT_LT(checked.mean_error, unchecked.mean_error);
  // An offset: the model near the sensor follows it within the nudging's time constant, but the
  // other sensor then reads the other way.
  const TwinRun offset = twin(
      0.5, true, 36, 4, [](int index, double t) { return index == 0 && t > 6 ? 8000 : 0.0; },
      v4_check);
  std::printf("offset: mean |error| %.3f\n", offset.mean_error);
  EXPECT_EQ(offset.suspect, std::vector<int>{100});
  EXPECT_LT(offset.mean_error, clean.mean_error + 0.05);
}

}  // namespace
}  // namespace holdwatch::predictor
