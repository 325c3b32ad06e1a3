#include "analysis/coarse_graining.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "sim_core/common/constants.hpp"
#include "sim_core/common/format.hpp"
#include "sim_core/coupled/ship_cargo.hpp"
#include "sim_core/dem/cargo_model.hpp"
#include "sim_core/hull/roll_model.hpp"
#include "sim_core/waves/roll_excitation.hpp"

namespace holdwatch::analysis {

RollRecord rigid_cargo_roll(const scene::Scene& s, double duration, double step) {
  if (!s.hull || !s.waves) throw std::invalid_argument("the scene needs a hull and waves");
  const scene::HullComponent& hull = *s.hull;
  const waves::WaveField field = coupled::make_wave_field(*s.waves);
  const waves::BeamSeaRollExcitation excitation(field, hull.ship.coefficients.displacement,
                                                hull.ship.gz.gm(),
                                                hull.ship.wave_slope_coefficient);
  const hull::RollModel model(hull.ship.coefficients, hull.ship.gz);
  hull::RollState st = model.initial_state(0.0, 0.0, 0.0, excitation.moment(0.0), 0.0);
  RollRecord r;
  r.time.push_back(0);
  r.roll.push_back(0);
  while (st.time < duration + 1) {
    model.step(st, step, &excitation, 0.0);
    r.time.push_back(st.time);
    r.roll.push_back(st.roll);
  }
  return r;
}

BedRun run_bed(const dem::CargoSceneDef& bed, const liquefaction::CargoLiquefactionDef& liq,
               const RollRecord& roll, double duration, double output_step, int fills,
               double hold_length) {
  if (fills < 1) throw std::invalid_argument("run_bed: fills must be at least 1");
  const int samples = static_cast<int>(std::floor(duration / output_step)) + 1;
  BedRun r;
  r.liquefied.assign(static_cast<std::size_t>(samples), 0.0);
  double sum = 0, sum2 = 0, shift2 = 0, dy = 0, dz = 0;
  long moments = 0;
  for (int fill = 0; fill < fills; ++fill) {
    dem::CargoSceneDef scene = bed;
    scene.motion = {};
    scene.motion.series.time = roll.time;
    scene.motion.series.roll = roll.roll;
    scene.motion.series.sway.assign(roll.time.size(), 0.0);
    scene.motion.series.heave.assign(roll.time.size(), 0.0);
    scene.fill.seed = 1000 + static_cast<std::uint64_t>(fill);
    dem::CargoModel model(scene);
    liquefaction::attach_liquefaction(model, liq);
    const Vec2 cog0 = model.observe().centre_of_gravity;
    const double scale = hold_length / scene.thickness;
    const long per_output = std::lround(output_step / model.dt());
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < samples; ++k) {
      if (k > 0) {
        model.reset_wall_load();
        model.advance(per_output);
        const dem::CargoObservables obs = model.observe();
        const double m = obs.wall_moment * scale;
        sum += m;
        sum2 += m * m;
        const double shift =
            model.total_mass() * scale * kGravity * (obs.centre_of_gravity.y - cog0.y);
        shift2 += shift * shift;
        ++moments;
      }
      r.liquefied[static_cast<std::size_t>(k)] +=
          liquefaction::liquefaction_of(model)->summary().liquefied_fraction / fills;
    }
    r.wall_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / fills;
    const Vec2 cog = model.observe().centre_of_gravity;
    dy += (cog.y - cog0.y) / fills;
    dz += (cog.z - cog0.z) / fills;
    r.mass = model.total_mass() * scale;
    r.dt = model.dt();
  }
  const double n = static_cast<double>(std::max(1L, moments));
  r.moment_mean = sum / n;
  r.moment_rms = std::sqrt(sum2 / n);
  r.moment_sd = std::sqrt(std::max(0.0, sum2 / n - r.moment_mean * r.moment_mean));
  r.shift_moment_rms = std::sqrt(shift2 / n);
  r.cog_shift_y = dy;
  r.cog_shift_z = dz;
  return r;
}

namespace {

// Runs jobs [0, n) on `threads` threads; each job writes only its own result slot. The first
// exception a job throws is rethrown here once every thread has stopped.
void run_parallel(std::size_t n, int threads, const std::function<void(std::size_t)>& job) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  const int extra = std::max(0, std::min<int>(threads, static_cast<int>(n)) - 1);
  for (int k = 0; k < extra; ++k) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

double crossing_time(const std::vector<double>& v, double step, double level) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (v[k] >= level) return static_cast<double>(k) * step;
  }
  return -1;
}

// One voyage of the fit: a condition at a sea seed, its roll and the full bed's response.
struct Voyage {
  std::string label;
  std::vector<scene::Override> set;
  bool verification = false;
  RollRecord roll;
  BedRun full;
};

std::vector<scene::Override> with_seed(std::vector<scene::Override> set, std::uint64_t seed) {
  set.push_back({"waves.seed", std::to_string(seed)});
  return set;
}

}  // namespace

CoarseGrainingCalibration calibrate_coarse_graining(const CoarseGrainingOptions& o) {
  if (o.calibration_seeds.empty()) throw std::invalid_argument("calibrate: no calibration seeds");
  if (o.particle_counts.empty()) throw std::invalid_argument("calibrate: no particle counts");
  if (!(o.scale_low > 0) || !(o.scale_high > o.scale_low))
    throw std::invalid_argument("calibrate: the scale range must be 0 < low < high");
  if (o.passes < 1) throw std::invalid_argument("calibrate: passes must be at least 1");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<CalibrationCondition> conditions =
      o.conditions.empty() ? std::vector<CalibrationCondition>{{"scene", {}}} : o.conditions;

  // The reduced bed a scene's predictor builds for the hold at a count and scales (any rule the
  // scene names is set aside: the scales are the simulator's times these).
  const auto reduced_bed = [&](const std::vector<scene::Override>& set, int count,
                               const Scales& scales, dem::CargoSceneDef& bed,
                               liquefaction::CargoLiquefactionDef& liq) {
    std::vector<scene::Override> s = set;
    s.push_back({"predictor.model.coarse_graining", "~"});
    s.push_back({"predictor.model.particle_count", std::to_string(count)});
    s.push_back({"predictor.model.hardening_scale", fmt(scales.hardening, 17)});
    s.push_back({"predictor.model.friction_scale", fmt(scales.friction, 17)});
    const scene::Scene sc = scene::load_scene(o.scene_file, s);
    for (const predictor::MonitoredHoldDef& h : sc.predictor->holds) {
      if (h.hold == o.hold) {
        bed = h.model;
        liq = h.liquefaction;
        return;
      }
    }
    throw std::invalid_argument("calibrate: the scene's predictor does not monitor hold " +
                                std::to_string(o.hold));
  };

  CoarseGrainingCalibration result;
  std::vector<Voyage> voyages;
  for (const bool verification : {false, true}) {
    for (const std::uint64_t seed : verification ? o.verification_seeds : o.calibration_seeds) {
      for (const CalibrationCondition& c : conditions) {
        Voyage v;
        v.label = c.label + " seed " + std::to_string(seed);
        v.set = with_seed(c.set, seed);
        v.verification = verification;
        voyages.push_back(std::move(v));
      }
    }
  }
  std::vector<double> hold_lengths(voyages.size());
  std::vector<dem::CargoSceneDef> full_beds(voyages.size());
  std::vector<liquefaction::CargoLiquefactionDef> full_liquefaction(voyages.size());
  for (std::size_t i = 0; i < voyages.size(); ++i) {
    const scene::Scene sc = scene::load_scene(o.scene_file, voyages[i].set);
    if (!sc.predictor || !sc.hull || o.hold < 1 ||
        o.hold > static_cast<int>(sc.hull->holds.size()) || !sc.liquefaction) {
      throw std::invalid_argument("calibrate: " + o.scene_file +
                                  " needs a predictor, liquefaction and a hold " +
                                  std::to_string(o.hold));
    }
    if (std::none_of(sc.predictor->holds.begin(), sc.predictor->holds.end(),
                     [&](const predictor::MonitoredHoldDef& h) { return h.hold == o.hold; })) {
      throw std::invalid_argument("calibrate: the scene's predictor does not monitor hold " +
                                  std::to_string(o.hold));
    }
    const coupled::HoldDef& hd = sc.hull->holds[static_cast<std::size_t>(o.hold - 1)];
    full_beds[i] = hd.cargo;
    full_liquefaction[i] = *sc.liquefaction;
    hold_lengths[i] = hd.length * hd.count;
    voyages[i].roll = rigid_cargo_roll(sc, o.duration);
    result.hold_name = hd.name;
    result.full_particle_count = hd.cargo.particles.count;
    result.full_radius = 0.5 * (hd.cargo.particles.radius_min + hd.cargo.particles.radius_max);
  }
  for (int count : o.particle_counts) {
    if (count < 4 || count > result.full_particle_count)
      throw std::invalid_argument("calibrate: particle count " + std::to_string(count) +
                                  " is outside 4.." + std::to_string(result.full_particle_count));
  }
  run_parallel(voyages.size(), o.threads, [&](std::size_t i) {
    voyages[i].full = run_bed(full_beds[i], full_liquefaction[i], voyages[i].roll, o.duration,
                              o.output_step, o.fills, hold_lengths[i]);
  });

  // Reduced-bed runs of one set of voyages (calibration or verification) at a count and scales,
  // cached: the searches revisit points and the scoring reuses them.
  std::map<std::tuple<int, double, double, bool>, std::vector<BedRun>> runs;
  const auto runs_at = [&](int count, const Scales& sc,
                           bool verification) -> const std::vector<BedRun>& {
    const auto key = std::make_tuple(count, sc.hardening, sc.friction, verification);
    auto it = runs.find(key);
    if (it != runs.end()) return it->second;
    std::vector<BedRun> rs(voyages.size());
    run_parallel(voyages.size(), o.threads, [&](std::size_t i) {
      if (voyages[i].verification != verification) return;
      dem::CargoSceneDef bed;
      liquefaction::CargoLiquefactionDef liq;
      reduced_bed(voyages[i].set, count, sc, bed, liq);
      rs[i] =
          run_bed(bed, liq, voyages[i].roll, o.duration, o.output_step, o.fills, hold_lengths[i]);
    });
    return runs.emplace(key, std::move(rs)).first->second;
  };
  const auto error_of = [&](int count, const Scales& sc, bool verification) {
    const std::vector<BedRun>& rs = runs_at(count, sc, verification);
    CoarseGrainingError e;
    double log_sd = 0, log_shift = 0;
    int n = 0;
    for (std::size_t i = 0; i < voyages.size(); ++i) {
      if (voyages[i].verification != verification) continue;
      const BedRun& full = voyages[i].full;
      const BedRun& red = rs[i];
      double e2 = 0;
      for (std::size_t k = 0; k < full.liquefied.size(); ++k) {
        const double d = red.liquefied[k] - full.liquefied[k];
        e2 += d * d;
      }
      e.liquefied_rms += std::sqrt(e2 / static_cast<double>(full.liquefied.size()));
      const double t = crossing_time(red.liquefied, o.output_step, 0.5);
      const double t_full = crossing_time(full.liquefied, o.output_step, 0.5);
      e.t50_error += (t < 0) == (t_full < 0) ? (t < 0 ? 0.0 : std::abs(t - t_full)) : o.duration;
      log_sd += std::log(std::max(red.moment_sd, 1e-30) / std::max(full.moment_sd, 1e-30));
      log_shift +=
          std::log(std::max(red.shift_moment_rms, 1e-30) / std::max(full.shift_moment_rms, 1e-30));
      ++n;
    }
    if (n > 0) {
      e.liquefied_rms /= n;
      e.t50_error /= n;
      e.moment_sd_ratio = std::exp(log_sd / n);
      e.shift_moment_ratio = std::exp(log_shift / n);
    }
    return e;
  };

  // Minimises loss(scale) over [scale_low, scale_high]: a grid in factors of two, then a
  // golden-section search in ln(scale) between the grid best's neighbours. Returns the best
  // scale seen (the loss is noisy: DEM fills are chaotic, so the search keeps every point).
  const auto minimise = [&](const std::function<double(double)>& loss,
                            std::vector<std::pair<double, double>>& tried) {
    std::map<double, double> seen;
    const auto at = [&](double x) {
      auto it = seen.find(x);
      if (it != seen.end()) return it->second;
      const double l = loss(x);
      seen.emplace(x, l);
      tried.emplace_back(x, l);
      return l;
    };
    std::vector<double> grid;
    for (double x = o.scale_low; x <= o.scale_high * (1 + 1e-9); x *= 2) grid.push_back(x);
    std::size_t best = 0;
    for (std::size_t k = 0; k < grid.size(); ++k) {
      if (at(grid[k]) < at(grid[best])) best = k;
    }
    double a = std::log(grid[best > 0 ? best - 1 : best]);
    double b = std::log(grid[std::min(best + 1, grid.size() - 1)]);
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    for (int k = 0; k < o.refinements && b - a > 1e-3; ++k) {
      if (at(std::exp(x1)) <= at(std::exp(x2))) {
        b = x2;
        x2 = x1;
        x1 = b - g * (b - a);
      } else {
        a = x1;
        x1 = x2;
        x2 = a + g * (b - a);
      }
    }
    double x_best = grid[best];
    for (const auto& [x, l] : seen) {
      if (l < seen[x_best]) x_best = x;
    }
    return x_best;
  };

  for (int count : o.particle_counts) {
    CountCalibration c;
    c.particle_count = count;
    c.radius_ratio = std::sqrt(static_cast<double>(result.full_particle_count) / count);
    // One target per scale, by turns: the friction scale brings the shift moment to the full
    // bed's (|mean ln ratio|), then the hardening scale the liquefied history (its RMS error).
    for (int pass = 0; pass < o.passes; ++pass) {
      c.scales.friction = minimise(
          [&](double f) {
            return std::abs(
                std::log(error_of(count, {c.scales.hardening, f}, false).shift_moment_ratio));
          },
          c.friction_tried);
      c.scales.hardening = minimise(
          [&](double h) {
            return error_of(count, {h, c.scales.friction}, false).liquefied_rms;
          },
          c.hardening_tried);
    }
    c.calibration_uncalibrated = error_of(count, {}, false);
    c.calibration_calibrated = error_of(count, c.scales, false);
    if (!o.verification_seeds.empty()) {
      c.verification_uncalibrated = error_of(count, {}, true);
      c.verification_calibrated = error_of(count, c.scales, true);
    }
    result.counts.push_back(c);
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::string coarse_graining_rule_yaml(const CoarseGrainingCalibration& c,
                                      const CoarseGrainingOptions& o,
                                      const std::string& command_line) {
  const auto seeds = [](const std::vector<std::uint64_t>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
    return s + "]";
  };
  const auto errors = [](const CoarseGrainingError& e) {
    return "{liquefied_rms: " + fmt(e.liquefied_rms, 4) + ", t50_error_s: " + fmt(e.t50_error, 4) +
           ", moment_sd_ratio: " + fmt(e.moment_sd_ratio, 3) +
           ", shift_moment_ratio: " + fmt(e.shift_moment_ratio, 3) + "}";
  };
  std::ostringstream y;
  y << "# Coarse-graining rule of the predictor's reduced bed (predictor.model.coarse_graining),\n"
       "# written by `holdwatch calibrate` (analysis/coarse_graining.hpp says how it is fitted):\n"
       "#   "
    << command_line
    << "\n"
       "# The hardening scale multiplies K_G^p, the friction scale both contact friction laws,\n"
       "# of a reduced bed whose disks are radius_ratio times the full bed's; a scene's reduced\n"
       "# bed takes them interpolated in ln(ratio). Fitted on one hold section (the reference's);\n"
       "# a hold of another shape uses them by its ratio (assumed). Moment ratios are geometric\n"
       "# means over the voyages.\n"
       "# Errors are against the full bed, the same roll driving both: calibration seeds were\n"
       "# fitted on, verification seeds only scored.\n";
  y << "reference: {scene: " << o.scene_file.substr(o.scene_file.find_last_of('/') + 1)
    << ", hold: " << o.hold << ", particle_count: " << c.full_particle_count
    << ", radius_m: " << fmt(c.full_radius, 4) << ", duration_s: " << fmt(o.duration, 4)
    << ", fills: " << o.fills << "}\n";
  y << "conditions: [";
  for (std::size_t i = 0; i < o.conditions.size(); ++i) {
    y << (i ? ", " : "") << o.conditions[i].label;
  }
  y << "]\ncalibration_seeds: " << seeds(o.calibration_seeds)
    << "\nverification_seeds: " << seeds(o.verification_seeds) << "\nlevels:\n";
  for (const CountCalibration& k : c.counts) {
    y << "  - radius_ratio: " << fmt(k.radius_ratio, 9)
      << "\n    particle_count: " << k.particle_count
      << "\n    hardening_scale: " << fmt(k.scales.hardening, 4)
      << "\n    friction_scale: " << fmt(k.scales.friction, 4)
      << "\n    calibration_uncalibrated: " << errors(k.calibration_uncalibrated)
      << "\n    calibration_calibrated: " << errors(k.calibration_calibrated);
    if (!o.verification_seeds.empty()) {
      y << "\n    verification_uncalibrated: " << errors(k.verification_uncalibrated)
        << "\n    verification_calibrated: " << errors(k.verification_calibrated);
    }
    y << "\n";
  }
  return y.str();
}

}  // namespace holdwatch::analysis
