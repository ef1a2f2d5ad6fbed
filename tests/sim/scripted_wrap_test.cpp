// A few runs of the physics acceptance sweep (docs/simulation.md): per preset on both paper
// rods, the knee a* (a tight wrap) and an advance above it where the gap is open by at least
// half a diameter (20 mm above a*, criterion C.1), from one pre-wrap, R = r_rod, L' = 60 mm,
// every rod with the same rope past the grasp point (sweep_scenario). The full sweep is
// `ropewrap sim-sweep`.

#include "sim/scripted_wrap.hpp"

#include <gtest/gtest.h>

#include "sim/wrap_sweep.hpp"

namespace ropewrap::sim {
namespace {

struct Knee {
  const char* preset;
  double rod_radius_mm;
  double tight_mm;  // a*: the sweep's knee on this rod
  double open_mm;   // an advance where the gap is open
};

void PrintTo(const Knee& k, std::ostream* os) {
  *os << k.preset << " on r " << k.rod_radius_mm << " mm: a* = " << k.tight_mm << " mm, open at "
      << k.open_mm << " mm";
}

class ScriptedWrap : public ::testing::TestWithParam<Knee> {};

TEST_P(ScriptedWrap, GapClosesAtTheKneeAndOpensAboveIt) {
  const Knee k = GetParam();
  const double r = 1e-3 * k.rod_radius_mm;
  const SweepRun tight = run_sweep_case({k.preset, r, 1e-3 * k.tight_mm, r, 0.06});
  const SweepRun open = run_sweep_case({k.preset, r, 1e-3 * k.open_mm, r, 0.06});
  ASSERT_TRUE(tight.ok) << tight.error;
  ASSERT_TRUE(open.ok) << open.error;
  const double d = tight.rope_diameter_m;
  ASSERT_TRUE(tight.metrics.gap_m && open.metrics.gap_m && tight.metrics.sag_m &&
              open.metrics.sag_m);
  EXPECT_LE(*tight.metrics.gap_m, 0.1 * d) << k.preset;
  EXPECT_GE(*open.metrics.gap_m, 0.5 * d) << k.preset;
  EXPECT_FALSE(tight.metrics.crossed);
  EXPECT_FALSE(open.metrics.crossed);
  // radial tightness with R = r_rod: the last turn hangs at most 1.5 d below the rod
  EXPECT_LE(*tight.metrics.sag_m, 1.5 * d);
  EXPECT_LE(*open.metrics.sag_m, 1.5 * d);
  // nothing tunnels: no capsule more than 1 mm inside the rod
  EXPECT_GT(tight.metrics.min_clearance_m, -0.001);
  EXPECT_GT(open.metrics.min_clearance_m, -0.001);
}

INSTANTIATE_TEST_SUITE_P(Presets,
                         ScriptedWrap,
                         ::testing::Values(Knee{"yarn_light", 21, 10, 30},
                                           Knee{"yarn_heavy", 21, 20, 40},
                                           Knee{"paracord", 21, 0, 20},
                                           Knee{"yarn_light", 17, 10, 30},
                                           Knee{"yarn_heavy", 17, 20, 40},
                                           Knee{"paracord", 17, 0, 20}),
                         [](const auto& info) {
                           return std::string(info.param.preset) + "_r" +
                                  std::to_string(static_cast<int>(info.param.rod_radius_mm));
                         });

// C.3: the radial controller needs a larger R to show. A stiff cord laid on the paper's
// R0 = 1.5 r keeps part of that loose coil (its bending set), sagging well past t_R = 1.5 d,
// where R = r_rod lays it tight.
TEST(ScriptedWrapRadius, LooseSpiralLeavesTheStiffCordSagging) {
  const SweepRun loose = run_sweep_case({"paracord", 0.021, 0.010, 1.5 * 0.021, 0.06});
  const SweepRun tight = run_sweep_case({"paracord", 0.021, 0.010, 0.021, 0.06});
  ASSERT_TRUE(loose.ok) << loose.error;
  ASSERT_TRUE(tight.ok) << tight.error;
  ASSERT_TRUE(loose.metrics.sag_m && tight.metrics.sag_m);
  const double d = loose.rope_diameter_m;
  EXPECT_GT(*loose.metrics.sag_m, 1.5 * d);
  EXPECT_LE(*tight.metrics.sag_m, 1.5 * d);
}

TEST(ScriptedWrapFailure, SlotThatDoesNotHoldLosesTheRopeWithAReason) {
  auto sc = sweep_scenario("yarn_light", 0.021);
  ASSERT_TRUE(sc.ok());
  SimOptions o;
  o.render = false;
  o.slot_squeeze = -1.0;  // a 3 r wide slot: clearance instead of interference
  o.pad_friction = 0.0;
  o.slot_radial_play_m = 0.03;
  auto world = SimWorld::create(sc.value(), o, {true, 0.021, 0.06});
  ASSERT_TRUE(world.ok()) << world.error().brief();
  planning::SpiralParams spiral;
  spiral.advance_m = 0.01;
  const auto out = run_scripted_wrap(*world.value(), spiral);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().code, ErrorCode::kRopeLost);
  EXPECT_NE(out.error().message.find("the rope left the gripper during the"), std::string::npos)
      << out.error().message;
}

}  // namespace
}  // namespace ropewrap::sim
