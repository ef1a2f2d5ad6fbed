#pragma once
// `ropewrap sim` (one autonomous wrapping session in the simulator, resumable) and
// `ropewrap experiment` (the paper's six rod x rope scenarios, two at a time).

#include <CLI/CLI.hpp>

namespace ropewrap::app {

void add_session_commands(CLI::App& app, int& exit_code, const std::string& self_path);

}  // namespace ropewrap::app
