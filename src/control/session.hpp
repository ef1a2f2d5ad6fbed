#pragma once
// The wrapping session (paper Fig. 3, the perception–motion synergy): rod estimation → rope
// estimation → (with `hold_fixed_section`) the right arm grasps the fixed section → per wrap
// { grasp point → plan with the L′/R search → pick, spiral, release, align → capture → wrap
// quality → feedback } until both stop rules hold or the wrap limit is hit. Between wraps the
// record is checkpointed; when the active section runs short (no feasible plan or no grasp
// point after some wraps, or the rope left the gripper during the spiral), the last turn went
// back over earlier ones (the next spiral would start on the fixed section's side), or it
// sprang off its helix (the next spiral would start from its loose coil), the rope is unwrapped
// to its initial drape through Robot::reset_rope, keeping what was learnt, and the log says so.
// A rope that leaves the gripper in a spiral laid on the initial drape, which no unwrap
// lengthens (a first wrap, or a later wrap's rerun after its unwrap), is tried once more from
// the drape with R one R_retry_step_m smaller (where nothing plans there, the search climbs,
// but stays below the R that lost the rope); a loss at that R stops the session.
// An advance no spiral can lay even then moves toward 0 by the controller's
// a_unreachable_step_m until one can; the wrap records, and the feedback uses, the a it laid.
//
// The session acts only on what perception measures from the camera's frames; `truth` (the
// simulator's) is recorded beside it for evaluation. Every failure ends the session with a
// stop_reason; no motion is planned from a failed estimate.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "control/controller_config.hpp"
#include "control/session_record.hpp"
#include "core/fiducial_marker.hpp"
#include "core/rgbd_frame.hpp"
#include "perception/perception_config.hpp"
#include "robot/camera.hpp"
#include "robot/robot.hpp"

namespace ropewrap::control {

struct SessionSetup {
  robot::Camera* camera{nullptr};
  robot::Robot* robot{nullptr};
  FiducialMarker marker;
  Pose T_world_marker{Pose::Identity()};
  ControllerConfig controller;
  perception::PerceptionConfig perception;
  std::filesystem::path urdf;  //!< robot model (the left arm plans)
  //! home joints: where every wrap starts (and the right arm's start)
  std::filesystem::path home_yaml;
  //! The right arm grasps the fixed section before the first wrap (the scenario's `hold:
  //! right_arm`), where the operator's drape lays it: `prewraps` + ½ turns before the point
  //! where the active section leaves the rod in the first frame (planning::fixed_section_axial_m).
  //! The left arm then plans around it. A resumed session plans it again (the same frame gives
  //! the same plan) and does not run it: the robot already holds.
  bool hold_fixed_section{false};
  //! A clamp holds the fixed section this far below the rod's lower edge, behind the rod (the
  //! scenario's `hold: right_gripper` or `fixture`, the paper's 13 mm; nullopt: no clamp). The
  //! section shows under the rod down to the clamp; the wrap check leaves it out where the first
  //! frame's drape lays it, as it does the right arm's hold.
  std::optional<double> clamp_below_rod_m;
  int prewraps{0};
  //! Evaluation only: the simulator's truth after a wrap (empty on hardware).
  std::function<std::optional<TruthSample>()> truth;
  //! Every frame taken, by name ("initial", "wrap_01"), for the output folder.
  std::function<void(const std::string& name, const RgbdFrame& frame)> on_frame;
  //! Folder for a wrap's perception overlays (empty: none).
  std::function<std::filesystem::path(int wrap)> debug_dir;
  //! Called with the record after every completed wrap; an error ends the session.
  std::function<Status(const SessionRecord&)> checkpoint;
  //! Progress (wrap, phase) and log lines.
  std::function<void(int wrap, const std::string& phase)> progress;
  std::function<void(const std::string& line)> log;
};

//! Runs a session from `start`: a fresh record (no wraps) estimates the rod and rope from the
//! camera's first frame; a resumed one re-estimates them from `initial` (its first frame) and
//! continues from `current` (the last wrap's frame). Returns the final record; its stop_reason
//! says why it ended.
SessionRecord run_session(const SessionSetup& setup,
                          SessionRecord start,
                          const std::optional<RgbdFrame>& initial = std::nullopt,
                          const std::optional<RgbdFrame>& current = std::nullopt);

}  // namespace ropewrap::control
