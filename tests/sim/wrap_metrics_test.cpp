#include "sim/wrap_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/units.hpp"

namespace ropewrap::sim {
namespace {

constexpr double kRod = 0.021, kD = 0.007, kR = kD / 2;

struct Shape {
  int turns{2};           // full turns after the drape
  double pitch{kD};       // axial advance per turn
  double last_pitch{kD};  // pitch of the last turn
  double last_sag{0};     // extra radius at the bottom of the last turn [m]
  double last_lift{0};    // radius gained from the last top crossing to the front [m]
  double last_slide{0};   // axial distance gained there: a turn that sprang along [m]
  Pose T_world_rod{pose_from_xyz_rpy({0.45, 0.02, 0.40}, {0, 0, 0})};
};

// A hand-built centreline: fixed section up the back, helix over the top and around, then the
// active section straight down from the front tangent point.
std::vector<Eigen::Vector3d> centreline(const Shape& s) {
  std::vector<Eigen::Vector3d> p;
  const double rho = kRod + kR;
  for (double z = -(kRod + 0.013); z < 0; z += 0.002) p.emplace_back(-rho, 0, z);
  const double end = kPi + kPi + 2 * kPi * s.turns;
  double y = 0;
  const double step = 0.02;
  for (double phi = kPi; phi <= end + 1e-9; phi += step) {
    // the last pitch over the last two turns, so that the newest turn keeps it against the one
    // before at every angle; the sag on the last wrap (between the last two top crossings)
    const double pitch = phi > end - 4 * kPi ? s.last_pitch : s.pitch;
    double rr = rho;
    if (phi > end - 2.5 * kPi)
      rr += s.last_sag * std::max(0.0, std::sin(phi));  // bottom: sin φ = 1
    const double spring =
        std::max(0.0, phi - (end - 0.5 * kPi)) / (0.5 * kPi);  // 0 at the top, 1 at the front
    rr += s.last_lift * spring;
    p.emplace_back(rr * std::cos(phi), y + s.last_slide * spring, -rr * std::sin(phi));
    y += pitch * step / (2 * kPi);
  }
  for (double z = 0; z > -0.2; z -= 0.005) p.emplace_back(rho + s.last_lift, y + s.last_slide, z);
  for (auto& q : p) q = s.T_world_rod * q;
  return p;
}

WrapMetrics measure(const Shape& s) {
  const auto c = centreline(s);
  return compute_wrap_metrics(c, {s.T_world_rod, kRod, 0.28}, kD, 0, c[0]);
}

TEST(WrapMetrics, TightHelixHasNoGapAndSagOfOneRopeRadius) {
  const WrapMetrics m = measure({});
  ASSERT_TRUE(m.gap_m && m.sag_m && m.pitch_m);
  EXPECT_EQ(m.turns(), 2);
  EXPECT_NEAR(*m.gap_m, 0.0, 1e-4);
  EXPECT_NEAR(*m.pitch_m, kD, 1e-4);
  EXPECT_NEAR(*m.sag_m, kR, 1e-4);
  EXPECT_NEAR(*m.max_radial_gap_m, 0.0, 1e-6);
  EXPECT_FALSE(m.crossed);
  // drape (A → top → B, π) + 2 turns; where the rope meets and leaves the rod tangentially it
  // counts while within 1 mm + 0.1 d of the surface (≈ 0.3 rad each end here)
  EXPECT_NEAR(m.winding_rad, kPi + 4 * kPi + 0.6, 0.2);
  EXPECT_NEAR(m.fixed_shift_m, 0.0, 1e-12);
}

TEST(WrapMetrics, GapIsTheAxialSpacingOfTheLastTwoTurnsMinusTheDiameter) {
  Shape s;
  s.last_pitch = kD + 0.005;
  const WrapMetrics m = measure(s);
  ASSERT_TRUE(m.gap_m);
  EXPECT_NEAR(*m.gap_m, 0.005, 2e-4);
  EXPECT_FALSE(m.crossed);
}

// A paracord turn laid over the top that sprang along the rod and off it on its way down the
// front (the sessions': 44 mm along, 11 mm off the face): the camera sees that gap, and the
// truth measured it between two earlier turns (0) while it left untouching passes out.
TEST(WrapMetrics, FrontGapCountsALastTurnThatSprangOffTheRod) {
  Shape s;
  s.last_lift = 0.011;
  s.last_slide = 0.030;
  const WrapMetrics m = measure(s);
  ASSERT_TRUE(m.gap_at_front_m && m.gap_at_top_m);
  EXPECT_NEAR(*m.gap_at_front_m, 0.030, 2e-4);
  EXPECT_NEAR(*m.gap_at_top_m, 0.0, 2e-4);  // it still crossed the top against the turn before
  EXPECT_FALSE(m.crossed);
}

TEST(WrapMetrics, SagMeasuresTheLastTurnBelowTheRodsLowerEdge) {
  Shape s;
  s.last_sag = 0.010;
  const WrapMetrics m = measure(s);
  ASSERT_TRUE(m.sag_m);
  EXPECT_NEAR(*m.sag_m, kR + 0.010, 2e-4);
  EXPECT_NEAR(*m.max_radial_gap_m, 0.010, 2e-4);
}

TEST(WrapMetrics, TurnWoundBackOverThePreviousOneIsCrossed) {
  Shape s;
  s.last_pitch = -0.5 * kD;
  EXPECT_TRUE(measure(s).crossed);
  s.last_pitch = 0.6 * kD;  // closer than touching: riding on the previous turn
  EXPECT_TRUE(measure(s).crossed);
}

TEST(WrapMetrics, DrapeAloneHasNoTurnsAndNoGap) {
  Shape s;
  s.turns = 0;
  const WrapMetrics m = measure(s);
  EXPECT_EQ(m.turns(), 0);
  EXPECT_FALSE(m.gap_m.has_value());
  EXPECT_FALSE(m.sag_m.has_value());
  EXPECT_NEAR(m.winding_rad, kPi + 0.6, 0.2);
}

TEST(WrapMetrics, WorkInTheRodFrameOfAYawedAndPitchedRod) {
  Shape s;
  s.last_pitch = kD + 0.003;
  s.T_world_rod = pose_from_xyz_rpy({0.44, 0.0, 0.38}, {0, deg_to_rad(5), deg_to_rad(10)});
  const WrapMetrics m = measure(s);
  ASSERT_TRUE(m.gap_m && m.sag_m);
  EXPECT_NEAR(*m.gap_m, 0.003, 2e-4);
  EXPECT_NEAR(*m.sag_m, kR, 1e-4);
}

TEST(WrapMetrics, FixedShiftIsTheDisplacementOfTheReferencePoint) {
  const auto c = centreline({});
  const Eigen::Vector3d start = c[3] - Eigen::Vector3d(0, 0.004, 0.003);
  const WrapMetrics m = compute_wrap_metrics(c, {Shape{}.T_world_rod, kRod, 0.28}, kD, 3, start);
  EXPECT_NEAR(m.fixed_shift_m, 0.005, 1e-12);
}

TEST(WrapMetrics, JsonUsesMillimetresAndDegrees) {
  Shape s;
  s.last_pitch = kD + 0.002;
  const auto j = nlohmann::json::parse(measure(s).to_json());
  EXPECT_NEAR(j["gap_mm"].get<double>(), 2.0, 0.2);
  EXPECT_NEAR(j["sag_mm"].get<double>(), 3.5, 0.1);
  EXPECT_FALSE(j["crossed"].get<bool>());
  EXPECT_NEAR(j["winding_deg"].get<double>(), 900 + 34, 12);
}

}  // namespace
}  // namespace ropewrap::sim
