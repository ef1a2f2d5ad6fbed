// The algorithms written by hand because no packaged library has them: DBSCAN, the maximum
// inscribed rectangle, the cylinder fits, the circular hue statistics.

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "core/units.hpp"
#include "perception/cylinder_fit.hpp"
#include "perception/dbscan.hpp"
#include "perception/estimates.hpp"
#include "perception/hue.hpp"
#include "perception/inscribed_rectangle.hpp"
#include "perception/point_cloud.hpp"

namespace ropewrap::perception {
namespace {

TEST(Dbscan, SeparatesTwoBlobsAndMarksIsolatedPointsAsNoise) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      pts.emplace_back(0.002f * i, 0.002f * j, 0.f);
      pts.emplace_back(0.5f + 0.002f * i, 0.002f * j, 0.f);
    }
  }
  pts.emplace_back(0.25f, 0.25f, 0.25f);
  const auto label = dbscan(pts, 0.005, 5);
  ASSERT_EQ(label.size(), pts.size());
  EXPECT_EQ(label.back(), -1);
  EXPECT_NE(label[0], label[1]);  // the blobs alternate in the list
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
    EXPECT_EQ(label[i], label[0]);
    EXPECT_EQ(label[i + 1], label[1]);
  }
}

TEST(Dbscan, ChainBelowMinPointsIsNoise) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 20; ++i) pts.emplace_back(0.01f * i, 0.f, 0.f);  // 3 neighbours within 10 mm
  for (int l : dbscan(pts, 0.0105, 4)) EXPECT_EQ(l, -1);
  for (int l : dbscan(pts, 0.0105, 3)) EXPECT_EQ(l, 0);
}

TEST(VoxelDownsample, OneCentroidPerOccupiedCube) {
  const std::vector<Eigen::Vector3f> pts{
      {0.001f, 0.001f, 0.001f}, {0.003f, 0.003f, 0.003f}, {0.011f, 0.f, 0.f}};
  const auto v = voxel_downsample(pts, 0.004);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v[0].x(), 0.002f, 1e-6f);
}

TEST(InscribedRectangle, FindsTheLargestRectangleInAnLShape) {
  cv::Mat m = cv::Mat::zeros(100, 100, CV_8UC1);
  m(cv::Rect(10, 10, 20, 80)).setTo(255);  // 1600 px
  m(cv::Rect(10, 60, 80, 30)).setTo(255);  // 2400 px (overlapping the first)
  const cv::Rect r = largest_inscribed_rect(m);
  EXPECT_EQ(r, cv::Rect(10, 60, 80, 30));
}

TEST(InscribedRectangle, RotatedRectangleIsRecoveredAlongItsDirection) {
  cv::Mat m = cv::Mat::zeros(300, 400, CV_8UC1);
  const cv::RotatedRect rr({200, 150}, {240, 40}, 10.0f);
  cv::Point2f c[4];
  rr.points(c);
  std::vector<cv::Point> poly(c, c + 4);
  cv::fillConvexPoly(m, poly, 255);
  const auto q = largest_inscribed_rotated_rect(m, deg_to_rad(10));
  EXPECT_NEAR(cv::norm(q[1] - q[0]), 240, 4);
  EXPECT_NEAR(cv::norm(q[2] - q[1]), 40, 4);
  cv::Point2f centre = 0.25f * (q[0] + q[1] + q[2] + q[3]);
  EXPECT_NEAR(centre.x, 200, 2);
  EXPECT_NEAR(centre.y, 150, 2);
}

std::vector<Eigen::Vector3d> half_cylinder(const Cylinder& c,
                                           const Eigen::Vector3d& viewer,
                                           double sigma,
                                           int seed,
                                           double half_angle = 1.3) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, sigma);
  Eigen::Vector3d toward = viewer - c.point;
  toward = (toward - toward.dot(c.axis) * c.axis).normalized();
  const Eigen::Vector3d side = c.axis.cross(toward);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 40; ++j) {
      const double phi = -half_angle + 2 * half_angle * j / 39.0;
      const Eigen::Vector3d p = c.point + (-0.1 + 0.2 * i / 199.0) * c.axis +
                                c.radius_m * (std::cos(phi) * toward + std::sin(phi) * side);
      pts.push_back(p + noise(rng) * (p - viewer).normalized());  // noise along the ray
    }
  }
  return pts;
}

TEST(CylinderFit, RecoversRadiusAndAxisOfANoisyHalfCylinder) {
  Cylinder truth{{0.45, 0.02, 0.40}, Eigen::Vector3d(0.1, 1, 0.05).normalized(), 0.021};
  const Eigen::Vector3d viewer(1.05, 0.02, 0.48);
  const auto pts = half_cylinder(truth, viewer, 0.0006, 1);
  Cylinder start = truth;
  start.radius_m = 0.017;
  start.point += Eigen::Vector3d(0.004, 0, -0.003);
  start.axis = Eigen::Vector3d(0, 1, 0);
  auto fit = fit_cylinder(pts, start, 0.0015, 12000, &viewer);
  ASSERT_TRUE(fit.ok()) << fit.error().brief();
  EXPECT_NEAR(fit->cylinder.radius_m, 0.021, 0.0002);
  EXPECT_GT(std::abs(fit->cylinder.axis.dot(truth.axis)), std::cos(deg_to_rad(0.2)));
  const Eigen::Vector3d d = fit->cylinder.point - truth.point;
  EXPECT_LT((d - d.dot(truth.axis) * truth.axis).norm(), 0.0003);
}

TEST(CylinderFit, IcpBringsTheTemplateOntoTheSurface) {
  Cylinder truth{{0.45, 0.02, 0.40}, Eigen::Vector3d(0, 1, 0), 0.021};
  const Eigen::Vector3d viewer(1.05, 0.02, 0.48);
  const auto pts = half_cylinder(truth, viewer, 0.0003, 2, 0.5 * kPi);
  Cylinder start = truth;
  start.point += Eigen::Vector3d(0.006, 0.003, 0.004);
  auto icp = icp_half_cylinder(pts, start, 0.2, viewer, 30, 0.02);
  ASSERT_TRUE(icp.ok()) << icp.error().brief();
  const Eigen::Vector3d d = icp->cylinder.point - truth.point;
  EXPECT_LT((d - d.dot(truth.axis) * truth.axis).norm(), 0.001);
  EXPECT_LT(icp->rms_m, 0.001);
}

TEST(CylinderFit, TooFewPointsIsAnError) {
  auto fit = fit_cylinder(
      std::vector<Eigen::Vector3d>(5, Eigen::Vector3d::Zero()), Cylinder{}, 0.001, 100);
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().code, ErrorCode::kInvalidArgument);
}

TEST(Hue, RedRopeWrappingThroughZeroSplitsFromABlueRod) {
  HueHistogram h{};
  for (int k = -3; k <= 3; ++k) h[(180 + k) % 180] += 100 - 20 * std::abs(k);  // red around 0
  for (int k = -4; k <= 4; ++k) h[114 + k] += 1000 - 100 * std::abs(k);        // blue rod
  const int offset = rotation_offset(h);
  const HueHistogram r = rotate(h, offset);
  const int t = otsu_threshold(r);
  const int red = (0 + offset) % 180, blue = (114 + offset) % 180;
  EXPECT_TRUE((red < t) != (blue < t)) << "threshold " << t << " red " << red << " blue " << blue;
  const Gaussian g = fit_gaussian(r, red < t ? 0 : t, red < t ? t : 180);
  EXPECT_NEAR(hue_distance(std::fmod(g.mu - offset + 180, 180), 0), 0, 0.3);
  EXPECT_GT(g.sigma, 0.8);
  EXPECT_LT(g.sigma, 3.0);
}

TEST(Hue, CircularDistanceAndRangeWrap) {
  EXPECT_DOUBLE_EQ(hue_distance(178, 2), 4);
  HueRange r{175, 3};
  EXPECT_TRUE(r.contains(179));
  EXPECT_TRUE(r.contains(1));
  EXPECT_FALSE(r.contains(90));
  EXPECT_DOUBLE_EQ(r.width(), 8);
}

}  // namespace
}  // namespace ropewrap::perception
