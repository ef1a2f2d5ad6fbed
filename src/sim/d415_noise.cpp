#include "sim/d415_noise.hpp"

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace ropewrap::sim {
namespace {

// Hue rotation = rotation about the grey axis (1,1,1)/√3 of RGB space (Rodrigues), times a gain.
cv::Matx33f color_matrix(double gain, double hue_rad) {
  const double c = std::cos(hue_rad), s = std::sin(hue_rad), k = (1 - c) / 3.0,
               q = s / std::sqrt(3.0);
  const double a = c + k, b = k - q, e = k + q;
  // BGR order: rotating R→G→B in RGB is the same matrix with rows/cols permuted
  return cv::Matx33f(static_cast<float>(gain * a),
                     static_cast<float>(gain * e),
                     static_cast<float>(gain * b),
                     static_cast<float>(gain * b),
                     static_cast<float>(gain * a),
                     static_cast<float>(gain * e),
                     static_cast<float>(gain * e),
                     static_cast<float>(gain * b),
                     static_cast<float>(gain * a));
}

}  // namespace

RgbdFrame make_d415_frame(const cv::Mat& color_bgr,
                          const cv::Mat& depth_m,
                          const CameraIntrinsics& k,
                          const D415NoiseOptions& o,
                          std::uint64_t seed) {
  RgbdFrame f;
  f.intrinsics = k;
  f.depth_scale_m = o.depth.depth_unit_m;
  const int W = depth_m.cols, H = depth_m.rows;
  f.depth.create(H, W, CV_16UC1);
  if (!o.enabled) {
    for (int v = 0; v < H; ++v) {
      const float* z = depth_m.ptr<float>(v);
      uint16_t* out = f.depth.ptr<uint16_t>(v);
      for (int u = 0; u < W; ++u)
        out[u] = static_cast<uint16_t>(std::lround(std::min(z[u] / o.depth.depth_unit_m, 65535.0)));
    }
    f.color = color_bgr.clone();
    return f;
  }

  cv::RNG rng(seed);
  const double fb = k.fx * o.depth.baseline_m;  // disparity [px] = fb / z
  const double min_z = o.depth.min_z_m_at_1280 * k.width / 1280.0;
  // scratch images reused between frames of the same size (no page faults per frame)
  thread_local cv::Mat gauss, uniform, noise, c16;
  gauss.create(H, W, CV_32FC1);
  uniform.create(H, W, CV_32FC1);
  rng.fill(gauss, cv::RNG::NORMAL, 0.0, 1.0);
  rng.fill(uniform, cv::RNG::UNIFORM, 0.0, 1.0);
  for (int v = 0; v < H; ++v) {
    const float* z = depth_m.ptr<float>(v);
    const float* g = gauss.ptr<float>(v);
    const float* un = uniform.ptr<float>(v);
    uint16_t* out = f.depth.ptr<uint16_t>(v);
    // stereo occlusion: scanning right to left, a pixel whose right-image column is not left of
    // every column seen so far is hidden behind a nearer surface
    float min_right = 1e9f;
    for (int u = W - 1; u >= 0; --u) {
      const double zu = z[u];
      bool valid = zu > 0 && zu >= min_z && zu <= o.depth.max_z_m;
      if (zu > 0) {
        const float ur = static_cast<float>(u - fb / zu);
        if (ur >= min_right) valid = false;
        min_right = std::min(min_right, ur);
        if (u < fb / zu) valid = false;  // left invalid band
      }
      if (valid && un[u] < o.depth.dropout_fraction) valid = false;
      if (valid && u > 0 && v > 0 && u + 1 < W && v + 1 < H) {
        // grazing incidence: the depth slope per metre of image-plane footprint gives
        // cos(incidence) = 1 / sqrt(1 + gx² + gy²) (the ray's own tilt, < 22° here, ignored)
        const float zl = z[u - 1], zr = z[u + 1], zt = depth_m.ptr<float>(v - 1)[u],
                    zb = depth_m.ptr<float>(v + 1)[u];
        if (zl > 0 && zr > 0 && zt > 0 && zb > 0) {
          const double gx = (zr - zl) * k.fx / (2 * zu), gy = (zb - zt) * k.fy / (2 * zu);
          const double cos2 = 1.0 / (1.0 + gx * gx + gy * gy);
          if (cos2 < o.depth.grazing_cos * o.depth.grazing_cos) valid = false;
        }
      }
      if (!valid) {
        out[u] = 0;
        continue;
      }
      const double noisy = zu + o.depth.sigma_z(zu, k.fx) * g[u];
      out[u] = static_cast<uint16_t>(
          std::clamp<long>(std::lround(noisy / o.depth.depth_unit_m), 1, 65535));
    }
  }

  const double gain = 1.0 + rng.uniform(-o.exposure_drift, o.exposure_drift);
  const double hue = rng.uniform(-o.hue_drift_deg, o.hue_drift_deg) * CV_PI / 180.0;
  cv::Mat c;
  cv::transform(color_bgr, c, color_matrix(gain, hue));
  if (o.blur_sigma_px > 0) cv::GaussianBlur(c, c, cv::Size(3, 3), o.blur_sigma_px);
  noise.create(H, W, CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, o.color_sigma_dn);
  c.convertTo(c16, CV_16SC3);
  c16 += noise;
  c16.convertTo(f.color, CV_8UC3);
  return f;
}

}  // namespace ropewrap::sim
