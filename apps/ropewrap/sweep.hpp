#pragma once
// `ropewrap sim-sweep`: the physics acceptance sweep (sim/wrap_sweep.hpp) as a command.

#include <CLI/CLI.hpp>

namespace ropewrap::app {

void add_sweep_command(CLI::App& app, int& exit_code);

}  // namespace ropewrap::app
