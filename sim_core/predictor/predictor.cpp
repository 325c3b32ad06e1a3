#include "sim_core/predictor/predictor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim_core/common/constants.hpp"
#include "sim_core/common/format.hpp"
#include "sim_core/liquefaction/soil_water.hpp"
#include "sim_core/predictor/alert_codes.hpp"
#include "sim_core/predictor/ensemble_analysis.hpp"
#include "sim_core/stability/heeling_arm.hpp"

namespace holdwatch::predictor {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    const double x = q * static_cast<double>(v.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(x));
    const std::size_t j = std::min(i + 1, v.size() - 1);
    return v[i] + (x - static_cast<double>(i)) * (v[j] - v[i]);
  };
  p.p10 = at(0.1);
  p.p50 = at(0.5);
  p.p90 = at(0.9);
  return p;
}

double mean_of(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// n standard normal draws shifted to mean zero (n > 1): a small ensemble's draws centred on the
// declared value, so that its mean starts where the declaration says.
std::vector<double> centred_normals(Random& random, int n, double sd) {
  std::vector<double> v(static_cast<std::size_t>(n), 0.0);
  if (n < 2 || !(sd > 0)) return v;
  for (double& x : v) x = sd * random.normal();
  const double mean = mean_of(v);
  for (double& x : v) x -= mean;
  return v;
}

// Cubic Hermite through (t0, x0, v0) and (t1, x1, v1): value, rate, acceleration at t.
void hermite(double t0, double x0, double v0, double t1, double x1, double v1, double t, double& x,
             double& v, double& a) {
  const double h = t1 - t0;
  if (h <= 0) {
    x = x1;
    v = v1;
    a = 0;
    return;
  }
  const double s = std::clamp((t - t0) / h, 0.0, 1.0);
  const double s2 = s * s, s3 = s2 * s;
  x = (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * h * v0 + (-2 * s3 + 3 * s2) * x1 +
      (s3 - s2) * h * v1;
  v = ((6 * s2 - 6 * s) * x0 + (3 * s2 - 4 * s + 1) * h * v0 + (-6 * s2 + 6 * s) * x1 +
       (3 * s2 - 2 * s) * h * v1) /
      h;
  a = ((12 * s - 6) * x0 + (6 * s - 4) * h * v0 + (-12 * s + 6) * x1 + (6 * s - 2) * h * v1) /
      (h * h);
}

}  // namespace

Predictor::Predictor(const PredictorDef& def)
    : def_(def),
      imu_guard_(def.imu_guard),
      motion_filter_(def.motion_filter),
      roll_id_(def.roll_identification),
      measured_list_(def.measured_list) {
  if (def_.holds.empty())
    throw std::invalid_argument("the predictor needs at least one monitored hold");
  const int member_count = std::max(1, def_.ensemble.members);
  for (const MonitoredHoldDef& h : def_.holds) {
    HoldRuntime rt;
    // Each member's draw of what is uncertain: the cargo-wide moisture, the coarse bed's
    // hardening scale and its fill (one member: the declared values and the scene's fill).
    Random draws(def_.ensemble.seed * 1000003ULL + static_cast<std::uint64_t>(h.hold));
    const std::vector<double> moisture =
        centred_normals(draws, member_count, def_.ensemble.moisture_sd);
    const std::vector<double> log_hardening =
        centred_normals(draws, member_count, def_.ensemble.hardening_log_sd);
    for (int m = 0; m < member_count; ++m) {
      const std::size_t mi = static_cast<std::size_t>(m);
      dem::CargoSceneDef scene = h.model;
      scene.motion = {};
      liquefaction::CargoLiquefactionDef liquefaction = h.liquefaction;
      if (member_count > 1) {
        scene.fill.seed = h.model.fill.seed + static_cast<std::uint64_t>(m);
        // S = w G_s / e0 with w = MC / (1 - MC): a member can be no wetter than saturated (the
        // water beyond that drains).
        const double e0 = liquefaction::void_ratio_from_porosity(liquefaction.initial_porosity);
        const double w_saturated = liquefaction.ubcsand.s_sat * e0 / liquefaction.specific_gravity;
        const double highest = h.with_liquefaction ? w_saturated / (1 + w_saturated) : 0.95;
        for (dem::LayerDef& layer : scene.layers) {
          layer.moisture_content =
              std::clamp(layer.moisture_content + moisture[mi], 0.01, highest * (1 - 1e-9));
        }
        if (liquefaction.initial_saturation) {
          // A declared S0 moves as the moisture that gives it.
          const double w0 = *liquefaction.initial_saturation * e0 / liquefaction.specific_gravity;
          const double mc = std::clamp(w0 / (1 + w0) + moisture[mi], 0.01, highest * (1 - 1e-9));
          liquefaction.initial_saturation =
              liquefaction::saturation_from_moisture(mc, liquefaction.specific_gravity, e0);
        }
        liquefaction.ubcsand.k_g_p *= std::exp(log_hardening[mi]);
      }
      Member member;
      member.model = std::make_unique<dem::CargoModel>(scene);
      member.model->use_external_kinematics(true);
      if (h.with_liquefaction) liquefaction::attach_liquefaction(*member.model, liquefaction);
      member.cog0 = member.model->observe().centre_of_gravity;
      member.log_hardening = member_count > 1 ? log_hardening[mi] : 0.0;
      rt.members.push_back(std::move(member));
    }
    rt.scale = h.hold_length / h.model.thickness;
    for (std::size_t s = 0; s < h.sensors.size(); ++s) rt.guards.emplace_back(def_.pressure_guard);
    rt.check = SensorCheck(def_.sensor_check, h.sensors.size());
    rt.target_sum.assign(h.sensors.size(), 0.0);
    rt.gauge_sum.assign(h.sensors.size(), 0.0);
    rt.target_count.assign(h.sensors.size(), 0);
    holds_.push_back(std::move(rt));
    HoldNowcast n;
    n.hold = h.hold;
    n.sensor_pressure.assign(h.sensors.size(), 0.0);
    nowcast_.push_back(n);
  }
  add_alert_rules();
  update_nowcast();
}

void Predictor::add_alert_rules() {
  const AlertThresholds& a = def_.alerts;
  const auto rule = [&](const std::string& id, int code, int instance, const std::string& title,
                        const std::string& quantity, const std::string& unit,
                        AlertPriority priority, bool higher, double threshold, double clear,
                        bool from_forecast = false, double imminent_threshold = 0,
                        double imminent_within = 0) {
    AlertRule r;
    r.id = id;
    r.code = code;
    r.instance = instance;
    r.title = title;
    r.quantity = quantity;
    r.unit = unit;
    r.priority = priority;
    r.higher_is_worse = higher;
    r.threshold = threshold;
    r.clear_threshold = clear;
    r.min_on_time = from_forecast ? a.forecast_min_on_time : a.min_on_time;
    r.min_off_time = a.min_off_time;
    r.escalation_time = a.escalation_time;
    r.imminent_threshold = imminent_threshold;
    r.imminent_within = imminent_within;
    return alerts_.add_rule(r);
  };
  for (const MonitoredHoldDef& h : def_.holds) {
    const std::string k = std::to_string(h.hold);
    rule_onset_.push_back(rule("liquefaction_onset", code(AlertCode::kLiquefactionOnset), h.hold,
                               "CARGO LIQUEFACTION ONSET HOLD " + k,
                               "liquefied fraction of hold " + k, "", AlertPriority::kCaution, true,
                               a.onset_fraction, 0.5 * a.onset_fraction));
    rule_forecast_.push_back(rule("liquefaction_forecast", code(AlertCode::kLiquefactionForecast),
                                  h.hold, "LIQUEFACTION FORECAST HOLD " + k,
                                  "probability that hold " + k + " liquefies within the horizon",
                                  "", AlertPriority::kWarning, true, a.forecast_probability,
                                  0.5 * a.forecast_probability, true));
    rule_liquefied_.push_back(rule("cargo_liquefied", code(AlertCode::kCargoLiquefied), h.hold,
                                   "CARGO LIQUEFIED HOLD " + k, "liquefied fraction of hold " + k,
                                   "", AlertPriority::kWarning, true, a.liquefied_fraction,
                                   0.8 * a.liquefied_fraction));
    for (std::size_t s = 0; s < h.sensors.size(); ++s) {
      rule_sensor_lost_.push_back(
          rule("sensor_lost", code(AlertCode::kSensorLost), h.hold * 100 + h.sensors[s].index,
               "PORE PRESSURE SENSOR LOST HOLD " + k,
               "seconds without valid readings from sensor " + std::to_string(h.sensors[s].index) +
                   " of hold " + k,
               "s", AlertPriority::kCaution, true, def_.pressure_guard.lost_after,
               0.5 * def_.pressure_guard.lost_after));
      rule_sensor_suspect_.push_back(rule("sensor_suspect", code(AlertCode::kSensorSuspect),
                                          h.hold * 100 + h.sensors[s].index,
                                          "PORE PRESSURE SENSOR SUSPECT HOLD " + k,
                                          "sensor " + std::to_string(h.sensors[s].index) +
                                              " of hold " + k + " disagreeing with the others",
                                          "", AlertPriority::kCaution, true, 1, 0.5));
    }
  }
  rule_heel_forecast_ =
      rule("heel_forecast", code(AlertCode::kHeelForecast), 0, "HEEL FROM CARGO SHIFT FORECAST",
           "probability of a heel beyond the limit within the horizon", "", AlertPriority::kWarning,
           true, a.heel_forecast_probability, 0.5 * a.heel_forecast_probability, true,
           a.heel_alarm_probability, a.heel_alarm_within);
  rule_heel_ = rule("heel_from_cargo_shift", code(AlertCode::kHeelFromCargoShift), 0,
                    "HEEL FROM CARGO SHIFT",
                    "static heel from the cargo shift, or the measured list where larger", "rad",
                    AlertPriority::kAlarm, true, a.heel_limit, 0.8 * a.heel_limit);
  rule_residual_ =
      rule("residual_stability", code(AlertCode::kResidualStability), 0, "RESIDUAL STABILITY LOW",
           "residual area between GZ and the heeling arm", "m rad", AlertPriority::kAlarm, false,
           a.residual_area_min, 1.15 * a.residual_area_min);
  rule_is_code_ = rule("is_code_criteria", code(AlertCode::kIsCodeCriteria), 0,
                       "INTACT STABILITY CRITERIA NOT MET", "IS Code 2.2 criteria failing", "",
                       AlertPriority::kWarning, true, 1, 0.5);
}

GuardResult Predictor::on_imu(const ImuInput& s, double now) {
  const GuardResult r = imu_guard_.check(s, now);
  if (r.verdict == InputVerdict::kRejected) return r;
  if (r.issue == InputIssue::kClockReset) {
    knots_ = 0;
    motion_filter_.reset();
    axis_acceleration_.clear();
    axis_next_ = 0;
    axis_next_time_ = -1e300;
    measured_list_.reset();
  }
  const MotionEstimate e =
      motion_filter_.update(s.stamp, s.roll, s.roll_rate, s.accel_y, s.accel_z);
  ImuKnot k;
  k.t = s.stamp;
  k.roll = e.roll;
  k.rate = e.rate;
  k.acceleration = e.acceleration;
  k.has_accel = def_.use_accelerometer && std::abs(s.accel_z) > 1.0;
  k.specific_force = {e.accel_y, e.accel_z};
  if (knots_ == 0) {
    prev_ = k;
    last_ = k;
    time_ = std::max(time_, k.t);
    for (HoldRuntime& h : holds_) {
      for (PressureGuard& g : h.guards) g.expect_from(now);
    }
  } else {
    prev_ = last_;
    last_ = k;
  }
  ++knots_;
  roll_id_.add(s.stamp, e.roll);
  measured_list_.add(s.stamp, e.roll);
  if (k.has_accel && def_.forecast.enabled) record_axis_acceleration(k);
  return r;
}

void Predictor::record_axis_acceleration(const ImuKnot& k) {
  const double h = def_.roll_identification.step;
  if (k.t < axis_next_time_) return;
  const std::size_t capacity =
      static_cast<std::size_t>(std::max(1L, std::lround(def_.forecast.motion_memory / h)));
  const double c = std::cos(k.roll), sn = std::sin(k.roll);
  const Vec2 a{c * k.specific_force.y - sn * k.specific_force.z,
               sn * k.specific_force.y + c * k.specific_force.z - def_.gravity};
  if (axis_acceleration_.size() < capacity) {
    axis_acceleration_.push_back(a);
  } else {
    axis_acceleration_[axis_next_] = a;
    axis_next_ = (axis_next_ + 1) % capacity;
  }
  axis_next_time_ = (axis_next_time_ < -1e299 ? k.t : axis_next_time_) + h;
  if (axis_next_time_ <= k.t) axis_next_time_ = k.t + h;
}

dem::HoldKinematics Predictor::kinematics_at(double t) const {
  dem::HoldKinematics k;
  double x = last_.roll, v = last_.rate, a = last_.acceleration;
  if (knots_ >= 2 && def_.motion_filter.enabled) {
    // The filter's own acceleration, interpolated: differentiating an interpolant of filtered
    // roll and rate twice would bring back the noise the filter removed.
    const double w =
        last_.t > prev_.t ? std::clamp((t - prev_.t) / (last_.t - prev_.t), 0.0, 1.0) : 1.0;
    x = prev_.roll + w * (last_.roll - prev_.roll);
    v = prev_.rate + w * (last_.rate - prev_.rate);
    a = prev_.acceleration + w * (last_.acceleration - prev_.acceleration);
  } else if (knots_ >= 2) {
    hermite(prev_.t, prev_.roll, prev_.rate, last_.t, last_.roll, last_.rate, t, x, v, a);
  }
  k.roll = x;
  k.roll_rate = v;
  k.roll_acceleration = a;
  if (last_.has_accel) {
    // a_O = R f + g_world, g_world = (0, -g): the uniform field becomes -f exactly.
    const double w = knots_ >= 2 && last_.t > prev_.t
                         ? std::clamp((t - prev_.t) / (last_.t - prev_.t), 0.0, 1.0)
                         : 1.0;
    const double fy =
        prev_.specific_force.y + w * (last_.specific_force.y - prev_.specific_force.y);
    const double fz =
        prev_.specific_force.z + w * (last_.specific_force.z - prev_.specific_force.z);
    const double c = std::cos(x), s = std::sin(x);
    k.origin_acceleration = {c * fy - s * fz, s * fy + c * fz - def_.gravity};
  }
  return k;
}

void Predictor::advance() {
  if (knots_ == 0 || last_.t <= time_) return;
  for (HoldRuntime& h : holds_) {
    for (Member& member : h.members) {
      dem::CargoModel& m = *member.model;
      // The model keeps its own clock; map it onto the IMU time line.
      const double offset = time_ - m.time();
      const long steps = std::lround((last_.t - time_) / m.dt());
      m.reset_wall_load();
      for (long s = 0; s < steps; ++s) {
        m.set_kinematics(kinematics_at(m.time() + offset + m.dt()));
        m.step();
      }
    }
  }
  time_ = last_.t;
  update_nowcast();
}

void Predictor::update_nowcast() {
  for (std::size_t i = 0; i < holds_.size(); ++i) {
    const HoldRuntime& h = holds_[i];
    HoldNowcast& n = nowcast_[i];
    const std::size_t count = h.members.size();
    std::vector<double> liquefied(count, 0.0), saturation(count, 0.0), moment(count, 0.0);
    double dy = 0, dz = 0, mass = 0, correction = 0;
    n.healthy = true;
    std::fill(n.sensor_pressure.begin(), n.sensor_pressure.end(), 0.0);
    for (std::size_t k = 0; k < count; ++k) {
      const Member& member = h.members[k];
      const dem::CargoObservables o = member.model->observe();
      dy += o.centre_of_gravity.y - member.cog0.y;
      dz += o.centre_of_gravity.z - member.cog0.z;
      moment[k] = o.wall_moment * h.scale;
      mass += member.model->total_mass() * h.scale;
      correction += member.correction;
      n.healthy = n.healthy && o.finite && o.particles_outside == 0;
      if (const auto* liq = liquefaction::liquefaction_of(*member.model)) {
        const liquefaction::LiquefactionSummary s = liq->summary();
        liquefied[k] = s.liquefied_fraction;
        saturation[k] = s.mean_saturation;
      }
      for (std::size_t s = 0; s < def_.holds[i].sensors.size(); ++s) {
        n.sensor_pressure[s] += model_sensor_pressure(*member.model, def_.holds[i].sensors[s]);
      }
    }
    const double c = static_cast<double>(count);
    for (double& pressure : n.sensor_pressure) pressure /= c;
    n.time = time_;
    n.members = static_cast<int>(count);
    n.cog_shift_y = dy / c;
    n.cog_shift_z = dz / c;
    n.cargo_moment = mean_of(moment);
    n.cargo_mass = mass / c;
    n.saturation_correction = correction / c;
    n.liquefied_fraction = mean_of(liquefied);
    n.mean_saturation = mean_of(saturation);
    n.liquefied_fraction_range = percentiles(liquefied);
    n.cargo_moment_range = percentiles(moment);
    double square_sum = 0;
    for (double x : saturation) square_sum += (x - n.mean_saturation) * (x - n.mean_saturation);
    n.saturation_spread = count > 1 ? std::sqrt(square_sum / (c - 1)) : 0.0;
  }
  double moment = 0, dy = 0, dz = 0, mass = 0;
  for (const HoldNowcast& n : nowcast_) {
    moment += n.cargo_moment;
    dy += n.cargo_mass * n.cog_shift_y;
    dz += n.cargo_mass * n.cog_shift_z;
    mass += n.cargo_mass;
  }
  assessment_ = assess_moment(moment, mass > 0 ? dy / mass : 0, mass > 0 ? dz / mass : 0, mass);
  update_measured_list();
}

Assessment Predictor::assess_moment(double total_moment, double dy, double dz, double mass) const {
  Assessment a;
  a.total_cargo_moment = total_moment;
  const stability::HeelingArm arm =
      stability::HeelingArm::from_cargo_shift(mass, dy, dz, def_.ship.displacement);
  const stability::HeelingArm toward = arm.toward_positive();
  const stability::StaticHeel heel = stability::static_heel_angle(def_.ship.gz, toward);
  a.heel = heel.angle;
  a.heel_side = arm.arm(0.0) < 0 ? -1 : 1;
  a.capsizes = !heel.found;
  a.residual_area = stability::residual_area(def_.ship.gz, toward, def_.ship.flooding_angle).area;
  a.is_code = stability::assess_is_code(def_.ship.gz, def_.ship.flooding_angle);
  a.grain_code = stability::assess_grain_code(def_.ship.gz, arm, def_.ship.flooding_angle,
                                              def_.ship.deck_edge_angle);
  return a;
}

double Predictor::model_sensor_pressure(const dem::CargoModel& m, const SensorPlacement& s) const {
  const auto* liq = liquefaction::liquefaction_of(m);
  if (!liq) return 0.0;
  const dem::ParticleArrays& p = m.particles();
  double sum = 0;
  int n = 0;
  double best = kInf, nearest = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double d = std::hypot(p.y[i] - s.y, p.z[i] - s.z);
    if (d <= s.radius) {
      sum += liq->pore_pressure(i);
      ++n;
    }
    if (d < best) {
      best = d;
      nearest = liq->pore_pressure(i);
    }
  }
  // A sensor the coarse model's particles have left reads the nearest particle.
  return n > 0 ? sum / n : nearest;
}

Predictor::NearSensor Predictor::model_near_sensor(const dem::CargoModel& m,
                                                   const SensorPlacement& s) const {
  NearSensor out;
  const auto* liq = liquefaction::liquefaction_of(m);
  if (!liq) return out;
  const liquefaction::SoilWaterParams& sw = liq->def().soil_water;
  const dem::ParticleArrays& p = m.particles();
  double suction_sum = 0, saturation_sum = 0, best = kInf, nearest = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (liq->liquefied()[i]) continue;
    const double d = std::hypot(p.y[i] - s.y, p.z[i] - s.z);
    const double suction =
        std::min(liquefaction::pore_water_pressure(sw, liq->saturation()[i]), 0.0);
    if (d <= s.radius) {
      suction_sum += suction;
      saturation_sum += liq->saturation()[i];
      ++out.count;
    }
    if (d < best) {
      best = d;
      nearest = suction;
    }
  }
  out.suction = out.count > 0 ? suction_sum / out.count : nearest;
  out.saturation = out.count > 0 ? saturation_sum / out.count : 0.0;
  return out;
}

GuardResult Predictor::on_pressure(int hold, int index, double stamp, double pressure, double now) {
  for (std::size_t i = 0; i < def_.holds.size(); ++i) {
    if (def_.holds[i].hold != hold) continue;
    for (std::size_t s = 0; s < def_.holds[i].sensors.size(); ++s) {
      if (def_.holds[i].sensors[s].index != index) continue;
      const GuardResult r = holds_[i].guards[s].check(stamp, pressure, now);
      if (r.verdict == InputVerdict::kRejected || holds_[i].guards[s].stuck()) return r;
      const SensorPlacement& placement = def_.holds[i].sensors[s];
      // Only the suction range carries saturation information. A reading at or above
      // atmospheric is a target of zero suction (its excess is pore pressure the model builds
      // itself); the model's side is the mean suction of its unliquefied particles near the
      // sensor, the ones the correction can move.
      const double target = std::min(pressure - kAtmosphericPressure, 0.0);
      HoldRuntime& h = holds_[i];
      // The innovation the sensor check watches is against the members' mean.
      NearSensor near_sensor;
      double near_suction = 0;
      for (const Member& member : h.members) {
        near_sensor = model_near_sensor(*member.model, placement);
        near_suction += near_sensor.suction;
      }
      near_suction /= static_cast<double>(h.members.size());
      SensorCheck& check = h.check;
      if (target < 0 && near_suction < 0) check.add(s, stamp, target - near_suction);
      if (!def_.assimilation.enabled || check.suspect(s)) return r;
      if (h.members.size() == 1) {
        const double dt = std::max(0.0, std::min(stamp - last_pressure_time_, 10.0));
        nudge(i, placement, target, near_sensor, dt > 0 ? dt : 0.5);
        last_pressure_time_ = std::max(last_pressure_time_, stamp);
        return r;
      }
      h.target_sum[s] += target;
      h.gauge_sum[s] += pressure - kAtmosphericPressure;
      ++h.target_count[s];
      if (h.last_analysis < -1e299) h.last_analysis = stamp;
      if (stamp - h.last_analysis >= def_.ensemble.analysis_interval) {
        analyse(i);
        h.last_analysis = stamp;
      }
      return r;
    }
  }
  return {InputVerdict::kRejected, InputIssue::kUnknownFrame};
}

void Predictor::nudge(std::size_t hold, const SensorPlacement& s, double target,
                      const NearSensor& near_sensor, double dt) {
  Member& member = holds_[hold].members[0];
  dem::CargoModel& m = *member.model;
  auto* liq = const_cast<liquefaction::CargoLiquefaction*>(liquefaction::liquefaction_of(m));
  if (!liq) return;
  const liquefaction::SoilWaterParams& sw = liq->def().soil_water;
  // (Counting liquefied particles as zero suction instead of leaving them out was tried: on S1
  // with three sea seeds it lagged the truth and warned late in two of them.)
  const double modelled = near_sensor.suction;
  if (target >= 0 && modelled >= 0) return;
  // Cargo-wide moisture is only read from suction against suction. When one side is saturated
  // the difference is local: a liquefied particle's excess pressure near the sensor would
  // otherwise be taken for a too-wet cargo and drain the whole hold.
  const bool cargo_wide = target < 0 && modelled < 0;
  const dem::ParticleArrays& p = m.particles();
  // Mean saturation near the sensor and the curve's slope there.
  const double s_mean =
      near_sensor.count > 0 ? near_sensor.saturation : liq->summary().mean_saturation;
  const double ds_probe = 1e-3;
  const double s_lo = std::clamp(s_mean - ds_probe, sw.s_res + 1e-6, sw.s_sat - 2 * ds_probe);
  const double slope = (liquefaction::pore_water_pressure(sw, s_lo + 2 * ds_probe) -
                        liquefaction::pore_water_pressure(sw, s_lo)) /
                       (2 * ds_probe);
  if (!(slope > 0) || !std::isfinite(slope)) return;
  const double gain = 1.0 - std::exp(-dt / def_.assimilation.time_constant);
  const double ds = std::clamp(gain * (target - modelled) / slope, -def_.assimilation.max_step,
                               def_.assimilation.max_step);
  // The cargo-wide share is split among the sensors the assimilation trusts now: one left out
  // as suspect does not leave its share of the moisture unwatched.
  std::size_t trusted = 0;
  for (std::size_t k = 0; k < def_.holds[hold].sensors.size(); ++k) {
    trusted += holds_[hold].check.suspect(k) ? 0 : 1;
  }
  const double sensors = static_cast<double>(std::max<std::size_t>(1, trusted));
  for (std::size_t i = 0; i < p.size(); ++i) {
    // A liquefied particle has lost its grain structure; its pressure is the model's own excess
    // pore pressure, not suction, so it is left alone (and keeps its liquefied state).
    if (liq->liquefied()[i]) continue;
    const bool near = std::hypot(p.y[i] - s.y, p.z[i] - s.z) <= s.radius;
    // The cargo-wide share of this sensor's correction, plus the local remainder near it.
    const double share = near ? 1.0 : (cargo_wide ? 1.0 / sensors : 0.0);
    const double si = std::clamp(liq->saturation()[i] + share * ds, sw.s_res + 1e-6, sw.s_sat);
    liq->set_particle_state(i, si, liq->void_ratio()[i]);
  }
  if (cargo_wide) member.correction += ds / sensors;
}

void Predictor::analyse(std::size_t hold) {
  HoldRuntime& h = holds_[hold];
  const std::vector<SensorPlacement>& sensors = def_.holds[hold].sensors;
  std::vector<std::size_t> observed;
  for (std::size_t s = 0; s < sensors.size(); ++s) {
    if (h.target_count[s] > 0) observed.push_back(s);
  }
  const auto clear = [&] {
    std::fill(h.target_sum.begin(), h.target_sum.end(), 0.0);
    std::fill(h.gauge_sum.begin(), h.gauge_sum.end(), 0.0);
    std::fill(h.target_count.begin(), h.target_count.end(), 0);
  };
  if (observed.empty() || !liquefaction::liquefaction_of(*h.members[0].model)) return clear();
  // State: row 0 the mean saturation of the cargo's unliquefied particles, row 1 + a that of the
  // unliquefied particles near observed sensor a, row 1 + p the member's ln K_G^p scale.
  // Observation a: the mean suction near sensor a; observation p + a: the mean gauge pore
  // pressure there, excess included, which tells how fast the bed builds pore pressure (the
  // hardening) once it is saturated.
  const Eigen::Index members = static_cast<Eigen::Index>(h.members.size());
  const Eigen::Index p = static_cast<Eigen::Index>(observed.size());
  EnsembleAnalysisInput in;
  const Eigen::Index hardening_row = 1 + p;
  in.predicted.resize(2 * p, members);
  in.observed.resize(2 * p);
  in.error_sd = Eigen::VectorXd::Constant(2 * p, def_.ensemble.observation_error);
  in.mask = Eigen::MatrixXd::Zero(2 + p, 2 * p);
  in.prior_spread_relaxation = def_.ensemble.prior_spread_relaxation;
  Eigen::MatrixXd state(2 + p, members);
  for (Eigen::Index k = 0; k < members; ++k) {
    const dem::CargoModel& m = *h.members[static_cast<std::size_t>(k)].model;
    const liquefaction::CargoLiquefaction& liq = *liquefaction::liquefaction_of(m);
    double sum = 0;
    int count = 0;
    for (std::size_t i = 0; i < m.particles().size(); ++i) {
      if (liq.liquefied()[i]) continue;
      sum += liq.saturation()[i];
      ++count;
    }
    state(0, k) = count > 0 ? sum / count : liq.summary().mean_saturation;
    state(hardening_row, k) = h.members[static_cast<std::size_t>(k)].log_hardening;
    for (Eigen::Index a = 0; a < p; ++a) {
      const SensorPlacement& s = sensors[observed[static_cast<std::size_t>(a)]];
      const NearSensor near = model_near_sensor(m, s);
      in.predicted(a, k) = near.suction;
      in.predicted(p + a, k) = model_sensor_pressure(m, s);
      state(1 + a, k) = near.count > 0 ? near.saturation : state(0, k);
    }
  }
  for (Eigen::Index a = 0; a < p; ++a) {
    const std::size_t s = observed[static_cast<std::size_t>(a)];
    in.observed(a) = h.target_sum[s] / h.target_count[s];
    in.observed(p + a) = h.gauge_sum[s] / h.target_count[s];
    in.mask(1 + a, a) = 1;
    in.mask(hardening_row, p + a) = 1;
    // As in the nudging: only suction against suction tells the cargo-wide moisture; a
    // saturated reading, or members saturated there, correct only the sensor's surroundings.
    if (in.observed(a) < 0 && in.predicted.row(a).mean() < 0) in.mask(0, a) = 1;
  }
  clear();
  const Eigen::MatrixXd prior = state;
  Random random(def_.ensemble.seed * 6364136223846793005ULL +
                1442695040888963407ULL * static_cast<std::uint64_t>(hold + 1) +
                static_cast<std::uint64_t>(h.analyses++));
  if (!ensemble_analysis(state, in, random)) return;
  // Each member's increments onto its particles: near an observed sensor the local row's, the
  // cargo-wide row's elsewhere (liquefied particles keep their state, as in the nudging).
  for (Eigen::Index k = 0; k < members; ++k) {
    Member& member = h.members[static_cast<std::size_t>(k)];
    dem::CargoModel& m = *member.model;
    auto* liq = const_cast<liquefaction::CargoLiquefaction*>(liquefaction::liquefaction_of(m));
    const liquefaction::SoilWaterParams& sw = liq->def().soil_water;
    const dem::ParticleArrays& particles = m.particles();
    const double wide = state(0, k) - prior(0, k);
    for (std::size_t i = 0; i < particles.size(); ++i) {
      if (liq->liquefied()[i]) continue;
      double increment = wide, nearest = kInf;
      for (Eigen::Index a = 0; a < p; ++a) {
        const SensorPlacement& s = sensors[observed[static_cast<std::size_t>(a)]];
        const double d = std::hypot(particles.y[i] - s.y, particles.z[i] - s.z);
        if (d <= s.radius && d < nearest) {
          nearest = d;
          increment = state(1 + a, k) - prior(1 + a, k);
        }
      }
      const double si = std::clamp(liq->saturation()[i] + increment, sw.s_res + 1e-6, sw.s_sat);
      liq->set_particle_state(i, si, liq->void_ratio()[i]);
    }
    member.correction += wide;
    // The hardening scale within a factor e^3 of the declared one either way.
    member.log_hardening = std::clamp(state(hardening_row, k), -3.0, 3.0);
    liq->set_plastic_modulus_number(def_.holds[hold].liquefaction.ubcsand.k_g_p *
                                    std::exp(member.log_hardening));
  }
}

void Predictor::assess(double t) {
  const ForecastResult& f = forecast_;
  for (std::size_t i = 0; i < holds_.size(); ++i) {
    const HoldNowcast& n = nowcast_[i];
    char cause[200];
    std::snprintf(cause, sizeof cause, "mean saturation %.3f, CoG shift %.3f m", n.mean_saturation,
                  n.cog_shift_y);
    alerts_.update(rule_onset_[i], t, n.liquefied_fraction, kInf, cause);
    double p = 0, ttb = kInf;
    if (f.valid) {
      const std::string name = "liquefied_fraction_hold_" + std::to_string(n.hold);
      for (const ThresholdCrossing& c : f.crossings) {
        if (c.name == name) {
          p = c.probability;
          ttb = c.probability > 0 ? c.time.p50 - (t - f.start_time) : kInf;
        }
      }
    }
    alerts_.update(rule_liquefied_[i], t, n.liquefied_fraction,
                   n.liquefied_fraction >= def_.alerts.liquefied_fraction ? 0 : ttb, cause);
    std::snprintf(cause, sizeof cause, "forecast of %d members over %.0f s", f.members, f.horizon);
    if (f.valid) alerts_.update(rule_forecast_[i], t, p, std::max(0.0, ttb), cause);
  }
  update_measured_list();
  const Assessment& a = assessment_;
  char cause[200];
  std::snprintf(cause, sizeof cause, "total cargo moment %.3g N m, Grain Code heel %s",
                a.total_cargo_moment,
                a.grain_code.heel_angle.pass ? "within limit" : "beyond limit");
  // The heel alarm watches the model's heel and the measured list, whichever is larger: a
  // shift that has happened raises it at once, whatever the model thinks.
  const double model_heel = a.capsizes ? kPi : a.heel;
  const double measured = a.measured_list.valid ? std::abs(a.measured_list.list) : 0.0;
  char heel_cause[240];
  if (measured > model_heel) {
    std::snprintf(heel_cause, sizeof heel_cause,
                  "measured list %.1f deg to %s (IMU roll over %.0f s); model heel %.1f deg",
                  measured / kDegree, a.measured_list.list < 0 ? "port" : "starboard",
                  a.measured_list.window, model_heel / kDegree);
  } else {
    std::snprintf(heel_cause, sizeof heel_cause, "%s; measured list %s", cause,
                  a.measured_list.valid ? (fmt(a.measured_list.list / kDegree, 2) + " deg").c_str()
                                        : "not yet known");
  }
  alerts_.update(rule_heel_, t, std::max(model_heel, measured), kInf, heel_cause);
  alerts_.update(rule_residual_, t, a.residual_area, kInf, cause);
  alerts_.update(rule_is_code_, t, a.is_code.all_pass ? 0.0 : 1.0, kInf,
                 "current loading condition");
  if (f.valid) {
    for (const ThresholdCrossing& c : f.crossings) {
      if (c.name == "heel") {
        alerts_.update(rule_heel_forecast_, t, c.probability,
                       c.probability > 0 ? std::max(0.0, c.time.p50 - (t - f.start_time)) : kInf,
                       "forecast heel from cargo shift");
      }
    }
  }
  std::size_t r = 0;
  for (std::size_t i = 0; i < holds_.size(); ++i) {
    for (std::size_t s = 0; s < holds_[i].guards.size(); ++s, ++r) {
      const PressureGuard& g = holds_[i].guards[s];
      const double silent = g.lost(t) ? def_.pressure_guard.lost_after + 1 : 0.0;
      alerts_.update(rule_sensor_lost_[r], t, silent, kInf, g.lost(t) ? "no valid reading" : "");
      const SensorCheck& check = holds_[i].check;
      alerts_.update(rule_sensor_suspect_[r], t, check.suspect(s) ? 1.0 : 0.0, kInf,
                     check.suspect(s) ? check.reason(s, sensor_names(i)) : std::string());
    }
  }
  alerts_.tick(t);
}

bool Predictor::forecast_due(double t) const {
  return def_.forecast.enabled && roll_id_.estimate().valid &&
         t - last_forecast_start_ >= def_.forecast.period;
}

void Predictor::take_forecast(const ForecastResult& f) {
  forecast_ = f;
}

ForecastResult Predictor::forecast(int members, const MemberExecutor& executor) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const ForecastDef& fd = def_.forecast;
  ForecastResult out;
  out.start_time = time_;
  out.horizon = fd.horizon;
  last_forecast_start_ = time_;
  const int m_count = members > 0 ? members : fd.members;
  out.members = m_count;
  const std::size_t nh = holds_.size();
  const int samples = static_cast<int>(std::floor(fd.horizon / fd.output_step)) + 1;
  for (int k = 0; k < samples; ++k) out.times.push_back(k * fd.output_step);
  // Per member series: [member][sample].
  struct MemberSeries {
    std::vector<std::vector<double>> liquefied;  // [hold][sample]
    std::vector<double> moment, heel, residual;
    bool diverged = false;
  };
  std::vector<MemberSeries> series(static_cast<std::size_t>(m_count));
  const RollModelEstimate roll_estimate = roll_id_.estimate();
  const double shift_window = roll_estimate.valid && roll_estimate.natural_frequency > 0
                                  ? 2 * kPi / roll_estimate.natural_frequency
                                  : fd.shift_window;
  const auto run_member = [&](int m) {
    MemberSeries& ms = series[static_cast<std::size_t>(m)];
    ms.liquefied.assign(nh, std::vector<double>(static_cast<std::size_t>(samples), 0.0));
    ms.moment.assign(static_cast<std::size_t>(samples), 0.0);
    ms.heel = ms.moment;
    ms.residual = ms.moment;
    // Forecast member m starts from analysis member m (cycling when there are fewer), so a
    // probability carries the cargo state's uncertainty beside the sea's.
    std::vector<dem::CargoModel> models;
    std::vector<Vec2> cog0;
    models.reserve(nh);
    for (const HoldRuntime& h : holds_) {
      const Member& source = h.members[static_cast<std::size_t>(m) % h.members.size()];
      models.push_back(*source.model);
      cog0.push_back(source.cog0);
    }
    RollFuture future(roll_id_, def_.ship.roll_inertia,
                      fd.seed * 1000003ULL + static_cast<std::uint64_t>(m));
    const double h = future.step();
    // Sway and heave: blocks of the measured roll-axis acceleration, drawn at seeded random
    // offsets (a block bootstrap keeps its spectrum within a block; the roll future is drawn
    // separately, so their correlation is lost). Without a record the hold only rolls.
    Random blocks(fd.seed * 7919ULL + 104729ULL * static_cast<std::uint64_t>(m + 1));
    const std::size_t recorded = axis_acceleration_.size();
    const std::size_t block =
        static_cast<std::size_t>(std::max(1L, std::lround(fd.motion_block / h)));
    std::size_t block_left = 0, block_at = 0;
    const auto next_axis_acceleration = [&]() -> Vec2 {
      if (recorded == 0) return {0, 0};
      if (block_left == 0) {
        block_at =
            static_cast<std::size_t>(blocks.uniform() * static_cast<double>(recorded)) % recorded;
        block_left = std::min(block, recorded);
      }
      const Vec2 a = axis_acceleration_[(axis_next_ + block_at) % recorded];
      block_at = (block_at + 1) % recorded;
      --block_left;
      return a;
    };
    double moment_change = 0;
    double t = 0;
    int next_sample = 0;
    // Mass-weighted CoG shift of the monitored cargo (ship scale), now and averaged over the
    // last `window` steps: the static heel is that of the settled shift, not of the cargo's
    // sway within a roll cycle, which a coarse model exaggerates.
    const auto shift_now = [&](double& dy, double& dz, double& mass) {
      dy = dz = mass = 0;
      for (std::size_t i = 0; i < nh; ++i) {
        const Vec2 c = models[i].observe().centre_of_gravity;
        const double cm = models[i].total_mass() * holds_[i].scale;
        dy += cm * (c.y - cog0[i].y);
        dz += cm * (c.z - cog0[i].z);
        mass += cm;
      }
    };
    const std::size_t window =
        static_cast<std::size_t>(std::max(1L, std::lround(shift_window / h)));
    std::vector<double> window_dy(window, 0.0), window_dz(window, 0.0);
    double sum_dy = 0, sum_dz = 0, cargo_mass = 0;
    std::size_t filled = 0, slot = 0;
    const auto push_shift = [&](double dy, double dz) {
      sum_dy += dy - window_dy[slot];
      sum_dz += dz - window_dz[slot];
      window_dy[slot] = dy;
      window_dz[slot] = dz;
      slot = (slot + 1) % window;
      filled = std::min(filled + 1, window);
    };
    double dy0 = 0, dz0 = 0;
    shift_now(dy0, dz0, cargo_mass);
    push_shift(dy0, dz0);
    const auto record = [&](int k) {
      double moment = 0;
      for (std::size_t i = 0; i < nh; ++i) {
        moment += models[i].observe().wall_moment * holds_[i].scale;
        if (const auto* liq = liquefaction::liquefaction_of(models[i])) {
          ms.liquefied[i][static_cast<std::size_t>(k)] = liq->summary().liquefied_fraction;
        }
      }
      const double n = static_cast<double>(filled);
      const double dy = cargo_mass > 0 ? sum_dy / n / cargo_mass : 0;
      const double dz = cargo_mass > 0 ? sum_dz / n / cargo_mass : 0;
      const Assessment a = assess_moment(moment, dy, dz, cargo_mass);
      ms.moment[static_cast<std::size_t>(k)] = moment;
      ms.heel[static_cast<std::size_t>(k)] = a.capsizes ? kPi : a.heel;
      ms.residual[static_cast<std::size_t>(k)] = a.residual_area;
      return moment;
    };
    record(next_sample++);
    // Roll knots on the future's grid t_n = n h: the nowcast's filtered roll and rate at n = 0,
    // then the future's values; rates at the knots by central differences and, between knots,
    // the cubic Hermite's roll, rate and acceleration. (A linear roll with the backward
    // difference's rate and the second difference's acceleration, constant over a step, shook
    // the cargo with a staircase acceleration that lagged the roll by one step.) The knot one
    // step ahead is drawn before its interval is run, so a member's cargo moment reaches the
    // roll two steps (2 s at the default step) after it arose, short against the tens of
    // seconds over which a liquefying cargo's shift grows.
    double x0 = last_.roll, v0 = last_.rate;
    double x1 = future.advance(0.0), x2 = future.advance(0.0);
    std::vector<long> steps_done(nh, 0);
    Vec2 axis1 = next_axis_acceleration();
    long n = 0;
    while (next_sample < samples) {
      const double ta = static_cast<double>(n) * h, tb = ta + h;
      const double v1 = (x2 - x0) / (2 * h);
      // Sway and heave: linear between the resampled values at the knots.
      const Vec2 axis0 = axis1;
      axis1 = next_axis_acceleration();
      for (std::size_t i = 0; i < nh; ++i) {
        dem::CargoModel& model = models[i];
        const double dt = model.dt();
        model.reset_wall_load();
        // Each model steps on its own dt up to the knot (nearest step), so the cargo's clock
        // stays on the roll's whatever h / dt is.
        while ((static_cast<double>(steps_done[i]) + 0.5) * dt < tb) {
          const double tk = static_cast<double>(steps_done[i] + 1) * dt;
          dem::HoldKinematics k;
          hermite(ta, x0, v0, tb, x1, v1, tk, k.roll, k.roll_rate, k.roll_acceleration);
          const double w = std::clamp((tk - ta) / h, 0.0, 1.0);
          k.origin_acceleration = {axis0.y + w * (axis1.y - axis0.y),
                                   axis0.z + w * (axis1.z - axis0.z)};
          model.set_kinematics(k);
          model.step();
          ++steps_done[i];
        }
      }
      // Two-way coupling through the heeling moment of the cargo's shift since the forecast
      // start (+x roll: g m (-dy cos phi + dz sin phi), as stability::HeelingArm). The measured
      // roll the future was identified on already holds the cargo's own dynamic reaction and
      // its present shift; the contact-force noise of a coarse model's wall moment would add a
      // random roll excitation the real cargo does not make.
      double dy = 0, dz = 0, mass = 0;
      shift_now(dy, dz, mass);
      if (!std::isfinite(dy) || !std::isfinite(dz)) {
        // A diverged member says nothing about the cargo: it is left out and counted.
        ms.diverged = true;
        return;
      }
      push_shift(dy, dz);
      moment_change = def_.gravity * (-(dy - dy0) * std::cos(x1) + (dz - dz0) * std::sin(x1));
      x0 = x1;
      v0 = v1;
      x1 = x2;
      x2 = future.advance(moment_change);
      ++n;
      t = tb;
      if (t + 1e-9 >= out.times[static_cast<std::size_t>(next_sample)]) record(next_sample++);
    }
  };
  executor(m_count, run_member);

  // Percentiles and crossings over the members that stayed finite.
  const std::size_t launched = series.size();
  series.erase(std::remove_if(series.begin(), series.end(),
                              [](const MemberSeries& ms) { return ms.diverged; }),
               series.end());
  out.diverged = static_cast<int>(launched - series.size());
  if (out.diverged > 0) {
    out.degraded = std::to_string(out.diverged) + " of " + std::to_string(m_count) +
                   " forecast members went non-finite and were left out";
  }
  if (series.empty()) {
    out.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return out;  // not valid: no member to report
  }
  const int finite_members = static_cast<int>(series.size());
  out.liquefied.assign(nh, {});
  out.member_liquefied.assign(nh, {});
  for (int k = 0; k < samples; ++k) {
    const std::size_t ks = static_cast<std::size_t>(k);
    for (std::size_t i = 0; i < nh; ++i) {
      std::vector<double> v;
      for (const MemberSeries& ms : series) v.push_back(ms.liquefied[i][ks]);
      out.liquefied[i].push_back(percentiles(v));
      out.member_liquefied[i].push_back(std::move(v));
    }
    std::vector<double> mo, he, re;
    for (const MemberSeries& ms : series) {
      mo.push_back(ms.moment[ks]);
      he.push_back(ms.heel[ks]);
      re.push_back(ms.residual[ks]);
    }
    out.cargo_moment.push_back(percentiles(mo));
    out.heel.push_back(percentiles(he));
    out.residual_area.push_back(percentiles(re));
  }
  const auto crossing = [&](const std::string& name, auto&& crossed) {
    ThresholdCrossing c;
    c.name = name;
    std::vector<double> times;
    for (const MemberSeries& ms : series) {
      for (int k = 0; k < samples; ++k) {
        if (crossed(ms, static_cast<std::size_t>(k))) {
          times.push_back(out.times[static_cast<std::size_t>(k)]);
          break;
        }
      }
    }
    c.probability = static_cast<double>(times.size()) / finite_members;
    c.time = percentiles(times);
    out.crossings.push_back(c);
  };
  for (std::size_t i = 0; i < nh; ++i) {
    crossing("liquefied_fraction_hold_" + std::to_string(def_.holds[i].hold),
             [&](const MemberSeries& ms, std::size_t k) {
               return ms.liquefied[i][k] >= fd.liquefied_threshold;
             });
  }
  crossing("heel",
           [&](const MemberSeries& ms, std::size_t k) { return ms.heel[k] >= fd.heel_threshold; });
  crossing("residual_area", [&](const MemberSeries& ms, std::size_t k) {
    return ms.residual[k] < fd.residual_area_threshold;
  });
  out.valid = true;
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

std::vector<std::string> Predictor::sensor_names(std::size_t hold) const {
  std::vector<std::string> names;
  for (const SensorPlacement& s : def_.holds[hold].sensors) {
    names.push_back("sensor " + std::to_string(s.index));
  }
  return names;
}

void Predictor::update_measured_list() {
  Assessment& a = assessment_;
  const RollModelEstimate roll = roll_id_.estimate();
  a.measured_list =
      measured_list_.estimate(measured_list_.window_for(roll.valid ? roll.natural_frequency : 0.0));
  a.list_innovation =
      a.measured_list.valid && !a.capsizes ? a.measured_list.list - a.heel_side * a.heel : 0.0;
}

PredictorHealth Predictor::health(double now) const {
  PredictorHealth h;
  h.measured_list = assessment_.measured_list;
  h.list_innovation = assessment_.list_innovation;
  h.imu_accepted = imu_guard_.counters().accepted;
  h.imu_rejected = imu_guard_.counters().rejected;
  h.last_imu_issue = imu_guard_.counters().last_issue;
  for (std::size_t i = 0; i < holds_.size(); ++i) {
    for (std::size_t s = 0; s < holds_[i].guards.size(); ++s) {
      const int id = def_.holds[i].hold * 100 + def_.holds[i].sensors[s].index;
      if (holds_[i].guards[s].lost(now)) h.lost_sensors.push_back(id);
      if (holds_[i].guards[s].stuck()) h.stuck_sensors.push_back(id);
      if (holds_[i].check.suspect(s)) h.suspect_sensors.push_back(id);
      h.sensor_suspicions += holds_[i].check.flagged(s);
      h.sensor_innovation.emplace_back(id, holds_[i].check.mean(s));
    }
  }
  const RollModelEstimate e = roll_id_.estimate();
  h.roll_model_valid = e.valid;
  h.natural_frequency = e.natural_frequency;
  h.damping_ratio = e.damping_ratio;
  h.nowcast_lag = imu_guard_.has_data() ? imu_guard_.last_stamp() - time_ : 0;
  h.forecast_members = forecast_.members;
  h.degraded = forecast_.degraded;
  return h;
}

}  // namespace holdwatch::predictor
