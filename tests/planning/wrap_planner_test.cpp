// One rod's wrap planner: the L′/R search from home with its climb, as the session calls it.

#include "planning/wrap_planner.hpp"

#include <gtest/gtest.h>

#include "core/data_paths.hpp"
#include "planning/wrap_motion.hpp"

namespace ropewrap::planning {
namespace {

// On the paper scenarios' rod (r 21 mm) with 6 mm of padding the gripper housing cannot lay
// R = r (FeasibilitySearch.ClimbsBack…): the planner's ceiling lets the search climb above it,
// and a ceiling given for one plan (the session's retry after a spiral lost the rope) holds it
// there.
TEST(WrapPlanner, ACeilingGivenForOnePlanStopsTheSearchClimbingAboveIt) {
  const double r = 0.021, d = 0.0032;
  WrapPlannerOptions o;
  o.feasibility.radius_ceiling_m = 1.5 * r;
  o.collision_padding_m = 0.006;
  auto planner = WrapPlanner::create(data_path("robots/yumi/yumi.urdf"),
                                     data_path("robots/yumi/home.yaml"),
                                     {{0.45, -0.04, 0.40}, Eigen::Vector3d::UnitY(), r, 0.12},
                                     o);
  ASSERT_TRUE(planner.ok()) << planner.error().brief();
  SpiralParams start;
  start.radius_m = r;
  start.lprime_m = 0.06;
  start.advance_m = 0.02;
  start.axial_origin_m = 0.03;
  const auto grasp = [&](const SpiralParams& q) {
    return geometric_grasp_point(planner->T_world_rod(), r, d, q);
  };

  auto climbed = planner->plan(start, grasp);
  ASSERT_TRUE(climbed.ok()) << climbed.error().brief();
  EXPECT_GT(climbed->spiral.spiral.radius_m, r);

  auto held = planner->plan(start, grasp, r);
  ASSERT_FALSE(held.ok());
  EXPECT_EQ(held.error().code, ErrorCode::kUnreachable);
  EXPECT_NE(held.error().message.find("(R from 21 mm down to r):"), std::string::npos)
      << held.error().message;

  // the options' ceiling is back for the next plan
  auto again = planner->plan(start, grasp);
  ASSERT_TRUE(again.ok()) << again.error().brief();
  EXPECT_DOUBLE_EQ(again->spiral.spiral.radius_m, climbed->spiral.spiral.radius_m);
}

}  // namespace
}  // namespace ropewrap::planning
