#pragma once
// The fiducial marker fixed to the robot (paper §III-A): what it is and where it sits.
//
// `robots/<robot>/marker.yaml` describes it once; the simulator draws the marker from it and
// perception composes the detected marker pose with it to localise the camera, so both read the
// same numbers. Marker frame (OpenCV ArUco): origin at the marker centre, x right, y up as
// printed, z out of the face toward the viewer.

#include <filesystem>
#include <string>

#include "core/pose.hpp"
#include "core/result.hpp"

namespace ropewrap {

struct FiducialMarker {
  std::string dictionary{"DICT_4X4_50"};   //!< OpenCV ArUco dictionary name
  int id{23};                              //!< marker id in the dictionary
  double size_m{0.06};                     //!< edge of the black square [m]
  std::string parent_link;                 //!< robot link the marker is fixed to
  Pose T_parent_marker{Pose::Identity()};  //!< marker pose in that link
};

//! Reads marker.yaml (keys dictionary, id, size_mm, parent_link, xyz_m, rpy_deg). Errors:
//! kFileNotFound, kParseError naming the key; kInvalidArgument for a dictionary other than
//! DICT_4X4_50 or a size outside (5, 500) mm.
Result<FiducialMarker> load_fiducial_marker(const std::filesystem::path& path);

//! World pose of a link that hangs from the URDF's root through fixed joints only (a robot's
//! body or head, where a marker can be fixed). Errors: kFileNotFound, kParseError (not a URDF),
//! kInvalidArgument (no such link, or a movable joint on the way from the root, named).
Result<Pose> fixed_link_pose(const std::filesystem::path& urdf_path, const std::string& link);

//! The marker's pose in the world for a robot whose marker link is fixed to the URDF's root:
//! fixed_link_pose(parent_link) * T_parent_marker. Errors: fixed_link_pose's.
Result<Pose> marker_world_pose(const FiducialMarker& marker,
                               const std::filesystem::path& urdf_path);

}  // namespace ropewrap
