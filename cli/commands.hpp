// Subcommands of the holdwatch executable. Each takes the arguments after its name and returns
// the process exit status; errors are printed to stderr with their reason.
#pragma once

#include <string>
#include <vector>

namespace holdwatch::cli {

using Args = std::vector<std::string>;

int run_command(const Args& args);
int validate_command(const Args& args);
int voyage_command(const Args& args);
int calibrate_command(const Args& args);

}  // namespace holdwatch::cli
