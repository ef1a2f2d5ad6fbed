#pragma once
// One arm of a robot as a kinematic chain read from its URDF (urdfdom, chains built here as
// KDL::Chain): forward kinematics, the geometric Jacobian, joint position and velocity limits.
//
// Another robot works by configuration alone: name its base and tip links in an `ArmSpec`.
// The tip is any frame: the flange (`yumi_link_7_l`), or the rope point between the fingers
// (`gripper_l_rope`) that the spiral is planned for. Joints are in chain order, which for YuMi is
// the driver's order 1, 2, 7, 3, 4, 5, 6; fixed joints are folded into the links. KDL stays
// out of this header.

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "core/result.hpp"

namespace ropewrap::planning {

struct ArmSpec {
  std::string base_link{"world"};
  std::string tip_link;  //!< e.g. "gripper_l_rope"
};

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

class ArmModel {
 public:
  //! Errors: kFileNotFound, kParseError (not a URDF), kInvalidArgument (a link that does not
  //! exist, a tip not below the base, a continuous/floating/planar joint on the chain, or
  //! revolute limits that are missing or empty — each named).
  static Result<ArmModel> load(const std::filesystem::path& urdf, const ArmSpec& spec);

  int dof() const;
  const std::vector<std::string>& joint_names() const;
  const Eigen::VectorXd& lower() const;  //!< [rad or m]
  const Eigen::VectorXd& upper() const;
  const Eigen::VectorXd& max_velocity() const;  //!< [rad/s or m/s]
  const ArmSpec& spec() const;

  //! Tip pose in the base frame. Precondition: q.size() == dof().
  Pose fk(const Eigen::VectorXd& q) const;
  //! Geometric Jacobian of the tip (linear; angular rows) in the base frame, reference point at
  //! the tip. Precondition: q.size() == dof().
  Jacobian jacobian(const Eigen::VectorXd& q) const;
  //! True when every joint lies within [lower - tol, upper + tol].
  bool within_limits(const Eigen::VectorXd& q, double tol = 1e-9) const;

  //! The chain, for solvers in this stage (a `KDL::Chain`); not part of the API.
  struct Chain;
  const Chain& chain() const;

 private:
  struct Data;
  std::shared_ptr<const Data> data_;
};

}  // namespace ropewrap::planning
