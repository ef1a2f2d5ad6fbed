#include "core/camera_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/units.hpp"

namespace ropewrap {
namespace {

TEST(CameraModel, D415DefaultsMatchTheColourStream) {
  const auto hd = CameraIntrinsics::d415(1280, 720);
  EXPECT_DOUBLE_EQ(hd.fx, 920.0);
  EXPECT_DOUBLE_EQ(hd.cx, 639.5);
  EXPECT_NEAR(rad_to_deg(hd.fovy_rad()), 42.7, 0.05);
  const auto vga = CameraIntrinsics::d415(640, 480);
  EXPECT_NEAR(vga.fx, 613.3, 0.05);
  EXPECT_NEAR(rad_to_deg(vga.fovy_rad()), rad_to_deg(hd.fovy_rad()), 1e-9);
}

TEST(CameraModel, ProjectInvertsUnproject) {
  const auto k = CameraIntrinsics::d415(1280, 720);
  const Eigen::Vector3d p = k.unproject(100.25, 600.5, 0.61);
  const Eigen::Vector2d uv = k.project(p);
  EXPECT_NEAR(uv.x(), 100.25, 1e-9);
  EXPECT_NEAR(uv.y(), 600.5, 1e-9);
  EXPECT_NEAR(p.z(), 0.61, 1e-12);
}

TEST(CameraModel, ValidateNamesTheBadField) {
  auto k = CameraIntrinsics::d415(1280, 720);
  k.fx = std::numeric_limits<double>::quiet_NaN();
  const Status s = k.validate();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(s.error().message.find("fx=nan"), std::string::npos) << s.error().message;
  k = CameraIntrinsics::d415(1280, 720);
  k.cx = 2000;
  ASSERT_FALSE(k.validate().ok());
  EXPECT_NE(k.validate().error().message.find("principal point"), std::string::npos);
}

TEST(CameraModel, DepthSigmaFollowsTheStereoFormula) {
  const D415Depth d;
  // σz = z² · 0.08 / (fx · B): 0.6 m at fx 920 → 0.569 mm
  EXPECT_NEAR(d.sigma_z(0.6, 920), 0.36 * 0.08 / (920 * 0.055), 1e-15);
  EXPECT_NEAR(d.sigma_z(0.6, 920) * 1e3, 0.569, 0.001);
}

}  // namespace
}  // namespace ropewrap
