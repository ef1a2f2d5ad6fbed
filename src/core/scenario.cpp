#include "core/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/units.hpp"

namespace ropewrap {

Pose RodSpec::T_world_rod() const { return pose_from_xyz_rpy(center_m, rpy_rad); }
Eigen::Vector3d RodSpec::axis() const { return T_world_rod().linear().col(1); }
Pose CameraSpec::T_world_camera() const { return look_at(position_m, look_at_m); }

namespace {

// One YAML mapping and its key path ("rod", "rope"), for messages that name the key.
class Section {
 public:
  Section(YAML::Node node, std::string path, std::string source)
      : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)) {}

  std::string where(const std::string& key) const {
    return source_ + ": " + (path_.empty() ? key : path_ + "." + key);
  }

  Status only_keys(const std::set<std::string>& allowed) const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        return make_error(ErrorCode::kUnknownKey,
                          where(key) + ": unknown key (expected one of: " + list + ")");
      }
    }
    return {};
  }

  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  Status require(const std::string& key, const std::string& form) const {
    if (!has(key))
      return make_error(ErrorCode::kMissingKey, where(key) + ": missing, expected " + form);
    return {};
  }

  Result<Section> section(const std::string& key, bool required) const {
    const YAML::Node n = node_[key];
    if (!n) {
      if (required)
        return make_error(ErrorCode::kMissingKey, where(key) + ": missing, expected a mapping");
      return Section(YAML::Node(YAML::NodeType::Map), join(key), source_);
    }
    if (!n.IsMap())
      return make_error(ErrorCode::kInvalidArgument, where(key) + ": expected a mapping of keys");
    return Section(n, join(key), source_);
  }

  // A number in [lo, hi]; `form` describes it for messages ("radius in mm, > 0").
  Result<double> number(const std::string& key,
                        double lo,
                        double hi,
                        const std::string& form,
                        std::optional<double> fallback = std::nullopt) const {
    const YAML::Node n = node_[key];
    if (!n) {
      if (fallback) return *fallback;
      return make_error(ErrorCode::kMissingKey, where(key) + ": missing, expected " + form);
    }
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      return make_error(ErrorCode::kInvalidArgument,
                        where(key) + ": expected " + form + ", got '" + text(n) + "'");
    }
    if (v < lo || v > hi) {
      std::ostringstream m;
      m << where(key) << ": " << v << " is out of range, expected " << form << " in [" << lo << ", "
        << hi << "]";
      return make_error(ErrorCode::kInvalidArgument, m.str());
    }
    return v;
  }

  Result<std::vector<double>> numbers(const std::string& key,
                                      std::size_t count,
                                      const std::string& form) const {
    const YAML::Node n = node_[key];
    if (!n) return make_error(ErrorCode::kMissingKey, where(key) + ": missing, expected " + form);
    if (!n.IsSequence() || n.size() != count) {
      return make_error(ErrorCode::kInvalidArgument,
                        where(key) + ": expected " + form + " (a list of " + std::to_string(count) +
                            " numbers), got '" + text(n) + "'");
    }
    std::vector<double> out(count);
    for (std::size_t i = 0; i < count; ++i) {
      if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], out[i]) ||
          !std::isfinite(out[i])) {
        return make_error(ErrorCode::kInvalidArgument,
                          where(key) + "[" + std::to_string(i) +
                              "]: expected a finite number, got '" + text(n[i]) + "'");
      }
    }
    return out;
  }

  Result<std::string> word(const std::string& key,
                           const std::vector<std::string>& allowed,
                           std::optional<std::string> fallback = std::nullopt) const {
    const YAML::Node n = node_[key];
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
    if (!n) {
      if (fallback) return *fallback;
      return make_error(ErrorCode::kMissingKey, where(key) + ": missing, expected " + list);
    }
    const std::string v = n.IsScalar() ? n.Scalar() : text(n);
    for (const auto& a : allowed) {
      if (v == a) return v;
    }
    return make_error(ErrorCode::kInvalidArgument,
                      where(key) + ": unknown value '" + v + "', expected " + list);
  }

  Result<std::array<std::uint8_t, 3>> rgb(const std::string& key,
                                          std::array<std::uint8_t, 3> fallback) const {
    if (!has(key)) return fallback;
    auto v = numbers(key, 3, "an [r, g, b] colour with 0–255 channels");
    if (!v) return v.error();
    std::array<std::uint8_t, 3> out{};
    for (int i = 0; i < 3; ++i) {
      const double c = v.value()[i];
      if (c < 0 || c > 255 || c != std::floor(c)) {
        return make_error(ErrorCode::kInvalidArgument,
                          where(key) + "[" + std::to_string(i) + "]: " + std::to_string(c) +
                              " is not an integer in [0, 255]");
      }
      out[i] = static_cast<std::uint8_t>(c);
    }
    return out;
  }

  const YAML::Node& node() const { return node_; }

 private:
  std::string join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  static std::string text(const YAML::Node& n) {
    YAML::Emitter e;
    e << YAML::Flow << n;
    return e.c_str();
  }

  YAML::Node node_;
  std::string path_;
  std::string source_;
};

#define RW_TRY(var, expr)               \
  auto var##_r = (expr);                \
  if (!var##_r) return var##_r.error(); \
  auto var = std::move(var##_r).value()

#define RW_TRY_STATUS(expr)                         \
  do {                                              \
    if (Status s_ = (expr); !s_) return s_.error(); \
  } while (false)

Eigen::Vector3d vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

Status parse_rod(const Section& s, RodSpec& rod) {
  RW_TRY_STATUS(s.only_keys({"radius_mm", "length_mm", "color_rgb", "center_m", "rpy_deg"}));
  RW_TRY(radius_mm, s.number("radius_mm", 5, 100, "rod radius in mm"));
  RW_TRY(length_mm, s.number("length_mm", 50, 1000, "rod length in mm"));
  RW_TRY(color, s.rgb("color_rgb", rod.color_rgb));
  RW_TRY(center, s.numbers("center_m", 3, "the rod centre [x, y, z] in metres"));
  std::vector<double> rpy{0, 0, 0};
  if (s.has("rpy_deg")) {
    RW_TRY(r, s.numbers("rpy_deg", 3, "[roll, pitch, yaw] in degrees"));
    rpy = r;
  }
  for (int i = 0; i < 3; ++i) {
    if (std::abs(rpy[i]) > 30) {
      return make_error(
          ErrorCode::kInvalidArgument,
          s.where("rpy_deg") + "[" + std::to_string(i) + "]: " + std::to_string(rpy[i]) +
              " deg is out of range, expected |angle| <= 30 deg (rod roughly along world y)");
    }
  }
  rod.radius_m = mm_to_m(radius_mm);
  rod.length_m = mm_to_m(length_mm);
  rod.color_rgb = color;
  rod.center_m = vec3(center);
  rod.rpy_rad = vec3(rpy) * deg_to_rad(1.0);
  return {};
}

Status parse_rope(const Section& s, RopeSpec& rope) {
  RW_TRY_STATUS(s.only_keys({"preset",
                             "prewraps",
                             "hold",
                             "diameter_mm",
                             "linear_density_g_per_m",
                             "bending_stiffness_Nm2",
                             "friction",
                             "yield_curvature_per_m",
                             "color_rgb",
                             "length_m"}));
  RW_TRY(preset, s.word("preset", rope_preset_names()));
  rope.preset = preset;
  RopeProperties p = *rope_preset(preset);
  RW_TRY(prewraps, s.number("prewraps", 0, 2, "a whole number of turns", 0.0));
  if (prewraps != std::floor(prewraps)) {
    return make_error(ErrorCode::kInvalidArgument,
                      s.where("prewraps") + ": expected a whole number of turns");
  }
  rope.prewraps = static_cast<int>(prewraps);
  RW_TRY(hold,
         s.word("hold", {"right_gripper", "fixture", "right_arm"}, std::string("right_gripper")));
  rope.hold = hold == "fixture"     ? FixedHold::kFixture
              : hold == "right_arm" ? FixedHold::kRightArm
                                    : FixedHold::kRightGripper;
  RW_TRY(d_mm, s.number("diameter_mm", 1, 20, "rope diameter in mm", m_to_mm(p.diameter_m)));
  RW_TRY(rho,
         s.number("linear_density_g_per_m",
                  0.2,
                  50,
                  "linear density in g/m",
                  p.linear_density_kg_per_m * 1e3));
  RW_TRY(ei,
         s.number("bending_stiffness_Nm2",
                  1e-9,
                  1e-3,
                  "bending stiffness EI in N m^2",
                  p.bending_stiffness_Nm2));
  RW_TRY(mu, s.number("friction", 0.05, 2.0, "a Coulomb friction coefficient", p.friction));
  RW_TRY(ky,
         s.number("yield_curvature_per_m",
                  0,
                  1000,
                  "a yield curvature in 1/m (0 = elastic)",
                  p.yield_curvature_per_m));
  RW_TRY(len, s.number("length_m", 0.4, 2.0, "rope length in metres", p.length_m));
  RW_TRY(color, s.rgb("color_rgb", p.color_rgb));
  p.diameter_m = mm_to_m(d_mm);
  p.linear_density_kg_per_m = g_per_m_to_kg_per_m(rho);
  p.bending_stiffness_Nm2 = ei;
  p.friction = mu;
  p.yield_curvature_per_m = ky;
  p.length_m = len;
  p.color_rgb = color;
  rope.properties = p;
  return {};
}

Status parse_camera(const Section& s, CameraSpec& cam) {
  RW_TRY_STATUS(s.only_keys({"model", "width", "height", "position_m", "look_at_m", "noise"}));
  RW_TRY(model, s.word("model", {"d415"}, std::string("d415")));
  RW_TRY(width, s.number("width", 1, 10000, "image width in pixels", 1280.0));
  RW_TRY(height, s.number("height", 1, 10000, "image height in pixels", 720.0));
  if (!((width == 1280 && height == 720) || (width == 640 && height == 480))) {
    return make_error(ErrorCode::kInvalidArgument,
                      s.where("width") + ": " + std::to_string(static_cast<int>(width)) + "x" +
                          std::to_string(static_cast<int>(height)) +
                          " is not a D415 colour mode, expected 1280x720 or 640x480");
  }
  RW_TRY(pos, s.numbers("position_m", 3, "the camera position [x, y, z] in metres"));
  RW_TRY(at, s.numbers("look_at_m", 3, "the point the camera looks at [x, y, z] in metres"));
  RW_TRY(noise, s.word("noise", {"d415", "none"}, std::string("d415")));
  cam.model = model;
  cam.intrinsics = CameraIntrinsics::d415(static_cast<int>(width), static_cast<int>(height));
  cam.position_m = vec3(pos);
  cam.look_at_m = vec3(at);
  cam.noise = noise == "d415";
  const Eigen::Vector3d view = cam.look_at_m - cam.position_m;
  if (view.norm() < 0.05) {
    return make_error(ErrorCode::kInvalidArgument,
                      s.where("look_at_m") + ": the look-at point is " +
                          std::to_string(m_to_mm(view.norm())) +
                          " mm from the camera, expected >= 50 mm");
  }
  if (std::abs(view.normalized().z()) > 0.98) {
    return make_error(ErrorCode::kInvalidArgument,
                      s.where("look_at_m") +
                          ": the camera looks straight up or down; expected a view "
                          "within 78 deg of horizontal");
  }
  return {};
}

// The YuMi left arm runs the paper's whole spiral only in a diagonal band in front of the robot
// (notes/reachability.md §2, robust map: cells where at least one rod radius stays feasible for
// every y, yaw and roll variant; x <= 0.35 m is excluded because the gripper hits the torso).
// The band's far edge climbs about 2.5 cm in z per 3 cm in x. Issue 4's IK search replaces this
// envelope with the exact per-waypoint check.
Status check_reachable(const RodSpec& rod, const std::string& source) {
  const Eigen::Vector3d c = rod.center_m;
  const double x_max = std::min(0.55, 0.425 + (c.z() - 0.25) * 0.125 / 0.15);
  std::ostringstream m;
  m.precision(3);
  m << source << ": rod.center_m [" << c.x() << ", " << c.y() << ", " << c.z() << "] m: ";
  if (c.z() < 0.25 || c.z() > 0.50) {
    m << "z is outside the YuMi left arm's wrapping region, expected 0.25-0.50 m";
  } else if (c.y() < -0.05 || c.y() > 0.10) {
    m << "y is outside the YuMi left arm's wrapping region, expected -0.05-0.10 m";
  } else if (c.x() < 0.375 || c.x() > x_max) {
    m << "x is outside the YuMi left arm's wrapping region, expected 0.375-" << x_max
      << " m at this height";
  } else {
    return {};
  }
  return make_error(ErrorCode::kUnreachable, m.str());
}

Status check_visible(const Scenario& sc, const std::string& source) {
  const Pose T_camera_world = sc.camera.T_world_camera().inverse();
  const CameraIntrinsics& k = sc.camera.intrinsics;
  const double min_z = D415Depth{}.min_z_m_at_1280 * k.width / 1280.0;
  const Eigen::Vector3d a = sc.rod.axis();
  const Eigen::Vector3d centre = sc.rod.center_m;
  for (double t : {-0.5, 0.0, 0.5}) {
    const Eigen::Vector3d p_c = T_camera_world * (centre + t * sc.rod.length_m * a);
    std::ostringstream m;
    m.precision(3);
    const char* which = t < 0 ? "right end" : (t > 0 ? "left end" : "centre");
    if (p_c.z() < min_z) {
      m << source << ": camera: the rod's " << which << " is at depth " << p_c.z()
        << " m, expected >= " << min_z << " m (the D415's Min-Z) in front of the camera";
      return make_error(ErrorCode::kNotVisible, m.str());
    }
    const Eigen::Vector2d uv = k.project(p_c);
    if (uv.x() < 0 || uv.y() < 0 || uv.x() > k.width - 1 || uv.y() > k.height - 1) {
      m << source << ": camera: the rod's " << which << " projects to pixel (" << uv.x() << ", "
        << uv.y() << "), outside the " << k.width << "x" << k.height << " image";
      return make_error(ErrorCode::kNotVisible, m.str());
    }
  }
  return {};
}

}  // namespace

Result<Scenario> parse_scenario(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return make_error(ErrorCode::kParseError, source + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) {
    return make_error(ErrorCode::kParseError,
                      source + ": expected a mapping with keys name, seed, rod, rope, camera");
  }
  const Section top(root, "", source);
  RW_TRY_STATUS(top.only_keys({"name", "seed", "rod", "rope", "camera", "controller"}));
  Scenario sc;
  RW_TRY_STATUS(top.require("name", "a scenario name"));
  if (!root["name"].IsScalar() || root["name"].Scalar().empty()) {
    return make_error(ErrorCode::kInvalidArgument,
                      top.where("name") + ": expected a non-empty name");
  }
  sc.name = root["name"].Scalar();
  RW_TRY(seed, top.number("seed", 0, 4294967295.0, "a non-negative integer seed", 1.0));
  if (seed != std::floor(seed)) {
    return make_error(ErrorCode::kInvalidArgument,
                      top.where("seed") + ": expected a non-negative integer seed");
  }
  sc.seed = static_cast<std::uint64_t>(seed);
  RW_TRY(rod, top.section("rod", true));
  RW_TRY_STATUS(parse_rod(rod, sc.rod));
  RW_TRY(rope, top.section("rope", true));
  RW_TRY_STATUS(parse_rope(rope, sc.rope));
  RW_TRY(camera, top.section("camera", true));
  RW_TRY_STATUS(parse_camera(camera, sc.camera));
  RW_TRY(controller, top.section("controller", false));
  for (const auto& kv : controller.node()) {
    if (!kv.second.IsScalar()) {
      return make_error(
          ErrorCode::kInvalidArgument,
          controller.where(kv.first.as<std::string>()) + ": expected a scalar override");
    }
    sc.controller[kv.first.as<std::string>()] = kv.second.Scalar();
  }
  RW_TRY_STATUS(check_reachable(sc.rod, source));
  RW_TRY_STATUS(check_visible(sc, source));
  return sc;
}

Result<Scenario> load_scenario(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    return make_error(ErrorCode::kFileNotFound,
                      "scenario file '" + path.string() + "' cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path.string());
}

}  // namespace ropewrap
