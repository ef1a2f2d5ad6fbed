// Named joint values from YAML (robots/yumi/home.yaml and bad files).

#include "core/joint_values.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/data_paths.hpp"
#include "testing/temp_dir.hpp"

namespace ropewrap {
namespace {

class JointValuesFile : public testing::TempDirTest {};

TEST_F(JointValuesFile, YumiHomeHasBothArmsAndSelectsInChainOrder) {
  auto v = load_joint_values(data_path("robots/yumi/home.yaml"));
  ASSERT_TRUE(v.ok()) << v.error().brief();
  EXPECT_EQ(v->size(), 14u);
  auto q = select_joints(v.value(), {"yumi_joint_1_l", "yumi_joint_7_l"});
  ASSERT_TRUE(q.ok());
  EXPECT_DOUBLE_EQ(q.value()[0], -1.4069);
  EXPECT_DOUBLE_EQ(q.value()[1], 0.7069);
}

TEST_F(JointValuesFile, MissingJointAndBadValuesAreNamed) {
  EXPECT_EQ(select_joints({}, {"j"}).error().code, ErrorCode::kMissingKey);
  std::ofstream(dir_ / "bad.yaml") << "a: 1\nb: .nan\n";
  auto v = load_joint_values(dir_ / "bad.yaml");
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.error().message.find("'b'"), std::string::npos) << v.error().brief();
  EXPECT_EQ(load_joint_values(dir_ / "none.yaml").error().code, ErrorCode::kFileNotFound);
}

}  // namespace
}  // namespace ropewrap
