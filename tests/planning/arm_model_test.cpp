// The arm chains read from the YuMi URDF: FK against the test vectors of notes/yumi-model.md §8
// (KDL on the same model), limits, and the errors of a model without the named frames.

#include "planning/arm_model.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/data_paths.hpp"
#include "testing/temp_dir.hpp"

namespace ropewrap::planning {
namespace {

ArmModel arm(const std::string& tip) {
  auto a = ArmModel::load(data_path("robots/yumi/yumi.urdf"), {"world", tip});
  EXPECT_TRUE(a.ok()) << a.error().brief();
  return a.value();
}

TEST(ArmModel, LeftChainHasTheDriversJointOrderAndAbbLimits) {
  const ArmModel a = arm("gripper_l_base");
  ASSERT_EQ(a.dof(), 7);
  const std::vector<std::string> order{"yumi_joint_1_l",
                                       "yumi_joint_2_l",
                                       "yumi_joint_7_l",
                                       "yumi_joint_3_l",
                                       "yumi_joint_4_l",
                                       "yumi_joint_5_l",
                                       "yumi_joint_6_l"};
  EXPECT_EQ(a.joint_names(), order);
  EXPECT_NEAR(a.lower()[6], -3.996803987, 1e-9);  // axis 6: ±229°
  EXPECT_NEAR(a.upper()[4], 5.061454831, 1e-9);   // axis 4: ±290°
  EXPECT_NEAR(a.max_velocity()[0], 3.141592654, 1e-9);
}

struct Vector {
  std::string tip;
  std::vector<double> q;
  Eigen::Vector3d p;
};

TEST(ArmModel, ForwardKinematicsMatchesTheKdlTestVectors) {
  const std::vector<Vector> vectors{
      {"gripper_l_base", {0, 0, 0, 0, 0, 0, 0}, {0.5686, -0.0050, 0.5136}},
      {"gripper_l_base", {-1.4069, -2.0969, 0.7069, 0.2969, 0, 0, 0}, {0.3886, 0.3286, 0.2780}},
      {"gripper_l_base",
       {-1.1694, -2.3213, 1.1694, -0.3665, 0.2792, 1.2392, -0.3491},
       {0.1517, 0.3159, 0.0966}},
      {"gripper_r_base", {0, 0, 0, 0, 0, 0, 0}, {0.5685, 0.0059, 0.5146}},
      {"gripper_r_base", {1.4069, -2.0969, -0.7069, 0.2969, 0, 0, 0}, {0.3894, -0.3272, 0.2777}},
  };
  for (const auto& v : vectors) {
    const ArmModel a = arm(v.tip);
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(v.q.data(), 7);
    EXPECT_LT((a.fk(q).translation() - v.p).norm(), 2e-4) << v.tip << " " << q.transpose();
  }
}

TEST(ArmModel, JacobianMatchesFiniteDifferencesOfFk) {
  const ArmModel a = arm("gripper_l_rope");
  Eigen::VectorXd q(7);
  q << -1.2, -1.9, 0.8, 0.3, 0.4, 0.9, -0.5;
  const Jacobian J = a.jacobian(q);
  for (int i = 0; i < 7; ++i) {
    Eigen::VectorXd dq = q;
    dq[i] += 1e-7;
    const Eigen::Vector3d v = (a.fk(dq).translation() - a.fk(q).translation()) / 1e-7;
    EXPECT_LT((v - J.col(i).head<3>()).norm(), 1e-5) << "joint " << i;
  }
}

class ArmModelErrors : public testing::TempDirTest {};

TEST_F(ArmModelErrors, UnknownTipLinkIsNamed) {
  auto a = ArmModel::load(data_path("robots/yumi/yumi.urdf"), {"world", "gripper_x_rope"});
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(a.error().message.find("'gripper_x_rope'"), std::string::npos) << a.error().brief();
}

TEST_F(ArmModelErrors, TipNotBelowTheBaseIsRejected) {
  auto a = ArmModel::load(data_path("robots/yumi/yumi.urdf"), {"gripper_r_base", "gripper_l_rope"});
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("does not hang below"), std::string::npos) << a.error().brief();
}

TEST_F(ArmModelErrors, MissingAndBrokenFiles) {
  EXPECT_EQ(ArmModel::load(dir_ / "none.urdf", {"world", "x"}).error().code,
            ErrorCode::kFileNotFound);
  std::ofstream(dir_ / "bad.urdf")
      << "<robot name='x'><link name='a'/><joint name='j' type='revolute'>";
  EXPECT_EQ(ArmModel::load(dir_ / "bad.urdf", {"world", "x"}).error().code, ErrorCode::kParseError);
}

}  // namespace
}  // namespace ropewrap::planning
