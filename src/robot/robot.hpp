#pragma once
// Robot: what every arm backend implements (the simulator's kinematic YuMi, ROS 1 joint
// trajectory controllers). A trajectory's joint names say which arm moves; the planner has
// already checked it against the limits and for collisions.

#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "planning/trajectory.hpp"

namespace ropewrap::robot {

enum class Arm { kLeft, kRight };

class Robot {
 public:
  virtual ~Robot() = default;
  //! Runs the trajectory to its end. Errors: kInvalidArgument (a joint the robot lacks, an
  //! empty trajectory), the backend's execution errors.
  virtual Status execute(const planning::JointTrajectory& trajectory) = 0;
  //! Runs the trajectory as execute() does while watching `arm`'s gripper: once it no longer
  //! holds, the arm brakes along the path (for `braking_s`) to rest at the first of `stops_s`
  //! (times along the trajectory, increasing) that it can still reach so, and the call returns
  //! that stop's index; nothing when it ran to the end (the gripper held, or no stop was left).
  //! This default cannot watch: it runs to the end (a backend that can — YuMi's gripper reports
  //! its finger position during a motion — overrides it). Errors: as execute()'s.
  virtual Result<std::optional<std::size_t>> execute_watching(
      const planning::JointTrajectory& trajectory,
      Arm arm,
      const std::vector<double>& stops_s,
      double braking_s) {
    (void)arm, (void)stops_s, (void)braking_s;
    if (Status st = execute(trajectory); !st) return st.error();
    return std::optional<std::size_t>{};
  }
  //! Closes or opens a gripper and waits until it has.
  virtual Status set_gripper(Arm arm, bool closed) = 0;
  //! Whether a closed gripper has something between its fingers (YuMi: the fingers stopped
  //! before fully closed). A gripper that lost the rope says false.
  virtual Result<bool> holding(Arm arm) = 0;
  //! The operator's hand: take the rope off the rod back to its initial drape (the paper's
  //! authors did it by hand when the active section ran short). Backends without one return
  //! kInvalidArgument saying so.
  virtual Status reset_rope() = 0;
  //! Stands still for `seconds` (arms at rest, grippers as they are) while the scene goes on
  //! moving (a swinging rope). Errors: kInvalidArgument (seconds < 0 or not finite), the
  //! backend's.
  virtual Status wait(double seconds) = 0;
  //! The robot's clock [s], to time what it does (a wrap's execution): the simulated time of a
  //! simulator, a real robot's wall clock. Monotonic; only differences mean anything.
  virtual double clock_s() const = 0;
};

}  // namespace ropewrap::robot
