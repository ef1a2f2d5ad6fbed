#pragma once
// Simulated frames for the perception tests: paper scenarios, settled, captured with chosen
// noise seeds. The tests score perception against the simulator's truth; perception itself
// never sees it.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <utility>

#include "core/data_paths.hpp"
#include "core/fiducial_marker.hpp"
#include "core/scenario.hpp"
#include "perception/rod_estimation.hpp"
#include "perception/rope_estimation.hpp"
#include "sim/sim_world.hpp"

namespace ropewrap::testing {

inline Scenario paper_scenario(const std::string& name) {
  auto sc = load_scenario(data_path("scenarios/paper/" + name + ".yaml"));
  EXPECT_TRUE(sc.ok()) << sc.error().brief();
  return sc.value();
}

//! The scene with the rope draped over the rod and the left gripper parked, settled 0.5 s (what
//! `ropewrap sim-frame` renders).
inline std::unique_ptr<sim::SimWorld> settled_world(const Scenario& sc) {
  sim::InitialGrasp grasp;
  grasp.grasped = false;
  auto world = sim::SimWorld::create(sc, {}, grasp);
  EXPECT_TRUE(world.ok()) << world.error().brief();
  if (!world.ok()) return nullptr;
  const Status s = world.value()->advance(0.5);
  EXPECT_TRUE(s.ok()) << s.error().brief();
  return std::move(world).value();
}

//! World pose of the robot's marker, as the CLI computes it from robots/yumi.
inline Pose world_marker_pose() {
  auto marker = load_fiducial_marker(data_path("robots/yumi/marker.yaml"));
  return marker_world_pose(marker.value(), data_path("robots/yumi/yumi.urdf")).value();
}

//! A settled drape and one frame of it.
struct DrapeFrame {
  std::unique_ptr<sim::SimWorld> world;
  RgbdFrame frame;
};

inline DrapeFrame drape_frame(const Scenario& sc, std::uint64_t seed) {
  DrapeFrame out;
  out.world = settled_world(sc);
  if (!out.world) return out;
  auto f = out.world->capture(seed);
  EXPECT_TRUE(f.ok()) << f.error().brief();
  if (f.ok()) out.frame = std::move(f).value();
  return out;
}

//! Rod estimation with the frame's true extrinsics and default configuration.
inline Result<perception::RodEstimate> estimate_rod_default(const RgbdFrame& f) {
  return perception::estimate_rod(
      f, *f.T_world_camera, world_marker_pose().translation(), perception::RodEstimationConfig{});
}

//! Pixels inside the visible rope, from the true centreline: discs of radius (d/2 - 1.5 px)
//! around centreline samples whose depth matches what the frame shows there.
inline cv::Mat true_rope_pixels(const std::vector<Eigen::Vector3d>& centreline,
                                double diameter_m,
                                const RgbdFrame& frame,
                                const Pose& T_world_camera) {
  cv::Mat mask = cv::Mat::zeros(frame.color.size(), CV_8UC1);
  const Pose T_camera_world = T_world_camera.inverse();
  for (std::size_t i = 0; i + 1 < centreline.size(); ++i) {
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d p =
          T_camera_world * (centreline[i] + (k / 8.0) * (centreline[i + 1] - centreline[i]));
      const Eigen::Vector2d q = frame.intrinsics.project(p);
      const int u = static_cast<int>(std::lround(q.x())), v = static_cast<int>(std::lround(q.y()));
      if (u < 0 || v < 0 || u >= frame.color.cols || v >= frame.color.rows) continue;
      const double z = frame.depth_m(u, v);
      if (z <= 0 || std::abs(z - (p.z() - 0.5 * diameter_m)) > std::max(0.004, diameter_m))
        continue;
      const double r_px = 0.5 * diameter_m * frame.intrinsics.fx / p.z() - 1.5;
      cv::circle(mask, {u, v}, std::max(0, static_cast<int>(r_px)), 255, cv::FILLED);
    }
  }
  return mask;
}

//! Pixels that see the true rod: the ray meets the rod's cylinder within its length and the
//! frame's depth there is the surface's (within 4 mm), so occluders are left out.
inline cv::Mat true_rod_pixels(const RodSpec& rod,
                               const RgbdFrame& frame,
                               const Pose& T_world_camera) {
  cv::Mat mask = cv::Mat::zeros(frame.color.size(), CV_8UC1);
  const Eigen::Vector3d o = T_world_camera.translation(), u = rod.axis();
  for (int v = 0; v < mask.rows; ++v) {
    for (int x = 0; x < mask.cols; ++x) {
      const double z = frame.depth_m(x, v);
      if (z <= 0) continue;
      const Eigen::Vector3d ray_c = frame.intrinsics.unproject(x, v, 1.0);
      const Eigen::Vector3d d = T_world_camera.linear() * ray_c;  // z-normalised ray in world
      const Eigen::Vector3d w = o - rod.center_m;
      const Eigen::Vector3d wp = w - w.dot(u) * u, dp = d - d.dot(u) * u;
      const double a = dp.squaredNorm(), b = 2 * wp.dot(dp),
                   c = wp.squaredNorm() - rod.radius_m * rod.radius_m;
      const double disc = b * b - 4 * a * c;
      if (disc < 0) continue;
      const double t =
          (-b - std::sqrt(disc)) / (2 * a);  // optical depth of the hit (ray has z = 1)
      const Eigen::Vector3d hit = o + t * d;
      if (std::abs((hit - rod.center_m).dot(u)) > 0.5 * rod.length_m - 0.003) continue;
      if (std::abs(z - t) < 0.004) mask.at<std::uint8_t>(v, x) = 255;
    }
  }
  return mask;
}

//! The true centreline point at arc length `l` below the rod's lower edge along the hanging
//! (active) section: from where the rope last passes the height of the rod's underside.
inline Eigen::Vector3d true_point_below_rod(const std::vector<Eigen::Vector3d>& c,
                                            const RodSpec& rod,
                                            double l) {
  const Pose T_rod_world = rod.T_world_rod().inverse();
  std::size_t start = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if ((T_rod_world * c[i]).z() >= -rod.radius_m) start = i;
  }
  const double z0 = (T_rod_world * c[start]).z(), z1 = (T_rod_world * c[start + 1]).z();
  const double f = (z0 + rod.radius_m) / (z0 - z1);
  Eigen::Vector3d p = c[start] + f * (c[start + 1] - c[start]);
  double s = 0;
  for (std::size_t i = start + 1; i < c.size(); ++i) {
    const double step = (c[i] - p).norm();
    if (s + step >= l) return p + (l - s) / step * (c[i] - p);
    s += step;
    p = c[i];
  }
  return p;
}

//! Rod and rope estimated with defaults; empty (and a failed expectation naming the error)
//! when either stage fails.
inline std::optional<std::pair<perception::RodEstimate, perception::RopeEstimate>> rod_and_rope(
    const RgbdFrame& f) {
  auto rod = estimate_rod_default(f);
  EXPECT_TRUE(rod.ok()) << rod.error().brief();
  if (!rod.ok()) return std::nullopt;
  auto rope = perception::estimate_rope(f, rod.value(), perception::RopeEstimationConfig{});
  EXPECT_TRUE(rope.ok()) << rope.error().brief();
  if (!rope.ok()) return std::nullopt;
  return std::make_pair(rod.value(), rope.value());
}

//! A drape of `sc` and the rod and rope estimated on its frame (defaults); empty, with a failed
//! expectation naming the step, when one fails.
struct EstimatedDrape {
  DrapeFrame drape;
  perception::RodEstimate rod;
  perception::RopeEstimate rope;
};

inline std::optional<EstimatedDrape> estimated_drape(const Scenario& sc, std::uint64_t seed) {
  EstimatedDrape out;
  out.drape = drape_frame(sc, seed);
  EXPECT_TRUE(out.drape.world) << "no settled drape of " << sc.name;
  if (!out.drape.world) return std::nullopt;
  auto e = rod_and_rope(out.drape.frame);
  if (!e) return std::nullopt;
  out.rod = e->first;
  out.rope = e->second;
  return out;
}

//! Where the scene's clamp holds the fixed section, as the session hands it to the wrap check
//! (a robot knows where its clamp is; here the simulator's weld of the rope's end): from the
//! rod's axis height straight down to it.
inline perception::HeldSection clamped_section(const sim::SimWorld& world,
                                               const perception::RodEstimate& rod) {
  const Eigen::Vector3d end = world.rope_centreline().front();
  return {Eigen::Vector3d(end.x(), end.y(), rod.center_world.z()), end};
}

//! Fixture: the settled drape of the paper scenario named by the parameter, one frame of it
//! (noise seed = the scenario's) and its default rod and rope estimates.
class PaperDrapeTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    sc_ = paper_scenario(GetParam());
    auto e = estimated_drape(sc_, sc_.seed);
    ASSERT_TRUE(e);
    drape_ = std::move(e->drape);
    rod_ = e->rod;
    rope_ = e->rope;
  }
  Scenario sc_;
  DrapeFrame drape_;
  perception::RodEstimate rod_;
  perception::RopeEstimate rope_;
};

}  // namespace ropewrap::testing
