#include "planning/collision_checker.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <random>
#include <set>
#include <sstream>

#include "core/check.hpp"
#include "core/units.hpp"

namespace ropewrap::planning {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> geometry(const CollisionPrimitive& p, double pad) {
  switch (p.shape) {
    case CollisionPrimitive::Shape::kBox:
      return std::make_shared<fcl::Boxd>(
          p.size.x() + 2 * pad, p.size.y() + 2 * pad, p.size.z() + 2 * pad);
    case CollisionPrimitive::Shape::kCylinder:
      return std::make_shared<fcl::Cylinderd>(p.size.x() + pad, p.size.y() + 2 * pad);
    case CollisionPrimitive::Shape::kSphere:
      return std::make_shared<fcl::Sphered>(p.size.x() + pad);
  }
  return nullptr;
}

fcl::Transform3d to_fcl(const Pose& T) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = T.linear();
  t.translation() = T.translation();
  return t;
}

struct Owned {
  std::string name;  // link or environment body
  std::unique_ptr<fcl::CollisionObjectd> object;
  Pose T_link_geom{Pose::Identity()};
};

struct Hit {
  const std::map<const fcl::CollisionObjectd*, std::string>* names;
  const fcl::CollisionObjectd* self;
  //! static objects this moving one may touch, sorted (null: none); pointers, not the names'
  //! string pairs, because this runs for every broad-phase pair of every checked point
  const std::vector<const fcl::CollisionObjectd*>* allowed;
  std::optional<std::string> other;
  std::set<std::string>* all{nullptr};  // collect every contact instead of stopping
};

bool on_pair(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto* h = static_cast<Hit*>(data);
  const fcl::CollisionObjectd* other = a == h->self ? b : a;
  if (h->allowed && std::binary_search(h->allowed->begin(), h->allowed->end(), other)) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  if (fcl::collide(a, b, request, result) > 0) {
    if (h->all) {
      h->all->insert(h->names->at(other));
      return false;
    }
    h->other = h->names->at(other);
    return true;  // stop
  }
  return false;
}

}  // namespace

EnvironmentBody rod_body(const Pose& T_world_rod, double radius_m, double length_m) {
  EnvironmentBody b;
  b.name = "rod";
  b.primitive.shape = CollisionPrimitive::Shape::kCylinder;
  b.primitive.size = Eigen::Vector3d(radius_m, length_m, 0);
  Pose z_to_y = Pose::Identity();
  z_to_y.linear() = Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitX())
                        .toRotationMatrix();  // cylinder z -> rod y
  b.primitive.T_link_geom = T_world_rod * z_to_y;
  return b;
}

EnvironmentBody table_body() {
  EnvironmentBody b;
  b.name = "table";
  b.primitive.shape = CollisionPrimitive::Shape::kBox;
  b.primitive.size = Eigen::Vector3d(2.0, 2.0, 0.04);
  b.primitive.T_link_geom = Pose::Identity();
  b.primitive.T_link_geom.translation() = Eigen::Vector3d(0.5, 0, -0.02);
  return b;
}

struct CollisionChecker::Impl {
  const RobotTree* tree{nullptr};
  std::vector<std::string> moving_joints;
  std::vector<Owned> moving;  // moving links' primitives
  std::map<std::size_t, Pose>
      tip_rigid;               // index into `moving` -> T_tip_link of links rigid with the tip
  std::vector<Owned> statics;  // the rest and the environment
  std::map<const fcl::CollisionObjectd*, std::string> names;
  std::set<std::pair<std::string, std::string>> allowed;  // (moving link, static body)
  std::vector<std::vector<const fcl::CollisionObjectd*>>
      allowed_objects;  // per moving object: `allowed`, sorted
  fcl::DynamicAABBTreeCollisionManagerd manager;

  std::vector<double> q_all;            // every joint's value by RobotTree::joint_index
  std::vector<int> moving_joint_index;  // the arm's joints in q_all
  std::vector<int> moving_link_index;   // per moving object: its link's RobotTree::link_index
  std::vector<Pose> poses;              // scratch: every link's pose

  //! Poses the moving links at q; calls `each(i, object)` per moving object until it returns true.
  template <class F>
  void pose_moving(const Eigen::VectorXd& q, F each) {
    for (std::size_t i = 0; i < moving_joint_index.size(); ++i)
      q_all[moving_joint_index[i]] = q[static_cast<int>(i)];
    tree->link_poses(q_all, poses);
    for (std::size_t i = 0; i < moving.size(); ++i) {
      Owned& o = moving[i];
      o.object->setTransform(to_fcl(poses[moving_link_index[i]] * o.T_link_geom));
      o.object->computeAABB();
      if (each(i, o)) return;
    }
  }
};

CollisionChecker::CollisionChecker() : impl_(std::make_unique<Impl>()) {}
CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;

Result<CollisionChecker> CollisionChecker::create(const RobotTree& tree,
                                                  const ArmModel& arm,
                                                  const std::map<std::string, double>& fixed_joints,
                                                  const std::vector<EnvironmentBody>& environment,
                                                  double pad) {
  const std::vector<std::string>& moving_joints = arm.joint_names();
  if (!(pad >= 0 && pad <= 0.05)) {
    return make_error(ErrorCode::kInvalidArgument,
                      "collision padding " + std::to_string(pad) + " m, expected in [0, 0.05]");
  }
  const auto all = tree.joint_names();
  for (const auto& j : moving_joints) {
    if (std::find(all.begin(), all.end(), j) == all.end()) {
      return make_error(ErrorCode::kInvalidArgument,
                        "joint '" + j + "' is not a movable joint of the robot model");
    }
  }
  CollisionChecker c;
  Impl& m = *c.impl_;
  m.tree = &tree;
  m.moving_joints = moving_joints;
  m.q_all.assign(tree.joint_count(), 0.0);
  for (const auto& [name, value] : fixed_joints) {
    if (const int j = tree.joint_index(name); j >= 0) m.q_all[j] = value;
  }
  for (const auto& name : moving_joints) m.moving_joint_index.push_back(tree.joint_index(name));
  const auto moved = tree.links_moved_by(moving_joints);
  const auto poses = tree.link_poses(fixed_joints);
  for (const RobotLink& link : tree.links()) {
    const bool is_moving = std::find(moved.begin(), moved.end(), link.name) != moved.end();
    for (const CollisionPrimitive& p : link.primitives) {
      Owned o{link.name, std::make_unique<fcl::CollisionObjectd>(geometry(p, pad)), p.T_link_geom};
      o.object->setTransform(to_fcl(poses.at(link.name) * p.T_link_geom));
      o.object->computeAABB();
      m.names[o.object.get()] = link.name;
      if (is_moving) m.moving_link_index.push_back(tree.link_index(link.name));
      (is_moving ? m.moving : m.statics).push_back(std::move(o));
    }
  }
  const auto rigid = tree.links_moved_by({moving_joints.back()});
  const auto tip = poses.find(arm.spec().tip_link);
  for (std::size_t i = 0; tip != poses.end() && i < m.moving.size(); ++i) {
    if (std::find(rigid.begin(), rigid.end(), m.moving[i].name) != rigid.end()) {
      m.tip_rigid[i] = tip->second.inverse() * poses.at(m.moving[i].name);
    }
  }
  for (const EnvironmentBody& b : environment) {
    // not grown: the padding is the robot's (header)
    Owned o{b.name,
            std::make_unique<fcl::CollisionObjectd>(geometry(b.primitive, 0.0)),
            Pose::Identity()};
    o.object->setTransform(to_fcl(b.primitive.T_link_geom));
    o.object->computeAABB();
    m.names[o.object.get()] = b.name;
    m.statics.push_back(std::move(o));
  }
  std::vector<fcl::CollisionObjectd*> objs;
  for (auto& s : m.statics) objs.push_back(s.object.get());
  m.manager.registerObjects(objs);
  m.manager.setup();
  // always-in-contact pairs from seeded random configurations
  std::mt19937_64 rng(0x5eed);
  std::map<std::pair<std::string, std::string>, int> count;
  constexpr int kSamples = 200;
  for (int k = 0; k < kSamples; ++k) {
    Eigen::VectorXd q(arm.dof());
    for (int i = 0; i < arm.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(arm.lower()[i], arm.upper()[i])(rng);
    std::set<std::pair<std::string, std::string>> seen;
    m.pose_moving(q, [&](std::size_t, Owned& o) {
      std::set<std::string> others;
      Hit hit{&m.names, o.object.get(), nullptr, std::nullopt, &others};
      m.manager.collide(o.object.get(), &hit, on_pair);
      for (const auto& other : others) seen.insert({o.name, other});
      return false;
    });
    for (const auto& p : seen) ++count[p];
  }
  for (const auto& [pair, n] : count) {
    if (n >= 0.95 * kSamples) m.allowed.insert(pair);
  }
  for (const Owned& o : m.moving) {
    std::vector<const fcl::CollisionObjectd*> objects;
    for (const Owned& st : m.statics) {
      if (m.allowed.count({o.name, st.name})) objects.push_back(st.object.get());
    }
    std::sort(objects.begin(), objects.end());
    m.allowed_objects.push_back(std::move(objects));
  }
  return c;
}

std::vector<std::pair<std::string, std::string>> CollisionChecker::allowed_pairs() const {
  return {impl_->allowed.begin(), impl_->allowed.end()};
}

std::optional<std::string> CollisionChecker::first_contact(const Eigen::VectorXd& q) const {
  Impl& m = *impl_;
  ROPEWRAP_CHECK(q.size() == static_cast<Eigen::Index>(m.moving_joints.size()),
                 "first_contact: q has the wrong size");
  std::optional<std::string> contact;
  m.pose_moving(q, [&](std::size_t i, Owned& o) {
    Hit hit{&m.names, o.object.get(), &m.allowed_objects[i], std::nullopt, nullptr};
    m.manager.collide(o.object.get(), &hit, on_pair);
    if (hit.other) contact = o.name + " touches " + *hit.other;
    return contact.has_value();
  });
  return contact;
}

std::optional<std::string> first_contact_along(const CollisionChecker& collisions,
                                               const JointTrajectory& t,
                                               double max_step_rad) {
  for (std::size_t i : points_to_check(t, max_step_rad)) {
    if (auto c = collisions.first_contact(t.points[i].q)) {
      std::ostringstream m;
      m.precision(3);
      m << *c << " at t = " << t.points[i].time_s << " s of " << t.duration_s() << " s";
      return m.str();
    }
  }
  return std::nullopt;
}

std::optional<std::string> CollisionChecker::first_contact_at_tip(const Pose& T_world_tip) const {
  Impl& m = *impl_;
  for (const auto& [i, T_tip_link] : m.tip_rigid) {
    Owned& o = m.moving[i];
    o.object->setTransform(to_fcl(T_world_tip * T_tip_link * o.T_link_geom));
    o.object->computeAABB();
    Hit hit{&m.names, o.object.get(), &m.allowed_objects[i], std::nullopt, nullptr};
    m.manager.collide(o.object.get(), &hit, on_pair);
    if (hit.other) return o.name + " touches " + *hit.other;
  }
  return std::nullopt;
}

}  // namespace ropewrap::planning
