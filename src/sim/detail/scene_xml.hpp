#pragma once
// MJCF text of the whole scene (private to src/sim): table, rod on its supports, robot links
// as mocap bodies, the ArUco marker, the D415 camera, the floating left gripper with its
// slot, the fixed-section hold, and the rope as freejoint-rooted sub-chains.

#include <string>
#include <vector>

#include "core/scenario.hpp"
#include "planning/robot_tree.hpp"
#include "sim/detail/rope_layout.hpp"
#include "sim/sim_options.hpp"

namespace ropewrap::sim::detail {

struct MarkerSpec {
  int id{23};
  double size_m{0.06};
  std::vector<std::vector<bool>> black;  //!< cells, row 0 at the top, border included
  Pose T_world_marker{Pose::Identity()};
};

struct SceneXmlInput {
  const Scenario* scenario{nullptr};
  const SimOptions* options{nullptr};
  const RopeLayout* rope{nullptr};
  const planning::RobotTree* robot{nullptr};
  std::map<std::string, Pose> robot_link_poses;  //!< world poses at the commanded joints
  MarkerSpec marker;
  Pose T_world_left_gripper{Pose::Identity()};
  //! where the right gripper (or the fixture) holds the fixed section: x up along the rope, y
  //! toward the gripper's base
  Pose T_world_right_gripper{Pose::Identity()};
};

//! Names of the rope's parts in the generated model.
std::string rope_body_name(int segment);
std::string rope_hinge_name(int segment, char axis);
std::string robot_body_name(const std::string& link);

//! The MJCF document.
std::string scene_xml(const SceneXmlInput& in);

}  // namespace ropewrap::sim::detail
