// Motion generation for one wrap (DESIGN §3.4, BM_MotionGeneration): the L'/R feasibility search
// from the paper's first guess R0 = 1.5 r, L' = 60 mm, each candidate with the spiral's IK (71
// waypoints, 6-joint mode), the approach, pick, connection, release, withdrawal and alignment
// motions, time parameterisation and collision checks of every trajectory point. The rod is
// 120 mm long with its +y end beyond the wrap so that a wrap is feasible (at the paper
// scenarios' 280 mm rod the forearm crosses the rod: docs/planning.md). The paper: 2.30 s.

#include <benchmark/benchmark.h>

#include "core/data_paths.hpp"
#include "core/joint_values.hpp"
#include "planning/wrap_motion.hpp"
#include "planning/wrap_planner.hpp"

namespace ropewrap::planning {
namespace {

// One wrap's motion on the benchmark rod, the search starting at `radius_m` and allowed to climb
// back up to R0 = 1.5 r (what the session asks for), the robot padded by `padding_m`.
void plan_motion_repeatedly(benchmark::State& state,
                            double radius_m,
                            double padding_m = WrapPlannerOptions{}.collision_padding_m) {
  const auto urdf = data_path("robots/yumi/yumi.urdf");
  auto arm = ArmModel::load(urdf, {"world", "gripper_l_rope"});
  auto tree = RobotTree::load(urdf.string());
  if (!arm || !tree) {
    state.SkipWithError("cannot load the robot model");
    return;
  }
  const IkSolver ik(arm.value(), WrapPlannerOptions{}.ik);  // the planner's IK budget
  const auto home_joints = load_joint_values(data_path("robots/yumi/home.yaml")).value();
  const Eigen::VectorXd home = select_joints(home_joints, arm->joint_names()).value();
  const Pose rod = rod_frame({0.45, -0.04, 0.40}, Eigen::Vector3d::UnitY());
  auto cc = CollisionChecker::create(tree.value(),
                                     arm.value(),
                                     home_joints,
                                     {rod_body(rod, 0.021, 0.12), table_body()},
                                     padding_m);
  SpiralParams start;
  start.radius_m = radius_m;
  start.lprime_m = 0.06;
  start.advance_m = 0.02;
  start.axial_origin_m = 0.03;
  FeasibilityOptions search;
  search.radius_ceiling_m = 1.5 * 0.021;
  const auto grasp_at = [&](const SpiralParams& s) {
    return geometric_grasp_point(rod, 0.021, 0.007, s);
  };
  int pairs = 0;
  double R = 0;
  for (auto _ : state) {
    auto f = plan_wrap_motion(ik, cc.value(), rod, 0.021, start, home, grasp_at, search);
    if (!f) {
      state.SkipWithError(f.error().brief().c_str());
      return;
    }
    pairs = static_cast<int>(f->spiral.rejected.size()) + 1;
    R = f->spiral.spiral.radius_m;
    benchmark::DoNotOptimize(f);
  }
  state.counters["pairs_tried"] = pairs;
  state.counters["R_mm"] = 1e3 * R;
  state.counters["paper_ms"] = 2300;
}

// From the paper's first guess R0 = 1.5 r, L' = 60 mm.
void BM_MotionGeneration(benchmark::State& state) { plan_motion_repeatedly(state, 1.5 * 0.021); }
BENCHMARK(BM_MotionGeneration)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// The radial rule asked for R = r on a robot that keeps 6 mm from the rod: its gripper housing
// cannot lay R = r, nothing from r down is feasible, and the search climbs back in 2 mm steps
// (docs/control.md): what a request the arm cannot lay costs.
void BM_MotionGenerationClimb(benchmark::State& state) {
  plan_motion_repeatedly(state, 0.021, 0.006);
}
BENCHMARK(BM_MotionGenerationClimb)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
}  // namespace ropewrap::planning
