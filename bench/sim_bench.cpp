// Simulator benchmarks: one D415 frame (render + noise) and one scripted wrap per preset.

#include <benchmark/benchmark.h>

#include "sim/scripted_wrap.hpp"
#include "sim/sim_world.hpp"
#include "sim/wrap_sweep.hpp"

namespace ropewrap::sim {
namespace {

// One RGB + depth frame at 1280x720: render, read back, D415 noise model.
void BM_RenderFrame(benchmark::State& state) {
  auto sc = sweep_scenario("yarn_light", 0.021);
  auto world = SimWorld::create(sc.value(), {}, {false, 0.021, 0.06});
  if (!world) {
    state.SkipWithError(world.error().brief().c_str());
    return;
  }
  std::uint64_t seed = 1;
  for (auto _ : state) {
    auto f = world.value()->capture(seed++);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// One scripted wrap (settle, spiral, release slide, withdraw, settle: 11 s simulated) from one
// pre-wrap on the 21 mm rod at a = 10 mm, R = r_rod, L' = 60 mm. Counter rtf = sim time / wall.
void BM_SimWrap(benchmark::State& state, const char* preset) {
  double sim_s = 0, wall_s = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto sc = sweep_scenario(preset, 0.021);
    SimOptions o;
    o.render = false;
    auto world = SimWorld::create(sc.value(), o, {true, 0.021, 0.06});
    state.ResumeTiming();
    planning::SpiralParams spiral;
    spiral.radius_m = 0.021;
    spiral.lprime_m = 0.06;
    spiral.advance_m = 0.010;
    auto out = run_scripted_wrap(*world.value(), spiral);
    if (!out) {
      state.SkipWithError(out.error().brief().c_str());
      return;
    }
    sim_s += out->sim_time_s;
    wall_s += out->wall_time_s;
  }
  state.counters["rtf"] = sim_s / wall_s;
}
BENCHMARK_CAPTURE(BM_SimWrap, yarn_light, "yarn_light")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_SimWrap, yarn_heavy, "yarn_heavy")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_SimWrap, paracord, "paracord")->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace ropewrap::sim
