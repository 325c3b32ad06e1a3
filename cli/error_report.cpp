#include "cli/error_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "analysis/coarse_graining.hpp"
#include "cli/plot.hpp"
#include "cli/stability_sweep.hpp"
#include "nodes/member_threads.hpp"
#include "scene/scene.hpp"
#include "sim_core/common/constants.hpp"
#include "sim_core/hull/roll_model.hpp"
#include "sim_core/predictor/predictor.hpp"
#include "sim_core/stability/heeling_arm.hpp"
#include "sim_core/waves/roll_excitation.hpp"

namespace holdwatch::cli {
namespace {

// Sample k (k >= 1) of a roll record as the IMU would give it: the roll, its rate by backward
// difference and the specific force of a ship that only rolls.
predictor::ImuInput imu_sample(const analysis::RollRecord& roll, std::size_t k) {
  predictor::ImuInput in;
  in.stamp = roll.time[k];
  in.frame_id = "imu_link";
  in.roll = roll.roll[k];
  in.roll_rate = (roll.roll[k] - roll.roll[k - 1]) / (roll.time[k] - roll.time[k - 1]);
  in.accel_y = kGravity * std::sin(in.roll);
  in.accel_z = kGravity * std::cos(in.roll);
  return in;
}

double crossing_time(const std::vector<double>& v, double step, double level) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (v[k] >= level) return static_cast<double>(k) * step;
  }
  return -1;
}

}  // namespace

std::vector<FidelityLevel> standard_ladder(const std::string& coarse_graining_rule) {
  std::vector<FidelityLevel> ladder{
      {"reference_512", 512, 0.0, 1, 3, false, {}},
      {"full_256", 256, 0.0, 1, 3, false, {}},
      {"reduced_128", 128, 0.7, 5, 3, false, {}},
      {"reduced_64_auto_dt", 64, 0.0, 5, 3, false, {}},
      {"reduced_64", 64, 0.7, 5, 3, true, {}},
      {"reduced_64_interval_20", 64, 0.7, 20, 3, false, {}},
      {"reduced_32", 32, 0.7, 5, 3, false, {}},
      {"reduced_16", 16, 0.7, 5, 3, false, {}},
      {"reduced_64_one_seed", 64, 0.7, 5, 1, false, {}},
  };
  if (coarse_graining_rule.empty()) return ladder;
  // The calibrated levels beside the uncalibrated ones: the rule's scales at each level's ratio
  // to the simulator's 256 disks (the rule is fitted against them).
  for (const int count : {64, 32}) {
    const std::optional<scene::CoarseGrainingScales> scales =
        scene::coarse_graining_scales(coarse_graining_rule, std::sqrt(256.0 / count));
    if (!scales) continue;
    ladder.push_back(
        {"reduced_" + std::to_string(count) + "_calibrated", count, 0.7, 5, 3, false, *scales});
  }
  return ladder;
}

std::vector<FidelityResult> error_report(const ErrorReportOptions& o) {
  const scene::Scene s = scene::load_scene(o.scenes_dir + "/s1_supramax_liquefaction.yaml");
  const analysis::RollRecord roll = analysis::rigid_cargo_roll(s, o.duration);
  const coupled::HoldDef& hold = s.hull->holds[2];
  const dem::CargoSceneDef& base = hold.cargo;
  const double length = hold.length * hold.count;
  const double displacement = s.hull->ship.coefficients.displacement;
  const std::vector<FidelityLevel> levels =
      o.levels.empty() ? standard_ladder(o.coarse_graining_rule) : o.levels;
  const int samples = static_cast<int>(std::floor(o.duration / o.output_step)) + 1;

  std::vector<FidelityResult> results;
  for (const FidelityLevel& level : levels) {
    FidelityResult r;
    r.level = level;
    dem::CargoSceneDef bed = base;
    const double scale = std::sqrt(static_cast<double>(base.particles.count) / level.particles);
    bed.particles.count = level.particles;
    bed.particles.radius_min *= scale;
    bed.particles.radius_max *= scale;
    const dem::TimeStepLimits lim =
        dem::time_step_limits(bed.contact, bed.particles, bed.thickness, bed.time.auto_dt_fraction);
    bed.time.dt = level.dt_of_limit > 0 ? level.dt_of_limit * lim.stable_limit : lim.automatic;
    liquefaction::CargoLiquefactionDef liq = *s.liquefaction;
    liq.update_interval_steps = level.liquefaction_interval;
    liq.ubcsand.k_g_p *= level.scales.hardening;
    liq.contact_friction_scale = level.scales.friction;
    const analysis::BedRun run =
        analysis::run_bed(bed, liq, roll, o.duration, o.output_step, level.seeds, length);
    r.mean_liquefied = run.liquefied;
    r.wall_seconds = run.wall_seconds;
    r.dt = run.dt;
    r.moment_mean = run.moment_mean;
    r.moment_rms = run.moment_rms;
    const stability::HeelingArm arm = stability::HeelingArm::from_cargo_shift(
                                          run.mass, run.cog_shift_y, run.cog_shift_z, displacement)
                                          .toward_positive();
    r.heel = stability::static_heel_angle(s.hull->ship.gz, arm).angle;
    r.real_time_factor = o.duration / std::max(r.wall_seconds, 1e-9);
    r.t50 = crossing_time(r.mean_liquefied, o.output_step, 0.5);
    r.t90 = crossing_time(r.mean_liquefied, o.output_step, 0.9);
    results.push_back(r);
  }
  const FidelityResult& ref = results.front();
  const auto time_error = [&](double t, double t_ref) {
    if (t < 0 && t_ref < 0) return 0.0;
    if (t < 0 || t_ref < 0) return o.duration;
    return std::abs(t - t_ref);
  };
  for (FidelityResult& r : results) {
    double e2 = 0;
    for (int k = 0; k < samples; ++k) {
      const double d = r.mean_liquefied[static_cast<std::size_t>(k)] -
                       ref.mean_liquefied[static_cast<std::size_t>(k)];
      e2 += d * d;
    }
    r.liquefied_rms_error = std::sqrt(e2 / samples);
    r.t50_error = time_error(r.t50, ref.t50);
    r.t90_error = time_error(r.t90, ref.t90);
    r.moment_mean_error =
        std::abs(r.moment_mean - ref.moment_mean) / std::max(std::abs(ref.moment_rms), 1e-30);
    r.moment_rms_error =
        std::abs(r.moment_rms - ref.moment_rms) / std::max(std::abs(ref.moment_rms), 1e-30);
    r.heel_error = std::abs(r.heel - ref.heel);
    // One figure for the front: liquefied-fraction RMS error plus the t50 error as a share of
    // the run and the relative moment errors, equally weighted.
    r.combined_error = r.liquefied_rms_error + r.t50_error / o.duration +
                       0.5 * (r.moment_mean_error + r.moment_rms_error);
  }
  mark_pareto(results);
  return results;
}

void mark_pareto(std::vector<FidelityResult>& results) {
  for (std::size_t i = 0; i < results.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < results.size() && !dominated; ++j) {
      if (i == j) continue;
      const bool no_worse = results[j].wall_seconds <= results[i].wall_seconds &&
                            results[j].combined_error <= results[i].combined_error;
      const bool better = results[j].wall_seconds < results[i].wall_seconds ||
                          results[j].combined_error < results[i].combined_error;
      dominated = no_worse && better;
    }
    results[i].pareto = !dominated;
  }
}

namespace {

int error_command(const std::vector<std::string>& args) {
  ErrorReportOptions o;
  o.scenes_dir = std::string(HOLDWATCH_SOURCE_DIR) + "/launch_configs/scenes";
  o.coarse_graining_rule =
      std::string(HOLDWATCH_SOURCE_DIR) + "/launch_configs/coarse_graining.yaml";
  std::string out = "reports/error";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--duration" && i + 1 < args.size())
      o.duration = std::stod(args[++i]);
    else if (args[i] == "--out" && i + 1 < args.size())
      out = args[++i];
    else
      throw std::invalid_argument("unknown option " + args[i]);
  }
  const std::vector<FidelityResult> rs = error_report(o);
  namespace fs = std::filesystem;
  fs::create_directories(out);
  const std::string csv = (fs::path(out) / "error_vs_runtime.csv").string();
  std::ofstream f(csv);
  f << "level,particles,dt_s,liquefaction_interval,seeds,wall_s,real_time_factor,liquefied_rms_"
       "error,"
       "t50_s,t50_error_s,t90_s,t90_error_s,moment_mean_nm,moment_mean_error,moment_rms_nm,moment_"
       "rms_error,"
       "heel_rad,heel_error_rad,combined_error,pareto,default\n";
  std::printf("%-24s %6s %9s %4s %5s %9s %8s %8s %8s %8s %9s %9s %9s %7s\n", "level", "disks",
              "dt_s", "k", "seeds", "wall_s", "rt_x", "liq_rms", "t50_s", "dt50_s", "dM_mean",
              "dM_rms", "heel_deg", "pareto");
  for (const FidelityResult& r : rs) {
    std::printf("%-24s %6d %9.3g %4d %5d %9.3f %8.1f %8.4f %8.1f %8.1f %9.3f %9.3f %9.3f %7s%s\n",
                r.level.name.c_str(), r.level.particles, r.dt, r.level.liquefaction_interval,
                r.level.seeds, r.wall_seconds, r.real_time_factor, r.liquefied_rms_error, r.t50,
                r.t50_error, r.moment_mean_error, r.moment_rms_error, r.heel * 180 / kPi,
                r.pareto ? "yes" : "", r.level.is_default ? "  (default)" : "");
    f << r.level.name << "," << r.level.particles << "," << r.dt << ","
      << r.level.liquefaction_interval << "," << r.level.seeds << "," << r.wall_seconds << ","
      << r.real_time_factor << "," << r.liquefied_rms_error << "," << r.t50 << "," << r.t50_error
      << "," << r.t90 << "," << r.t90_error << "," << r.moment_mean << "," << r.moment_mean_error
      << "," << r.moment_rms << "," << r.moment_rms_error << "," << r.heel << "," << r.heel_error
      << "," << r.combined_error << "," << (r.pareto ? 1 : 0) << "," << (r.level.is_default ? 1 : 0)
      << "\n";
  }
  f.close();
  // Log-log plot of error against wall time with the front and the default marked.
  const std::string gp = (fs::path(out) / "error_vs_runtime.gp").string();
  std::ofstream g(gp);
  g << "set datafile separator ','\nset terminal png size 1000,650\nset output '"
    << (fs::path(out) / "error_vs_runtime.png").string()
    << "'\nset termoption noenhanced\nset logscale xy\nset grid\nset xlabel 'wall time per run "
       "[s]'\n"
       "set ylabel 'combined error vs reference [-] (reference drawn at 1e-4)'\nset title 'Error "
       "against run time, S1 hold 3 (reference: "
    << rs.front().level.name
    << ")'\nset key top right\n"
       "plot '"
    << csv
    << "' every ::1 using 6:($19>0?$19:1e-4) with points pt 7 ps 1.5 title 'levels', "
       "'' every ::1 using 6:($20==1?($19>0?$19:1e-4):1/0) smooth unique with linespoints pt 6 ps "
       "2.5 lw 2 title 'Pareto front', "
       "'' every ::1 using 6:($21==1?($19>0?$19:1e-4):1/0) with points pt 3 ps 3 lw 2 title "
       "'predictor default', "
       "'' every ::1 using 6:($19>0?$19:1e-4):1 with labels offset 1,1 font ',8' notitle\n";
  g.close();
  run_gnuplot(gp);
  std::printf("wrote %s and error_vs_runtime.png\n", csv.c_str());
  return 0;
}

// One forecast member of the default predictor model on S1, its real-time factor, and an
// 8-member 120 s forecast on the machine's cores.
int forecast_command(const std::vector<std::string>& args) {
  const std::string file =
      std::string(HOLDWATCH_SOURCE_DIR) + "/launch_configs/scenes/s1_supramax_liquefaction.yaml";
  double history = 120;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--history" && i + 1 < args.size())
      history = std::stod(args[++i]);
    else
      throw std::invalid_argument("unknown option " + args[i]);
  }
  const scene::Scene s = scene::load_scene(file);
  predictor::Predictor p(*s.predictor);
  // Feed the ship's roll (hull model, rigid cargo) at 50 Hz as IMU samples.
  const analysis::RollRecord roll = analysis::rigid_cargo_roll(s, history);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  long fed = 0;
  for (std::size_t k = 1; k < roll.time.size(); ++k) {
    const predictor::ImuInput in = imu_sample(roll, k);
    p.on_imu(in, in.stamp);
    p.advance();
    ++fed;
  }
  const double nowcast_wall = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf(
      "nowcast: %ld IMU samples (%.0f s at 50 Hz), %.3f s wall: %.2f %% of a core at 50 Hz, "
      "%.2f %% at 100 Hz (the model steps are the same, the per-sample work doubles at most)\n",
      fed, history, nowcast_wall, 100 * nowcast_wall / history, 200 * nowcast_wall / history);
  const predictor::RollModelEstimate e = p.roll_identifier().estimate();
  std::printf("roll model: valid %d, w_n %.3f rad/s (ship %.3f), zeta %.3f\n", e.valid ? 1 : 0,
              e.natural_frequency, 2 * kPi / s.hull->roll_period, e.damping_ratio);
  const auto f1 = Clock::now();
  const std::clock_t c1 = std::clock();
  const predictor::MemberExecutor executor = nodes::member_threads(s.predictor->forecast.threads);
  const predictor::ForecastResult r1 = p.forecast(1, executor);  // one member, one thread
  const double one_wall = std::chrono::duration<double>(Clock::now() - f1).count();
  const double one_cpu = static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
  const auto f8 = Clock::now();
  const std::clock_t c8 = std::clock();
  const predictor::ForecastResult r8 = p.forecast(8, executor);
  const double eight_wall = std::chrono::duration<double>(Clock::now() - f8).count();
  const double eight_cpu = static_cast<double>(std::clock() - c8) / CLOCKS_PER_SEC;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::printf(
      "forecast: 1 member over %.0f s in %.3f s wall, %.3f s CPU: %.0fx real time on one core by "
      "CPU time "
      "(%.0fx by wall time; target >= 250x)\n",
      r1.horizon, one_wall, one_cpu, r1.horizon / one_cpu, r1.horizon / one_wall);
  std::printf(
      "forecast: %d members over %.0f s on %d threads (%u cores) in %.3f s wall (target <= 2 s), "
      "%.3f s CPU "
      "(%.3f s a core when both are free)\n",
      r8.members, r8.horizon, s.predictor->forecast.threads, cores, eight_wall, eight_cpu,
      eight_cpu /
          std::max(1, std::min<int>(s.predictor->forecast.threads, static_cast<int>(cores))));
  for (const predictor::ThresholdCrossing& c : r8.crossings) {
    std::printf("  P(%s) = %.2f, time p50 %.0f s\n", c.name.c_str(), c.probability, c.time.p50);
  }
  return 0;
}

// The whole predictor on S1 (two monitored holds, 100 Hz IMU, two transducers a hold at 2 Hz,
// alerts every second, forecasts when due) as a share of this machine's two cores, the
// single-model predictor and the ensemble side by side in one run (performance.md's budget).
int budget_command(const std::vector<std::string>& args) {
  int members = 8;
  double duration = 300;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--members" && i + 1 < args.size())
      members = std::stoi(args[++i]);
    else if (args[i] == "--duration" && i + 1 < args.size())
      duration = std::stod(args[++i]);
    else
      throw std::invalid_argument("unknown option " + args[i]);
  }
  if (members < 1 || !(duration > 0)) {
    throw std::invalid_argument("--members must be at least 1 and --duration positive");
  }
  const std::string file =
      std::string(HOLDWATCH_SOURCE_DIR) + "/launch_configs/scenes/s1_supramax_liquefaction.yaml";
  const scene::Scene s = scene::load_scene(file);
  const analysis::RollRecord roll = analysis::rigid_cargo_roll(s, duration, 0.01);
  std::printf(
      "S1: %zu monitored holds, %.0f s, IMU 100 Hz, readings 2 Hz, forecasts of %d members "
      "every %.0f s on %d threads\n",
      s.predictor->holds.size(), duration, s.predictor->forecast.members,
      s.predictor->forecast.period, s.predictor->forecast.threads);
  std::printf("%8s %12s %12s %10s %14s\n", "members", "build_cpu_s", "run_cpu_s", "forecasts",
              "share_2_cores");
  for (const int m : {1, members}) {
    predictor::PredictorDef def = *s.predictor;
    def.ensemble.members = m;
    const std::clock_t c0 = std::clock();
    predictor::Predictor p(def);
    const std::clock_t c1 = std::clock();
    const predictor::MemberExecutor executor = nodes::member_threads(def.forecast.threads);
    int forecasts = 0;
    double next_reading = 0.5, next_assessment = 1;
    for (std::size_t k = 1; k < roll.time.size() && roll.time[k] <= duration; ++k) {
      const double t = roll.time[k];
      const predictor::ImuInput in = imu_sample(roll, k);
      p.on_imu(in, t);
      p.advance();
      if (t >= next_reading) {
        // A steady 2 kPa suction at every transducer: a reading's work does not depend on it.
        for (const predictor::MonitoredHoldDef& h : def.holds) {
          for (const predictor::SensorPlacement& sp : h.sensors) {
            p.on_pressure(h.hold, sp.index, t, kAtmosphericPressure - 2000, t);
          }
        }
        next_reading += 0.5;
      }
      if (t >= next_assessment) {
        p.assess(t);
        next_assessment += 1;
      }
      if (p.forecast_due(t)) {
        p.take_forecast(p.forecast(0, executor));
        ++forecasts;
      }
    }
    const double build = static_cast<double>(c1 - c0) / CLOCKS_PER_SEC;
    const double run = static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
    std::printf("%8d %12.2f %12.2f %10d %13.1f%%\n", m, build, run, forecasts,
                100 * run / duration / 2);
  }
  std::printf("target: the ensemble's run within 50%% of the 2 cores (the build is once)\n");
  return 0;
}

int stability_command(const std::vector<std::string>& args) {
  const bool quick = !args.empty() && args[0] == "--quick";
  const std::vector<SweepRow> rows = stability_sweep(quick);
  int failed = 0;
  std::printf("%-18s %-46s %-8s %7s  %s\n", "component", "case", "outcome", "wall_s", "detail");
  for (const SweepRow& r : rows) {
    std::printf("%-18s %-46s %-8s %7.2f  %s\n", r.component.c_str(), r.case_name.c_str(),
                r.outcome.c_str(), r.seconds, r.detail.c_str());
    failed += r.outcome == "failed";
  }
  std::printf("%zu cases: %d failed\n", rows.size(), failed);
  return failed ? 2 : 0;
}

}  // namespace

int bench_command(const std::vector<std::string>& args) {
  try {
    if (args.empty())
      throw std::invalid_argument("usage: holdwatch bench error|forecast|stability [options]");
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "error") return error_command(rest);
    if (args[0] == "forecast") return forecast_command(rest);
    if (args[0] == "stability") return stability_command(rest);
    if (args[0] == "budget") return budget_command(rest);
    throw std::invalid_argument("unknown benchmark '" + args[0] +
                                "' (error, forecast, stability, budget)");
  } catch (const std::exception& e) {
    std::cerr << "holdwatch bench: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace holdwatch::cli
