// Generated scenario variants: valid scenarios, reproducible from (seed, index), spread over
// the ranges they promise, with rope and rod colours perception can tell apart.

#include "core/scenario_variants.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/scenario.hpp"

namespace ropewrap {
namespace {

double hue_deg(const std::array<std::uint8_t, 3>& c) {
  const double r = c[0], g = c[1], b = c[2];
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  double h = mx == r ? std::fmod((g - b) / d, 6.0) : mx == g ? (b - r) / d + 2 : (r - g) / d + 4;
  h *= 60;
  return h < 0 ? h + 360 : h;
}

TEST(ScenarioVariants, SameSeedAndIndexGiveTheSameScenario) {
  EXPECT_EQ(variant_scenario_yaml(7, 3), variant_scenario_yaml(7, 3));
  EXPECT_NE(variant_scenario_yaml(7, 3), variant_scenario_yaml(7, 4));
  EXPECT_NE(variant_scenario_yaml(7, 3), variant_scenario_yaml(8, 3));
}

TEST(ScenarioVariants, VariantsParseAndStayWithinTheirRanges) {
  const VariantRanges ranges;
  std::set<std::string> presets;
  std::set<std::array<std::uint8_t, 3>> rod_colours, rope_colours;
  std::set<long> radii_mm;
  for (int i = 0; i < 12; ++i) {
    const std::string yaml = variant_scenario_yaml(1, i);
    auto sc = parse_scenario(yaml, "variant " + std::to_string(i));
    ASSERT_TRUE(sc.ok()) << sc.error().brief() << "\n" << yaml;
    EXPECT_EQ(sc->name, "variant_1_" + std::to_string(i));
    EXPECT_EQ(sc->seed, 1000u + static_cast<unsigned>(i));
    EXPECT_GE(sc->rod.radius_m, 1e-3 * ranges.rod_radius_mm_min);
    EXPECT_LE(sc->rod.radius_m, 1e-3 * ranges.rod_radius_mm_max);
    EXPECT_LE(std::abs(sc->rod.rpy_rad.z()), ranges.rod_yaw_deg_max * M_PI / 180 + 1e-9);
    EXPECT_LE((sc->camera.position_m - Eigen::Vector3d(1.05, -0.03, 0.46)).cwiseAbs().maxCoeff(),
              ranges.camera_shift_m_max + 5e-4);
    EXPECT_GE(sc->camera.position_m.z(), 0.46 - 5e-4)
        << "a lower camera sees the marker behind the rod";
    EXPECT_LE((sc->camera.look_at_m - Eigen::Vector3d(0.45, -0.03, 0.34)).cwiseAbs().maxCoeff(),
              ranges.aim_shift_m_max + 5e-4);
    double dh = std::abs(hue_deg(sc->rod.color_rgb) - hue_deg(sc->rope.properties.color_rgb));
    dh = std::min(dh, 360 - dh);
    EXPECT_GE(dh, 40.0) << yaml;
    EXPECT_EQ(sc->rope.prewraps, sc->rope.preset == "paracord" ? 1 : 0);
    presets.insert(sc->rope.preset);
    rod_colours.insert(sc->rod.color_rgb);
    rope_colours.insert(sc->rope.properties.color_rgb);
    radii_mm.insert(std::lround(1e3 * sc->rod.radius_m));
  }
  EXPECT_EQ(presets.size(), 3u);
  EXPECT_GE(radii_mm.size(), 4u);
  EXPECT_GE(*radii_mm.rbegin() - *radii_mm.begin(), 3);
  EXPECT_GE(rod_colours.size(), 3u);
  EXPECT_GE(rope_colours.size(), 3u);
}

}  // namespace
}  // namespace ropewrap
