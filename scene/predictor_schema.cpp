// The `predictor:` scene component: which holds the predictor monitors, its reduced cargo model,
// the installed pore-pressure sensors it assimilates, its forecast and its alert thresholds.
//
// Reduced model (coarse graining). The predictor's model of a hold keeps the hold section, the
// particle density, the cargo mass per metre, the contact modulus E* (so k_n = t E* and the
// overlap under the bed's weight stay the same), the damping ratios, the friction laws and every
// intensive liquefaction parameter; only the particle count falls, and the radius grows as
// r_reduced = r sqrt(count / count_reduced) so that the mass is kept. The contact duration and the
// stable step grow with sqrt(mass) ~ r, which is where the speed comes from; the error this costs
// is what `holdwatch bench error` reports. Two calibrated scales correct what coarse graining
// changes: K_G^p (the compaction rate) and the contact friction (the bed's shift); a scene gives
// them itself or names the rule `holdwatch calibrate` wrote (`coarse_graining: FILE`, relative to
// the scene), which gives them at the hold's radius ratio r_reduced / r.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "scene/scene.hpp"
#include "scene/yaml_reader.hpp"
#include "sim_core/common/constants.hpp"
#include "sim_core/common/format.hpp"
#include "sim_core/liquefaction/friction_laws.hpp"

namespace holdwatch::scene {
namespace {

struct CoarseGrainingLevel {
  double radius_ratio = 1;
  CoarseGrainingScales scales;
};

// The levels of a rule file (analysis/coarse_graining.hpp writes it), in increasing ratio.
std::vector<CoarseGrainingLevel> read_coarse_graining_rule(const std::string& file) {
  const YAML::Node root = load_yaml_mapping(file, "coarse-graining rule");
  YamlReader r(root, file, "", nullptr);
  for (const char* k : {"reference", "conditions", "calibration_seeds", "verification_seeds"}) {
    r.raw(k);  // what the rule was fitted on: read by people, not by the loader
  }
  std::vector<CoarseGrainingLevel> levels;
  for (YamlReader lr : r.map_list("levels")) {
    CoarseGrainingLevel l;
    l.radius_ratio = lr.required_number("radius_ratio", Range::closed(1.0, 1000.0));
    lr.integer("particle_count", 0, 1, 100000);
    l.scales.hardening = lr.required_number("hardening_scale", Range::positive());
    l.scales.friction = lr.number("friction_scale", 1.0, Range::positive());
    for (const char* k : {"calibration_uncalibrated", "calibration_calibrated",
                          "verification_uncalibrated", "verification_calibrated"}) {
      lr.raw(k);
    }
    lr.finish();
    levels.push_back(l);
  }
  r.finish();
  if (levels.empty()) r.fail("levels", "is required: at least one fitted level");
  std::sort(levels.begin(), levels.end(),
            [](const auto& a, const auto& b) { return a.radius_ratio < b.radius_ratio; });
  for (std::size_t i = 1; i < levels.size(); ++i) {
    if (levels[i].radius_ratio == levels[i - 1].radius_ratio)
      r.fail("levels", "lists the radius ratio " + fmt(levels[i].radius_ratio) + " twice");
  }
  return levels;
}

}  // namespace

std::optional<CoarseGrainingScales> coarse_graining_scales(const std::string& rule_file,
                                                           double ratio) {
  const std::vector<CoarseGrainingLevel> levels = read_coarse_graining_rule(rule_file);
  constexpr double kTolerance = 1e-5;  // a ratio written to 6 significant digits
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const CoarseGrainingLevel& b = levels[i];
    if (std::abs(ratio / b.radius_ratio - 1) <= kTolerance) return b.scales;
    if (i == 0 || ratio > b.radius_ratio) continue;
    const CoarseGrainingLevel& a = levels[i - 1];
    if (ratio < a.radius_ratio) return std::nullopt;
    const double w = std::log(ratio / a.radius_ratio) / std::log(b.radius_ratio / a.radius_ratio);
    const auto between = [w](double x, double y) {
      return std::exp((1 - w) * std::log(x) + w * std::log(y));
    };
    return CoarseGrainingScales{between(a.scales.hardening, b.scales.hardening),
                                between(a.scales.friction, b.scales.friction)};
  }
  return std::nullopt;
}

void read_predictor(YamlReader& root, Scene& scene) {
  if (!root.has("predictor")) return;
  YamlReader r = root.map("predictor");
  if (!scene.hull || scene.hull->type != HullComponent::Type::kDynamic || !scene.cargo) {
    r.fail(
        "",
        "needs a dynamic hull with cargo (hull.type: dynamic): the predictor assesses that ship");
  }
  const HullComponent& hull = *scene.hull;
  predictor::PredictorDef def;

  // Monitored holds: numbers 1..N into hull.holds; default every hold.
  std::vector<double> numbers =
      r.number_list("holds", Range::closed(1, static_cast<double>(hull.holds.size())));
  if (numbers.empty()) {
    for (std::size_t i = 0; i < hull.holds.size(); ++i)
      numbers.push_back(static_cast<double>(i + 1));
  }

  YamlReader mr = r.map("model");
  const int count = static_cast<int>(mr.integer("particle_count", 64, 4, 100000));
  const double settle =
      mr.number("settle_time_s", scene.cargo->fill.settle_time, Range::non_negative());
  const int interval = static_cast<int>(mr.integer("liquefaction_interval_steps", 5, 1, 1000));
  const auto dt = mr.optional_number("dt_s", Range::positive());
  const double dt_of_limit = mr.number("dt_of_stable_limit", 0.7, Range::open_closed(0.0, 1.0));
  const std::optional<double> hardening_scale =
      mr.optional_number("hardening_scale", Range::positive());
  const std::optional<double> friction_scale =
      mr.optional_number("friction_scale", Range::positive());
  const std::string rule_name = mr.text("coarse_graining", "");
  std::string rule_file;
  if (!rule_name.empty()) {
    if (hardening_scale || friction_scale) {
      mr.fail("coarse_graining",
              "names a rule, and the scales are given as well: give the rule or the scales");
    }
    const std::filesystem::path named(rule_name);
    rule_file = named.is_absolute()
                    ? rule_name
                    : (std::filesystem::path(r.file()).parent_path() / named).string();
  }
  mr.finish();

  std::vector<predictor::SensorPlacement> placements;
  std::vector<int> placement_holds;
  for (YamlReader sr : r.map_list("pressure_sensors")) {
    predictor::SensorPlacement p;
    placement_holds.push_back(
        static_cast<int>(sr.integer("hold", 1, 1, static_cast<long>(hull.holds.size()))));
    p.index = static_cast<int>(sr.integer("index", 0, 0, 99));
    p.y = sr.required_number("y_m");
    p.z = sr.required_number("z_m");
    p.radius = sr.number("radius_m", 1.5, Range::positive());
    sr.finish();
    placements.push_back(p);
  }

  for (double number : numbers) {
    const int k = static_cast<int>(std::lround(number));
    const coupled::HoldDef& hd = hull.holds[static_cast<std::size_t>(k - 1)];
    predictor::MonitoredHoldDef h;
    h.hold = k;
    h.model = hd.cargo;
    const double scale = std::sqrt(static_cast<double>(hd.cargo.particles.count) / count);
    h.model.particles.count = count;
    h.model.particles.radius_min *= scale;
    h.model.particles.radius_max *= scale;
    h.model.fill.settle_time = settle;
    h.model.time.dt.reset();
    const dem::TimeStepLimits lim0 = dem::time_step_limits(
        h.model.contact, h.model.particles, h.model.thickness, h.model.time.auto_dt_fraction);
    // Default step: a share of the stable limit (the error report measures what it costs).
    h.model.time.dt = dt ? *dt : dt_of_limit * lim0.stable_limit;
    CoarseGrainingScales scales{hardening_scale.value_or(1.0), friction_scale.value_or(1.0)};
    if (!rule_file.empty()) {
      const std::optional<CoarseGrainingScales> at = coarse_graining_scales(rule_file, scale);
      if (!at) {
        mr.fail("coarse_graining",
                "hold " + std::to_string(k) + "'s reduced bed has the radius ratio " + fmt(scale) +
                    " (" + std::to_string(count) + " of " +
                    std::to_string(hd.cargo.particles.count) + " disks), outside the ratios" +
                    " fitted in " + rule_file + ": run holdwatch calibrate --counts " +
                    std::to_string(count));
      }
      scales = *at;
    }
    h.with_liquefaction = scene.liquefaction.has_value();
    if (h.with_liquefaction) {
      h.liquefaction = *scene.liquefaction;
      h.liquefaction.update_interval_steps = interval;
      h.liquefaction.ubcsand.k_g_p *= scales.hardening;
      h.liquefaction.contact_friction_scale = scales.friction;
    } else if (scales.friction != 1.0) {
      for (dem::LayerDef& l : h.model.layers) {
        l.friction = scales.friction *
                     l.friction.value_or(liquefaction::friction_from_moisture(l.moisture_content));
        l.rolling_friction =
            scales.friction * l.rolling_friction.value_or(
                                  liquefaction::rolling_friction_from_moisture(l.moisture_content));
      }
    }
    h.hold_length = hd.length * hd.count;
    for (std::size_t i = 0; i < placements.size(); ++i) {
      if (placement_holds[i] == k) h.sensors.push_back(placements[i]);
    }
    const dem::TimeStepLimits l = dem::time_step_limits(
        h.model.contact, h.model.particles, h.model.thickness, h.model.time.auto_dt_fraction);
    if (dt && *dt > l.stable_limit) {
      throw SceneError(r.file(), "predictor.model.dt_s",
                       "exceeds the stability limit " + std::to_string(l.stable_limit) +
                           " s of the reduced model");
    }
    def.holds.push_back(h);
  }

  def.ship.gz = hull.ship.gz;
  def.ship.displacement = hull.ship.coefficients.displacement;
  def.ship.roll_inertia =
      hull.ship.coefficients.roll_inertia + hull.ship.coefficients.added_inertia;
  def.ship.flooding_angle = std::min(hull.ship.flooding_angle, kPi);
  def.ship.deck_edge_angle = std::min(hull.ship.deck_edge_angle, kPi);
  def.gravity = scene.cargo->gravity;

  YamlReader ar = r.map("assimilation");
  def.assimilation.enabled = ar.boolean("enabled", true);
  def.assimilation.time_constant = ar.number("time_constant_s", 30.0, Range::positive());
  def.assimilation.max_step = ar.number("max_saturation_step", 0.02, Range::open_closed(0.0, 0.5));
  ar.finish();

  YamlReader er = r.map("ensemble");
  const predictor::EnsembleDef ensemble_defaults;
  def.ensemble.members = static_cast<int>(er.integer("members", ensemble_defaults.members, 1, 256));
  def.ensemble.moisture_sd =
      er.number("moisture_sd", ensemble_defaults.moisture_sd, Range::closed(0.0, 0.2));
  def.ensemble.hardening_log_sd =
      er.number("hardening_log_sd", ensemble_defaults.hardening_log_sd, Range::closed(0.0, 3.0));
  def.ensemble.analysis_interval =
      er.number("analysis_interval_s", ensemble_defaults.analysis_interval, Range::positive());
  def.ensemble.observation_error =
      er.number("observation_error_pa", ensemble_defaults.observation_error, Range::positive());
  def.ensemble.prior_spread_relaxation =
      er.number("prior_spread_relaxation", ensemble_defaults.prior_spread_relaxation,
                Range::closed(0.0, 1.0));
  def.ensemble.seed = static_cast<std::uint64_t>(er.integer("seed", 1, 0, 2147483647L));
  er.finish();

  YamlReader fr = r.map("forecast");
  def.forecast.enabled = fr.boolean("enabled", true);
  def.forecast.horizon = fr.number("horizon_s", 120.0, Range::positive());
  def.forecast.period = fr.number("period_s", 30.0, Range::positive());
  def.forecast.members = static_cast<int>(fr.integer("members", 8, 1, 256));
  def.forecast.threads = static_cast<int>(fr.integer("threads", 2, 1, 64));
  def.forecast.seed = static_cast<std::uint64_t>(fr.integer("seed", 1, 0, 2147483647L));
  def.forecast.output_step = fr.number("output_step_s", 2.0, Range::positive());
  fr.finish();

  YamlReader rr = r.map("roll_identification");
  def.roll_identification.order = static_cast<int>(rr.integer("order", 4, 2, 8));
  def.roll_identification.step =
      rr.number("step_s", predictor::RollIdentificationDef{}.step, Range::positive());
  def.roll_identification.memory = rr.number("memory_s", 300.0, Range::positive());
  def.roll_identification.min_history = rr.number(
      "min_history_s", predictor::RollIdentificationDef{}.min_history, Range::non_negative());
  rr.finish();
  if (def.roll_identification.memory <= def.roll_identification.step) {
    throw SceneError(r.file(), "predictor.roll_identification.memory_s", "must exceed step_s");
  }

  YamlReader th = r.map("alerts");
  def.alerts.onset_fraction = th.number("onset_fraction", 0.05, Range::open_closed(0.0, 1.0));
  def.alerts.liquefied_fraction =
      th.number("liquefied_fraction", 0.5, Range::open_closed(0.0, 1.0));
  def.alerts.forecast_probability =
      th.number("forecast_probability", 0.5, Range::open_closed(0.0, 1.0));
  def.alerts.heel_forecast_probability =
      th.number("heel_forecast_probability", 0.3, Range::open_closed(0.0, 1.0));
  def.alerts.heel_alarm_probability =
      th.number("heel_alarm_probability", 0.5, Range::open_closed(0.0, 1.0));
  def.alerts.heel_alarm_within = th.number("heel_alarm_within_s", 30.0, Range::non_negative());
  if (def.alerts.heel_alarm_probability < def.alerts.heel_forecast_probability) {
    throw SceneError(
        r.file(), "predictor.alerts.heel_alarm_probability",
        "must be at least heel_forecast_probability (the alarm escalates that warning)");
  }
  def.alerts.heel_limit =
      th.number("heel_limit_deg", 12.0, Range::open_closed(0.0, 90.0)) * kDegree;
  def.alerts.residual_area_min = th.number("residual_area_min_m_rad", 0.075, Range::positive());
  def.alerts.min_on_time = th.number("min_on_time_s", 5.0, Range::non_negative());
  def.alerts.forecast_min_on_time = th.number("forecast_min_on_time_s", 0.0, Range::non_negative());
  def.alerts.min_off_time = th.number("min_off_time_s", 30.0, Range::non_negative());
  def.alerts.escalation_time = th.number("escalation_time_s", 300.0, Range::non_negative());
  th.finish();
  def.forecast.liquefied_threshold = def.alerts.liquefied_fraction;
  def.forecast.heel_threshold = def.alerts.heel_limit;
  def.forecast.residual_area_threshold = def.alerts.residual_area_min;
  def.use_accelerometer = r.boolean("use_accelerometer", true);
  YamlReader mf = r.map("motion_filter");
  def.motion_filter.enabled = mf.boolean("enabled", true);
  def.motion_filter.roll_noise =
      mf.number("roll_noise_rad", def.motion_filter.roll_noise, Range::positive());
  def.motion_filter.rate_noise =
      mf.number("roll_rate_noise_rad_s", def.motion_filter.rate_noise, Range::positive());
  def.motion_filter.jerk_density =
      mf.number("jerk_density", def.motion_filter.jerk_density, Range::positive());
  def.motion_filter.accel_time_constant =
      mf.number("accel_time_constant_s", def.motion_filter.accel_time_constant, Range::positive());
  mf.finish();
  YamlReader sc = r.map("sensor_check");
  const predictor::SensorCheckDef check_defaults;
  def.sensor_check.enabled = sc.boolean("enabled", check_defaults.enabled);
  def.sensor_check.window = sc.number("window_s", check_defaults.window, Range::positive());
  def.sensor_check.suspect_innovation =
      sc.number("suspect_innovation_pa", check_defaults.suspect_innovation, Range::positive());
  def.sensor_check.suspect_after =
      sc.number("suspect_after_s", check_defaults.suspect_after, Range::non_negative());
  def.sensor_check.agree_after =
      sc.number("agree_after_s", check_defaults.agree_after, Range::non_negative());
  sc.finish();
  YamlReader ml = r.map("measured_list");
  const predictor::MeasuredListDef list_defaults;
  def.measured_list.enabled = ml.boolean("enabled", list_defaults.enabled);
  def.measured_list.window_periods =
      ml.number("window_periods", list_defaults.window_periods, Range::positive());
  def.measured_list.fallback_window =
      ml.number("fallback_window_s", list_defaults.fallback_window, Range::positive());
  def.measured_list.max_window =
      ml.number("max_window_s", list_defaults.max_window, Range::closed(1.0, 3600.0));
  ml.finish();
  if (def.measured_list.fallback_window > def.measured_list.max_window) {
    throw SceneError(r.file(), "predictor.measured_list.fallback_window_s",
                     "must not exceed max_window_s");
  }
  r.finish();
  scene.predictor = def;
}

}  // namespace holdwatch::scene
