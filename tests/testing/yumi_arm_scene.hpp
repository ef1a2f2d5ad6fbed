#pragma once
// One YuMi arm from robots/yumi for planning tests: the chain from the world to `tip`, the whole
// robot tree, an IK solver, and the robot's home joints (all of them, and the arm's in chain
// order).

#include <Eigen/Core>
#include <string>

#include "core/data_paths.hpp"
#include "core/joint_values.hpp"
#include "planning/arm_model.hpp"
#include "planning/ik_solver.hpp"
#include "planning/robot_tree.hpp"

namespace ropewrap::testing {

struct YumiArmScene {
  explicit YumiArmScene(const std::string& tip)
      : arm(planning::ArmModel::load(data_path("robots/yumi/yumi.urdf"), {"world", tip}).value()) {}
  planning::ArmModel arm;
  planning::RobotTree tree =
      planning::RobotTree::load(data_path("robots/yumi/yumi.urdf").string()).value();
  planning::IkSolver ik{arm};
  JointValues home_joints = load_joint_values(data_path("robots/yumi/home.yaml")).value();
  Eigen::VectorXd home = select_joints(home_joints, arm.joint_names()).value();
};

}  // namespace ropewrap::testing
