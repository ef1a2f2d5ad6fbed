#pragma once
// WrapPlanner: everything one rod's wraps need, loaded once — the left arm's model and IK, the
// robot's collision model with the rod and the table, and the home configuration — so the CLI,
// the scripted arm wrap and the session plan each wrap with one call.
//
// `hold_fixed_section` plans the right arm's grasp of the fixed section once; the left arm's
// wraps are then planned with the right arm where it holds (a collision body; at home before).
// The rod is the one given at creation (a scenario's, or perception's estimate); a new rod needs
// a new planner.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/result.hpp"
#include "planning/fixed_section_hold.hpp"
#include "planning/wrap_motion.hpp"

namespace ropewrap::planning {

struct RodModel {
  Eigen::Vector3d center_m{0.45, 0.02, 0.40};
  Eigen::Vector3d axis{0, 1, 0};
  double radius_m{0.021};
  double length_m{0.28};
};

struct WrapPlannerOptions {
  std::string tip_link{"gripper_l_rope"};      //!< the arm's rope point
  std::string hold_tip_link{"gripper_r_tip"};  //!< the holding arm's grasp frame (its finger tips)
  HoldOptions hold{};
  //! 24 attempts, with a 50 ms deadline only as a safety net, so that a plan does not depend on
  //! the machine's load. A seeded solve along a path that succeeds does so in its first or
  //! second attempt (876 in three sessions: at most 2 attempts, 0.93 ms; a random reachable pose
  //! from the joints' mid-range needs at most 16); an unreachable waypoint then costs about 4 ms
  //! here (18 to 39, median 32, fit the solver's own 5 ms deadline on an unreachable pose).
  IkOptions ik = [] {
    IkOptions o;
    o.max_attempts = 24;
    o.timeout_s = 0.05;
    return o;
  }();
  FeasibilityOptions feasibility{};
  AuxOptions aux{};
  //! The robot's collision shapes are grown by this (CollisionChecker): its clearance from the
  //! rod and the table
  double collision_padding_m{0.003};
};

class WrapPlanner {
 public:
  //! Errors: kFileNotFound / kParseError (URDF, home joints), kInvalidArgument (a rod with a
  //! non-finite centre, a zero axis or non-positive sizes; a tip the URDF lacks; a collision
  //! padding outside [0, 0.05] m).
  static Result<WrapPlanner> create(const std::filesystem::path& urdf,
                                    const std::filesystem::path& home_yaml,
                                    const RodModel& rod,
                                    const WrapPlannerOptions& options = {});
  ~WrapPlanner();
  WrapPlanner(WrapPlanner&&) noexcept;
  WrapPlanner& operator=(WrapPlanner&&) noexcept;

  //! One wrap from the home configuration: the L′/R search starting at `start` (its a and
  //! axial origin kept), each candidate's grasp point from `grasp_point`. `radius_ceiling_m`,
  //! when given, replaces the options' `feasibility.radius_ceiling_m` for this plan (the R the
  //! search may climb to when nothing at or below `start`'s is feasible; at or below `start`'s:
  //! no climb). Errors as plan_wrap_motion's.
  Result<WrapMotion> plan(const SpiralParams& start,
                          const std::function<Eigen::Vector3d(const SpiralParams&)>& grasp_point,
                          std::optional<double> radius_ceiling_m = std::nullopt) const;

  //! The way home from `motion`'s spiral stopped at `stop_s` (plan_spiral_exit), around the
  //! robot and the rod as planned. Errors as plan_spiral_exit's.
  Result<std::vector<JointTrajectory>> plan_spiral_exit(const WrapMotion& motion,
                                                        double stop_s) const;

  //! The right arm's approach and pick of the fixed section (rope diameter d, the section's
  //! rod-frame y `axial_m`); from then on the left arm plans around the right arm holding it.
  //! Errors as plan_fixed_section_hold's; the planner keeps the right arm at home then.
  Result<FixedSectionHold> hold_fixed_section(double rope_diameter_m, double axial_m);

  const ArmModel& arm() const;
  const ArmModel& hold_arm() const;
  const Pose& T_world_rod() const;
  const RodModel& rod() const;
  //! Every robot joint at home (the right arm's included).
  const std::map<std::string, double>& home_joints() const;
  //! The arm's joints at home, chain order.
  const Eigen::VectorXd& home() const;

 private:
  WrapPlanner();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ropewrap::planning
