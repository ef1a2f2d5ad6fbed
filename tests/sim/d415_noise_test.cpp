#include "sim/d415_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

namespace ropewrap::sim {
namespace {

cv::Mat plane(int w, int h, float z) { return cv::Mat(h, w, CV_32FC1, cv::Scalar(z)); }
cv::Mat grey(int w, int h) { return cv::Mat(h, w, CV_8UC3, cv::Scalar(128, 128, 128)); }

TEST(D415Noise, DepthNoiseMatchesTheStereoFormula) {
  const auto k = CameraIntrinsics::d415(1280, 720);
  D415NoiseOptions o;
  o.depth.dropout_fraction = 0;
  for (float z : {0.6f, 1.0f, 1.5f}) {
    const RgbdFrame f = make_d415_frame(grey(1280, 720), plane(1280, 720, z), k, o, 11);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int v = 100; v < 620; ++v) {
      for (int u = 300; u < 1200; ++u) {
        const double d = f.depth_m(u, v);
        ASSERT_GT(d, 0) << u << "," << v;
        sum += d - z, sum2 += (d - z) * (d - z), ++n;
      }
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    // Gaussian σz plus the variance of 1 mm quantisation (1/12 mm²)
    const double expected = std::sqrt(std::pow(o.depth.sigma_z(z, k.fx), 2) + 1e-6 / 12.0);
    EXPECT_NEAR(sd, expected, 0.05 * expected) << "z = " << z;
    EXPECT_NEAR(mean, 0.0, 0.02e-3) << "z = " << z;
  }
}

TEST(D415Noise, NearerThanMinZAndLeftBandAreInvalid) {
  const auto k = CameraIntrinsics::d415(1280, 720);
  D415NoiseOptions o;
  o.depth.dropout_fraction = 0;
  const RgbdFrame near = make_d415_frame(grey(1280, 720), plane(1280, 720, 0.40f), k, o, 1);
  EXPECT_EQ(cv::countNonZero(near.depth), 0);  // below Min-Z 0.44 m
  const RgbdFrame f = make_d415_frame(grey(1280, 720), plane(1280, 720, 1.0f), k, o, 1);
  const int band = static_cast<int>(std::ceil(k.fx * o.depth.baseline_m / 1.0));  // 51 px at 1 m
  for (int u = 0; u < band - 1; ++u) EXPECT_EQ(f.depth.at<uint16_t>(360, u), 0) << u;
  EXPECT_GT(f.depth.at<uint16_t>(360, band + 2), 0);
}

TEST(D415Noise, OcclusionShadowLiesLeftOfAForegroundEdge) {
  const auto k = CameraIntrinsics::d415(1280, 720);
  D415NoiseOptions o;
  o.depth.dropout_fraction = 0;
  cv::Mat z = plane(1280, 720, 1.2f);
  z(cv::Rect(700, 0, 200, 720)).setTo(0.6f);  // a near box, columns 700..899
  const RgbdFrame f = make_d415_frame(grey(1280, 720), z, k, o, 3);
  // shadow width = fx B (1/0.6 − 1/1.2) = 42 px left of column 700
  const double shadow = k.fx * o.depth.baseline_m * (1 / 0.6 - 1 / 1.2);
  for (int u = 700 - static_cast<int>(shadow) + 2; u < 700; ++u)
    EXPECT_EQ(f.depth.at<uint16_t>(300, u), 0) << u;
  EXPECT_GT(f.depth.at<uint16_t>(300, 700 - static_cast<int>(shadow) - 3), 0);
  EXPECT_GT(f.depth.at<uint16_t>(300, 750), 0);  // the near surface itself is seen
  EXPECT_GT(f.depth.at<uint16_t>(300, 905), 0);  // no shadow right of it
}

TEST(D415Noise, DropoutRateIsAsConfigured) {
  const auto k = CameraIntrinsics::d415(1280, 720);
  D415NoiseOptions o;
  o.depth.dropout_fraction = 0.05;
  const RgbdFrame f = make_d415_frame(grey(1280, 720), plane(1280, 720, 0.6f), k, o, 5);
  const cv::Mat roi = f.depth(cv::Rect(200, 0, 1080, 720));
  const double invalid = 1.0 - cv::countNonZero(roi) / static_cast<double>(roi.total());
  EXPECT_NEAR(invalid, 0.05, 0.003);
}

TEST(D415Noise, SameSeedSameFrameOtherSeedOtherFrame) {
  const auto k = CameraIntrinsics::d415(640, 480);
  const D415NoiseOptions o;
  const auto a = make_d415_frame(grey(640, 480), plane(640, 480, 0.7f), k, o, 9);
  const auto b = make_d415_frame(grey(640, 480), plane(640, 480, 0.7f), k, o, 9);
  const auto c = make_d415_frame(grey(640, 480), plane(640, 480, 0.7f), k, o, 10);
  EXPECT_EQ(cv::norm(a.depth, b.depth, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a.color, b.color, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a.depth, c.depth, cv::NORM_INF), 0);
}

TEST(D415Noise, ColourNoiseAndDriftStayWithinTheirBounds) {
  const auto k = CameraIntrinsics::d415(640, 480);
  const D415NoiseOptions o;
  const auto f = make_d415_frame(grey(640, 480), plane(640, 480, 0.7f), k, o, 2);
  cv::Scalar mean, sd;
  cv::meanStdDev(f.color, mean, sd);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(mean[c], 128, 128 * o.exposure_drift + 1) << c;  // gain drift, grey stays grey
    EXPECT_NEAR(sd[c], o.color_sigma_dn, 0.3) << c;
  }
}

TEST(D415Noise, DisabledNoiseOnlyQuantises) {
  const auto k = CameraIntrinsics::d415(640, 480);
  D415NoiseOptions o;
  o.enabled = false;
  const auto f = make_d415_frame(grey(640, 480), plane(640, 480, 0.6004f), k, o, 1);
  EXPECT_EQ(f.depth.at<uint16_t>(240, 10), 600);
  EXPECT_EQ(cv::norm(f.color, grey(640, 480), cv::NORM_INF), 0);
}

}  // namespace
}  // namespace ropewrap::sim
