#pragma once
// The robot as the simulator draws it (private to src/sim): every URDF link with collision
// primitives becomes one MuJoCo mocap body, posed by forward kinematics of commanded joint
// positions. Kinematic on purpose: YuMi is position-controlled, so the arm moves exactly as
// commanded and the rope still reacts to it (DESIGN §2, "robot in sim").

#include <map>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "core/result.hpp"

namespace ropewrap::sim::detail {

struct UrdfPrimitive {
  enum class Shape { kBox, kCylinder, kSphere } shape{Shape::kBox};
  Eigen::Vector3d size{0, 0, 0};  //!< box full sizes; cylinder (radius, length, 0); sphere (r)
  Pose T_link_geom{Pose::Identity()};
};

struct UrdfLink {
  std::string name;
  std::vector<UrdfPrimitive> primitives;
};

//! A URDF tree for posing links: joint values by name, fixed joints included.
class UrdfScene {
 public:
  //! Parses the file with urdfdom. Errors: kFileNotFound, kParseError.
  static Result<UrdfScene> load(const std::string& path);

  //! Links that carry collision primitives (the ones the simulator draws).
  const std::vector<UrdfLink>& links() const { return links_; }

  //! World pose of every link for the given joint values [rad or m]; joints not named stay 0.
  std::map<std::string, Pose> link_poses(const std::map<std::string, double>& q) const;

  //! Names of the movable joints in the URDF.
  std::vector<std::string> joint_names() const;

 private:
  struct Joint {
    std::string name, parent, child;
    Pose T_parent_joint{Pose::Identity()};
    Eigen::Vector3d axis{0, 0, 1};
    enum class Type { kFixed, kRevolute, kPrismatic } type{Type::kFixed};
  };
  std::string root_;
  std::vector<Joint> joints_;  // in tree order (parents before children)
  std::vector<UrdfLink> links_;
};

}  // namespace ropewrap::sim::detail
