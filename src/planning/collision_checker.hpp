#pragma once
// Collision checking of one moving arm against the rest of the robot and the scene, with FCL
// 0.7 on the URDF's primitive collision geometry (boxes, cylinders, spheres) and environment
// primitives (the rod, the table). The moving arm's links are tested against every static body
// through FCL's dynamic AABB tree; the arm's own links are not tested against each other (the
// URDF's primitives of neighbouring links overlap by design). Pairs that touch in nearly every
// configuration (a shoulder link and the body it is mounted on) are allowed: at creation 200
// seeded random configurations within the arm's limits are checked, and a (link, body) pair in
// contact in >= 95 % of them is not reported (MoveIt's "always in collision" rule). The robot's
// shapes are grown by `padding_m` (MoveIt's link padding), the environment's are not: padding_m
// is the clearance kept from the rod and the table, and twice it between two links of the robot
// (docs/design-notes.md: grown on both sides, the gripper's housing could not lay R = r).

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "planning/arm_model.hpp"
#include "planning/robot_tree.hpp"
#include "planning/trajectory.hpp"

namespace ropewrap::planning {

struct EnvironmentBody {
  std::string name;              //!< e.g. "rod", "table"
  CollisionPrimitive primitive;  //!< T_link_geom is its pose in the world
};

//! A cylinder body of radius r along the rod frame's y axis (the rod frame of wrap_path.hpp).
EnvironmentBody rod_body(const Pose& T_world_rod, double radius_m, double length_m);
//! The tabletop: a 2 x 2 m slab under z = 0.
EnvironmentBody table_body();

class CollisionChecker {
 public:
  //! The planned arm's joints move (chain order); every other joint stays at its value in
  //! `fixed_joints` (0 when absent). Errors: kInvalidArgument (an arm joint not in the tree,
  //! a padding outside [0, 0.05] m).
  static Result<CollisionChecker> create(const RobotTree& tree,
                                         const ArmModel& arm,
                                         const std::map<std::string, double>& fixed_joints,
                                         const std::vector<EnvironmentBody>& environment,
                                         double padding_m = 0.003);
  ~CollisionChecker();
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;

  //! The first contact at the arm's joint values `q` ("yumi_link_5_l touches rod"), or
  //! nothing when the arm is free. Precondition: q.size() == arm.dof().
  std::optional<std::string> first_contact(const Eigen::VectorXd& q) const;

  //! The first contact of the links rigid with the arm's tip (those moved by its last joint:
  //! the flange and the gripper) when the tip is at `T_world_tip`, whatever the joints that put
  //! it there; nothing when they are free. No IK needed: a path search can reject a tip pose
  //! before solving for it.
  std::optional<std::string> first_contact_at_tip(const Pose& T_world_tip) const;

  //! The (link, body) pairs found always in contact and therefore not reported.
  std::vector<std::pair<std::string, std::string>> allowed_pairs() const;

 private:
  CollisionChecker();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

//! The first contact along a timed trajectory ("yumi_link_4_l touches rod at t = 5.14 s of
//! 7.36 s"), tested at points_to_check(trajectory, max_step_rad); nothing when it is free.
std::optional<std::string> first_contact_along(const CollisionChecker& collisions,
                                               const JointTrajectory& trajectory,
                                               double max_step_rad);

}  // namespace ropewrap::planning
