#pragma once
// Rigid poses and the frame-naming convention, written once for the whole project.
//
// `T_A_B` is the pose of frame B in frame A: it maps coordinates measured in B into A, so
// `p_A = T_A_B * p_B` and `T_A_C = T_A_B * T_B_C`. Points carry their frame as `p_A_point`.
// The world frame is the paper's: origin on the tabletop under the robot base, x front, y left,
// z up. Camera frames follow OpenCV: z forward (optical axis), x right, y down in the image.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ropewrap {

using Pose = Eigen::Isometry3d;

//! Rotation from roll, pitch, yaw [rad] about fixed x, then y, then z (URDF convention).
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy_rad);

//! Pose from a translation [m] and URDF roll-pitch-yaw [rad].
Pose pose_from_xyz_rpy(const Eigen::Vector3d& xyz_m, const Eigen::Vector3d& rpy_rad);

//! Optical-frame pose T_world_camera of a camera at `eye` looking at `target`, image "up"
//! as close to `up` as possible. Precondition: eye != target and the view not parallel to up.
Pose look_at(const Eigen::Vector3d& eye,
             const Eigen::Vector3d& target,
             const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

}  // namespace ropewrap
