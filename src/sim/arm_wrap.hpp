#pragma once
// One wrap executed by the kinematic YuMi (`ropewrap sim-wrap --arm`, and the session's robot):
// each segment's joint trajectory is played on the robot's links step by step, the left
// gripper's slot rides on the arm's rope point (forward kinematics of the tip), and the
// gripper closes and opens where the plan says (after the pick, after the release slide).
//
// Start from a SimWorld whose rope hangs free (InitialGrasp::grasped = false): the pick takes
// it from there, as on the real robot.

#include <functional>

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

//! Plays `motion` (joint names and tip as `arm`'s). Errors: kRopeLost (the rope is not in the
//! slot after the pick, the spiral or the release slide: the phase, time and distance seen),
//! kInvalidArgument (a motion whose joints the robot lacks), and SimWorld::advance's errors.
Result<WrapOutcome> run_arm_wrap(SimWorld& world, const planning::WrapMotion& motion, const planning::ArmModel& arm,
                                 const ArmWrapScript& script = {},
                                 const std::function<void(double)>& observer = nullptr);

}  // namespace ropewrap::sim
