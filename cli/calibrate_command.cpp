// `holdwatch calibrate`: fits the predictor's coarse graining against the simulator's full bed
// (analysis/coarse_graining.hpp) and writes the rule scenes name in
// `predictor.model.coarse_graining`.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <stdexcept>

#include "analysis/coarse_graining.hpp"
#include "cli/commands.hpp"
#include "sim_core/common/random.hpp"

namespace holdwatch::cli {
namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw std::invalid_argument("empty item in the list '" + text + "'");
    out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// Verification sea seeds drawn from [100000, 2^31) with their own seed, as voyage matrices do.
std::vector<std::uint64_t> draw_seeds(int count, std::uint64_t draw_seed) {
  Random rng(draw_seed);
  std::vector<std::uint64_t> out;
  std::set<std::uint64_t> seen;
  while (static_cast<int>(out.size()) < count) {
    const auto v = static_cast<std::uint64_t>(std::floor(rng.uniform(100000.0, 2147483648.0)));
    if (seen.insert(v).second) out.push_back(v);
  }
  return out;
}

void print_error(const char* label, const analysis::CoarseGrainingError& e) {
  std::printf(
      "    %-26s liquefied RMS %.4f  |t50 error| %6.1f s  moment sd ratio %.2f  "
      "shift moment ratio %.2f\n",
      label, e.liquefied_rms, e.t50_error, e.moment_sd_ratio, e.shift_moment_ratio);
}

}  // namespace

int calibrate_command(const Args& args) {
  const std::string usage =
      "usage: holdwatch calibrate [--scene FILE] [--hold K] [--counts 32,64] [--duration S]\n"
      "         [--fills N] [--calibration-seeds 1,2] [--verification-draw N] [--draw-seed S]\n"
      "         [--passes N] [--threads N] [--out FILE]\n"
      "  fits the predictor's friction and hardening scales per particle count against the full\n"
      "  bed on the calibration sea seeds (Hs 1.5 / 5 / 7 m, Tp 8 / 11 / 12.5 s, S1's wet hold "
      "3),\n"
      "  scores them on the drawn verification seeds and writes the rule (default\n"
      "  reports/calibrate/coarse_graining.yaml; the shipped one is\n"
      "  launch_configs/coarse_graining.yaml)\n"
      "  example: holdwatch calibrate --out launch_configs/coarse_graining.yaml";
  try {
    analysis::CoarseGrainingOptions o;
    o.scene_file =
        std::string(HOLDWATCH_SOURCE_DIR) + "/launch_configs/scenes/s1_supramax_liquefaction.yaml";
    o.calibration_seeds = {1, 2};
    // The gate's sea states (launch_configs/matrices/gate.yaml), hold 3 loaded as in the scene.
    o.conditions = {
        {"hs1.5", {{"waves.significant_height_m", "1.5"}, {"waves.peak_period_s", "8.0"}}},
        {"hs5", {{"waves.significant_height_m", "5.0"}, {"waves.peak_period_s", "11.0"}}},
        {"hs7", {{"waves.significant_height_m", "7.0"}, {"waves.peak_period_s", "12.5"}}}};
    int verification_draw = 2;
    std::uint64_t draw_seed = 532569517;
    std::string out = "reports/calibrate/coarse_graining.yaml";
    std::string command_line = "holdwatch calibrate";
    for (const std::string& a : args) command_line += " " + a;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      const auto value = [&]() -> const std::string& {
        if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
        return args[++i];
      };
      if (a == "--help" || a == "-h") {
        std::cout << usage << "\n";
        return 0;
      } else if (a == "--scene") {
        o.scene_file = value();
      } else if (a == "--hold") {
        o.hold = std::stoi(value());
      } else if (a == "--counts") {
        o.particle_counts.clear();
        for (const std::string& c : split_list(value())) o.particle_counts.push_back(std::stoi(c));
      } else if (a == "--duration") {
        o.duration = std::stod(value());
      } else if (a == "--fills") {
        o.fills = std::stoi(value());
      } else if (a == "--calibration-seeds") {
        o.calibration_seeds.clear();
        for (const std::string& c : split_list(value()))
          o.calibration_seeds.push_back(std::stoull(c));
      } else if (a == "--verification-draw") {
        verification_draw = std::stoi(value());
      } else if (a == "--draw-seed") {
        draw_seed = std::stoull(value());
      } else if (a == "--passes") {
        o.passes = std::stoi(value());
      } else if (a == "--threads") {
        o.threads = std::stoi(value());
      } else if (a == "--out") {
        out = value();
      } else {
        throw std::invalid_argument("unknown option " + a + "\n" + usage);
      }
    }
    if (!(o.duration > 0) || o.fills < 1 || o.threads < 1 || verification_draw < 0) {
      throw std::invalid_argument("--duration must be positive, --fills and --threads at least 1");
    }
    o.verification_seeds = draw_seeds(verification_draw, draw_seed);
    command_line += "  (verification seeds drawn with seed " + std::to_string(draw_seed) + ")";
    const analysis::CoarseGrainingCalibration c = analysis::calibrate_coarse_graining(o);
    std::printf("%s of %s: full bed %d disks (r %.3f m)\n", c.hold_name.c_str(),
                o.scene_file.c_str(), c.full_particle_count, c.full_radius);
    for (const analysis::CountCalibration& k : c.counts) {
      std::printf("  %d disks (radius ratio %.3f): hardening scale %.3g, friction scale %.3g\n",
                  k.particle_count, k.radius_ratio, k.scales.hardening, k.scales.friction);
      std::printf("    friction tried (scale:|ln shift ratio|)");
      for (const auto& [x, l] : k.friction_tried) std::printf(" %.3g:%.3f", x, l);
      std::printf("\n    hardening tried (scale:liquefied RMS)");
      for (const auto& [x, l] : k.hardening_tried) std::printf(" %.3g:%.4f", x, l);
      std::printf("\n");
      print_error("calibration, scales 1", k.calibration_uncalibrated);
      print_error("calibration, calibrated", k.calibration_calibrated);
      if (!o.verification_seeds.empty()) {
        print_error("verification, scales 1", k.verification_uncalibrated);
        print_error("verification, calibrated", k.verification_calibrated);
      }
    }
    namespace fs = std::filesystem;
    if (fs::path(out).has_parent_path()) fs::create_directories(fs::path(out).parent_path());
    std::ofstream f(out);
    if (!f) throw std::runtime_error("cannot write " + out);
    f << analysis::coarse_graining_rule_yaml(c, o, command_line);
    std::printf("wrote %s (%.0f s wall)\n", out.c_str(), c.wall_seconds);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "holdwatch calibrate: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace holdwatch::cli
