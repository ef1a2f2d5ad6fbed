#include "perceive.hpp"

#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "control/fixed_section.hpp"
#include "core/data_paths.hpp"
#include "core/fiducial_marker.hpp"
#include "core/rgbd_frame.hpp"
#include "core/units.hpp"
#include "exit_codes.hpp"
#include "perception/camera_localisation.hpp"
#include "perception/estimates.hpp"
#include "perception/grasp_selection.hpp"
#include "perception/rod_estimation.hpp"
#include "perception/rope_estimation.hpp"
#include "perception/wrap_quality.hpp"

namespace ropewrap::app {
namespace {

//! Milliseconds since construction or the previous lap.
class Stopwatch {
 public:
  double lap_ms() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_{std::chrono::steady_clock::now()};
};

struct PerceiveArgs {
  std::string frame_dir;
  std::string reference_dir;
  std::string stage{"all"};
  std::string debug_dir;
  double l_gp_mm{0};
  double clamp_below_rod_mm{-1};  // < 0: no clamp
  int prewraps{0};
  bool use_camera_yaml{false};
};

int fail(const Error& e) { return report_failure(e); }

//! An estimate's JSON (perception writes it as text, keeping nlohmann out of its headers).
template <typename Estimate>
nlohmann::json as_json(const Estimate& e) {
  return nlohmann::json::parse(perception::to_json(e));
}

int run_perceive(const PerceiveArgs& a) {
  auto frame = load_frame(a.frame_dir);
  if (!frame) return fail(frame.error());
  auto marker = load_fiducial_marker(data_path("robots/yumi/marker.yaml"));
  if (!marker) return fail(marker.error());
  auto marker_pose = marker_world_pose(marker.value(), data_path("robots/yumi/yumi.urdf"));
  if (!marker_pose) return fail(marker_pose.error());
  const Pose T_world_marker = marker_pose.value();

  std::unique_ptr<perception::DebugWriter> debug;
  if (!a.debug_dir.empty()) debug = std::make_unique<perception::DebugWriter>(a.debug_dir);
  const perception::PerceptionConfig config;
  nlohmann::json out;

  // rod and rope come from the reference frame (the unwrapped scene) when one is given
  std::optional<RgbdFrame> reference;
  if (!a.reference_dir.empty()) {
    auto r = load_frame(a.reference_dir);
    if (!r) return fail(r.error());
    reference = std::move(r).value();
  }
  const RgbdFrame& base = reference ? *reference : frame.value();
  auto camera = a.use_camera_yaml
                    ? perception::camera_from_frame(base)
                    : perception::localise_camera(base, marker.value(), T_world_marker);
  std::string camera_note;
  if (!camera && !a.use_camera_yaml && camera.error().code == ErrorCode::kNotVisible &&
      base.T_world_camera) {
    camera_note = camera.error().brief() + "; using camera.yaml's T_world_camera";
    std::cerr << "ropewrap: " << camera_note << "\n";
    camera = perception::camera_from_frame(base);
  }
  if (!camera) return fail(camera.error());
  out["camera"] = as_json(camera.value());
  if (!camera_note.empty()) out["camera"]["note"] = camera_note;
  Stopwatch clock;
  auto rod = perception::estimate_rod(
      base, camera->T_world_camera, T_world_marker.translation(), config.rod, debug.get());
  if (!rod) return fail(rod.error());
  out["timing_ms"]["rod_estimation"] = clock.lap_ms();
  out["rod_estimate"] = as_json(rod.value());
  if (a.stage != "rod") {
    auto rope = perception::estimate_rope(base, rod.value(), config.rope, debug.get());
    if (!rope) return fail(rope.error());
    out["timing_ms"]["rope_estimation"] = clock.lap_ms();
    out["rope_estimate"] = as_json(rope.value());
    if (a.stage == "grasp" || a.stage == "all") {
      const perception::HueSegmenter segmenter(rope->hue, config.rope.gate);
      perception::GraspRequest request;
      // default: the paper's first wrap, L = 2 pi R0 + L' with R0 = 1.5 r_rod and L' = 60 mm
      request.l_gp_active_m =
          a.l_gp_mm > 0 ? mm_to_m(a.l_gp_mm) : 2 * kPi * 1.5 * rod->radius_m + 0.06;
      auto grasp = perception::select_grasp(
          frame.value(), rod.value(), rope.value(), request, config.grasp, segmenter, debug.get());
      if (!grasp) return fail(grasp.error());
      out["timing_ms"]["grasp_selection"] = clock.lap_ms();
      out["grasp"] = as_json(grasp.value());
    }
    if (a.stage == "wrap" || a.stage == "all") {
      // the clamp's section is placed on the unwrapped scene, as the session places it
      std::optional<perception::HeldSection> held;
      if (a.clamp_below_rod_mm >= 0) {
        auto axial_m =
            control::fixed_section_axial_m(base, rod.value(), rope.value(), config, a.prewraps);
        if (!axial_m) return fail(axial_m.error());
        held = control::clamped_section(
            rod.value(), rope.value(), axial_m.value(), mm_to_m(a.clamp_below_rod_mm));
        out["clamped_section"] = {{"axial_mm", m_to_mm(axial_m.value())},
                                  {"below_rod_mm", a.clamp_below_rod_mm}};
      }
      auto wrap = perception::check_wrap(frame.value(),
                                         rod.value(),
                                         rope.value(),
                                         config.wrap,
                                         debug.get(),
                                         held ? &*held : nullptr);
      if (!wrap && a.stage == "all" && wrap.error().code == ErrorCode::kRopeLost) {
        // every stage that applies: an unwrapped scene has no wrap to check, which is said,
        // not fatal
        out["wrap_quality_error"] = wrap.error().brief();
      } else {
        if (!wrap) return fail(wrap.error());
        out["timing_ms"]["feedback"] = clock.lap_ms();
        out["wrap_quality"] = as_json(wrap.value());
      }
    }
  }
  std::cout << out.dump(1) << "\n";
  return 0;
}

}  // namespace

void add_perceive_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PerceiveArgs>();
  CLI::App* cmd = app.add_subcommand(
      "perceive", "Perception stages on one frame folder; JSON estimates on stdout");
  cmd->add_option("--frame", args->frame_dir, "frame folder (color.png, depth.png, camera.yaml)")
      ->required();
  cmd->add_option(
      "--reference",
      args->reference_dir,
      "frame of the unwrapped scene to estimate rod and rope from (default: --frame itself)");
  cmd->add_option("--stage",
                  args->stage,
                  "rod; rope (+rod); grasp (+rod, rope); wrap (+rod, rope: h, q_a, crossing); all")
      ->check(CLI::IsMember({"rod", "rope", "grasp", "wrap", "all"}))
      ->capture_default_str();
  cmd->add_option("--debug", args->debug_dir, "write overlays and masks as PNGs into this folder");
  cmd->add_option("--l-gp-mm",
                  args->l_gp_mm,
                  "active-section grasp length below the rod [mm] (default: the paper's first L = "
                  "3 pi r_rod + 60)");
  cmd->add_option("--clamp-below-rod-mm",
                  args->clamp_below_rod_mm,
                  "a clamp holds the fixed section this far below the rod (the scenario's "
                  "right_gripper or fixture: 13): the wrap check leaves that section out of h, "
                  "placed on --reference (the unwrapped scene) as a session places it")
      ->check(CLI::Range(0.0, 500.0));
  cmd->add_option("--prewraps", args->prewraps, "full turns on the rod before the first wrap")
      ->check(CLI::Range(0, 2))
      ->capture_default_str();
  cmd->add_flag("--camera-yaml",
                args->use_camera_yaml,
                "take the camera pose from camera.yaml, not the marker");
  cmd->callback([args, &exit_code] { exit_code = run_perceive(*args); });
}

}  // namespace ropewrap::app
