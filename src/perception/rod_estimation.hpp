#pragma once
// Rod estimation (paper §III-A): the rod's pose, radius and length from one RGB-D frame.
//
// 1. crop the world-frame cloud to the space between robot and camera, above the table;
// 2. voxel grid, DBSCAN, keep the large cluster nearest the camera (rod and its support);
// 3. its padded 3-D box selects pixels; k-means (k = 2) on circular hue of the chroma-gated
//    ones keeps the thicker class (the rod, not the rope; grey supports fail the gate; the
//    paper keeps the larger, which a long thick rope can be);
// 4. close that mask wider than a rope, maximum inscribed rectangle along the mask's main
//    direction: the rectangle's pixels are Q', their rod-class 3-D points P';
// 5. half-cylinder template ICP against P', then a robust cylinder fit for pose + radius;
// 6. length and centre from the rod-class points along the fitted axis.
// Works for rods at any yaw/pitch in view; the axis is returned pointing to world +y (or +x).

#include <Eigen/Core>

#include "core/result.hpp"
#include "core/rgbd_frame.hpp"
#include "perception/debug_images.hpp"
#include "perception/estimates.hpp"
#include "perception/perception_config.hpp"

namespace ropewrap::perception {

//! `p_world_marker` anchors the crop (the rod is in front of the robot's marker). Errors:
//! kInvalidArgument (frame.validate(), or depth with no valid pixel), kNotVisible (nothing in
//! the crop box, no cluster large enough, no coloured rod class, no inscribed rectangle, or a
//! fit outside the plausible radius/length ranges: each names what was seen and expected).
Result<RodEstimate> estimate_rod(const RgbdFrame& frame,
                                 const Pose& T_world_camera,
                                 const Eigen::Vector3d& p_world_marker,
                                 const RodEstimationConfig& config,
                                 const DebugWriter* debug = nullptr);

//! Image outline of a rod of the estimate's geometry seen from `T_world_camera`: the two
//! silhouette generators' end points, ordered top-left, top-right, bottom-right, bottom-left.
std::array<cv::Point2f, 4> rod_outline(const RodEstimate& rod,
                                       const CameraIntrinsics& K,
                                       const Pose& T_world_camera);

}  // namespace ropewrap::perception
