// `holdwatch voyage`: the README's main job. The simulator and the predictor run on one
// in-process bus over a ship scene (S1 by default); each warning is printed as it is published;
// afterwards a short report: truth against nowcast against forecast, the warnings on the
// timeline, the lead time of the first warning, and a quick error-against-run-time table.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>

#include "analysis/voyage_picture.hpp"
#include "cli/commands.hpp"
#include "cli/error_report.hpp"
#include "nodes/bridge/bridge_options.hpp"
#include "nodes/voyage.hpp"
#include "scene/scene.hpp"
#include "sim_core/predictor/alert_codes.hpp"

namespace holdwatch::cli {
namespace {

namespace fs = std::filesystem;
using nodes::msg::toSeconds;

// The run's CSV files and voyage.png (analysis/voyage_picture.hpp: the layout replay and the
// sweep write too).
void write_report(const fs::path& dir, const nodes::VoyageResult& r, const scene::Scene& s) {
  std::vector<int> monitored;
  if (s.predictor) {
    for (const auto& h : s.predictor->holds) monitored.push_back(h.hold);
  }
  for (const auto& [name, text] :
       analysis::picture_csvs({monitored, r.states, r.forecasts, r.warnings, r.truth, 0})) {
    std::ofstream f(dir / name);
    f << text;
    if (!f) throw std::runtime_error((dir / name).string() + ": cannot write");
  }
  std::string log;
  if (!analysis::draw_pictures({dir.string()}, "voyage.png", s.name, &log)) {
    std::cerr << "warning: voyage.png could not be drawn (the CSV files are complete): " << log;
  }
}

}  // namespace

int voyage_command(const Args& all_args) {
  try {
    std::string file =
        std::string(HOLDWATCH_SOURCE_DIR) + "/launch_configs/scenes/s1_supramax_liquefaction.yaml";
    std::string out = "out/voyage";
    double duration = 0;
    bool error_table = true;
    std::vector<scene::Override> overrides;
    double rate = 0;
    bridge::BridgeOptions bridge_options;
    const Args args = bridge::take_bridge_options(all_args, &bridge_options);
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--out" && i + 1 < args.size())
        out = args[++i];
      else if (args[i] == "--rate" && i + 1 < args.size())
        rate = std::stod(args[++i]);
      else if (args[i] == "--duration" && i + 1 < args.size())
        duration = std::stod(args[++i]);
      else if (args[i] == "--set" && i + 1 < args.size())
        overrides.push_back(scene::parse_override(args[++i]));
      else if (args[i] == "--no-error-table")
        error_table = false;
      else if (!args[i].empty() && args[i][0] != '-')
        file = args[i];
      else
        throw std::invalid_argument("unknown option " + args[i]);
    }
    const scene::Scene s = scene::load_scene(file, overrides);
    const fs::path dir(out);
    fs::create_directories(dir);
    nodes::VoyageConfig config;
    config.duration_s = duration;
    if (rate < 0 || !std::isfinite(rate)) throw std::invalid_argument("--rate must be > 0");
    config.real_time = rate > 0;
    config.rate = rate > 0 ? rate : 1.0;
    // The bridge on the voyage's bus: sentences to --bridge, commands from --bridge-listen.
    std::shared_ptr<bridge::InProcessBridge> bridge;
    if (bridge_options.enabled) {
      if (s.predictor) {
        for (const auto& h : s.predictor->holds) bridge_options.config.holds.push_back(h.hold);
      }
      bridge = std::make_shared<bridge::InProcessBridge>(bridge_options.config);
      config.attach = [bridge](const std::shared_ptr<nodes::transport::InProcessBus>& bus) {
        return bridge->attach(bus);
      };
      const auto& d = bridge_options.config.destination;
      std::printf("holdwatch voyage: bridge in-process, IEC 61162-450 datagrams to %s:%d\n",
                  d.address.c_str(), d.port);
    }
    std::printf("holdwatch voyage: %s, %.0f s simulated, predictor in-process\n", s.name.c_str(),
                duration > 0 ? duration : s.cargo->time.duration);
    // The predictor republishes active alerts cyclically; print each alert revision once.
    std::map<std::pair<int, int>, int> printed;
    const nodes::VoyageResult r =
        nodes::run_voyage(s, config, [&printed](const nodes::msg::StabilityWarning& w) {
          const auto key = std::make_pair(w.alert_id, w.instance);
          const auto it = printed.find(key);
          if (it != printed.end() && it->second == w.revision) return;
          printed[key] = w.revision;
          std::printf("  %s\n", nodes::describe(w).c_str());
          std::fflush(stdout);
        });
    write_report(dir, r, s);
    if (bridge && bridge->app())
      std::printf("bridge: %s\n", bridge::summary(bridge->app()->stats()).c_str());
    // Lead time: first warning or alarm of each monitored hold against the truth crossing 50 %.
    std::printf("voyage: %.0f s simulated in %.1f s wall (%.1fx real time)%s\n", r.duration_s,
                r.wall_seconds, r.duration_s / std::max(r.wall_seconds, 1e-9),
                r.capsized ? ", the ship CAPSIZED" : "");
    std::map<int, double> truth50;
    for (const auto& t : r.truth) {
      for (std::size_t k = 0; k < t.holds.size(); ++k) {
        const int hold = static_cast<int>(k) + 1;
        if (!truth50.count(hold) && t.holds[k].liquefied_fraction >= 0.5)
          truth50[hold] = toSeconds(t.header.stamp_ns);
      }
    }
    std::map<int, double> first_warning;
    for (const auto& w : r.warnings) {
      const bool liquefaction = predictor::is_hold_alert(w.alert_id);
      if (liquefaction && w.priority != nodes::msg::AlertPriority::kCaution &&
          w.state != nodes::msg::AlertState::kNormal && !first_warning.count(w.instance)) {
        first_warning[w.instance] = toSeconds(w.header.stamp_ns);
      }
    }
    for (const auto& [hold, t] : truth50) {
      if (first_warning.count(hold)) {
        std::printf(
            "hold %d: truth 50 %% liquefied at %.1f s; first liquefaction warning at %.1f s: lead "
            "time %+.1f s\n",
            hold, t, first_warning[hold], t - first_warning[hold]);
      } else {
        std::printf("hold %d: truth 50 %% liquefied at %.1f s; no liquefaction warning\n", hold, t);
      }
    }
    std::printf("report: %s/voyage.png, truth.csv, nowcast.csv, forecast.csv, warnings.csv\n",
                out.c_str());
    if (error_table) {
      ErrorReportOptions o;
      o.scenes_dir = std::string(HOLDWATCH_SOURCE_DIR) + "/launch_configs/scenes";
      o.duration = 90;
      o.levels = {{"full_256", 256, 0.0, 1, 1, false, {}},
                  {"reduced_64 (default)", 64, 0.7, 5, 1, true, {}},
                  {"reduced_32", 32, 0.7, 5, 1, false, {}}};
      std::printf(
          "error against run time (quick: 90 s of S1 hold 3, one seed; `holdwatch bench error` for "
          "the full ladder):\n");
      std::printf("  %-22s %6s %8s %8s %10s %10s\n", "level", "disks", "wall_s", "rt_x", "liq_rms",
                  "t50_err_s");
      for (const FidelityResult& fr : error_report(o)) {
        std::printf("  %-22s %6d %8.2f %8.1f %10.4f %10.1f\n", fr.level.name.c_str(),
                    fr.level.particles, fr.wall_seconds, fr.real_time_factor,
                    fr.liquefied_rms_error, fr.t50_error);
      }
    }
    return r.capsized ? 3 : 0;
  } catch (const std::exception& e) {
    std::cerr << "holdwatch voyage: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace holdwatch::cli
