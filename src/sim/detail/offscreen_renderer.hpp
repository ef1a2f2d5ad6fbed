#pragma once
// Headless MuJoCo rendering (private to src/sim): an EGL surfaceless OpenGL context on Mesa
// (llvmpipe) and a MuJoCo render context drawing one camera into colour + metric depth.
//
// One GL context per process, created on first use and current on the calling thread; all
// rendering must happen on that thread (notes/simulation-findings.md §8 gotcha 5).

#include <mujoco/mujoco.h>

#include <memory>
#include <opencv2/core/mat.hpp>

#include "core/result.hpp"

namespace ropewrap::sim::detail {

struct RenderedImages {
  cv::Mat color_bgr;  //!< CV_8UC3, top row first
  cv::Mat depth_m;    //!< CV_32FC1 optical depth [m]; 0 where nothing was hit
};

class OffscreenRenderer {
 public:
  //! Creates the render context for `model` at the model's offscreen size. Errors:
  //! kRenderError (no EGL display/context, or the model's offscreen buffer is smaller).
  static Result<std::unique_ptr<OffscreenRenderer>> create(const mjModel* model,
                                                           int width,
                                                           int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  //! Renders camera `camera_id` of the current state `data`. Geom groups listed hidden in
  //! `hidden_groups` (bit i = group i) are not drawn. The images stay valid until the next call.
  const RenderedImages& render(const mjModel* model,
                               mjData* data,
                               int camera_id,
                               unsigned hidden_groups = 1u << 3);

 private:
  OffscreenRenderer() = default;
  int width_{0};
  int height_{0};
  mjvScene scene_{};
  mjvOption option_{};
  mjvCamera camera_{};
  mjvPerturb perturb_{};
  mjrContext context_{};
  std::vector<unsigned char> rgb_;
  std::vector<float> depth_;
  RenderedImages last_;
};

}  // namespace ropewrap::sim::detail
