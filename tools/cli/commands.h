// Subcommands of the hexgap program. Each returns the process exit code:
//   0 success / valid, 1 internal failure, 2 bad input or arguments, 3 invalid.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "kernel/result.h"

namespace hexgap::cli {

enum ExitCode : int { kOk = 0, kInternal = 1, kBadInput = 2, kInvalid = 3 };

struct GlobalOptions {
  bool quiet = false;
};

// Each `add_*` registers a subcommand; `run` is set to the function to call
// when it was chosen.
void add_mesh_command(CLI::App& app, GlobalOptions& g, std::function<int()>& run);
void add_validate_command(CLI::App& app, GlobalOptions& g, std::function<int()>& run);
void add_stats_command(CLI::App& app, GlobalOptions& g, std::function<int()>& run);
void add_surface_check_command(CLI::App& app, GlobalOptions& g, std::function<int()>& run);
void add_report_command(CLI::App& app, GlobalOptions& g, std::function<int()>& run);

// Prints "hexgap: error: <message>" on stderr and returns kBadInput.
int bad_input(const std::string& message);
// The same for an error of the library: kInternal when it is hexgap's own fault.
int failed(const Error& error);

// Runs the chosen subcommand; exceptions stop here and become exit code 1
// (tier 3 of the error model), printed under `program`.
int run_command(const std::function<int()>& run, const char* program);

}  // namespace hexgap::cli
