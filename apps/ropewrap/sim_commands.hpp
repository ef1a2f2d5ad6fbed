#pragma once
// The simulator's subcommands of the ropewrap CLI: sim-frame, sim-wrap and sim-sweep.
// Each returns the process exit code (0 success, 1 failure, 2 bad input) after printing a
// one-line summary to stdout or the error to stderr; nothing half-written stays behind.

#include <CLI/CLI.hpp>

namespace ropewrap::app {

void add_sim_commands(CLI::App& app, int& exit_code);

}  // namespace ropewrap::app
