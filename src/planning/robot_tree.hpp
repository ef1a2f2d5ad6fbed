#pragma once
// The whole URDF tree for posing every link and its collision primitives (boxes, cylinders,
// spheres): forward kinematics of joint values by name, fixed joints included. The collision
// checker of this stage and the simulator's kinematic YuMi (each link a mocap body, DESIGN §2)
// both pose links through it, so planning and simulation share one forward kinematics.

#include <map>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "core/result.hpp"

namespace ropewrap::planning {

struct CollisionPrimitive {
  enum class Shape { kBox, kCylinder, kSphere } shape{Shape::kBox};
  Eigen::Vector3d size{0, 0, 0};  //!< box full sizes; cylinder (radius, length, 0); sphere (r)
  Pose T_link_geom{Pose::Identity()};
};

struct RobotLink {
  std::string name;
  std::vector<CollisionPrimitive> primitives;
};

//! A URDF tree for posing links: joint values by name, fixed joints included.
class RobotTree {
 public:
  //! Parses the file with urdfdom. Errors: kFileNotFound, kParseError.
  static Result<RobotTree> load(const std::string& path);

  //! Links that carry collision primitives (the ones the simulator draws).
  const std::vector<RobotLink>& links() const { return links_; }

  //! World pose of every link for the given joint values [rad or m]; joints not named stay 0.
  std::map<std::string, Pose> link_poses(const std::map<std::string, double>& q) const;

  //! The same by index, for callers that pose the robot at every checked point or physics step:
  //! `q` holds every joint's value at its joint_index (size joint_count(); fixed joints' are
  //! ignored), `out` receives every link's pose at its link_index (resized; no allocation once
  //! it has its size).
  void link_poses(const std::vector<double>& q, std::vector<Pose>& out) const;
  //! Joints of the URDF, fixed ones included, and a joint's or link's index (−1: none).
  std::size_t joint_count() const { return joints_.size(); }
  int joint_index(const std::string& joint) const;
  int link_index(const std::string& link) const;

  //! Names of the movable joints in the URDF.
  std::vector<std::string> joint_names() const;

  //! Links whose pose depends on any of `joints` (everything below them in the tree).
  std::vector<std::string> links_moved_by(const std::vector<std::string>& joints) const;

  //! The link a link hangs from ("" for the root).
  std::string parent_link(const std::string& link) const;

 private:
  struct Joint {
    std::string name, parent, child;
    int parent_index{0}, child_index{0};  // into link_names_
    Pose T_parent_joint{Pose::Identity()};
    Eigen::Vector3d axis{0, 0, 1};
    enum class Type { kFixed, kRevolute, kPrismatic } type{Type::kFixed};
  };
  std::string root_;
  std::vector<Joint> joints_;            // in tree order (parents before children)
  std::vector<std::string> link_names_;  // the root, then every joint's child in joints_ order
  std::vector<RobotLink> links_;
};

}  // namespace ropewrap::planning
