#include "planning/arm_model.hpp"

#include <urdf_model/model.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "core/check.hpp"
#include "core/urdf_file.hpp"
#include "planning/detail/kdl_chain.hpp"

namespace ropewrap::planning {

struct ArmModel::Data {
  ArmSpec spec;
  Chain chain;
  std::vector<std::string> names;
  Eigen::VectorXd lower, upper, velocity;
};

namespace {

KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(
      KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
      KDL::Vector(p.position.x, p.position.y, p.position.z));
}

}  // namespace

Result<ArmModel> ArmModel::load(const std::filesystem::path& urdf_path, const ArmSpec& spec) {
  auto loaded = load_urdf(urdf_path);
  if (!loaded) return loaded.error();
  const std::shared_ptr<urdf::ModelInterface> model = loaded.value();
  for (const std::string* l : {&spec.base_link, &spec.tip_link}) {
    if (!model->getLink(*l)) {
      return make_error(ErrorCode::kInvalidArgument,
                        urdf_path.string() + " has no link '" + *l + "'");
    }
  }
  // walk up from the tip to the base
  std::vector<urdf::JointConstSharedPtr> joints;
  for (urdf::LinkConstSharedPtr l = model->getLink(spec.tip_link); l->name != spec.base_link;
       l = l->getParent()) {
    if (!l->parent_joint) {
      return make_error(ErrorCode::kInvalidArgument,
                        "link '" + spec.tip_link + "' does not hang below '" + spec.base_link +
                            "' in " + urdf_path.string());
    }
    joints.push_back(l->parent_joint);
  }
  auto data = std::make_shared<Data>();
  data->spec = spec;
  std::vector<double> lo, hi, vel;
  for (auto it = joints.rbegin(); it != joints.rend(); ++it) {
    const urdf::Joint& j = **it;
    const KDL::Frame F = to_kdl(j.parent_to_joint_origin_transform);
    const KDL::Vector axis = F.M * KDL::Vector(j.axis.x, j.axis.y, j.axis.z);
    KDL::Joint kj(j.name, KDL::Joint::None);
    if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::PRISMATIC) {
      if (!j.limits || !(j.limits->upper > j.limits->lower)) {
        return make_error(ErrorCode::kInvalidArgument,
                          "joint '" + j.name + "' has no limits or an empty range");
      }
      kj =
          KDL::Joint(j.name,
                     F.p,
                     axis,
                     j.type == urdf::Joint::REVOLUTE ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
      data->names.push_back(j.name);
      lo.push_back(j.limits->lower);
      hi.push_back(j.limits->upper);
      vel.push_back(j.limits->velocity > 0 ? j.limits->velocity : 1.0);
    } else if (j.type != urdf::Joint::FIXED) {
      return make_error(ErrorCode::kInvalidArgument,
                        "joint '" + j.name +
                            "' is continuous, floating or planar; an arm chain takes revolute, "
                            "prismatic and fixed joints");
    }
    data->chain.chain.addSegment(KDL::Segment(j.child_link_name, kj, F));
  }
  if (data->names.empty()) {
    return make_error(
        ErrorCode::kInvalidArgument,
        "no movable joint between '" + spec.base_link + "' and '" + spec.tip_link + "'");
  }
  const auto vec = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()).eval();
  };
  data->lower = vec(lo);
  data->upper = vec(hi);
  data->velocity = vec(vel);
  ArmModel m;
  m.data_ = std::move(data);
  return m;
}

int ArmModel::dof() const { return static_cast<int>(data_->names.size()); }
const std::vector<std::string>& ArmModel::joint_names() const { return data_->names; }
const Eigen::VectorXd& ArmModel::lower() const { return data_->lower; }
const Eigen::VectorXd& ArmModel::upper() const { return data_->upper; }
const Eigen::VectorXd& ArmModel::max_velocity() const { return data_->velocity; }
const ArmSpec& ArmModel::spec() const { return data_->spec; }
const ArmModel::Chain& ArmModel::chain() const { return data_->chain; }

Pose ArmModel::fk(const Eigen::VectorXd& q) const {
  ROPEWRAP_CHECK(q.size() == dof(), "ArmModel::fk: q has the wrong size");
  KDL::ChainFkSolverPos_recursive solver(data_->chain.chain);
  KDL::JntArray jq(dof());
  jq.data = q;
  KDL::Frame F;
  solver.JntToCart(jq, F);
  return detail::to_pose(F);
}

Jacobian ArmModel::jacobian(const Eigen::VectorXd& q) const {
  ROPEWRAP_CHECK(q.size() == dof(), "ArmModel::jacobian: q has the wrong size");
  KDL::ChainJntToJacSolver solver(data_->chain.chain);
  KDL::JntArray jq(dof());
  jq.data = q;
  KDL::Jacobian J(dof());
  solver.JntToJac(jq, J);
  return J.data;
}

bool ArmModel::within_limits(const Eigen::VectorXd& q, double tol) const {
  return q.size() == dof() && (q.array() >= data_->lower.array() - tol).all() &&
         (q.array() <= data_->upper.array() + tol).all();
}

}  // namespace ropewrap::planning
