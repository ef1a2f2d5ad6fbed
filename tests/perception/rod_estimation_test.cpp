// Rod estimation on simulated D415 frames, scored against the scene's truth (issue: rod radius
// |mean error| <= 0.5 mm and SD <= 0.5 mm over 10 noise seeds, axis position <= 2 mm,
// direction <= 1 deg, length <= 5 mm; also for a yawed and a pitched rod).

#include "perception/rod_estimation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/units.hpp"
#include "perception/camera_localisation.hpp"
#include "perception/sim_frames.hpp"

namespace ropewrap::perception {
namespace {

struct RodErrors {
  double radius_m, position_m, direction_rad, length_m;
};

RodErrors errors(const RodEstimate& e, const RodSpec& truth, double length_m) {
  const Eigen::Vector3d u = truth.axis();
  const Eigen::Vector3d d = e.center_world - truth.center_m;
  return {e.radius_m - truth.radius_m,
          (d - d.dot(u) * u).norm(),
          std::acos(std::min(1.0, std::abs(e.axis_world.dot(u)))),
          e.length_m - length_m};
}

class RodAccuracy : public ::testing::TestWithParam<std::string> {};

// Each frame is estimated twice: with the true extrinsics of camera.yaml, and with the camera
// localised from the marker (what a real robot does), whose own error adds to the pose's.
TEST_P(RodAccuracy, RadiusUnbiasedAndPoseWithinTolerancesOverTenSeeds) {
  const Scenario sc = testing::paper_scenario(GetParam());
  auto world = testing::settled_world(sc);
  ASSERT_TRUE(world);
  const Pose T_world_marker = testing::world_marker_pose();
  auto marker = load_fiducial_marker(data_path("robots/yumi/marker.yaml"));
  ASSERT_TRUE(marker.ok());
  std::vector<double> radius_err[2];
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    auto frame = world->capture(seed);
    ASSERT_TRUE(frame.ok()) << frame.error().brief();
    const RgbdFrame& f = frame.value();
    auto localised = localise_camera(f, marker.value(), T_world_marker);
    ASSERT_TRUE(localised.ok()) << localised.error().brief();
    const Pose cameras[2] = {*f.T_world_camera, localised->T_world_camera};
    for (int k = 0; k < 2; ++k) {
      const char* source = k == 0 ? "camera.yaml" : "marker";
      auto rod = estimate_rod(f, cameras[k], T_world_marker.translation(), RodEstimationConfig{});
      ASSERT_TRUE(rod.ok()) << rod.error().brief();
      const RodErrors e = errors(rod.value(), sc.rod, sc.rod.length_m);
      radius_err[k].push_back(e.radius_m);
      EXPECT_LT(e.position_m, 0.002) << source << " seed " << seed;
      EXPECT_LT(e.direction_rad, deg_to_rad(1.0)) << source << " seed " << seed;
      EXPECT_LT(std::abs(e.length_m), 0.005) << source << " seed " << seed;
      EXPECT_LT(std::abs((rod->center_world - sc.rod.center_m).dot(sc.rod.axis())), 0.0025)
          << source << " seed " << seed;
    }
  }
  for (const auto& errs : radius_err) {
    double mean = 0, var = 0;
    for (double r : errs) mean += r / errs.size();
    for (double r : errs) var += (r - mean) * (r - mean) / (errs.size() - 1);
    EXPECT_LT(std::abs(mean), 0.0005) << "mean radius error " << m_to_mm(mean) << " mm";
    EXPECT_LT(std::sqrt(var), 0.0005) << "radius SD " << m_to_mm(std::sqrt(var)) << " mm";
  }
}

INSTANTIATE_TEST_SUITE_P(PaperRods, RodAccuracy, ::testing::Values("rod1_rope1", "rod2_rope1"));

struct Tilted {
  std::string name;
  Eigen::Vector3d rpy_deg;
};

void PrintTo(const Tilted& t, std::ostream* os) { *os << t.name; }

class RodTilted : public ::testing::TestWithParam<Tilted> {};

TEST_P(RodTilted, AxisFollowsARodNotParallelToTheImage) {
  Scenario sc = testing::paper_scenario("rod1_rope1");
  sc.rod.rpy_rad = GetParam().rpy_deg * kPi / 180;
  auto drape = testing::drape_frame(sc, 3);
  ASSERT_TRUE(drape.world);
  const RgbdFrame& f = drape.frame;
  auto rod = testing::estimate_rod_default(f);
  ASSERT_TRUE(rod.ok()) << rod.error().brief();
  const RodErrors e = errors(rod.value(), sc.rod, sc.rod.length_m);
  EXPECT_LT(std::abs(e.radius_m), 0.0005);
  EXPECT_LT(e.position_m, 0.002);
  EXPECT_LT(e.direction_rad, deg_to_rad(1.0));
  EXPECT_LT(std::abs(e.length_m), 0.005);
}

INSTANTIATE_TEST_SUITE_P(Poses,
                         RodTilted,
                         ::testing::Values(Tilted{"yawed10", {0, 0, 10}},
                                           Tilted{"pitched5", {5, 0, 0}}),
                         [](const auto& info) { return info.param.name; });

//! The settled Rod1 x Rope1 drape, whose frames the localisation tests read, and the robot's
//! marker; null / an error when either cannot be made.
std::pair<std::unique_ptr<sim::SimWorld>, Result<FiducialMarker>> marker_scene() {
  return {testing::settled_world(testing::paper_scenario("rod1_rope1")),
          load_fiducial_marker(data_path("robots/yumi/marker.yaml"))};
}

TEST(CameraLocalisation, MarkerAndDepthPlaceTheCameraWithinTwoMillimetres) {
  auto [world, marker] = marker_scene();
  ASSERT_TRUE(world);
  ASSERT_TRUE(marker.ok());
  for (std::uint64_t seed : {1, 2, 3}) {
    auto frame = world->capture(seed);
    ASSERT_TRUE(frame.ok());
    const RgbdFrame& f = frame.value();
    auto cam = localise_camera(f, marker.value(), testing::world_marker_pose());
    ASSERT_TRUE(cam.ok()) << cam.error().brief();
    const Pose& truth = *f.T_world_camera;
    EXPECT_LT((cam->T_world_camera.translation() - truth.translation()).norm(), 0.002);
    const Eigen::AngleAxisd dR(truth.linear().transpose() * cam->T_world_camera.linear());
    EXPECT_LT(dR.angle(), deg_to_rad(0.3));
    EXPECT_LT(cam->reprojection_error_px, 0.5);
    EXPECT_EQ(cam->source, "marker+depth");
  }
}

// A heavy yarn riding over the rod poked into the marker's quiet zone (seed-8 variant_8_1): 23
// of its 5524 depth pixels lay 0.35 m in front of the marker, and the plane fitted to all of them
// put the camera 0.6 m off and the rod 42 degrees askew. Here a few of the zone's pixels below
// the marker are set that near.
TEST(CameraLocalisation, DepthInFrontOfPartOfTheMarkersZoneDoesNotTiltItsPlane) {
  auto [world, marker] = marker_scene();
  ASSERT_TRUE(world);
  ASSERT_TRUE(marker.ok());
  auto frame = world->capture(1);
  ASSERT_TRUE(frame.ok());
  RgbdFrame f = frame.value();
  auto clear = localise_camera(f, marker.value(), testing::world_marker_pose());
  ASSERT_TRUE(clear.ok()) << clear.error().brief();
  // a 6 x 6 px patch under the marker's bottom edge, inside the 1.25x zone the plane is read in
  const auto& c = clear->marker_corners_px;
  const int u0 = static_cast<int>(0.5 * (c[2].x + c[3].x)) - 3;
  const int v0 = static_cast<int>(std::max(c[2].y, c[3].y)) + 2;
  const double near_m = f.depth_m(u0, v0) - 0.35;
  int painted = 0;
  for (int v = v0; v < v0 + 6; ++v) {
    for (int u = u0; u < u0 + 6; ++u) {
      f.depth.at<std::uint16_t>(v, u) =
          static_cast<std::uint16_t>(std::lround(near_m / f.depth_scale_m));
      ++painted;
    }
  }
  ASSERT_EQ(painted, 36);
  auto cam = localise_camera(f, marker.value(), testing::world_marker_pose());
  ASSERT_TRUE(cam.ok()) << cam.error().brief();
  // where the unoccluded frame put it (within 2 mm and 0.3 deg of the truth, test above), to half
  // a millimetre (the 36 pixels the patch took from the marker's face)
  const Pose& without = clear->T_world_camera;
  EXPECT_LT((cam->T_world_camera.translation() - without.translation()).norm(), 5e-4);
  const Eigen::AngleAxisd dR(without.linear().transpose() * cam->T_world_camera.linear());
  EXPECT_LT(dR.angle(), deg_to_rad(0.02));
  EXPECT_EQ(cam->source, "marker+depth");
}

TEST(CameraLocalisation, MissingMarkerIsNotVisibleAndNamesTheIdsSeen) {
  const Scenario sc = testing::paper_scenario("rod1_rope1");
  auto drape = testing::drape_frame(sc, 1);
  ASSERT_TRUE(drape.world);
  RgbdFrame f = drape.frame;
  FiducialMarker m;
  m.id = 7;  // not the one on the robot
  auto cam = localise_camera(f, m, testing::world_marker_pose());
  ASSERT_FALSE(cam.ok());
  EXPECT_EQ(cam.error().code, ErrorCode::kNotVisible);
  EXPECT_NE(cam.error().message.find("ids seen: 23"), std::string::npos) << cam.error().message;
}

TEST(RodEstimation, AllInvalidDepthIsRejected) {
  const Scenario sc = testing::paper_scenario("rod1_rope1");
  auto drape = testing::drape_frame(sc, 1);
  ASSERT_TRUE(drape.world);
  RgbdFrame f = drape.frame;
  f.depth.setTo(0);
  auto rod = testing::estimate_rod_default(f);
  ASSERT_FALSE(rod.ok());
  EXPECT_EQ(rod.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(rod.error().message.find("no valid pixel"), std::string::npos) << rod.error().message;
}

TEST(RodEstimation, GreyRodIsNotTakenForARod) {
  const Scenario base = testing::paper_scenario("rod1_rope1");
  Scenario sc = base;
  sc.rod.color_rgb = {150, 150, 152};
  auto drape = testing::drape_frame(sc, 1);
  ASSERT_TRUE(drape.world);
  const RgbdFrame& f = drape.frame;
  auto rod = testing::estimate_rod_default(f);
  // the red rope alone is not a rod: either no coloured cluster, or no rectangle / fit
  ASSERT_FALSE(rod.ok());
  EXPECT_EQ(rod.error().code, ErrorCode::kNotVisible) << rod.error().brief();
}

// A generated variant (seed 2, variant 1) where the chenille hanging to the table fills more
// of the cluster's pixels than the thin rod: the larger hue class is the rope.
TEST(RodEstimation, ALongThickRopeIsNotTakenForAThinRod) {
  Scenario sc = testing::paper_scenario("rod2_rope2");
  sc.rod.radius_m = 0.0154;
  sc.rod.length_m = 0.12;
  sc.rod.color_rgb = {40, 150, 60};
  sc.rod.rpy_rad = Eigen::Vector3d(0, 0, deg_to_rad(2.3));
  sc.rope.properties.color_rgb = {230, 110, 20};
  sc.camera.position_m = {1.065, 0.006, 0.476};
  sc.camera.look_at_m = {0.441, -0.016, 0.334};
  auto drape = testing::drape_frame(sc, 2001);
  ASSERT_TRUE(drape.world);
  auto rod = testing::estimate_rod_default(drape.frame);
  ASSERT_TRUE(rod.ok()) << rod.error().brief();
  const RodErrors e = errors(rod.value(), sc.rod, sc.rod.length_m);
  EXPECT_LT(std::abs(e.radius_m), 0.0005) << "radius " << m_to_mm(rod->radius_m) << " mm";
  EXPECT_LT(e.position_m, 0.002);
  EXPECT_LT(e.direction_rad, deg_to_rad(1.0));
  EXPECT_LT(std::abs(e.length_m), 0.005);
}

TEST(RodEstimation, ColourDepthSizeMismatchIsRejected) {
  RgbdFrame f;
  f.intrinsics = CameraIntrinsics::d415(640, 480);
  f.color = cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  f.depth = cv::Mat(720, 1280, CV_16UC1, cv::Scalar(600));
  auto rod = estimate_rod(f, Pose::Identity(), Eigen::Vector3d::Zero(), RodEstimationConfig{});
  ASSERT_FALSE(rod.ok());
  EXPECT_EQ(rod.error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace ropewrap::perception
