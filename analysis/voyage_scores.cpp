#include "analysis/voyage_scores.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "analysis/voyage_picture.hpp"
#include "scene/scene.hpp"

namespace holdwatch::analysis {
namespace {

using nlohmann::json;
namespace msg = nodes::msg;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kFewForecasts = 20;  ///< reliability bins with fewer are marked

// Linear interpolation of a sampled truth at t (NaN past the last sample).
double truth_at(const std::vector<double>& time, const std::vector<double>& v, double t) {
  if (time.empty() || t > time.back() + 1e-9) return kNaN;
  const std::size_t i = sample_at_or_before(time, t);
  if (i + 1 >= time.size() || time[i + 1] <= time[i]) return v[i];
  const double f = std::clamp((t - time[i]) / (time[i + 1] - time[i]), 0.0, 1.0);
  return v[i] + f * (v[i + 1] - v[i]);
}

// Nearest-rank percentile of sorted values (p in 0..100); NaN when empty.
double nearest_rank(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const auto n = static_cast<double>(sorted.size());
  const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(p / 100.0 * n)));
  return sorted[std::min(rank, sorted.size()) - 1];
}

double crps(const std::vector<double>& members, double y) {
  if (members.empty()) return kNaN;
  double a = 0, b = 0;
  for (double x : members) a += std::abs(x - y);
  for (double x : members) {
    for (double z : members) b += std::abs(x - z);
  }
  const auto n = static_cast<double>(members.size());
  return a / n - 0.5 * b / (n * n);
}

// JSON has no NaN or infinity: null stands for both (the definitions say which).
json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
double number_of(const json& j) {
  return j.is_null() ? kNaN : j.get<double>();
}

json crossings_json(const std::map<int, double>& m) {
  json j = json::object();
  for (const auto& [hold, t] : m) j[std::to_string(hold)] = number(t);
  return j;
}
std::map<int, double> crossings_of(const json& j) {
  std::map<int, double> m;
  for (const auto& [hold, t] : j.items()) m[std::stoi(hold)] = number_of(t);
  return m;
}

int priority_reached(const AlertEpisode& a) {
  return std::isnan(a.alarm) ? a.priority : 3;
}

const char* priority_name(int p) {
  return p >= 3 ? "alarm" : p == 2 ? "warning" : "caution";
}

}  // namespace

double forecast_latency(const MatrixDef& m, const predictor::PredictorDef& def) {
  return m.latency_model == "fixed" ? m.latency_fixed_s : 0.5 * def.forecast.period;
}

RunRecord run_and_record(const RunSpec& spec, const MatrixDef& matrix, const std::string& commit,
                         std::string* series_csv,
                         std::vector<std::pair<std::string, std::string>>* picture_csvs) {
  const auto w0 = std::chrono::steady_clock::now();
  RunRecord r;
  r.id = spec.id;
  r.group = spec.group;
  r.set = spec.set;
  r.seed = spec.seed;
  r.labels = spec.labels;
  r.commit = commit;
  r.scene_hash = text_hash(spec.scene_text);
  r.duration_s = spec.duration_s;
  try {
    const scene::Scene s = scene::load_scene_text(spec.scene_text, spec.base_scene);
    if (!s.hull || !s.predictor || !s.waves || !s.sensors) {
      throw std::invalid_argument("the run needs hull, waves, sensors and predictor components");
    }
    const predictor::PredictorDef& def = *s.predictor;
    if (s.waves->kind == coupled::WaveKind::kJonswap) {
      r.hs_m = s.waves->jonswap.spectrum.significant_height;
      r.tp_s = s.waves->jonswap.spectrum.peak_period;
    }
    for (const auto& h : def.holds) r.monitored.push_back(h.hold);
    r.horizon_s = def.forecast.horizon;
    r.latency_s = forecast_latency(matrix, def);

    nodes::VoyageConfig vc;
    vc.duration_s = spec.duration_s;
    vc.predictor.forecast_latency_s = r.latency_s;
    std::vector<std::pair<predictor::ForecastResult, double>> forecasts;
    vc.predictor.on_forecast = [&](const predictor::ForecastResult& f, double t) {
      forecasts.emplace_back(f, t);
    };
    const auto v0 = std::chrono::steady_clock::now();
    const nodes::VoyageResult vr = nodes::run_voyage(s, vc);
    r.voyage_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - v0).count();
    r.simulated_s = vr.duration_s;
    r.capsized = vr.capsized;

    const VoyageSeries series = voyage_series(vr, s);
    // A non-finite truth or nowcast is a failed run, never a silent score.
    for (std::size_t j = 0; j < series.truth_time.size(); ++j) {
      bool finite = std::isfinite(series.truth_heel[j]);
      for (const auto& h : series.truth_liquefied) finite = finite && std::isfinite(h[j]);
      for (const auto& h : series.truth_moment) finite = finite && std::isfinite(h[j]);
      if (!finite) {
        throw std::runtime_error("the simulator's state went non-finite at t = " +
                                 std::to_string(series.truth_time[j]) + " s");
      }
    }
    for (std::size_t i = 0; i < series.nowcast_time.size(); ++i) {
      for (std::size_t j = 0; j < series.nowcast_time[i].size(); ++j) {
        if (!std::isfinite(series.nowcast_liquefied[i][j]) ||
            !std::isfinite(series.nowcast_moment[i][j])) {
          throw std::runtime_error(
              "the nowcast of hold " + std::to_string(series.monitored[i]) +
              " went non-finite at t = " + std::to_string(series.nowcast_time[i][j]) + " s");
        }
      }
    }
    EvaluationThresholds th;
    th.liquefied = def.alerts.liquefied_fraction;
    th.heel = def.alerts.heel_limit;
    th.horizon = def.forecast.horizon;
    r.window_s = th.window;
    const VoyageEvaluation e = evaluate_voyage(series, th);
    r.truth_heel = e.truth_heel;
    for (int hold : r.monitored) {
      const std::size_t k = static_cast<std::size_t>(hold - 1);
      r.truth_liquefied[hold] =
          e.truth_liquefied.count(hold) ? e.truth_liquefied.at(hold) : kNotCrossed;
      r.truth_onset[hold] =
          first_crossing(series.truth_time, series.truth_liquefied[k], def.alerts.onset_fraction);
    }
    r.alerts = series.alerts;
    if (series_csv) *series_csv = voyage_series_csv(series);
    if (picture_csvs) {
      *picture_csvs =
          analysis::picture_csvs({r.monitored, vr.states, vr.forecasts, vr.warnings, vr.truth, 0});
    }

    for (const auto& [f, effect] : forecasts) {
      ForecastRecord fr;
      fr.start_s = f.start_time;
      fr.effect_s = effect;
      fr.compute_s = f.wall_seconds;
      for (std::size_t i = 0; i < def.holds.size(); ++i) {
        const std::string name = "liquefied_fraction_hold_" + std::to_string(def.holds[i].hold);
        double p = 0;
        for (const auto& c : f.crossings) {
          if (c.name == name) p = c.probability;
        }
        fr.p_liquefy.push_back(p);
        std::array<std::vector<double>, 3> members;
        std::array<double, 3> truth{};
        const std::size_t k = static_cast<std::size_t>(def.holds[i].hold - 1);
        for (std::size_t l = 0; l < kCrpsLeads.size(); ++l) {
          truth[l] =
              truth_at(series.truth_time, series.truth_liquefied[k], f.start_time + kCrpsLeads[l]);
          // The forecast's own sample at that lead (its times are a grid from 0).
          const auto it = std::find_if(f.times.begin(), f.times.end(),
                                       [&](double t) { return t + 1e-9 >= kCrpsLeads[l]; });
          if (it != f.times.end() && i < f.member_liquefied.size()) {
            members[l] = f.member_liquefied[i][static_cast<std::size_t>(it - f.times.begin())];
          } else {
            truth[l] = kNaN;  // the forecast does not reach that lead
          }
        }
        fr.members_at_lead.push_back(members);
        fr.truth_at_lead.push_back(truth);
      }
      for (const auto& c : f.crossings) {
        if (c.name == "heel") fr.p_heel = c.probability;
      }
      r.forecasts.push_back(std::move(fr));
    }

    // Nowcast sums per window: every monitored hold's liquefied fraction, their total moment.
    std::map<int, WindowSums> windows;
    const auto window_of = [&](double t) -> WindowSums& {
      const int w = static_cast<int>(std::floor(t / r.window_s));
      WindowSums& ws = windows[w];
      ws.index = w;
      return ws;
    };
    const std::size_t common = series.nowcast_time.empty() ? 0 : series.nowcast_time[0].size();
    for (std::size_t j = 0; j < common; ++j) {
      const double t = series.nowcast_time[0][j];
      const std::size_t q = sample_at_or_before(series.truth_time, t);
      double now_moment = 0, truth_moment = 0;
      for (std::size_t i = 0; i < series.monitored.size(); ++i) {
        if (j >= series.nowcast_time[i].size()) continue;
        const std::size_t k = static_cast<std::size_t>(series.monitored[i] - 1);
        WindowSums& ws = window_of(series.nowcast_time[i][j]);
        const double dl = series.nowcast_liquefied[i][j] - series.truth_liquefied[k][q];
        ws.liquefied_sq += dl * dl;
        ++ws.liquefied_samples;
        now_moment += series.nowcast_moment[i][j];
        truth_moment += series.truth_moment[k][q];
      }
      WindowSums& ws = window_of(t);
      ++ws.moment_samples;
      ws.moment_error_sq += (now_moment - truth_moment) * (now_moment - truth_moment);
      ws.moment_truth_sq += truth_moment * truth_moment;
      ws.moment_error += now_moment - truth_moment;
    }
    for (const auto& [w, ws] : windows) r.windows.push_back(ws);
    r.ok = true;
  } catch (const std::exception& ex) {
    r.ok = false;
    r.reason = ex.what();
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return r;
}

std::string to_json(const RunRecord& r) {
  json j;
  j["id"] = r.id;
  j["group"] = r.group;
  j["set"] = to_string(r.set);
  j["seed"] = r.seed;
  j["hs_m"] = r.hs_m;
  j["tp_s"] = r.tp_s;
  json labels = json::array();
  for (const auto& [axis, level] : r.labels) labels.push_back({axis, level});
  j["labels"] = labels;
  j["status"] = r.ok ? "ok" : "failed";
  j["reason"] = r.reason;
  j["commit"] = r.commit;
  char hash[24];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.scene_hash));
  j["scene_hash"] = hash;
  j["duration_s"] = r.duration_s;
  j["simulated_s"] = r.simulated_s;
  j["capsized"] = r.capsized;
  j["wall_s"] = r.wall_s;
  j["voyage_wall_s"] = r.voyage_wall_s;
  j["monitored"] = r.monitored;
  j["horizon_s"] = r.horizon_s;
  j["latency_s"] = r.latency_s;
  j["window_s"] = r.window_s;
  j["truth_liquefied_s"] = crossings_json(r.truth_liquefied);
  j["truth_onset_s"] = crossings_json(r.truth_onset);
  j["truth_heel_s"] = number(r.truth_heel);
  json alerts = json::array();
  for (const AlertEpisode& a : r.alerts) {
    alerts.push_back({{"id", a.alert_id},
                      {"instance", a.instance},
                      {"priority", a.priority},
                      {"start_s", a.start},
                      {"end_s", number(a.end)},
                      {"alarm_s", number(a.alarm)},
                      {"text", a.text},
                      {"cause", a.cause}});
  }
  j["alerts"] = alerts;
  json forecasts = json::array();
  for (const ForecastRecord& f : r.forecasts) {
    json members = json::array(), truth = json::array();
    for (std::size_t i = 0; i < f.members_at_lead.size(); ++i) {
      members.push_back(f.members_at_lead[i]);
      truth.push_back({number(f.truth_at_lead[i][0]), number(f.truth_at_lead[i][1]),
                       number(f.truth_at_lead[i][2])});
    }
    forecasts.push_back({{"start_s", f.start_s},
                         {"effect_s", f.effect_s},
                         {"compute_s", f.compute_s},
                         {"p_liquefy", f.p_liquefy},
                         {"p_heel", f.p_heel},
                         {"members_at_lead", members},
                         {"truth_at_lead", truth}});
  }
  j["forecasts"] = forecasts;
  json windows = json::array();
  for (const WindowSums& w : r.windows) {
    windows.push_back({w.index, w.liquefied_samples, w.liquefied_sq, w.moment_samples,
                       w.moment_error_sq, w.moment_truth_sq, w.moment_error});
  }
  j["windows"] = windows;
  // 17 significant digits: every double reads back as the same bits.
  return j.dump(1) + "\n";
}

RunRecord record_from_json(const std::string& text, const std::string& file) {
  RunRecord r;
  std::string field;
  try {
    const json j = json::parse(text);
    const auto get = [&](const char* key) -> const json& {
      field = key;
      return j.at(key);
    };
    r.id = get("id").get<std::string>();
    r.group = get("group").get<std::string>();
    const std::string set = get("set").get<std::string>();
    if (set != "calibration" && set != "verification")
      throw std::invalid_argument("unknown set '" + set + "'");
    r.set = set == "calibration" ? SeedSet::kCalibration : SeedSet::kVerification;
    r.seed = get("seed").get<long>();
    r.hs_m = get("hs_m").get<double>();
    r.tp_s = get("tp_s").get<double>();
    for (const auto& l : get("labels"))
      r.labels.emplace_back(l.at(0).get<std::string>(), l.at(1).get<std::string>());
    const std::string status = get("status").get<std::string>();
    if (status != "ok" && status != "failed")
      throw std::invalid_argument("unknown status '" + status + "'");
    r.ok = status == "ok";
    r.reason = get("reason").get<std::string>();
    r.commit = get("commit").get<std::string>();
    r.scene_hash = std::stoull(get("scene_hash").get<std::string>(), nullptr, 16);
    r.duration_s = get("duration_s").get<double>();
    r.simulated_s = get("simulated_s").get<double>();
    r.capsized = get("capsized").get<bool>();
    r.wall_s = get("wall_s").get<double>();
    r.voyage_wall_s = get("voyage_wall_s").get<double>();
    r.monitored = get("monitored").get<std::vector<int>>();
    r.horizon_s = get("horizon_s").get<double>();
    r.latency_s = get("latency_s").get<double>();
    r.window_s = get("window_s").get<double>();
    r.truth_liquefied = crossings_of(get("truth_liquefied_s"));
    r.truth_onset = crossings_of(get("truth_onset_s"));
    r.truth_heel = number_of(get("truth_heel_s"));
    for (const json& a : get("alerts")) {
      AlertEpisode e;
      e.alert_id = a.at("id").get<int>();
      e.instance = a.at("instance").get<int>();
      e.priority = a.at("priority").get<int>();
      e.start = a.at("start_s").get<double>();
      e.end = number_of(a.at("end_s"));
      e.alarm = number_of(a.at("alarm_s"));
      e.text = a.at("text").get<std::string>();
      e.cause = a.at("cause").get<std::string>();
      r.alerts.push_back(e);
    }
    for (const json& f : get("forecasts")) {
      ForecastRecord fr;
      fr.start_s = f.at("start_s").get<double>();
      fr.effect_s = f.at("effect_s").get<double>();
      fr.compute_s = f.at("compute_s").get<double>();
      fr.p_liquefy = f.at("p_liquefy").get<std::vector<double>>();
      fr.p_heel = f.at("p_heel").get<double>();
      for (const json& m : f.at("members_at_lead")) {
        std::array<std::vector<double>, 3> a;
        for (std::size_t l = 0; l < 3; ++l) a[l] = m.at(l).get<std::vector<double>>();
        fr.members_at_lead.push_back(a);
      }
      for (const json& t : f.at("truth_at_lead")) {
        fr.truth_at_lead.push_back({number_of(t.at(0)), number_of(t.at(1)), number_of(t.at(2))});
      }
      if (fr.p_liquefy.size() != r.monitored.size() ||
          fr.members_at_lead.size() != r.monitored.size() ||
          fr.truth_at_lead.size() != r.monitored.size()) {
        throw std::invalid_argument("a forecast does not have one entry per monitored hold");
      }
      r.forecasts.push_back(std::move(fr));
    }
    for (const json& w : get("windows")) {
      WindowSums s;
      s.index = w.at(0).get<int>();
      s.liquefied_samples = w.at(1).get<long>();
      s.liquefied_sq = w.at(2).get<double>();
      s.moment_samples = w.at(3).get<long>();
      s.moment_error_sq = w.at(4).get<double>();
      s.moment_truth_sq = w.at(5).get<double>();
      s.moment_error = w.at(6).get<double>();
      r.windows.push_back(s);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": " + (field.empty() ? std::string("(top level)") : field) +
                             ": not a valid run record: " + e.what());
  }
  return r;
}

WindowScores window_scores(const WindowSums& w) {
  WindowScores s;
  const auto nl = static_cast<double>(w.liquefied_samples),
             nm = static_cast<double>(w.moment_samples);
  s.liquefied_rms = nl > 0 ? std::sqrt(w.liquefied_sq / nl) : kNaN;
  s.moment_relative_rms =
      w.moment_truth_sq > 0 ? std::sqrt(w.moment_error_sq / w.moment_truth_sq) : kNaN;
  s.moment_relative_bias = w.moment_truth_sq > 0 && nm > 0
                               ? (w.moment_error / nm) / std::sqrt(w.moment_truth_sq / nm)
                               : kNaN;
  return s;
}

std::string sea_band(double hs) {
  if (hs < 2.5) return "wmo0-4";
  if (hs < 4.0) return "wmo5";
  if (hs < 6.0) return "wmo6";
  if (hs < 9.0) return "wmo7";
  return "wmo8+";
}

const std::vector<std::string>& gate_score_names() {
  static const std::vector<std::string> names = {"runs",
                                                 "failed_runs",
                                                 "voyage_hours",
                                                 "false_alarms_per_100h",
                                                 "false_warnings_per_100h",
                                                 "false_cautions_per_100h",
                                                 "voyages_with_false_alarm",
                                                 "voyages_with_false_warning",
                                                 "voyages_with_false_caution",
                                                 "unconfirmed_alerts",
                                                 "sensor_cautions_per_100h",
                                                 "liquefaction_events",
                                                 "liquefaction_missed",
                                                 "liquefaction_lead_p5_s",
                                                 "liquefaction_lead_p50_s",
                                                 "liquefaction_lead_p95_s",
                                                 "heel_events",
                                                 "heel_missed",
                                                 "heel_alarm_lead_p5_s",
                                                 "heel_alarm_lead_p50_s",
                                                 "heel_alarm_lead_p95_s",
                                                 "brier_liquefy",
                                                 "brier_skill_liquefy",
                                                 "climatology_liquefy",
                                                 "forecasts_liquefy",
                                                 "brier_heel",
                                                 "brier_skill_heel",
                                                 "climatology_heel",
                                                 "forecasts_heel",
                                                 "crps_liquefied_30s",
                                                 "crps_liquefied_60s",
                                                 "crps_liquefied_120s",
                                                 "nowcast_liquefied_rms",
                                                 "nowcast_liquefied_rms_worst_window",
                                                 "cargo_moment_relative_rms",
                                                 "cargo_moment_relative_bias"};
  return names;
}

namespace {

struct Pair {
  double p;
  int o;
};

PopulationScores score_population(const std::vector<const RunRecord*>& runs) {
  PopulationScores out;
  ScoreMap& s = out.scores;
  double hours = 0;
  int failed = 0, ok = 0;
  std::map<std::string, int> false_by_alert;
  std::array<int, 4> false_count{}, voyages_with{};
  int unconfirmed = 0, sensor_cautions = 0;
  std::vector<Pair> liquefy, heel;
  std::array<double, 3> crps_sum{};
  std::array<int, 3> crps_n{};
  std::map<int, WindowSums> windows;
  for (const RunRecord* rp : runs) {
    const RunRecord& r = *rp;
    if (!r.ok) {
      ++failed;
      continue;
    }
    ++ok;
    hours += r.simulated_s / 3600.0;
    std::array<bool, 4> any{};
    for (const AlertEpisode& a : r.alerts) {
      if (predictor::is_sensor_alert(a.alert_id)) {
        ++sensor_cautions;
        continue;
      }
      double crossing = r.truth_heel;
      if (a.alert_id == predictor::code(predictor::AlertCode::kLiquefactionOnset)) {
        crossing = r.truth_onset.count(a.instance) ? r.truth_onset.at(a.instance) : kNotCrossed;
      } else if (is_liquefaction_warning(a.alert_id)) {
        crossing =
            r.truth_liquefied.count(a.instance) ? r.truth_liquefied.at(a.instance) : kNotCrossed;
      } else if (!is_stability_alert(a.alert_id)) {
        continue;  // not a cargo or stability alert: nothing to judge it by
      }
      const int p = std::clamp(priority_reached(a), 1, 3);
      const double raised = p == 3 && !std::isnan(a.alarm) ? a.alarm : a.start;
      const bool confirmed = !std::isnan(crossing) && crossing <= raised + r.horizon_s;
      if (confirmed) continue;
      if (std::isnan(crossing) && raised + r.horizon_s > r.simulated_s && !r.capsized) {
        ++unconfirmed;
        continue;
      }
      ++false_count[static_cast<std::size_t>(p)];
      any[static_cast<std::size_t>(p)] = true;
      ++false_by_alert[std::string(priority_name(p)) + "/" + std::to_string(a.alert_id)];
    }
    for (int p = 1; p <= 3; ++p)
      voyages_with[static_cast<std::size_t>(p)] += any[static_cast<std::size_t>(p)] ? 1 : 0;

    // Events and leads (the first standing alert; evaluate_voyage's rules).
    for (int hold : r.monitored) {
      const double c = r.truth_liquefied.count(hold) ? r.truth_liquefied.at(hold) : kNotCrossed;
      if (std::isnan(c)) continue;
      double first = kNotCrossed;
      for (const AlertEpisode& a : r.alerts) {
        if (!is_liquefaction_warning(a.alert_id) || a.instance != hold || priority_reached(a) < 2)
          continue;
        const bool standing = std::isnan(a.end) || a.end > c;
        if (standing) first = earliest(first, a.start);
      }
      out.liquefaction_leads.push_back(!std::isnan(first) && first < c ? c - first : -kInf);
    }
    if (!std::isnan(r.truth_heel)) {
      double first = kNotCrossed;
      for (const AlertEpisode& a : r.alerts) {
        if (!is_stability_alert(a.alert_id) || std::isnan(a.alarm)) continue;
        if (std::isnan(a.end) || a.end > r.truth_heel) first = earliest(first, a.alarm);
      }
      out.heel_leads.push_back(!std::isnan(first) && first < r.truth_heel ? r.truth_heel - first
                                                                          : -kInf);
    }

    for (const ForecastRecord& f : r.forecasts) {
      const double end = f.start_s + r.horizon_s;
      for (std::size_t i = 0; i < r.monitored.size(); ++i) {
        const int hold = r.monitored[i];
        const double c = r.truth_liquefied.count(hold) ? r.truth_liquefied.at(hold) : kNotCrossed;
        const bool happened = !std::isnan(c) && c <= end;
        if (happened || end <= r.simulated_s) liquefy.push_back({f.p_liquefy[i], happened ? 1 : 0});
        for (std::size_t l = 0; l < kCrpsLeads.size(); ++l) {
          const double y = f.truth_at_lead[i][l];
          if (std::isnan(y) || f.members_at_lead[i][l].empty()) continue;
          crps_sum[l] += crps(f.members_at_lead[i][l], y);
          ++crps_n[l];
        }
      }
      const bool heeled = !std::isnan(r.truth_heel) && r.truth_heel <= end;
      if (heeled || end <= r.simulated_s) heel.push_back({f.p_heel, heeled ? 1 : 0});
    }
    for (const WindowSums& w : r.windows) {
      WindowSums& t = windows[w.index];
      t.index = w.index;
      t += w;
    }
  }
  const auto per_100h = [&](double n) { return hours > 0 ? n / hours * 100.0 : kNaN; };
  s["runs"] = ok + failed;
  s["failed_runs"] = failed;
  s["voyage_hours"] = hours;
  s["false_cautions_per_100h"] = per_100h(false_count[1]);
  s["false_warnings_per_100h"] = per_100h(false_count[2]);
  s["false_alarms_per_100h"] = per_100h(false_count[3]);
  s["voyages_with_false_caution"] = voyages_with[1];
  s["voyages_with_false_warning"] = voyages_with[2];
  s["voyages_with_false_alarm"] = voyages_with[3];
  s["unconfirmed_alerts"] = unconfirmed;
  s["sensor_cautions_per_100h"] = per_100h(sensor_cautions);
  for (const auto& [key, n] : false_by_alert) out.false_per_100h_by_alert[key] = per_100h(n);

  std::sort(out.liquefaction_leads.begin(), out.liquefaction_leads.end());
  std::sort(out.heel_leads.begin(), out.heel_leads.end());
  const auto leads = [&](const std::string& prefix, const std::string& events,
                         const std::vector<double>& v) {
    s[events + "_events"] = static_cast<double>(v.size());
    s[events + "_missed"] = static_cast<double>(std::count(v.begin(), v.end(), -kInf));
    for (const auto& [name, p] :
         {std::pair<const char*, double>{"p5", 5}, {"p50", 50}, {"p95", 95}}) {
      s[prefix + name + "_s"] = nearest_rank(v, p);  // -inf (missed) is written as null
    }
  };
  leads("liquefaction_lead_", "liquefaction", out.liquefaction_leads);
  leads("heel_alarm_lead_", "heel", out.heel_leads);

  const auto brier = [&](const std::string& name, const std::vector<Pair>& pairs,
                         std::array<ReliabilityBin, 10>& bins) {
    double bs = 0, obar = 0;
    for (const Pair& q : pairs) {
      bs += (q.p - q.o) * (q.p - q.o);
      obar += q.o;
      const auto b = static_cast<std::size_t>(std::clamp(static_cast<int>(q.p * 10), 0, 9));
      ++bins[b].forecasts;
      bins[b].mean_probability += q.p;
      bins[b].observed_frequency += q.o;
    }
    for (ReliabilityBin& b : bins) {
      if (b.forecasts == 0) continue;
      b.mean_probability /= b.forecasts;
      b.observed_frequency /= b.forecasts;
    }
    const auto n = static_cast<double>(pairs.size());
    s["forecasts_" + name] = n;
    if (pairs.empty()) {
      s["brier_" + name] = s["climatology_" + name] = s["brier_skill_" + name] = kNaN;
      return;
    }
    bs /= n;
    obar /= n;
    const double clim = obar * (1 - obar);
    s["brier_" + name] = bs;
    s["climatology_" + name] = obar;
    s["brier_skill_" + name] = clim > 0 ? 1 - bs / clim : kNaN;
  };
  brier("liquefy", liquefy, out.reliability_liquefy);
  brier("heel", heel, out.reliability_heel);
  for (std::size_t l = 0; l < kCrpsLeads.size(); ++l) {
    s["crps_liquefied_" + std::to_string(static_cast<int>(kCrpsLeads[l])) + "s"] =
        crps_n[l] > 0 ? crps_sum[l] / crps_n[l] : kNaN;
  }

  WindowSums total;
  double worst = kNaN;
  for (const auto& [index, w] : windows) {
    out.windows.push_back(w);
    total += w;
    const double rms = window_scores(w).liquefied_rms;
    if (!std::isnan(rms)) worst = std::isnan(worst) ? rms : std::max(worst, rms);
  }
  const WindowScores all = window_scores(total);
  s["nowcast_liquefied_rms"] = all.liquefied_rms;
  s["nowcast_liquefied_rms_worst_window"] = worst;
  s["cargo_moment_relative_rms"] = all.moment_relative_rms;
  s["cargo_moment_relative_bias"] = all.moment_relative_bias;
  return out;
}

}  // namespace

SweepScores score_records(const std::vector<RunRecord>& records) {
  SweepScores out;
  std::map<std::string, std::map<std::string, std::vector<const RunRecord*>>> groups;
  for (const RunRecord& r : records) {
    const std::string set = to_string(r.set);
    groups[set]["all"].push_back(&r);
    groups[set][sea_band(r.hs_m)].push_back(&r);
    if (!r.ok) out.failed.emplace_back(r.id, r.reason);
  }
  for (const char* set : {"calibration", "verification"}) groups[set]["all"];  // both sets always
  for (const auto& [set, bands] : groups) {
    for (const auto& [band, runs] : bands) out.sets[set][band] = score_population(runs);
  }
  return out;
}

std::vector<std::string> run_findings(const RunRecord& r) {
  if (!r.ok) return {};
  const ScoreMap s = score_population({&r}).scores;
  std::vector<std::string> out;
  if (s.at("voyages_with_false_alarm") > 0) out.push_back("false alarm");
  if (s.at("voyages_with_false_warning") > 0) out.push_back("false warning");
  if (s.at("liquefaction_missed") > 0) out.push_back("liquefaction missed");
  if (s.at("heel_missed") > 0) out.push_back("heel alarm missed");
  return out;
}

}  // namespace holdwatch::analysis
