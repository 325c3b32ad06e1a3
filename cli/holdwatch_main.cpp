// holdwatch: one executable with subcommands (the node executables are separate).
#include <cstring>
#include <iostream>

#include "analysis/sweep.hpp"
#include "cli/bag_commands.hpp"
#include "cli/commands.hpp"
#include "cli/error_report.hpp"
#include "cli/soak.hpp"
#include "cli/validation_reports.hpp"

namespace {

void usage(std::ostream& out) {
  out << "usage: holdwatch <command> [arguments]\n\n"
         "commands:\n"
         "  run <scene.yaml> [--out DIR] [--set key.path=value]...  run a scene, write\n"
         "        DIR/timeseries.csv, DIR/plot.png and DIR/snapshots/\n"
         "  validate <scene.yaml> [--set key.path=value]...         check a scene without running\n"
         "  voyage [scene.yaml] [--out DIR] [--duration S] [--rate R] simulated voyage with the "
         "predictor\n"
         "        in-process: warnings as they come, then a report: DIR/truth.csv, nowcast.csv,\n"
         "        forecast.csv, warnings.csv and voyage.png (default scene S1)\n"
         "  report v1|v2|v3|v5|v6 [--out DIR] [--duration S]        validation reports (CSV + "
         "plot)\n"
         "  report v4 [--out DIR] [--jobs N] [--duration S] [--quick] V4's times to 50 % / 100 % "
         "liquefied over\n"
         "        S0 0.5-0.8 x roll 0.2-0.4 rad x 0.5-1.5 Hz (36 runs, N threads): "
         "DIR/v4/v4_sensitivity.csv\n"
         "        and .png; --quick: 2 cases\n"
         "  report s1 [--out DIR] [--jobs N]                        predictor acceptance on the "
         "simulator's\n"
         "        truth: `sweep run launch_configs/matrices/s1.yaml` (calm/dry, wet hold 3, heel;\n"
         "        calibration seeds 1-3 beside drawn verification seeds) into DIR (default "
         "reports/s1)\n"
         "  sweep run|slurm|task|report|resume|list ...             a voyage matrix locally or as "
         "a Slurm\n"
         "        job array, scored on held-out seeds (holdwatch sweep --help; docs/sweep.md)\n"
         "  calibrate [--counts 32,64] [--out FILE] [--help]          fit the predictor's coarse "
         "graining\n"
         "        (hardening scale per particle count) against the full bed on calibration sea "
         "seeds,\n"
         "        scored on drawn verification seeds (launch_configs/coarse_graining.yaml)\n"
         "  bench error [--duration S] [--out DIR]                  error against run time, every "
         "fidelity level\n"
         "  bench forecast [--history S]                            nowcast and forecast speed on "
         "S1\n"
         "  bench budget [--members M] [--duration S]               the whole predictor on S1 "
         "(100 Hz IMU, forecasts), one model and an ensemble of M, as a share of 2 cores\n"
         "  bench stability [--quick]                               stiff and extreme cases: "
         "stable / refused / failed\n"
         "  bench replay [--bag FILE | --scene S --duration S]      replay speed against real time "
         "(default 1 h of T1)\n"
         "  bench soak [--hours H] [--scene FILE] [--sample-minutes M] [--set k=v]...\n"
         "        a long voyage as fast as possible (default 24 h of T1): resident memory and\n"
         "        bookkeeping over time, warnings at the end, drift checks (exit 4 if one fails)\n"
         "  simulate <scene.yaml> [--record FILE] [--duration S] [--real-time | --rate R] [--set "
         "k=v]...\n"
         "        a voyage (simulator + predictor in-process, warnings printed); with --record "
         "the\n"
         "        simulator's topics and the scene go straight into a bag (.bag) or LCM log "
         "(.lcmlog);\n"
         "        the same scene records to the same bytes (--keep-wall-times: keep the wall "
         "times)\n"
         "  replay <bag|lcmlog> --out DIR [--scene FILE] [--set k=v]... [--rate R] [--topic-map "
         "FROM=TO]...\n"
         "        the predictor over a recording, deterministic: DIR/predictor.bag, replay.csv,\n"
         "        warnings.csv, report.txt, truth.csv, nowcast.csv, forecast.csv, replay.png\n"
         "  voyage and replay run the bridge in-process with --bridge ADDR:PORT (IEC 61162-450\n"
         "        datagrams there) [--bridge-listen [ADDR:]PORT (ACN/HRM in)] [--bridge-alr]\n"
         "        [--bridge-signalk HOST:PORT] [--bridge-alc-period S] [--bridge-hbt-period S]\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 1 : 0;
  }
  const std::string command = argv[1];
  const holdwatch::cli::Args args(argv + 2, argv + argc);
  if (command == "run") return holdwatch::cli::run_command(args);
  if (command == "validate") return holdwatch::cli::validate_command(args);
  if (command == "report") return holdwatch::cli::report_command(args);
  if (command == "sweep") return holdwatch::analysis::sweep_command(args);
  if (command == "simulate") return holdwatch::cli::simulate_command(args);
  if (command == "replay") return holdwatch::cli::replay_command(args);
  if (command == "bench" && !args.empty() && args[0] == "replay")
    return holdwatch::cli::bench_replay_command(holdwatch::cli::Args(args.begin() + 1, args.end()));
  if (command == "bench" && !args.empty() && args[0] == "soak") {
    return holdwatch::cli::bench_soak_command(holdwatch::cli::Args(args.begin() + 1, args.end()));
  }
  if (command == "bench") return holdwatch::cli::bench_command(args);
  if (command == "voyage") return holdwatch::cli::voyage_command(args);
  if (command == "calibrate") return holdwatch::cli::calibrate_command(args);
  std::cerr << "holdwatch: unknown command '" << command << "'\n";
  usage(std::cerr);
  return 1;
}
