#pragma once
// `ropewrap plan`: the left arm's wrapping motion for a scenario's rod (or a rod estimate).

#include <CLI/CLI.hpp>

namespace ropewrap::app {

void add_plan_command(CLI::App& app, int& exit_code);

}  // namespace ropewrap::app
