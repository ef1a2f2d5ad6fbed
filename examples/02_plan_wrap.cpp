// Example 2: one wrap's left-arm motion for a known rod. The planner searches the paper's L′/R
// pairs (L′ from 60 down to 20 mm, then R 5 mm smaller), keeps the first whose spiral and
// auxiliary motions (approach, pick, connection, release slide, withdrawal, alignment push,
// home) all solve by IK on one branch, stay within the joint limits and meet nothing, and
// times every segment.
//
//   build/bin/example_02_plan_wrap [scenario.yaml]

#include <iostream>

#include "core/data_paths.hpp"
#include "core/scenario.hpp"
#include "core/units.hpp"
#include "planning/wrap_planner.hpp"

using namespace ropewrap;

namespace {

int fail(const Error& e) {
  std::cerr << "example_02: " << e.brief() << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const auto scenario =
      load_scenario(argc > 1 ? argv[1] : data_path("scenarios/paper/rod1_rope1.yaml"));
  if (!scenario) return fail(scenario.error());
  // the rod as the scenario places it (a session plans for perception's estimate instead)
  planning::RodModel rod;
  rod.center_m = scenario->rod.center_m;
  rod.axis = scenario->rod.axis();
  rod.radius_m = scenario->rod.radius_m;
  rod.length_m = scenario->rod.length_m;
  auto planner = planning::WrapPlanner::create(
      data_path("robots/yumi/yumi.urdf"), data_path("robots/yumi/home.yaml"), rod);
  if (!planner) return fail(planner.error());

  // the paper's first wrap: R0 = 1.5 r, a0 = 20 mm; the grasp point where a straight hanging
  // rope of diameter d would have it
  planning::SpiralParams start;
  start.radius_m = 1.5 * rod.radius_m;
  start.advance_m = 0.02;
  const double d = scenario->rope.properties.diameter_m;
  auto motion = planner->plan(start, [&](const planning::SpiralParams& s) {
    return planning::geometric_grasp_point(planner->T_world_rod(), rod.radius_m, d, s);
  });
  if (!motion) return fail(motion.error());

  std::cout << "R " << m_to_mm(motion->spiral.spiral.radius_m) << " mm, L' "
            << m_to_mm(motion->spiral.spiral.lprime_m) << " mm (" << motion->spiral.rejected.size()
            << " pairs rejected first)\n";
  for (const std::string& why : motion->spiral.rejected) std::cout << "  rejected: " << why << "\n";
  for (const auto& segment : motion->segments) {
    std::cout << "  " << segment.name << ": " << segment.trajectory.duration_s() << " s, "
              << segment.trajectory.points.size() << " points\n";
  }
  std::cout << "one wrap: " << motion->duration_s() << " s of robot time\n";
  return 0;
}
