#pragma once
// `ropewrap plan`: the left arm's wrapping motion for a scenario's rod (or a rod estimate).

#include <CLI/CLI.hpp>

#include "core/result.hpp"
#include "core/scenario.hpp"
#include "planning/wrap_planner.hpp"

namespace ropewrap::app {

//! The planner as the session sets it up for `scenario` on `rod`: the YuMi model and its home,
//! with the planner options of config/default.yaml and the scenario's `controller:` overrides
//! (control::planner_options: the L' range, the R ceiling, the right arm's hold, the padding).
//! Errors: the controller config's, the planner's.
Result<planning::WrapPlanner> session_planner(const Scenario& scenario,
                                              const planning::RodModel& rod);

void add_plan_command(CLI::App& app, int& exit_code);

}  // namespace ropewrap::app
