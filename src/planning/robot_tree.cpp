#include "planning/robot_tree.hpp"

#include <urdf_model/model.h>

#include <algorithm>
#include <deque>
#include <filesystem>

#include "core/check.hpp"
#include "core/urdf_file.hpp"

namespace ropewrap::planning {
namespace {

Pose to_pose(const urdf::Pose& p) {
  double qx, qy, qz, qw;
  p.rotation.getQuaternion(qx, qy, qz, qw);
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

}  // namespace

Result<RobotTree> RobotTree::load(const std::string& path) {
  auto loaded = load_urdf(path);
  if (!loaded) return loaded.error();
  const std::shared_ptr<urdf::ModelInterface> model = loaded.value();
  RobotTree scene;
  scene.root_ = model->getRoot()->name;
  // breadth-first so that a joint's parent link is posed before its child
  std::deque<urdf::LinkConstSharedPtr> queue{model->getRoot()};
  while (!queue.empty()) {
    const urdf::LinkConstSharedPtr link = queue.front();
    queue.pop_front();
    RobotLink out{link->name, {}};
    for (const auto& c : link->collision_array) {
      if (!c || !c->geometry) continue;
      CollisionPrimitive prim;
      prim.T_link_geom = to_pose(c->origin);
      if (c->geometry->type == urdf::Geometry::BOX) {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        prim.shape = CollisionPrimitive::Shape::kBox;
        prim.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      } else if (c->geometry->type == urdf::Geometry::CYLINDER) {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        prim.shape = CollisionPrimitive::Shape::kCylinder;
        prim.size = Eigen::Vector3d(cy.radius, cy.length, 0);
      } else if (c->geometry->type == urdf::Geometry::SPHERE) {
        prim.shape = CollisionPrimitive::Shape::kSphere;
        prim.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(*c->geometry).radius, 0, 0);
      } else {
        continue;  // meshes are not drawn; the project's URDF uses primitives only
      }
      out.primitives.push_back(prim);
    }
    if (!out.primitives.empty()) scene.links_.push_back(out);
    for (const auto& j : link->child_joints) {
      Joint joint;
      joint.name = j->name;
      joint.parent = link->name;
      joint.child = j->child_link_name;
      joint.T_parent_joint = to_pose(j->parent_to_joint_origin_transform);
      joint.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      joint.type =
          j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS
              ? Joint::Type::kRevolute
              : (j->type == urdf::Joint::PRISMATIC ? Joint::Type::kPrismatic : Joint::Type::kFixed);
      scene.joints_.push_back(joint);
    }
    for (const auto& child : link->child_links) queue.push_back(child);
  }
  // a tree: every link but the root is the child of exactly one joint, whose parent comes earlier
  scene.link_names_.push_back(scene.root_);
  for (Joint& j : scene.joints_) {
    j.parent_index = scene.link_index(j.parent);
    j.child_index = static_cast<int>(scene.link_names_.size());
    scene.link_names_.push_back(j.child);
  }
  return scene;
}

std::map<std::string, Pose> RobotTree::link_poses(const std::map<std::string, double>& q) const {
  std::vector<double> values(joints_.size(), 0.0);
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const auto it = q.find(joints_[i].name);
    if (it != q.end()) values[i] = it->second;
  }
  std::vector<Pose> by_index;
  link_poses(values, by_index);
  std::map<std::string, Pose> poses;
  for (std::size_t i = 0; i < link_names_.size(); ++i) poses.emplace(link_names_[i], by_index[i]);
  return poses;
}

void RobotTree::link_poses(const std::vector<double>& q, std::vector<Pose>& out) const {
  ROPEWRAP_CHECK(q.size() == joints_.size(),
                 "link_poses: q holds " + std::to_string(q.size()) + " values, expected " +
                     std::to_string(joints_.size()));
  out.resize(link_names_.size());
  out[0] = Pose::Identity();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    Pose motion = Pose::Identity();
    if (j.type == Joint::Type::kRevolute)
      motion.linear() = Eigen::AngleAxisd(q[i], j.axis).toRotationMatrix();
    if (j.type == Joint::Type::kPrismatic) motion.translation() = q[i] * j.axis;
    out[j.child_index] = out[j.parent_index] * j.T_parent_joint * motion;
  }
}

int RobotTree::joint_index(const std::string& joint) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == joint) return static_cast<int>(i);
  }
  return -1;
}

int RobotTree::link_index(const std::string& link) const {
  const auto it = std::find(link_names_.begin(), link_names_.end(), link);
  return it == link_names_.end() ? -1 : static_cast<int>(it - link_names_.begin());
}

std::vector<std::string> RobotTree::joint_names() const {
  std::vector<std::string> names;
  for (const Joint& j : joints_) {
    if (j.type != Joint::Type::kFixed) names.push_back(j.name);
  }
  return names;
}

std::vector<std::string> RobotTree::links_moved_by(const std::vector<std::string>& joints) const {
  std::vector<std::string> moved;
  const auto contains = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  for (const Joint& j : joints_) {  // tree order: a parent's verdict comes first
    if (contains(joints, j.name) || contains(moved, j.parent)) moved.push_back(j.child);
  }
  return moved;
}

std::string RobotTree::parent_link(const std::string& link) const {
  for (const Joint& j : joints_) {
    if (j.child == link) return j.parent;
  }
  return "";
}

}  // namespace ropewrap::planning
