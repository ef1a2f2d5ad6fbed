#pragma once
// One wrap executed by the kinematic YuMi (`ropewrap sim-wrap --arm`, and the session's robot):
// each segment's joint trajectory is played on the robot's links step by step, the left
// gripper's slot rides on the arm's rope point (forward kinematics of the tip), and the
// gripper closes and opens where the plan says (after the pick, after the release slide).
//
// Start from a SimWorld whose rope hangs free (InitialGrasp::grasped = false): the pick takes
// it from there, as on the real robot.

#include <functional>
#include <optional>
#include <vector>

#include "core/result.hpp"
#include "planning/arm_model.hpp"
#include "planning/wrap_motion.hpp"
#include "sim/scripted_wrap.hpp"
#include "sim/sim_world.hpp"

namespace ropewrap::sim {

struct ArmWrapScript {
  double settle_s{0.3};        //!< before the first segment [s]
  double grip_settle_s{0.3};   //!< after each gripper command [s]
  double final_settle_s{2.0};  //!< after the last segment [s]
};

//! Plays one trajectory on the robot: at every physics step the commanded joints (Hermite
//! between the trajectory's points) pose the links, and the left slot follows the arm's tip
//! when `arm` is the left arm (tip = the rope frame). Errors: kInvalidArgument (a joint the
//! robot lacks, an empty trajectory; nothing moves then), SimWorld::advance's errors.
Status play_trajectory(SimWorld& world,
                       const planning::ArmModel& arm,
                       const planning::JointTrajectory& trajectory,
                       const std::function<void(double)>& observer = nullptr);

//! play_trajectory with a look every 10 physics steps at whether the gripper `holds()`: once it
//! does not, the arm brakes along the path for `braking_s` (its speed along the path falling
//! linearly to zero) to rest at the first of `stops_s` (times along the trajectory, in order)
//! still ahead by half that, and the call returns that stop's index; nothing when it ran to the
//! end. A run that keeps holding steps exactly as play_trajectory. Errors: play_trajectory's, and
//! kInvalidArgument (a braking time <= 0, stops out of order).
Result<std::optional<std::size_t>> play_trajectory_watching(
    SimWorld& world,
    const planning::ArmModel& arm,
    const planning::JointTrajectory& trajectory,
    const std::function<bool()>& holds,
    const std::vector<double>& stops_s,
    double braking_s,
    const std::function<void(double)>& observer = nullptr);

//! Closes the left gripper (the slot squeezes what lies in it) or opens it (the slot no longer
//! touches the rope), then waits `seconds`.
Status actuate_gripper(SimWorld& world,
                       bool close,
                       double seconds,
                       const std::function<void(double)>& observer = nullptr);

//! Plays `motion` (joint names and tip as `arm`'s). Errors: kRopeLost (the rope is not in the
//! slot after the pick, the spiral or the release slide: the phase, time and distance seen),
//! kInvalidArgument (a motion whose joints the robot lacks), and SimWorld::advance's errors.
Result<WrapOutcome> run_arm_wrap(SimWorld& world,
                                 const planning::WrapMotion& motion,
                                 const planning::ArmModel& arm,
                                 const ArmWrapScript& script = {},
                                 const std::function<void(double)>& observer = nullptr);

}  // namespace ropewrap::sim
