#include "core/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/data_paths.hpp"

namespace ropewrap {
namespace {

const std::string kValid = R"(
name: t
seed: 7
rod: {radius_mm: 21, length_mm: 280, center_m: [0.45, 0.02, 0.40]}
rope: {preset: paracord, prewraps: 1}
camera: {position_m: [1.05, 0.02, 0.48], look_at_m: [0.45, 0.02, 0.40]}
)";

// kValid with one line replaced (the line starting with `key:`)
std::string with(const std::string& key, const std::string& line) {
  std::string s = kValid;
  const auto b = s.find("\n" + key + ":");
  const auto e = s.find('\n', b + 1);
  return s.substr(0, b + 1) + line + s.substr(e);
}

Error expect_error(const std::string& yaml, ErrorCode code, const std::string& fragment) {
  const auto r = parse_scenario(yaml, "s.yaml");
  EXPECT_FALSE(r.ok());
  if (r.ok()) return {};
  EXPECT_EQ(r.error().code, code) << r.error().brief();
  EXPECT_NE(r.error().message.find(fragment), std::string::npos) << r.error().message;
  return r.error();
}

TEST(Scenario, ParsesValuesIntoSiUnits) {
  const auto r = parse_scenario(kValid);
  ASSERT_TRUE(r.ok()) << r.error().brief();
  EXPECT_EQ(r->seed, 7u);
  EXPECT_DOUBLE_EQ(r->rod.radius_m, 0.021);
  EXPECT_DOUBLE_EQ(r->rod.length_m, 0.28);
  EXPECT_EQ(r->rope.prewraps, 1);
  EXPECT_DOUBLE_EQ(r->rope.properties.diameter_m, 0.0032);
  EXPECT_EQ(r->camera.intrinsics.width, 1280);
  EXPECT_TRUE(r->rod.axis().isApprox(Eigen::Vector3d::UnitY()));
}

TEST(Scenario, TheFixedSectionIsClampedUnlessTheRightArmIsToHoldIt) {
  const auto clamped = parse_scenario(kValid);
  ASSERT_TRUE(clamped.ok()) << clamped.error().brief();
  EXPECT_EQ(clamped->rope.hold, FixedHold::kRightGripper);
  std::string text = kValid;
  const std::string rope = "prewraps: 1}";
  text.replace(text.find(rope), rope.size(), "prewraps: 1, hold: right_arm}");
  const auto arm = parse_scenario(text);
  ASSERT_TRUE(arm.ok()) << arm.error().brief();
  EXPECT_EQ(arm->rope.hold, FixedHold::kRightArm);
  text.replace(text.find("right_arm"), 9, "left_arm");
  const auto bad = parse_scenario(text);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("right_arm"), std::string::npos) << bad.error().brief();
}

TEST(Scenario, ExplicitRopeKeysOverrideThePreset) {
  const auto r =
      parse_scenario(with("rope", "rope: {preset: yarn_light, diameter_mm: 8.5, friction: 0.9}"));
  ASSERT_TRUE(r.ok()) << r.error().brief();
  EXPECT_DOUBLE_EQ(r->rope.properties.diameter_m, 0.0085);
  EXPECT_DOUBLE_EQ(r->rope.properties.friction, 0.9);
  EXPECT_DOUBLE_EQ(r->rope.properties.bending_stiffness_Nm2,
                   rope_preset("yarn_light")->bending_stiffness_Nm2);
}

TEST(Scenario, AllPaperScenariosParse) {
  for (const char* rod : {"1", "2"}) {
    for (const char* rope : {"1", "2", "3"}) {
      const auto path =
          data_path(std::string("scenarios/paper/rod") + rod + "_rope" + rope + ".yaml");
      const auto r = load_scenario(path);
      ASSERT_TRUE(r.ok()) << path << ": " << r.error().brief();
      EXPECT_DOUBLE_EQ(r->rod.radius_m, rod[0] == '1' ? 0.021 : 0.017);
    }
  }
}

TEST(Scenario, UnknownTopLevelKeyIsNamed) {
  expect_error(kValid + "robot: yumi\n", ErrorCode::kUnknownKey, "s.yaml: robot: unknown key");
}

TEST(Scenario, UnknownNestedKeyIsNamedWithItsPath) {
  expect_error(
      with("rod",
           "rod: {radius_mm: 21, length_mm: 280, center_m: [0.45, 0.02, 0.40], colour: red}"),
      ErrorCode::kUnknownKey,
      "rod.colour: unknown key");
}

TEST(Scenario, MissingRequiredKeyIsNamed) {
  expect_error(with("rod", "rod: {length_mm: 280, center_m: [0.45, 0.02, 0.40]}"),
               ErrorCode::kMissingKey,
               "rod.radius_mm: missing, expected rod radius in mm");
}

TEST(Scenario, NegativeRadiusIsOutOfRange) {
  expect_error(with("rod", "rod: {radius_mm: -3, length_mm: 280, center_m: [0.45, 0.02, 0.40]}"),
               ErrorCode::kInvalidArgument,
               "rod.radius_mm: -3 is out of range");
}

TEST(Scenario, WrongTypeIsReportedWithTheValueSeen) {
  expect_error(with("rod", "rod: {radius_mm: thick, length_mm: 280, center_m: [0.45, 0.02, 0.40]}"),
               ErrorCode::kInvalidArgument,
               "rod.radius_mm: expected rod radius in mm, got 'thick'");
  expect_error(with("rod", "rod: {radius_mm: 21, length_mm: 280, center_m: [0.45, 0.02]}"),
               ErrorCode::kInvalidArgument,
               "a list of 3 numbers");
}

TEST(Scenario, UnknownPresetListsTheKnownOnes) {
  expect_error(with("rope", "rope: {preset: silk}"),
               ErrorCode::kInvalidArgument,
               "rope.preset: unknown value 'silk', expected yarn_light | yarn_heavy | paracord");
}

TEST(Scenario, RodTheLeftArmCannotReachIsUnreachable) {
  expect_error(with("rod", "rod: {radius_mm: 21, length_mm: 280, center_m: [0.80, 0.02, 0.40]}"),
               ErrorCode::kUnreachable,
               "outside the YuMi left arm's wrapping region");
  expect_error(with("rod", "rod: {radius_mm: 21, length_mm: 280, center_m: [0.45, 0.02, 0.10]}"),
               ErrorCode::kUnreachable,
               "z is outside");
}

TEST(Scenario, CameraThatCannotSeeTheRodIsNotVisible) {
  // looking up, over the rod
  expect_error(
      with("camera", "camera: {position_m: [1.05, 0.02, 0.48], look_at_m: [0.45, 0.02, 0.80]}"),
      ErrorCode::kNotVisible,
      "outside the 1280x720 image");
  // too close: inside the D415's Min-Z
  expect_error(
      with("camera", "camera: {position_m: [0.70, 0.02, 0.42], look_at_m: [0.45, 0.02, 0.40]}"),
      ErrorCode::kNotVisible,
      "Min-Z");
}

TEST(Scenario, NonD415ResolutionIsRejected) {
  expect_error(with("camera",
                    "camera: {width: 800, height: 600, position_m: [1.05, 0.02, 0.48], look_at_m: "
                    "[0.45, 0.02, 0.40]}"),
               ErrorCode::kInvalidArgument,
               "not a D415 colour mode");
}

TEST(Scenario, NotYamlIsAParseError) {
  expect_error("rod: [unclosed", ErrorCode::kParseError, "not valid YAML");
}

TEST(Scenario, MissingFileIsFileNotFound) {
  const auto r = load_scenario("/nonexistent/scenario.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kFileNotFound);
}

}  // namespace
}  // namespace ropewrap
