#pragma once
// `ropewrap perceive`: the perception stages on one frame folder, as JSON on stdout.

#include <CLI/CLI.hpp>

namespace ropewrap::app {

void add_perceive_command(CLI::App& app, int& exit_code);

}  // namespace ropewrap::app
