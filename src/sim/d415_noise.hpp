#pragma once
// Synthetic Intel RealSense D415: turns an ideal render (colour + metric depth) into what the
// camera would deliver, in the frame format of core/rgbd_frame.hpp. Every random choice comes
// from `seed`, so the same render and seed give the same frame.
//
// Depth: σz = z² s / (fx B) Gaussian noise, 1 mm quantisation, invalid (0) below Min-Z and
// beyond Max-Z, in the left invalid band (u < fx B / z), in stereo occlusion shadows (surfaces
// the right imager cannot see, left of foreground edges), on grazing surfaces and by random
// dropout. Colour: exposure gain and hue drift per frame, 0.7 px blur, per-pixel noise.

#include <cstdint>
#include <opencv2/core/mat.hpp>

#include "core/camera_model.hpp"
#include "core/rgbd_frame.hpp"

namespace ropewrap::sim {

struct D415NoiseOptions {
  bool enabled{true};           //!< false: ideal images, only quantised (scenario `noise: none`)
  D415Depth depth;              //!< stereo model constants
  double color_sigma_dn{3.0};   //!< per-channel pixel noise [8-bit levels]
  double exposure_drift{0.03};  //!< gain drawn uniformly in 1 ± this, per frame
  double hue_drift_deg{4.0};    //!< hue rotation drawn uniformly in ± this, per frame
  double blur_sigma_px{0.7};    //!< optical blur
};

//! The D415 frame of an ideal render. `depth_m` is CV_32FC1 optical depth [m], 0 = no surface;
//! `color_bgr` is CV_8UC3. The frame's T_world_camera is left unset.
RgbdFrame make_d415_frame(const cv::Mat& color_bgr,
                          const cv::Mat& depth_m,
                          const CameraIntrinsics& intrinsics,
                          const D415NoiseOptions& options,
                          std::uint64_t seed);

}  // namespace ropewrap::sim
