#pragma once
// The feedback controller's parameters (paper §IV-D: K_PR, K_Pa, t_R, t_a; §V: a₀, R₀, L′),
// with the bounds on R and a that the authors' code lacked. Read from config/default.yaml,
// then a scenario's `controller:` overrides. SI inside; the file's keys carry their units.

#include <filesystem>
#include <map>
#include <string>

#include "core/result.hpp"

namespace ropewrap::planning {
struct WrapPlannerOptions;
}

namespace ropewrap::control {

struct ControllerConfig {
  double K_PR_m_per_mm{0.001};  //!< R step per mm of (h − t_R) [m/mm]
  double K_Pa_m{0.04};          //!< a step per unit q_a [m]
  double t_R_rope_diameters{1.5};
  double t_a{0.05};
  double q_a_zero{0.13};         //!< q_a at or below this counts as 0 (a gap under ~0.15 d)
  double crossed_max_q_a{0.25};  //!< a crossing flag with q_a at or above this is read as a gap
  double steady_max_q_a{0.333};  //!< a steady q_a above this (a gap wider than d/2) is not learnt
  //! A gap up to steady_max_q_a left by an a this many rope diameters or less above one whose
  //! turn went back or crossed is learnt there: a bisection could move a by half that at most
  double bracket_resolution_rope_diameters{0.5};
  //! A gap wider than max(a, 0) + this many rope diameters is a turn that sprang off its helix
  double sprung_gap_excess_rope_diameters{2.0};
  //! R's step down before a spiral on the initial drape that lost the rope runs again (the
  //! paper's 5 mm R step; a turn that sprang sends R to R_min instead: control/feedback.hpp)
  double R_retry_step_m{0.005};
  double a0_m{0.02};
  double R0_rod_radii{1.5};
  double R_min_rod_radii{1.0};
  double a_min_m{-0.03};
  double a_max_m{0.04};
  //! An a whose spiral the arm cannot lay, even from the drape, moves this far toward 0 until it
  //! can (0: the session stops `unreachable` instead)
  double a_unreachable_step_m{0.005};
  double lprime_min_m{0.02};
  double lprime_max_m{0.06};
  //! The planner keeps the robot this far from the rod and the table (the robot's collision
  //! shapes are grown by it: planning::WrapPlannerOptions::collision_padding_m)
  double collision_padding_m{0.003};
  int max_wraps{8};
  //! With the scenario's `hold: right_arm`: the right arm grasps the fixed section this far
  //! below the rod's lower edge (planning::HoldOptions::below_rod_m; the simulator drapes the
  //! section's end there)
  double hold_below_rod_m{0.04};
  //! ... and this far along the rod from where the section leaves it, away from the wrap zone
  //! (planning::HoldOptions::along_rod_m)
  double hold_along_rod_m{0.03};
  //! After a pick that closed on nothing the section may still swing: the robot stands still and
  //! looks every this often until its grasp point moved by at most repick_still_tolerance_m
  //! between two looks, for at most repick_still_max_s (then it plans on the last look)
  double repick_look_every_s{0.3};
  double repick_still_tolerance_m{0.002};
  double repick_still_max_s{6.0};
};

//! Reads `path` (every key required), then applies `overrides` (key → YAML scalar text).
//! Errors: kFileNotFound, kParseError, kUnknownKey / kMissingKey naming the key,
//! kInvalidArgument (a value of the wrong type or out of range: gains > 0, 0 < t_a < 1,
//! R_min <= R0, a_min < a0 < a_max, 0 <= bracket_resolution_rope_diameters <= 2,
//! 0 < L'min <= L'max, 0 <= collision_padding_mm <= 20, 1 <= max_wraps <= 50,
//! a sprung-gap excess > 0, 0 <= R_retry_step_mm <= 20, 0 <= a_unreachable_step_mm <= 20,
//! 10 <= hold_below_rod_mm <= 200, 0 <= hold_along_rod_mm <= 100,
//! 0.05 <= repick_look_every_s <= 2, 0.5 <= repick_still_tolerance_mm <= 20,
//! 0 <= repick_still_max_s <= 30).
Result<ControllerConfig> load_controller_config(
    const std::filesystem::path& path, const std::map<std::string, std::string>& overrides = {});

//! The planner's options as `config` sets them on a rod of `rod_radius_m`, what the session and
//! `ropewrap plan` plan with: the L′ range, R's ceiling for the search's climb (R0_rod_radii · r:
//! the radial feedback may ask for an R the arm cannot lay), the right arm's hold
//! (hold_below_rod_m, hold_along_rod_m) and the collision padding; the rest at the planner's
//! defaults.
planning::WrapPlannerOptions planner_options(const ControllerConfig& config, double rod_radius_m);

}  // namespace ropewrap::control
