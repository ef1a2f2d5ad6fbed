#include "core/scenario_variants.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

namespace ropewrap {
namespace {

using Rgb = std::array<int, 3>;

struct Colour {
  const char* name;
  Rgb rgb;
};

constexpr std::array<Colour, 4> kRodColours{{{"blue", {40, 70, 200}},
                                             {"green", {40, 150, 60}},
                                             {"purple", {120, 50, 180}},
                                             {"teal", {30, 140, 150}}}};
constexpr std::array<Colour, 4> kRopeColours{{{"red", {200, 30, 35}},
                                              {"orange", {230, 110, 20}},
                                              {"magenta", {200, 40, 150}},
                                              {"yellow-green", {150, 190, 30}}}};
constexpr std::array<const char*, 3> kPresets{"yarn_light", "yarn_heavy", "paracord"};
constexpr double kMinHueSeparationDeg = 40;

double hue_deg(const Rgb& c) {
  const double r = c[0], g = c[1], b = c[2];
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  if (d <= 0) return 0;
  double h = mx == r ? std::fmod((g - b) / d, 6.0) : mx == g ? (b - r) / d + 2 : (r - g) / d + 4;
  h *= 60;
  return h < 0 ? h + 360 : h;
}

double hue_separation_deg(const Rgb& a, const Rgb& b) {
  const double d = std::abs(hue_deg(a) - hue_deg(b));
  return std::min(d, 360 - d);
}

//! Uniform draws from mt19937_64, whose output sequence the standard fixes (the standard's
//! distributions are implementation-defined, which would make a variant depend on the library).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : gen_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(gen_() >> 11) * 0x1.0p-53;
  }
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(gen_() % n); }

 private:
  std::mt19937_64 gen_;
};

std::string list(const std::array<double, 3>& v) {
  std::ostringstream s;
  s.precision(4);
  s << "[" << v[0] << ", " << v[1] << ", " << v[2] << "]";
  return s.str();
}

std::string list(const Rgb& v) {
  return "[" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) +
         "]";
}

}  // namespace

std::string variant_scenario_yaml(std::uint64_t seed, int index, const VariantRanges& r) {
  const std::uint64_t scenario_seed = seed * 1000 + static_cast<std::uint64_t>(index);
  Draw draw(scenario_seed);
  const double radius_mm =
      std::round(10 * draw.uniform(r.rod_radius_mm_min, r.rod_radius_mm_max)) / 10;
  const double yaw_deg = std::round(10 * draw.uniform(-r.rod_yaw_deg_max, r.rod_yaw_deg_max)) / 10;
  const Colour rod = kRodColours[draw.index(kRodColours.size())];
  std::vector<Colour> ropes;
  for (const Colour& c : kRopeColours) {
    if (hue_separation_deg(c.rgb, rod.rgb) >= kMinHueSeparationDeg) ropes.push_back(c);
  }
  const Colour rope = ropes[draw.index(ropes.size())];
  const std::array<double, 3> camera_base{1.05, -0.03, 0.46}, aim_base{0.45, -0.03, 0.34};
  std::array<double, 3> camera{}, aim{};
  for (int i = 0; i < 3; ++i) {
    // never lower: seen from below the paper's height, the rod and the rope over it hide the
    // robot's marker, from which perception takes the camera pose
    const double lo = i == 2 ? 0.0 : -r.camera_shift_m_max;
    camera[i] = std::round(1000 * (camera_base[i] + draw.uniform(lo, r.camera_shift_m_max))) / 1000;
  }
  for (int i = 0; i < 3; ++i) {
    aim[i] =
        std::round(1000 * (aim_base[i] + draw.uniform(-r.aim_shift_m_max, r.aim_shift_m_max))) /
        1000;
  }
  const char* preset = kPresets[static_cast<std::size_t>(index) % kPresets.size()];

  std::ostringstream y;
  y.precision(6);
  y << "# Generated variant " << index << " of seed " << seed
    << " (core/scenario_variants): " << preset << ", " << rope.name << " rope on a " << rod.name
    << " rod of r = " << radius_mm << " mm, yawed " << yaw_deg << " deg; camera " << list(camera)
    << " aimed at " << list(aim) << ".\n"
    << "name: variant_" << seed << "_" << index << "\n"
    << "seed: " << scenario_seed << "\n"
    << "rod: {radius_mm: " << radius_mm << ", length_mm: 120, color_rgb: " << list(rod.rgb)
    << ", center_m: [0.45, -0.04, 0.40], rpy_deg: [0, 0, " << yaw_deg << "]}\n"
    << "rope: {preset: " << preset << ", prewraps: " << (std::string(preset) == "paracord" ? 1 : 0)
    << ", color_rgb: " << list(rope.rgb) << "}\n"
    << "camera: {model: d415, width: 1280, height: 720, position_m: " << list(camera)
    << ", look_at_m: " << list(aim) << ", noise: d415}\n"
    << "controller: {}\n";
  return y.str();
}

}  // namespace ropewrap
