#pragma once
// Camera localisation (paper §III-A): the camera's pose in the world from the fiducial marker
// on the robot, so a camera can be put anywhere without a hand-eye calibration.
//
// The marker is detected with OpenCV's ArUco module, its pose solved by `solvePnP` with
// SOLVEPNP_IPPE_SQUARE (the planar-square solver), and composed with the marker's known pose
// on the robot: T_world_camera = T_world_marker * inverse(T_camera_marker).

#include "core/fiducial_marker.hpp"
#include "core/result.hpp"
#include "core/rgbd_frame.hpp"
#include "perception/estimates.hpp"

namespace ropewrap::perception {

//! Errors: kNotVisible (the marker id is not in the image: says which ids were seen),
//! kInvalidArgument (frame.validate() fails, or a non-finite pose).
Result<CameraLocalisation> localise_camera(const RgbdFrame& frame,
                                           const FiducialMarker& marker,
                                           const Pose& T_world_marker);

//! The extrinsics written in camera.yaml. Errors: kMissingKey when the frame has none.
Result<CameraLocalisation> camera_from_frame(const RgbdFrame& frame);

}  // namespace ropewrap::perception
