#include "planning/wrap_planner.hpp"

#include <cmath>
#include <optional>

#include "core/joint_values.hpp"
#include "planning/robot_tree.hpp"

namespace ropewrap::planning {

struct WrapPlanner::Impl {
  RodModel rod;
  WrapPlannerOptions options;
  Pose T_world_rod{Pose::Identity()};
  std::optional<RobotTree> tree;  // the collision checker points into it: Impl never moves
  std::optional<IkSolver> ik;
  std::optional<CollisionChecker> collisions;
  std::optional<IkSolver> hold_ik;  // the right arm
  std::map<std::string, double> home_joints;
  Eigen::VectorXd home;

  //! `arm` moving against the rest of the robot at `fixed_joints`, the rod and the table.
  Result<CollisionChecker> checker(const ArmModel& arm,
                                   const std::map<std::string, double>& fixed_joints) const {
    return CollisionChecker::create(
        *tree,
        arm,
        fixed_joints,
        {rod_body(T_world_rod, rod.radius_m, rod.length_m), table_body()},
        options.collision_padding_m);
  }
};

WrapPlanner::WrapPlanner() : impl_(std::make_unique<Impl>()) {}
WrapPlanner::~WrapPlanner() = default;
WrapPlanner::WrapPlanner(WrapPlanner&&) noexcept = default;
WrapPlanner& WrapPlanner::operator=(WrapPlanner&&) noexcept = default;

Result<WrapPlanner> WrapPlanner::create(const std::filesystem::path& urdf,
                                        const std::filesystem::path& home_yaml,
                                        const RodModel& rod,
                                        const WrapPlannerOptions& options) {
  if (!rod.center_m.allFinite() || !(rod.axis.norm() > 1e-9) || !(rod.radius_m > 0) ||
      !(rod.length_m > 0) || !std::isfinite(rod.radius_m) || !std::isfinite(rod.length_m)) {
    return make_error(
        ErrorCode::kInvalidArgument,
        "rod: expected a finite centre, a non-zero axis and a positive radius and length");
  }
  WrapPlanner p;
  Impl& s = *p.impl_;
  s.rod = rod;
  s.options = options;
  auto arm = ArmModel::load(urdf, {"world", options.tip_link});
  if (!arm) return arm.error();
  auto tree = RobotTree::load(urdf.string());
  if (!tree) return tree.error();
  s.tree = std::move(tree).value();
  auto home_joints = load_joint_values(home_yaml);
  if (!home_joints) return home_joints.error();
  s.home_joints = home_joints.value();
  auto home = select_joints(s.home_joints, arm->joint_names());
  if (!home) return home.error();
  s.home = home.value();
  s.T_world_rod = rod_frame(rod.center_m, rod.axis.normalized());
  auto cc = s.checker(arm.value(), s.home_joints);
  if (!cc) return cc.error();
  s.collisions = std::move(cc).value();
  s.ik.emplace(std::move(arm).value(), options.ik);
  auto hold_arm = ArmModel::load(urdf, {"world", options.hold_tip_link});
  if (!hold_arm) return hold_arm.error();
  s.hold_ik.emplace(std::move(hold_arm).value(), options.ik);
  return p;
}

Result<WrapMotion> WrapPlanner::plan(
    const SpiralParams& start,
    const std::function<Eigen::Vector3d(const SpiralParams&)>& grasp_point,
    std::optional<double> radius_ceiling_m) const {
  const Impl& s = *impl_;
  FeasibilityOptions feasibility = s.options.feasibility;
  if (radius_ceiling_m) feasibility.radius_ceiling_m = *radius_ceiling_m;
  return plan_wrap_motion(*s.ik,
                          *s.collisions,
                          s.T_world_rod,
                          s.rod.radius_m,
                          start,
                          s.home,
                          grasp_point,
                          feasibility,
                          s.options.aux);
}

Result<std::vector<JointTrajectory>> WrapPlanner::plan_spiral_exit(const WrapMotion& motion,
                                                                   double stop_s) const {
  const Impl& s = *impl_;
  return planning::plan_spiral_exit(*s.ik, *s.collisions, motion, stop_s, s.options.feasibility);
}

Result<FixedSectionHold> WrapPlanner::hold_fixed_section(double rope_diameter_m, double axial_m) {
  Impl& s = *impl_;
  const ArmModel& right = s.hold_ik->arm();
  auto right_home = select_joints(s.home_joints, right.joint_names());
  if (!right_home) return right_home.error();
  // the right arm moves; the left stays at home
  auto cc = s.checker(right, s.home_joints);
  if (!cc) return cc.error();
  auto hold = plan_fixed_section_hold(*s.hold_ik,
                                      cc.value(),
                                      s.T_world_rod,
                                      s.rod.radius_m,
                                      rope_diameter_m,
                                      axial_m,
                                      right_home.value(),
                                      s.options.hold,
                                      s.options.feasibility);
  if (!hold) return hold.error();
  // from now on the left arm plans around the right arm where it holds
  std::map<std::string, double> holding = s.home_joints;
  const Eigen::VectorXd& q = hold->pick.points.back().q;
  for (std::size_t j = 0; j < right.joint_names().size(); ++j)
    holding[right.joint_names()[j]] = q[static_cast<int>(j)];
  auto left_cc = s.checker(s.ik->arm(), holding);
  if (!left_cc) return left_cc.error();
  s.collisions = std::move(left_cc).value();
  return hold;
}

const ArmModel& WrapPlanner::hold_arm() const { return impl_->hold_ik->arm(); }
const ArmModel& WrapPlanner::arm() const { return impl_->ik->arm(); }
const Pose& WrapPlanner::T_world_rod() const { return impl_->T_world_rod; }
const RodModel& WrapPlanner::rod() const { return impl_->rod; }
const std::map<std::string, double>& WrapPlanner::home_joints() const { return impl_->home_joints; }
const Eigen::VectorXd& WrapPlanner::home() const { return impl_->home; }

}  // namespace ropewrap::planning
