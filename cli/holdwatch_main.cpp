// holdwatch: one executable with subcommands (the node executables are separate).
#include <cstring>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/error_report.hpp"
#include "cli/validation_reports.hpp"

namespace {

void usage(std::ostream& out) {
  out << "usage: holdwatch <command> [arguments]\n\n"
         "commands:\n"
         "  run <scene.yaml> [--out DIR] [--set key.path=value]...  run a scene, write\n"
         "        DIR/timeseries.csv, DIR/plot.png and DIR/snapshots/\n"
         "  validate <scene.yaml> [--set key.path=value]...         check a scene without running\n"
         "  report v1|v2|v3|v6 [--out DIR] [--duration S]           validation reports (CSV + plot)\n"
         "  bench error [--duration S] [--out DIR]                  error against run time, every fidelity level\n"
         "  bench forecast [--history S]                            nowcast and forecast speed on S1\n"
         "  bench stability [--quick]                               stiff and extreme cases: stable / refused / failed\n";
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
  if (command == "bench") return holdwatch::cli::bench_command(args);
  std::cerr << "holdwatch: unknown command '" << command << "'\n";
  usage(std::cerr);
  return 1;
}
