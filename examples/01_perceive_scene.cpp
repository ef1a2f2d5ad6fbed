// Example 1: perception on one RGB-D frame. The simulator stands in for the D415 here: it
// renders the paper's Rod1 x Rope1 scene before any wrap; perception then sees only the pixels,
// the depth and the fiducial marker on the robot, as on the real robot, and estimates the
// camera's pose, the rod (pose, radius, length) and the rope (hue range, diameter).
//
//   build/bin/example_01_perceive_scene [scenario.yaml]

#include <iostream>

#include "core/data_paths.hpp"
#include "core/fiducial_marker.hpp"
#include "core/scenario.hpp"
#include "core/units.hpp"
#include "perception/camera_localisation.hpp"
#include "perception/perception_config.hpp"
#include "perception/rod_estimation.hpp"
#include "perception/rope_estimation.hpp"
#include "sim/sim_world.hpp"

using namespace ropewrap;

namespace {

int fail(const Error& e) {
  std::cerr << "example_01: " << e.brief() << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const auto scenario =
      load_scenario(argc > 1 ? argv[1] : data_path("scenarios/paper/rod1_rope1.yaml"));
  if (!scenario) return fail(scenario.error());

  // the frame: rope hanging over the rod, the left gripper parked out of view
  auto world = sim::SimWorld::create(scenario.value(), {}, sim::InitialGrasp{false});
  if (!world) return fail(world.error());
  auto frame = world.value()->capture(scenario->seed);
  if (!frame) return fail(frame.error());

  // the camera's pose from the marker on YuMi's torso, then the rod and the rope
  auto marker = load_fiducial_marker(data_path("robots/yumi/marker.yaml"));
  if (!marker) return fail(marker.error());
  auto T_world_marker = marker_world_pose(marker.value(), data_path("robots/yumi/yumi.urdf"));
  if (!T_world_marker) return fail(T_world_marker.error());
  auto camera = perception::localise_camera(frame.value(), marker.value(), T_world_marker.value());
  if (!camera) return fail(camera.error());
  const perception::PerceptionConfig config;
  auto rod = perception::estimate_rod(
      frame.value(), camera->T_world_camera, T_world_marker->translation(), config.rod);
  if (!rod) return fail(rod.error());
  auto rope = perception::estimate_rope(frame.value(), rod.value(), config.rope);
  if (!rope) return fail(rope.error());

  const auto& truth = scenario->rod;
  std::cout << "rod radius:    " << m_to_mm(rod->radius_m)
            << " mm (scene: " << m_to_mm(truth.radius_m) << " mm)\n"
            << "rod length:    " << m_to_mm(rod->length_m)
            << " mm (scene: " << m_to_mm(truth.length_m) << " mm)\n"
            << "rod centre:    " << rod->center_world.transpose()
            << " m (scene: " << truth.center_m.transpose() << " m)\n"
            << "rope diameter: " << m_to_mm(rope->diameter_m)
            << " mm (scene: " << m_to_mm(scenario->rope.properties.diameter_m) << " mm)\n"
            << "rope hue:      " << rope->hue.lo << " .. " << rope->hue.hi
            << " (OpenCV hue, 0-180)\n";
  return 0;
}
