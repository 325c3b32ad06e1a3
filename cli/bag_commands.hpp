// Bag subcommands of the holdwatch executable (cli/bag_commands.cpp):
//   simulate <scene.yaml> [--record FILE] ...   a voyage; with --record, straight into a bag/log
//   replay <bag> --out DIR ...                 the predictor over a recording, deterministic
//   bench replay [--bag FILE | --scene S --duration S]   replay speed against real time
#pragma once

#include "cli/commands.hpp"

namespace holdwatch::cli {

int simulate_command(const Args& args);
int replay_command(const Args& args);
// `holdwatch bench replay ...` (args after "replay").
int bench_replay_command(const Args& args);

}  // namespace holdwatch::cli
