#pragma once
// Scenario: the world a simulated session runs in (DESIGN §3.2) — rod, rope, camera, seed and
// controller overrides — parsed from YAML and validated before anything is built from it.
//
// `load_scenario(path)` is what the CLI calls. Lengths in the file carry their unit in the key
// (`radius_mm`, `center_m`), angles are `_deg`; the struct holds SI values. Validation rejects
// unknown and missing keys, wrong types, out-of-range values, a rod outside the YuMi left arm's
// wrapping region (notes/reachability.md) and a camera that cannot see the whole rod, with a
// message that names the key path, the value and the expected form.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "core/camera_model.hpp"
#include "core/pose.hpp"
#include "core/result.hpp"
#include "core/rope_properties.hpp"

namespace ropewrap {

struct RodSpec {
  double radius_m{0.021};  //!< [m]
  double length_m{0.28};   //!< [m]
  std::array<std::uint8_t, 3> color_rgb{{40, 70, 200}};
  Eigen::Vector3d center_m{0.45, 0.02, 0.40};  //!< rod centre in world [m]
  Eigen::Vector3d rpy_rad{0, 0, 0};            //!< rpy 0 → axis along world y

  //! Rod frame in world: origin at the centre, y = rod axis, x toward the front (+x world for
  //! rpy 0, the camera side), z up.
  Pose T_world_rod() const;
  //! Unit axis direction in world (the rod frame's y axis).
  Eigen::Vector3d axis() const;
};

//! How the fixed section is held below the rod: a right gripper clamped there (drawn, 13 mm
//! below the rod), a fixture's clamp, or the robot's right arm, which the session moves to it
//! and closes (where it can take it without blocking the left arm's spiral: 40 mm below).
enum class FixedHold { kRightGripper, kFixture, kRightArm };

struct RopeSpec {
  std::string preset{"yarn_light"};  //!< one of rope_preset_names()
  RopeProperties properties;         //!< the preset with the scenario's explicit keys applied
  int prewraps{0};                   //!< full turns already on the rod at the start (0–2)
  FixedHold hold{FixedHold::kRightGripper};
};

struct CameraSpec {
  std::string model{"d415"};
  CameraIntrinsics intrinsics{CameraIntrinsics::d415(1280, 720)};
  Eigen::Vector3d position_m{1.05, 0.02, 0.48};
  Eigen::Vector3d look_at_m{0.45, 0.02, 0.40};
  bool noise{true};  //!< `noise: d415` (true) or `noise: none`

  //! Optical-frame pose of the camera in world.
  Pose T_world_camera() const;
};

struct Scenario {
  std::string name;
  std::uint64_t seed{1};
  RodSpec rod;
  RopeSpec rope;
  CameraSpec camera;
  std::map<std::string, std::string> controller;  //!< overrides of config/default.yaml, as text
};

//! Parses and validates YAML text; `source` names the input in messages (a path or "<string>").
//! Errors: kParseError (not YAML), kUnknownKey, kMissingKey, kInvalidArgument (type or range),
//! kUnreachable (rod outside the left arm's region), kNotVisible (rod not in the camera image
//! or nearer than the D415's Min-Z).
Result<Scenario> parse_scenario(const std::string& yaml_text,
                                const std::string& source = "<string>");

//! Reads and parses a scenario file. Errors: kFileNotFound, then as parse_scenario.
Result<Scenario> load_scenario(const std::filesystem::path& path);

}  // namespace ropewrap
