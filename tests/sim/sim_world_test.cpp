#include "sim/sim_world.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/aruco.hpp>

#include "core/units.hpp"
#include "planning/fixed_section_hold.hpp"
#include "sim/wrap_sweep.hpp"

namespace ropewrap::sim {
namespace {

SimOptions physics_only() {
  SimOptions o;
  o.render = false;
  return o;
}

class SimWorldPreset : public ::testing::TestWithParam<std::string> {};

// Every MuJoCo warning, NaN or tunnelling makes advance() fail, so ok() is the "no warning" check.
TEST_P(SimWorldPreset, SettlesWithThePreWrapOnTheRodAndTheRopeInTheSlot) {
  auto sc = sweep_scenario(GetParam(), 0.021);
  ASSERT_TRUE(sc.ok()) << sc.error().brief();
  auto world = SimWorld::create(sc.value(), physics_only());
  ASSERT_TRUE(world.ok()) << world.error().brief();
  SimWorld& w = *world.value();
  const Status s = w.advance(1.0);
  ASSERT_TRUE(s.ok()) << s.error().brief();
  const WrapMetrics m = w.metrics();
  const double d = sc->rope.properties.diameter_m;
  EXPECT_EQ(m.turns(), 1);  // the pre-wrap
  // the rope in contact with the rod: drape and pre-wrap (3π as laid) less where the held fixed
  // section and the active section pull away from the surface near A and B
  EXPECT_GT(m.winding_rad, 2.3 * kPi);
  EXPECT_LT(m.winding_rad, 3.3 * kPi);
  EXPECT_GT(m.min_clearance_m, -0.0005);
  ASSERT_TRUE(m.pitch_m.has_value());
  EXPECT_NEAR(*m.pitch_m, d + 0.0005, 0.5 * d);  // laid at d + 0.5 mm, stays near it
  EXPECT_LT(w.rope_distance_to_gripper(), 0.5 * d + 0.004);
}

INSTANTIATE_TEST_SUITE_P(Presets,
                         SimWorldPreset,
                         ::testing::Values("yarn_light", "yarn_heavy", "paracord"));

// The right arm's hold is planned from the departure point B the camera sees: the drape puts
// the fixed section prewraps + ½ turns before it (planning::fixed_section_axial_m), within a
// quarter diameter (the simulated drape lays its turns 0.5 mm apart; `plan` used B − d/2,
// a diameter off with one pre-wrap).
TEST(SimWorld, TheFixedSectionLiesPrewrapsAndAHalfTurnsBeforeTheDeparturePoint) {
  for (int prewraps : {0, 1, 2}) {
    auto sc = sweep_scenario("yarn_light", 0.021);
    ASSERT_TRUE(sc.ok());
    sc->rope.prewraps = prewraps;
    auto world = SimWorld::create(sc.value(), physics_only());
    ASSERT_TRUE(world.ok()) << world.error().brief();
    const double d = sc->rope.properties.diameter_m;
    const double fixed_y =
        (sc->rod.T_world_rod().inverse() * world.value()->rope_centreline().front()).y();
    EXPECT_NEAR(planning::fixed_section_axial_m(world.value()->axial_departure_m(), d, prewraps),
                fixed_y,
                0.25 * d)
        << prewraps << " pre-wraps";
  }
}

// With the right arm's hold along the rod (SimOptions::fixed_along_rod_m) the section slants
// from where it leaves the rod down to its end, which stays there (welded) as the drape settles.
TEST(SimWorld, ASlantedFixedSectionEndsAlongTheRodWhereTheHoldTakesIt) {
  auto sc = sweep_scenario("paracord", 0.021);
  ASSERT_TRUE(sc.ok());
  SimOptions o = physics_only();
  o.fixed_below_rod_m = 0.04;
  o.fixed_along_rod_m = 0.03;
  auto world = SimWorld::create(sc.value(), o);
  ASSERT_TRUE(world.ok()) << world.error().brief();
  SimWorld& w = *world.value();
  ASSERT_TRUE(w.advance(0.5).ok());
  const double d = sc->rope.properties.diameter_m;
  const Pose T_rod_world = sc->rod.T_world_rod().inverse();
  const Eigen::Vector3d end = T_rod_world * w.rope_centreline().front();
  const double section_y =
      planning::fixed_section_axial_m(w.axial_departure_m(), d, sc->rope.prewraps);
  EXPECT_NEAR(end.y(), section_y - 0.03, 0.25 * d);
  EXPECT_NEAR(end.z(), -(sc->rod.radius_m + 0.04), 1e-3);
  EXPECT_EQ(w.metrics().turns(), 1);  // the pre-wrap still on the rod
}

TEST(SimWorld, SameScenarioGivesTheSameTrajectory) {
  auto sc = sweep_scenario("yarn_light", 0.017);
  ASSERT_TRUE(sc.ok());
  std::vector<Eigen::Vector3d> runs[2];
  for (auto& out : runs) {
    auto w = SimWorld::create(sc.value(), physics_only());
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE(w.value()->advance(0.3).ok());
    out = w.value()->rope_centreline();
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  for (std::size_t i = 0; i < runs[0].size(); ++i) EXPECT_EQ(runs[0][i], runs[1][i]) << i;
}

// Settles the drape of `sc` (gripper parked) and places the open gripper so that the hanging
// section, 0.12 m below the rod, runs through one of the slot's pads beyond the capture radius.
::testing::AssertionResult place_gripper_beside_the_section(SimWorld& w, const Scenario& sc) {
  if (!w.advance(3.0).ok()) return ::testing::AssertionFailure() << "the drape did not settle";
  const auto nodes = w.rope_centreline();
  const double below = sc.rod.T_world_rod().translation().z() - 0.12;
  std::size_t i = 0;
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    if (std::abs(nodes[k].z() - below) < std::abs(nodes[i].z() - below)) i = k;
  }
  const Eigen::Vector3d x = (nodes[i + 1] - nodes[i]).normalized();
  const Eigen::Vector3d y =
      (Eigen::Vector3d::UnitY() - x.dot(Eigen::Vector3d::UnitY()) * x).normalized();
  // the pad's inner face lies at the slot's half width, its outer one 10 mm beyond
  const double r = 0.5 * sc.rope.properties.diameter_m;
  const double pad_y = r * (1 - 0.5 * physics_only().slot_squeeze) + 0.009;
  if (pad_y <= w.slot_capture_radius_m())
    return ::testing::AssertionFailure() << "the pad lies within the capture radius";
  Pose T = Pose::Identity();
  T.linear() << x, y, x.cross(y);
  T.translation() = 0.5 * (nodes[i] + nodes[i + 1]) - pad_y * y;
  w.set_gripper_pose(T);
  if (!w.advance(0.1).ok()) return ::testing::AssertionFailure() << "advance failed";
  return ::testing::AssertionSuccess();
}

// The paracord's drape on the 21 mm rod with the open gripper beside its hanging section
// (place_gripper_beside_the_section); nothing when that cannot be set up.
std::unique_ptr<SimWorld> paracord_with_the_gripper_beside_the_section() {
  auto sc = sweep_scenario("paracord", 0.021);
  if (!sc.ok()) return nullptr;
  auto made = SimWorld::create(sc.value(), physics_only(), InitialGrasp{false});
  if (!made.ok() || !place_gripper_beside_the_section(*made.value(), sc.value())) return nullptr;
  return std::move(made).value();
}

// A pick that closes beside the hanging rope (the section had swung out of the slot's capture
// radius) must not kick it: real fingers sweep past or nudge it, while pads switched on inside
// the rope threw a paracord section's end 50 mm in 0.2 s and set it swinging.
TEST(SimWorld, FingersClosedBesideTheRopeDoNotKickIt) {
  const auto made = paracord_with_the_gripper_beside_the_section();
  ASSERT_TRUE(made);
  SimWorld& w = *made;
  const auto placed = w.rope_centreline();
  w.set_gripper_closed(true);
  ASSERT_TRUE(w.advance(0.2).ok());
  const auto after = w.rope_centreline();
  double moved = 0;
  for (std::size_t k = 0; k < after.size(); ++k)
    moved = std::max(moved, (after[k] - placed[k]).norm());
  EXPECT_LT(moved, 0.5e-3) << "the closed fingers moved the rope";
  EXPECT_TRUE(w.gripper_closed());
  EXPECT_GT(w.rope_distance_to_gripper(), w.slot_capture_radius_m()) << "nothing is held";
}

// Fingers that closed beside the rope hold nothing, also once the section comes between them
// (a swinging section passing the closed fingers before the robot asks whether it holds: a
// session took that for a pick and lost the rope a second into the spiral).
TEST(SimWorld, FingersClosedBesideTheRopeDoNotHoldItWhenItLaterPassesBetweenThem) {
  const auto made = paracord_with_the_gripper_beside_the_section();
  ASSERT_TRUE(made);
  SimWorld& w = *made;
  w.set_gripper_closed(true);
  ASSERT_TRUE(w.advance(0.05).ok());
  EXPECT_FALSE(w.holds_rope());
  // the closed gripper moved onto the section, its slot centred on the rope
  const auto nodes = w.rope_centreline();
  const Eigen::Vector3d g = w.gripper_pose().translation();
  std::size_t i = 0;
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    if ((nodes[k] - g).norm() < (nodes[i] - g).norm()) i = k;
  }
  Pose T = w.gripper_pose();
  T.translation() = nodes[i];
  w.set_gripper_pose(T);
  ASSERT_TRUE(w.advance(0.02).ok());
  ASSERT_LT(w.rope_distance_to_gripper(), w.slot_capture_radius_m());
  EXPECT_TRUE(w.gripper_closed());
  EXPECT_FALSE(w.holds_rope());
  const Status held = w.check_rope_held("after the pick");
  ASSERT_FALSE(held.ok());
  EXPECT_EQ(held.error().code, ErrorCode::kRopeLost);
  EXPECT_NE(held.error().message.find("closed beside the rope"), std::string::npos)
      << held.error().message;
  // opened and closed again there, the slot takes it
  w.set_gripper_closed(false);
  w.set_gripper_closed(true);
  ASSERT_TRUE(w.advance(0.05).ok());
  EXPECT_TRUE(w.holds_rope());
  EXPECT_TRUE(w.check_rope_held("after the pick").ok());
}

// A state saved with the fingers closed beside the rope restores them so: closed, without
// contact, and the world continues bit for bit.
TEST(SimWorld, AStateSavedWithTheFingersClosedBesideTheRopeRestoresThem) {
  auto sc = sweep_scenario("paracord", 0.021);
  ASSERT_TRUE(sc.ok());
  auto a = SimWorld::create(sc.value(), physics_only(), InitialGrasp{false});
  auto b = SimWorld::create(sc.value(), physics_only(), InitialGrasp{false});
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_TRUE(place_gripper_beside_the_section(*a.value(), sc.value()));
  a.value()->set_gripper_closed(true);
  ASSERT_TRUE(a.value()->advance(0.05).ok());
  ASSERT_TRUE(b.value()->restore_state(a.value()->save_state()).ok());
  EXPECT_TRUE(b.value()->gripper_closed());
  ASSERT_TRUE(a.value()->advance(0.2).ok());
  ASSERT_TRUE(b.value()->advance(0.2).ok());
  const auto ra = a.value()->rope_centreline(), rb = b.value()->rope_centreline();
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i) EXPECT_EQ(ra[i], rb[i]) << i;
}

// A resumed session continues from a saved state: the steps after a restore must be the steps
// the uninterrupted world takes, bit for bit (the rope's stick-slip amplifies any difference).
TEST(SimWorld, ARestoredStateContinuesBitForBit) {
  auto sc = sweep_scenario("yarn_light", 0.017);
  ASSERT_TRUE(sc.ok());
  auto a = SimWorld::create(sc.value(), physics_only());
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(
      a.value()->advance(0.4).ok());  // the drape still settling: contacts, slip, plastic set
  const std::string state = a.value()->save_state();
  ASSERT_TRUE(a.value()->advance(0.3).ok());
  auto b = SimWorld::create(sc.value(), physics_only());
  ASSERT_TRUE(b.ok());
  ASSERT_TRUE(b.value()->restore_state(state).ok());
  ASSERT_TRUE(b.value()->advance(0.3).ok());
  const auto ra = a.value()->rope_centreline(), rb = b.value()->rope_centreline();
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i) EXPECT_EQ(ra[i], rb[i]) << i;
}

TEST(SimWorld, CaptureSeesTheRodWhereTheScenarioPutsIt) {
  auto sc = sweep_scenario("yarn_light", 0.021);
  ASSERT_TRUE(sc.ok());
  Scenario scenario = sc.value();
  scenario.camera.noise = false;
  auto world = SimWorld::create(scenario, {}, {false, 0.021, 0.06});
  ASSERT_TRUE(world.ok()) << world.error().brief();
  auto frame = world.value()->capture(1);
  ASSERT_TRUE(frame.ok()) << frame.error().brief();
  const RgbdFrame& f = frame.value();
  ASSERT_TRUE(f.T_world_camera.has_value());
  // a rod-surface point off the rope: 40 mm from the rod centre toward its post, on the camera side
  const Pose T_cw = f.T_world_camera->inverse();
  const Eigen::Vector3d c = scenario.rod.center_m + Eigen::Vector3d(0, -0.04, 0);
  const Eigen::Vector3d to_cam = (scenario.camera.position_m - c).normalized();
  const Eigen::Vector3d surface =
      c + scenario.rod.radius_m * Eigen::Vector3d(to_cam.x(), 0, to_cam.z()).normalized();
  const Eigen::Vector3d p_c = T_cw * surface;
  const Eigen::Vector2d uv = f.intrinsics.project(p_c);
  const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
  EXPECT_NEAR(f.depth_m(u, v), p_c.z(), 0.0015);
  const cv::Vec3b bgr = f.color.at<cv::Vec3b>(v, u);
  EXPECT_GT(bgr[0], bgr[2] + 60) << "rod pixel should be blue, got BGR " << bgr;
  // the marker on the robot is an OpenCV ArUco marker that OpenCV finds again
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners;
  cv::aruco::detectMarkers(
      f.color, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), corners, ids);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(ids[0], 23);
}

// Test vectors of notes/yumi-model.md §8 (KDL on the same URDF): gripper_base positions.
TEST(SimWorld, ArmLinksFollowCommandedJointsByForwardKinematics) {
  auto sc = sweep_scenario("yarn_light", 0.021);
  ASSERT_TRUE(sc.ok());
  auto world = SimWorld::create(sc.value(), physics_only());
  ASSERT_TRUE(world.ok());
  SimWorld& w = *world.value();
  std::map<std::string, double> zero;
  for (const char* j : {"1", "2", "7", "3", "4", "5", "6"}) {
    zero[std::string("yumi_joint_") + j + "_l"] = 0;
    zero[std::string("yumi_joint_") + j + "_r"] = 0;
  }
  ASSERT_TRUE(w.set_arm_joints(zero).ok());
  EXPECT_TRUE(w.robot_link_pose("gripper_l_base")
                  .translation()
                  .isApprox(Eigen::Vector3d(0.5686, -0.0050, 0.5136), 2e-4));
  EXPECT_TRUE(w.robot_link_pose("gripper_r_base")
                  .translation()
                  .isApprox(Eigen::Vector3d(0.5685, 0.0059, 0.5146), 2e-4));
  const double q[] = {-1.1694, -2.3213, 1.1694, -0.3665, 0.2792, 1.2392, -0.3491};
  const char* names[] = {"1", "2", "7", "3", "4", "5", "6"};
  std::map<std::string, double> low;
  for (int i = 0; i < 7; ++i) low[std::string("yumi_joint_") + names[i] + "_l"] = q[i];
  ASSERT_TRUE(w.set_arm_joints(low).ok());
  EXPECT_NEAR(
      (w.robot_link_pose("gripper_l_base").translation() - Eigen::Vector3d(0.1517, 0.3159, 0.0966))
          .norm(),
      0,
      2e-4);
}

TEST(SimWorld, UnknownJointIsRejectedAndNothingMoves) {
  auto sc = sweep_scenario("yarn_light", 0.021);
  ASSERT_TRUE(sc.ok());
  auto world = SimWorld::create(sc.value(), physics_only());
  ASSERT_TRUE(world.ok());
  const Pose before = world.value()->robot_link_pose("gripper_l_base");
  const Status s = world.value()->set_arm_joints({{"yumi_joint_1_l", 0.3}, {"elbow", 1.0}});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(s.error().message.find("joint 'elbow' is not in the robot model"), std::string::npos);
  EXPECT_TRUE(world.value()->robot_link_pose("gripper_l_base").isApprox(before));
}

TEST(SimWorld, MissingRobotModelIsFileNotFound) {
  auto sc = sweep_scenario("paracord", 0.021);
  ASSERT_TRUE(sc.ok());
  ::setenv("ROPEWRAP_DATA_DIR", "/nonexistent/ropewrap", 1);
  auto world = SimWorld::create(sc.value(), physics_only());
  ::unsetenv("ROPEWRAP_DATA_DIR");
  ASSERT_FALSE(world.ok());
  EXPECT_EQ(world.error().code, ErrorCode::kFileNotFound);
  EXPECT_NE(world.error().message.find("yumi.urdf"), std::string::npos);
}

TEST(SimWorld, TruthJsonCarriesTheDesignKeys) {
  auto sc = sweep_scenario("yarn_heavy", 0.017);
  ASSERT_TRUE(sc.ok());
  auto world = SimWorld::create(sc.value(), physics_only());
  ASSERT_TRUE(world.ok());
  const auto j = nlohmann::json::parse(world.value()->truth_json());
  EXPECT_NEAR(j["rod"]["radius_mm"].get<double>(), 17.0, 1e-9);
  EXPECT_NEAR(j["rod"]["length_mm"].get<double>(), 120.0, 1e-9);
  EXPECT_NEAR(j["rod"]["center_m"][2].get<double>(), 0.40, 1e-12);
  EXPECT_NEAR(j["rod"]["axis"][1].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["rope"]["diameter_mm"].get<double>(), 10.0, 1e-9);
  for (const char* key :
       {"gap_mm", "sag_mm", "pitch_mm", "winding_deg", "crossed", "fixed_shift_mm"}) {
    EXPECT_TRUE(j["wrap"].contains(key)) << key;
  }
  EXPECT_EQ(j["marker"]["T_world_marker"].size(), 16u);
  // one point per 7.5 mm segment end (the sweep's rope on the 17 mm rod: 0.6325 m, 84 segments)
  EXPECT_EQ(j["rope"]["centreline_m"].size(),
            std::lround(sc->rope.properties.length_m / 0.0075) + 1u);
}

}  // namespace
}  // namespace ropewrap::sim
