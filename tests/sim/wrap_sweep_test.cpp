// The sweep's scenes, and its reading of its runs (knee a*, criteria C.1–C.4) on hand-made
// gap curves; the physics runs themselves are in scripted_wrap_test.

#include "sim/wrap_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/sim_world.hpp"

namespace ropewrap::sim {
namespace {

// one preset on one rod: gap_mm[i] at a = −40 + 10 i mm, R = r_rod
std::vector<SweepRun> curve(const std::string& preset,
                            double rod_m,
                            double d_m,
                            const std::vector<double>& gap_mm) {
  std::vector<SweepRun> runs;
  for (std::size_t i = 0; i < gap_mm.size(); ++i) {
    SweepRun r;
    r.c = {preset, rod_m, 1e-3 * (-40.0 + 10.0 * static_cast<double>(i)), rod_m, 0.06};
    r.ok = true;
    r.rope_diameter_m = d_m;
    r.metrics.gap_m = 1e-3 * gap_mm[i];
    r.metrics.sag_m = 0.5 * d_m;
    r.metrics.min_clearance_m = 0.0;
    r.real_time_factor = 1.5;
    runs.push_back(r);
  }
  return runs;
}

// Rods are compared with the same tail past the grasp point (R = r, L' = 60 mm): the thinner
// rod's rope is shorter by what its drape, pre-wrap and L = 2πR + L' take up less — for 4 mm
// less radius about 4 mm down to A, 3π · 4 mm over the top and one turn, 2π · 4 mm of L.
TEST(SweepScenario, GivesEveryRodTheSameRopePastTheGrasp) {
  for (const char* preset : {"yarn_light", "yarn_heavy", "paracord"}) {
    auto thick = sweep_scenario(preset, 0.021), thin = sweep_scenario(preset, 0.017);
    ASSERT_TRUE(thick.ok() && thin.ok()) << preset;
    EXPECT_DOUBLE_EQ(thick->rope.properties.length_m, 0.7) << preset;  // the preset's own rope
    const double tail_thick = thick->rope.properties.length_m -
                              SimWorld::rope_to_grasp_m(thick.value(), {}, {true, 0.021, 0.06});
    const double tail_thin = thin->rope.properties.length_m -
                             SimWorld::rope_to_grasp_m(thin.value(), {}, {true, 0.017, 0.06});
    EXPECT_NEAR(tail_thin, tail_thick, 1e-9) << preset;
    const double expected_m = 0.004 + 5 * M_PI * 0.004;
    EXPECT_NEAR(
        thick->rope.properties.length_m - thin->rope.properties.length_m, expected_m, 0.0075)
        << preset;
  }
}

TEST(SweepKnee, IsTheLargestTightAdvanceWithAnOpenGapTwentyMillimetresAbove) {
  // d = 7 mm: tight ≤ 0.7 mm, open ≥ 3.5 mm at a* + 20
  const auto runs =
      curve("yarn_light", 0.021, 0.007, {0.1, 0.2, 0.2, 0.1, 0.1, 0.0, 2.1, 4.0, 7.9, 11.9});
  const auto k = knee_advance(runs, 1e-4);
  ASSERT_TRUE(k.has_value());
  EXPECT_NEAR(*k, 0.010, 1e-12);  // a = 10: gap 0.0, gap(30) = 4.0; a = 20 is not tight
}

TEST(SweepKnee, IsAbsentWhenTheGapRisesTooSlowlyAboveTheTightAdvances) {
  // the light yarn on the 17 mm rod: gap(a* + 20) stays under d / 2 from every tight a*
  const auto runs =
      curve("yarn_light", 0.017, 0.007, {0.1, 0.1, 0.1, 0.0, 0.0, 1.8, 3.2, 5.7, 7.6, 11.2});
  EXPECT_FALSE(knee_advance(runs, 1e-4).has_value());
}

TEST(SweepKnee, IsAbsentWhereTheGapFallsBackAboveIt) {
  auto runs =
      curve("yarn_light", 0.021, 0.007, {0.1, 0.2, 0.2, 0.1, 0.1, 0.0, 2.1, 4.0, 7.9, 11.9});
  runs[7].metrics.gap_m = 1e-3 * 1.5;  // a = 30 falls 0.6 mm below a = 20's 2.1 mm
  // a* = 0 and 10 see the fall; below them the gap 20 mm above is still shut
  EXPECT_FALSE(knee_advance(runs, 1e-4).has_value());
}

TEST(SweepReport, NamesThePresetAndRodThatBreakEachCriterion) {
  std::vector<SweepRun> runs;
  for (const auto& c :
       {curve("paracord", 0.021, 0.0032, {0.0, 0.0, 0.0, 0.1, 0.1, 2.6, 6.5, 10.3, 13.5, 17.1}),
        curve("yarn_light", 0.021, 0.007, {0.1, 0.2, 0.2, 0.1, 0.1, 0.0, 2.1, 4.0, 7.9, 11.9}),
        curve("paracord", 0.017, 0.0032, {0.0, 0.1, 0.1, 0.1, 0.1, 1.6, 4.4, 7.2, 9.5, 12.3}),
        curve("yarn_light", 0.017, 0.007, {0.1, 0.1, 0.1, 0.0, 0.0, 1.8, 3.2, 5.7, 7.6, 11.2})}) {
    runs.insert(runs.end(), c.begin(), c.end());
  }
  const std::string md = sweep_report_markdown(runs, 1e-4);
  EXPECT_NE(md.find("**fails** (no a* for yarn_light on the 17 mm rod)"), std::string::npos) << md;
  EXPECT_NE(md.find("on every rod: **fails** (not on the 17 mm rod)"), std::string::npos) << md;
  // every run kept the rope and stayed outside the rod
  EXPECT_NE(md.find("- C.4 of 40 runs: 0 lost the rope, 0 pushed a capsule more than 1 mm inside "
                    "the rod, 0 failed "
                    "otherwise: **holds**"),
            std::string::npos)
      << md;
}

TEST(SweepReport, HoldsWhenEveryRodHasItsKneesInOrder) {
  std::vector<SweepRun> runs =
      curve("paracord", 0.021, 0.0032, {0.0, 0.0, 0.0, 0.1, 0.1, 2.6, 6.5, 10.3, 13.5, 17.1});
  const auto y =
      curve("yarn_light", 0.021, 0.007, {0.1, 0.2, 0.2, 0.1, 0.1, 0.0, 2.1, 4.0, 7.9, 11.9});
  runs.insert(runs.end(), y.begin(), y.end());
  const std::string md = sweep_report_markdown(runs, 1e-4);
  EXPECT_NE(md.find("(a* found for every preset and rod): **holds**\n"), std::string::npos) << md;
  EXPECT_NE(md.find("on every rod: **holds**\n"), std::string::npos) << md;
}

}  // namespace
}  // namespace ropewrap::sim
