// Perception benchmarks on fixed simulated 1280x720 frames (DESIGN §3.4): rod estimation, rope
// estimation, grasp selection and wrap quality, each with the paper's time (i5-7500 + GTX
// 1050 Ti, Table IV) as counter paper_ms and speedup = paper_ms / measured mean.
//
// The frames are rendered once per process from the Rod1 x Rope1 paper scenario: the unwrapped
// drape (rod, rope, grasp) and the scene after one scripted wrap at a = 20 mm (wrap quality, with
// the clamp's section left out of the height as the session leaves it).

#include <benchmark/benchmark.h>

#include <chrono>
#include <optional>

#include "core/data_paths.hpp"
#include "core/fiducial_marker.hpp"
#include "core/scenario.hpp"
#include "perception/grasp_selection.hpp"
#include "perception/rod_estimation.hpp"
#include "perception/rope_estimation.hpp"
#include "perception/wrap_quality.hpp"
#include "sim/scripted_wrap.hpp"
#include "sim/sim_world.hpp"

namespace ropewrap::perception {
namespace {

struct Frames {
  RgbdFrame drape, after_wrap;
  Eigen::Vector3d p_world_marker;
  RodEstimate rod;
  RopeEstimate rope;
  HeldSection clamped;  // the clamp's section, which the session leaves out of the height
};

//! Renders the frames on first use; an error message when the simulator cannot.
const Frames* frames(std::string& error) {
  static std::optional<Frames> f;
  static std::string failure;
  static bool tried = false;
  if (!tried) {
    tried = true;
    auto sc = load_scenario(data_path("scenarios/paper/rod1_rope1.yaml"));
    auto marker = load_fiducial_marker(data_path("robots/yumi/marker.yaml"));
    if (!sc || !marker) {
      failure = "cannot load the scenario or marker";
      error = failure;
      return nullptr;
    }
    auto marker_pose = marker_world_pose(marker.value(), data_path("robots/yumi/yumi.urdf"));
    if (!marker_pose) {
      failure = marker_pose.error().brief();
      error = failure;
      return nullptr;
    }
    Frames out;
    out.p_world_marker = marker_pose->translation();
    planning::SpiralParams spiral;
    spiral.radius_m = sc->rod.radius_m;
    spiral.lprime_m = 0.06;
    spiral.advance_m = 0.020;
    auto world = sim::SimWorld::create(sc.value(), {}, {true, spiral.radius_m, spiral.lprime_m});
    if (!world) {
      failure = world.error().brief();
      error = failure;
      return nullptr;
    }
    auto drape = world.value()->capture(1);
    auto wrap = sim::run_scripted_wrap(*world.value(), spiral);
    auto after = world.value()->capture(2);
    if (!drape || !wrap || !after) {
      failure = "the simulated wrap for the benchmark frames failed";
      error = failure;
      return nullptr;
    }
    out.drape = drape.value();
    out.after_wrap = after.value();
    auto rod = estimate_rod(
        out.drape, *out.drape.T_world_camera, out.p_world_marker, RodEstimationConfig{});
    auto rope = rod ? estimate_rope(out.drape, rod.value(), RopeEstimationConfig{})
                    : Result<RopeEstimate>(rod.error());
    if (!rope) {
      failure = rope.error().brief();
      error = failure;
      return nullptr;
    }
    out.rod = rod.value();
    out.rope = rope.value();
    // where the clamp holds the section (the simulator's weld of the rope's end), from the rod's
    // axis height down to it, as the session hands it to the wrap check
    const Eigen::Vector3d end = world.value()->rope_centreline().front();
    out.clamped = {Eigen::Vector3d(end.x(), end.y(), out.rod.center_world.z()), end};
    f = std::move(out);
  }
  error = failure;
  return f ? &*f : nullptr;
}

//! Runs `step` per iteration and reports paper_ms and speedup.
template <class Step>
void run(benchmark::State& state, double paper_ms, Step step) {
  std::string error;
  const Frames* f = frames(error);
  if (!f) {
    state.SkipWithError(error.c_str());
    return;
  }
  double total_ms = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!step(*f)) {
      state.SkipWithError("the perception step failed on the benchmark frame");
      return;
    }
    total_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["paper_ms"] = paper_ms;
  state.counters["speedup"] = paper_ms / (total_ms / static_cast<double>(state.iterations()));
}

void BM_RodEstimation(benchmark::State& state) {
  run(state, 13200, [](const Frames& f) {
    auto r =
        estimate_rod(f.drape, *f.drape.T_world_camera, f.p_world_marker, RodEstimationConfig{});
    benchmark::DoNotOptimize(r);
    return r.ok();
  });
}
BENCHMARK(BM_RodEstimation)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_RopeEstimation(benchmark::State& state) {
  run(state, 1040, [](const Frames& f) {
    auto r = estimate_rope(f.drape, f.rod, RopeEstimationConfig{});
    benchmark::DoNotOptimize(r);
    return r.ok();
  });
}
BENCHMARK(BM_RopeEstimation)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_GraspSelection(benchmark::State& state) {
  run(state, 4450, [](const Frames& f) {
    const HueSegmenter segmenter(f.rope.hue, RopeEstimationConfig{}.gate);
    GraspRequest request;
    request.l_gp_active_m = 2 * 3.14159265358979 * 1.5 * f.rod.radius_m + 0.06;
    auto g = select_grasp(f.drape, f.rod, f.rope, request, GraspSelectionConfig{}, segmenter);
    benchmark::DoNotOptimize(g);
    return g.ok();
  });
}
BENCHMARK(BM_GraspSelection)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_WrapQuality(benchmark::State& state) {
  run(state, 310, [](const Frames& f) {
    auto q = check_wrap(f.after_wrap, f.rod, f.rope, WrapQualityConfig{}, nullptr, &f.clamped);
    benchmark::DoNotOptimize(q);
    return q.ok();
  });
}
BENCHMARK(BM_WrapQuality)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
}  // namespace ropewrap::perception
