#pragma once
// The wrapping motion in joint space (paper §IV-B): the spiral of spiral_path.hpp sampled
// densely in the world, each sample's gripper pose solved by IK for the left arm, axis 6
// prescribed by the wrap angle (the paper's 6-joint mode: 216° at θ = 0 running continuously
// to −144° at θ = 2π), each waypoint seeded from the previous one so the path stays on one
// branch. The end points θ = 0 and 2π are dropped, as the paper says.
//
// The arm's tip must be its rope frame (`gripper_l_rope` on YuMi): URDF gripper frames have
// z from the flange toward the finger tips and the rope running along y between the fingers;
// the spiral's rope frame has x along the rope and y toward the gripper base, so
// T_world_tip = T_world_rod * spiral_pose_in_rod(θ) * kSpiralToTip.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "core/result.hpp"
#include "planning/ik_solver.hpp"
#include "planning/spiral_path.hpp"

namespace ropewrap::planning {

struct WrapPathOptions {
  int samples{72};  //!< intervals over one wrap (5° each); samples-1 waypoints
  double wrist_start_rad{3.7699111843};  //!< axis 6 at θ = 0 (216°)
  double wrist_end_rad{-2.5132741229};   //!< axis 6 at θ = 2π (−144°)
  int wrist_index{6};                    //!< axis 6 in chain order (YuMi: 1,2,7,3,4,5,6)
  //! Optional test of each solved waypoint (e.g. a collision check): a reason stops the path
  //! there, so a rejected spiral costs only the waypoints up to its first failure.
  std::function<std::optional<std::string>(const Eigen::VectorXd&)> check_waypoint;
  //! Optional test of every waypoint's tip pose before any IK (e.g. the gripper against the
  //! rod): the first reason rejects the path at no IK cost.
  std::function<std::optional<std::string>(const Pose&)> check_target;
  double max_joint_step_rad{0.8};  //!< larger steps between waypoints are a branch jump (a flip
                                   //!< moves a joint by 90° or more; the spiral's start moves
                                   //!< joint 7 by up to 24° per 5° of θ)
};

//! Rotation from the spiral's rope frame to a URDF gripper rope frame (see above).
Pose spiral_to_tip();

//! Rod frame in the world for a rod with centre `center` and axis `axis`: y along the axis,
//! z as close to world up as the axis allows, x = y × z (the front for an axis along world y).
Pose rod_frame(const Eigen::Vector3d& center, const Eigen::Vector3d& axis);

struct JointPath {
  std::vector<double> theta_rad;   //!< wrap angle of each waypoint
  std::vector<Pose> T_world_tip;   //!< the gripper pose asked for
  std::vector<Eigen::VectorXd> q;  //!< joint values (chain order)
};

//! Solves the spiral's waypoints, each seeded by the previous one (the first by `seed`).
//! Errors: kInvalidArgument (samples < 4, a non-finite rod frame), kUnreachable naming the
//! waypoint, its θ and axis-6 value when it has no IK solution, or the waypoint, the joint and
//! the step when consecutive solutions jump branches.
Result<JointPath> plan_spiral(const IkSolver& ik,
                              const Pose& T_world_rod,
                              const SpiralParams& spiral,
                              const Eigen::VectorXd& seed,
                              const WrapPathOptions& options = {});

}  // namespace ropewrap::planning
