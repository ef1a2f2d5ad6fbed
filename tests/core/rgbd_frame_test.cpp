#include "core/rgbd_frame.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "testing/temp_dir.hpp"

namespace ropewrap {
namespace {
namespace fs = std::filesystem;

class RgbdFrameTest : public testing::TempDirTest {
 protected:
  static RgbdFrame make_frame() {
    RgbdFrame f;
    f.intrinsics = CameraIntrinsics::d415(640, 480);
    f.color = cv::Mat(480, 640, CV_8UC3);
    f.depth = cv::Mat(480, 640, CV_16UC1);
    cv::RNG rng(42);
    rng.fill(f.color, cv::RNG::UNIFORM, 0, 256);
    rng.fill(f.depth, cv::RNG::UNIFORM, 0, 3000);
    f.T_world_camera = look_at({1.05, 0.02, 0.48}, {0.45, 0.02, 0.40});
    return f;
  }
};

TEST_F(RgbdFrameTest, RoundTripKeepsPixelsIntrinsicsAndExtrinsics) {
  const RgbdFrame f = make_frame();
  ASSERT_TRUE(save_frame(f, dir_).ok());
  EXPECT_FALSE(fs::exists(dir_.string() + ".partial"));
  EXPECT_FALSE(fs::exists(dir_.string() + ".old"));
  auto g = load_frame(dir_);
  ASSERT_TRUE(g.ok()) << g.error().brief();
  EXPECT_EQ(cv::norm(f.color, g->color, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(f.depth, g->depth, cv::NORM_INF), 0);
  EXPECT_DOUBLE_EQ(g->intrinsics.fx, f.intrinsics.fx);
  EXPECT_DOUBLE_EQ(g->intrinsics.cy, f.intrinsics.cy);
  EXPECT_DOUBLE_EQ(g->depth_scale_m, 0.001);
  ASSERT_TRUE(g->T_world_camera.has_value());
  EXPECT_TRUE(g->T_world_camera->matrix().isApprox(f.T_world_camera->matrix(), 1e-15));
  EXPECT_DOUBLE_EQ(g->depth_m(10, 20), f.depth.at<uint16_t>(20, 10) * 0.001);
}

TEST_F(RgbdFrameTest, SaveKeepsOtherFilesOfTheFolder) {
  std::ofstream(dir_ / "truth.json") << "{}";
  ASSERT_TRUE(save_frame(make_frame(), dir_).ok());
  EXPECT_TRUE(fs::exists(dir_ / "truth.json"));
  EXPECT_TRUE(fs::exists(dir_ / "color.png"));
}

TEST_F(RgbdFrameTest, MissingFolderIsFileNotFound) {
  const auto r = load_frame(dir_ / "nope");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kFileNotFound);
  EXPECT_NE(r.error().message.find("does not exist"), std::string::npos);
}

TEST_F(RgbdFrameTest, MissingDepthIsFileNotFoundNamingTheFile) {
  ASSERT_TRUE(save_frame(make_frame(), dir_).ok());
  fs::remove(dir_ / "depth.png");
  const auto r = load_frame(dir_);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kFileNotFound);
  EXPECT_NE(r.error().message.find("depth.png"), std::string::npos);
}

TEST_F(RgbdFrameTest, ColourDepthSizeMismatchIsRejected) {
  ASSERT_TRUE(save_frame(make_frame(), dir_).ok());
  cv::imwrite((dir_ / "depth.png").string(), cv::Mat(240, 320, CV_16UC1, cv::Scalar(600)));
  const auto r = load_frame(dir_);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("depth image is 320x240"), std::string::npos)
      << r.error().message;
}

TEST_F(RgbdFrameTest, NanInCameraYamlIsAParseErrorNamingTheKey) {
  ASSERT_TRUE(save_frame(make_frame(), dir_).ok());
  std::ofstream(dir_ / "camera.yaml")
      << "width: 640\nheight: 480\nfx: .nan\nfy: 613\ncx: 319.5\ncy: 239.5\n"
         "depth_scale_m: 0.001\n";
  const auto r = load_frame(dir_);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kParseError);
  EXPECT_NE(r.error().message.find("'fx' is not finite"), std::string::npos) << r.error().message;
}

TEST_F(RgbdFrameTest, EightBitDepthIsRejected) {
  RgbdFrame f = make_frame();
  f.depth.convertTo(f.depth, CV_8UC1);
  const Status s = save_frame(f, dir_ / "frame");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("16-bit"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "frame"));
}

}  // namespace
}  // namespace ropewrap
