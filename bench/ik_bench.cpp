// IK benchmarks (DESIGN §3.4): 10 000 random reachable poses per arm (targets = FK of joint
// values drawn uniformly within the limits), seed = middle of the joint ranges, tolerance
// 1e-5, 5 ms deadline; 7-joint, and the paper's 6-joint mode (axis 6 prescribed at the target
// configuration's value). BM_IK is ropewrap's solver, BM_IK_KDL the baseline: KDL's
// ChainIkSolverPos_NR_JL, one attempt of up to 100 iterations (in 6-joint mode axis 6's limits
// are pinned to the prescribed value). Counters: solve_rate, mean_ms per query (failures
// included). TRAC-IK publishes 99.70 % / 0.42 ms for the YuMi arm.

#include <benchmark/benchmark.h>

#include <chrono>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <random>

#include "core/data_paths.hpp"
#include "planning/detail/kdl_chain.hpp"
#include "planning/ik_solver.hpp"

namespace ropewrap::planning {
namespace {

constexpr int kQueries = 10000;

struct Targets {
  ArmModel arm;
  std::vector<Pose> poses;
  std::vector<Eigen::VectorXd> truth;
};

Targets targets(const std::string& side) {
  auto arm = ArmModel::load(data_path("robots/yumi/yumi.urdf"), {"world", "yumi_link_7_" + side});
  Targets t{arm.value(), {}, {}};
  std::mt19937_64 rng(side == "l" ? 1 : 2);
  for (int k = 0; k < kQueries; ++k) {
    Eigen::VectorXd q(t.arm.dof());
    for (int i = 0; i < q.size(); ++i) {
      q[i] = std::uniform_real_distribution<double>(t.arm.lower()[i], t.arm.upper()[i])(rng);
    }
    t.truth.push_back(q);
    t.poses.push_back(t.arm.fk(q));
  }
  return t;
}

//! Runs `solve(k)` (true when solved; it times itself through `clock`) on every target and
//! sets the counters.
template <class Solve>
void measure(benchmark::State& state, Solve solve) {
  int solved = 0;
  double total_ms = 0;
  for (auto _ : state) {
    solved = 0;
    total_ms = 0;
    for (int k = 0; k < kQueries; ++k) {
      double ms = 0;
      solved += solve(k, ms);
      total_ms += ms;
    }
  }
  state.counters["solve_rate"] = static_cast<double>(solved) / kQueries;
  state.counters["mean_ms"] = total_ms / kQueries;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void BM_IK(benchmark::State& state, const char* side, int joints) {
  const Targets t = targets(side);
  const IkSolver ik(t.arm);
  const Eigen::VectorXd mid = 0.5 * (t.arm.lower() + t.arm.upper());
  measure(state, [&](int k, double& ms) {
    std::optional<FixedJoint> fixed;
    if (joints == 6) fixed = FixedJoint{6, t.truth[k][6]};
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = ik.solve(t.poses[k], mid, fixed).ok();
    ms = ms_since(t0);
    return ok;
  });
}

void BM_IK_KDL(benchmark::State& state, const char* side, int joints) {
  const Targets t = targets(side);
  const KDL::Chain& chain = t.arm.chain().chain;
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIkSolverVel_pinv vel(chain);
  const Eigen::VectorXd mid = 0.5 * (t.arm.lower() + t.arm.upper());
  measure(state, [&](int k, double& ms) {
    KDL::JntArray lo(t.arm.dof()), hi(t.arm.dof()), seed(t.arm.dof()), out(t.arm.dof());
    lo.data = t.arm.lower();
    hi.data = t.arm.upper();
    seed.data = mid;
    if (joints == 6) lo(6) = hi(6) = seed(6) = t.truth[k][6];
    KDL::ChainIkSolverPos_NR_JL solver(chain, lo, hi, fk, vel, 100, 1e-5);
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = solver.CartToJnt(seed, detail::to_kdl(t.poses[k]), out) >= 0;
    ms = ms_since(t0);
    return ok;
  });
}

BENCHMARK_CAPTURE(BM_IK, left / 7, "l", 7)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_IK, left / 6, "l", 6)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_IK, right / 7, "r", 7)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_IK, right / 6, "r", 6)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_IK_KDL, left / 7, "l", 7)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_IK_KDL, left / 6, "l", 6)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_IK_KDL, right / 7, "r", 7)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_IK_KDL, right / 6, "r", 6)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace ropewrap::planning
