#include "perceive.hpp"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/data_paths.hpp"
#include "core/fiducial_marker.hpp"
#include "core/rgbd_frame.hpp"
#include "core/units.hpp"
#include "perception/camera_localisation.hpp"
#include "perception/rod_estimation.hpp"

namespace ropewrap::app {
namespace {

struct PerceiveArgs {
  std::string frame_dir;
  std::string reference_dir;
  std::string stage{"all"};
  std::string debug_dir;
  double l_gp_mm{0};
  bool use_camera_yaml{false};
};

int fail(const Error& e) {
  std::cerr << "perceive: " << e.brief() << "\n";
  return 1;
}

int run_perceive(const PerceiveArgs& a) {
  auto frame = load_frame(a.frame_dir);
  if (!frame) return fail(frame.error());
  auto marker = load_fiducial_marker(data_path("robots/yumi/marker.yaml"));
  if (!marker) return fail(marker.error());
  auto T_world_link = fixed_link_pose(data_path("robots/yumi/yumi.urdf"), marker->parent_link);
  if (!T_world_link) return fail(T_world_link.error());
  const Pose T_world_marker = T_world_link.value() * marker->T_parent_marker;

  std::unique_ptr<perception::DebugWriter> debug;
  if (!a.debug_dir.empty()) debug = std::make_unique<perception::DebugWriter>(a.debug_dir);
  const perception::PerceptionConfig config;
  nlohmann::json out;

  auto camera = a.use_camera_yaml ? perception::camera_from_frame(frame.value())
                                  : perception::localise_camera(frame.value(), marker.value(), T_world_marker);
  if (!camera) return fail(camera.error());
  out["camera"] = camera.value();
  auto rod = perception::estimate_rod(frame.value(), camera->T_world_camera, T_world_marker.translation(), config.rod,
                                      debug.get());
  if (!rod) return fail(rod.error());
  out["rod_estimate"] = rod.value();
  std::cout << out.dump(1) << "\n";
  return 0;
}

}  // namespace

void add_perceive_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PerceiveArgs>();
  CLI::App* cmd = app.add_subcommand("perceive", "Perception stages on one frame folder; JSON estimates on stdout");
  cmd->add_option("--frame", args->frame_dir, "frame folder (color.png, depth.png, camera.yaml)")->required();
  cmd->add_option("--stage", args->stage, "rod | rope | grasp | wrap | all")
      ->check(CLI::IsMember({"rod", "rope", "grasp", "wrap", "all"}))
      ->capture_default_str();
  cmd->add_option("--debug", args->debug_dir, "write overlays and masks as PNGs into this folder");
  cmd->add_flag("--camera-yaml", args->use_camera_yaml, "take the camera pose from camera.yaml, not the marker");
  cmd->callback([args, &exit_code] { exit_code = run_perceive(*args); });
}

}  // namespace ropewrap::app
