// config/default.yaml and scenario overrides: every key read, bad values named.

#include "control/controller_config.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/data_paths.hpp"
#include "planning/wrap_planner.hpp"
#include "testing/temp_dir.hpp"

namespace ropewrap::control {
namespace {

TEST(ControllerConfig, TheDefaultFileHoldsThePapersValues) {
  auto c = load_controller_config(data_path("config/default.yaml"));
  ASSERT_TRUE(c.ok()) << c.error().brief();
  EXPECT_EQ(c->K_PR_m_per_mm, 0.001);
  EXPECT_EQ(c->K_Pa_m, 0.04);
  EXPECT_EQ(c->t_R_rope_diameters, 1.5);
  EXPECT_EQ(c->t_a, 0.05);
  EXPECT_NEAR(c->a0_m, 0.020, 1e-12);
  EXPECT_EQ(c->R0_rod_radii, 1.5);
  EXPECT_NEAR(c->lprime_min_m, 0.020, 1e-12);
  EXPECT_NEAR(c->lprime_max_m, 0.060, 1e-12);
  EXPECT_EQ(c->steady_max_q_a, 0.333);  // this project's: a steady gap no wider than half the rope
  EXPECT_EQ(c->sprung_gap_excess_rope_diameters, 2.0);  // this project's: a turn that sprang
  EXPECT_NEAR(c->R_retry_step_m, 0.005, 1e-12);         // the paper's R step
  EXPECT_NEAR(c->a_unreachable_step_m, 0.005, 1e-12);   // this project's: an a the arm cannot lay
  EXPECT_NEAR(c->hold_below_rod_m,
              0.040,
              1e-12);  // this project's: the paper's 13 mm meets the left gripper
  EXPECT_NEAR(
      c->hold_along_rod_m, 0.030, 1e-12);  // this project's: clear of the left gripper at a < 0
  EXPECT_NEAR(c->collision_padding_m, 0.003, 1e-12);  // this project's: the robot's clearance
}

TEST(ControllerConfig, ScenarioOverridesReplaceKeys) {
  auto c = load_controller_config(data_path("config/default.yaml"),
                                  {{"a0_mm", "12.5"}, {"max_wraps", "4"}});
  ASSERT_TRUE(c.ok()) << c.error().brief();
  EXPECT_NEAR(c->a0_m, 0.0125, 1e-12);
  EXPECT_EQ(c->max_wraps, 4);
}

// the session and `ropewrap plan` plan with the same options (plan had kept the planner's
// L' range and no R ceiling whatever the scenario's controller map said)
TEST(ControllerConfig, ThePlannersOptionsCarryTheSearchRangeTheCeilingTheHoldAndThePadding) {
  auto c = load_controller_config(data_path("config/default.yaml"),
                                  {{"Lprime_min_mm", "25"},
                                   {"Lprime_max_mm", "45"},
                                   {"hold_below_rod_mm", "55"},
                                   {"hold_along_rod_mm", "12"},
                                   {"collision_padding_mm", "5"},
                                   {"R0_rod_radii", "1.4"}});
  ASSERT_TRUE(c.ok()) << c.error().brief();
  const planning::WrapPlannerOptions o = planner_options(c.value(), 0.017);
  EXPECT_NEAR(o.feasibility.lprime_min_m, 0.025, 1e-12);
  EXPECT_NEAR(o.feasibility.lprime_max_m, 0.045, 1e-12);
  EXPECT_NEAR(o.feasibility.radius_ceiling_m, 1.4 * 0.017, 1e-12);
  EXPECT_NEAR(o.hold.below_rod_m, 0.055, 1e-12);
  EXPECT_NEAR(o.hold.along_rod_m, 0.012, 1e-12);
  EXPECT_NEAR(o.collision_padding_m, 0.005, 1e-12);
  EXPECT_EQ(o.tip_link, planning::WrapPlannerOptions{}.tip_link);  // the rest: the planner's
}

TEST(ControllerConfig, AnUnknownKeyIsNamed) {
  auto c = load_controller_config(data_path("config/default.yaml"), {{"K_PR", "0.001"}});
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code, ErrorCode::kUnknownKey);
  EXPECT_NE(c.error().message.find("'K_PR'"), std::string::npos) << c.error().brief();
}

TEST(ControllerConfig, OutOfRangeAndNonNumericValuesAreRejected) {
  struct Case {
    const char* key;
    const char* value;
    const char* message;  // what the error must say
  };
  const Case cases[] = {
      {"K_Pa_m", "-0.04", "K_Pa_m"},
      {"t_a", "five", "t_a = 'five'"},
      {"a0_mm", "90", "a0_mm"},
      // a steady-gap limit at or below q_a_zero (0.13) would learn nothing the zero rule does not
      {"steady_max_q_a", "0.05", "steady_max_q_a must lie in (q_a_zero, 1]"},
      {"R_retry_step_mm", "-5", "R_retry_step_mm must lie in [0, 20]"},
      {"hold_below_rod_mm", "5", "hold_below_rod_mm must lie in [10, 200]"},
      {"collision_padding_mm", "25", "collision_padding_mm must lie in [0, 20]"},
  };
  for (const Case& c : cases) {
    auto r = load_controller_config(data_path("config/default.yaml"), {{c.key, c.value}});
    ASSERT_FALSE(r.ok()) << c.key << " = " << c.value;
    EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument) << r.error().brief();
    EXPECT_NE(r.error().message.find(c.message), std::string::npos) << r.error().brief();
  }
}

class ControllerConfigFile : public testing::TempDirTest {};

TEST_F(ControllerConfigFile, AMissingKeyIsNamed) {
  const auto p = dir_ / "controller_missing.yaml";
  std::ofstream(p) << "K_PR_m_per_mm: 0.001\n";
  auto c = load_controller_config(p);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code, ErrorCode::kMissingKey);
  EXPECT_NE(c.error().message.find("K_Pa_m"), std::string::npos) << c.error().brief();
}

}  // namespace
}  // namespace ropewrap::control
