// The recorded-frames camera replays a folder of frame folders in name order.

#include "robot/recorded_camera.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "testing/temp_dir.hpp"

namespace ropewrap::robot {
namespace {

RgbdFrame frame_of_grey(int grey) {
  RgbdFrame f;
  f.intrinsics = CameraIntrinsics::d415(640, 480);
  f.color = cv::Mat(480, 640, CV_8UC3, cv::Scalar(grey, grey, grey));
  f.depth = cv::Mat(480, 640, CV_16UC1, cv::Scalar(600));
  return f;
}

class RecordedCameraTest : public testing::TempDirTest {};

TEST_F(RecordedCameraTest, ReplaysTheFramesInNameOrderThenSaysItHasNoMore) {
  for (const auto& [name, grey] :
       {std::pair<const char*, int>{"wrap_02", 20}, {"initial", 10}, {"wrap_01", 15}}) {
    std::filesystem::create_directories(dir_ / name);
    ASSERT_TRUE(write_frame_files(frame_of_grey(grey), dir_ / name).ok());
  }
  std::filesystem::create_directories(dir_ / "debug");  // no color.png: not a frame
  auto cam = RecordedCamera::open(dir_);
  ASSERT_TRUE(cam.ok()) << cam.error().brief();
  EXPECT_EQ(cam->size(), 3u);
  for (int grey : {10, 15, 20}) {
    auto f = cam->capture();
    ASSERT_TRUE(f.ok()) << f.error().brief();
    EXPECT_EQ(f->color.at<cv::Vec3b>(5, 5)[0], grey);
  }
  auto after = cam->capture();
  ASSERT_FALSE(after.ok());
  EXPECT_EQ(after.error().code, ErrorCode::kNotVisible);
}

TEST_F(RecordedCameraTest, AFolderWithoutFramesOrNoFolderIsAnError) {
  auto empty = RecordedCamera::open(dir_);
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().code, ErrorCode::kNotVisible);
  auto missing = RecordedCamera::open(dir_ / "nope");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kFileNotFound);
}

}  // namespace
}  // namespace ropewrap::robot
