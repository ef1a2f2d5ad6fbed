#include "sim/detail/offscreen_renderer.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <mutex>

namespace ropewrap::sim::detail {
namespace {

// The process-wide EGL context. Mesa's surfaceless platform needs no display server.
struct EglContext {
  EGLDisplay display{EGL_NO_DISPLAY};
  EGLContext context{EGL_NO_CONTEXT};
  std::string error;
};

EglContext& egl() {
  static EglContext ctx;
  static std::once_flag once;
  std::call_once(once, [] {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display) {
      ctx.display =
          get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    }
    if (ctx.display == EGL_NO_DISPLAY) ctx.display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint major = 0, minor = 0;
    if (ctx.display == EGL_NO_DISPLAY || !eglInitialize(ctx.display, &major, &minor)) {
      ctx.error = "eglInitialize failed (is libegl-mesa0 installed?)";
      return;
    }
    const EGLint config_attribs[] = {EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_ALPHA_SIZE,
                                     8,
                                     EGL_DEPTH_SIZE,
                                     24,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    if (!eglChooseConfig(ctx.display, config_attribs, &config, 1, &n) || n < 1) {
      // Surfaceless contexts need no config; try without one.
      config = nullptr;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      ctx.error = "eglBindAPI(EGL_OPENGL_API) failed";
      return;
    }
    ctx.context = eglCreateContext(ctx.display, config, EGL_NO_CONTEXT, nullptr);
    if (ctx.context == EGL_NO_CONTEXT) {
      ctx.error = "eglCreateContext failed (EGL error " + std::to_string(eglGetError()) + ")";
      return;
    }
  });
  return ctx;
}

}  // namespace

Result<std::unique_ptr<OffscreenRenderer>> OffscreenRenderer::create(const mjModel* model,
                                                                     int width,
                                                                     int height) {
  EglContext& ctx = egl();
  if (!ctx.error.empty()) return make_error(ErrorCode::kRenderError, ctx.error);
  if (!eglMakeCurrent(ctx.display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx.context)) {
    return make_error(ErrorCode::kRenderError,
                      "eglMakeCurrent failed (EGL error " + std::to_string(eglGetError()) + ")");
  }
  std::unique_ptr<OffscreenRenderer> r(new OffscreenRenderer());
  r->width_ = width;
  r->height_ = height;
  mjv_defaultScene(&r->scene_);
  mjv_defaultOption(&r->option_);
  mjv_defaultCamera(&r->camera_);
  mjv_defaultPerturb(&r->perturb_);
  mjr_defaultContext(&r->context_);
  mjv_makeScene(model, &r->scene_, 4000);
  mjr_makeContext(model, &r->context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &r->context_);
  if (r->context_.offWidth < width || r->context_.offHeight < height) {
    return make_error(ErrorCode::kRenderError,
                      "offscreen buffer is " + std::to_string(r->context_.offWidth) + "x" +
                          std::to_string(r->context_.offHeight) + ", expected at least " +
                          std::to_string(width) + "x" + std::to_string(height));
  }
  r->scene_.flags[mjRND_SHADOW] = 0;  // 2/3 of the frame cost; the D415 view needs no shadows
  r->scene_.flags[mjRND_SKYBOX] = 0;
  r->rgb_.resize(static_cast<std::size_t>(3) * width * height);
  r->depth_.resize(static_cast<std::size_t>(width) * height);
  return r;
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

const RenderedImages& OffscreenRenderer::render(const mjModel* model,
                                                mjData* data,
                                                int camera_id,
                                                unsigned hidden_groups) {
  EglContext& ctx = egl();
  eglMakeCurrent(ctx.display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx.context);
  for (int g = 0; g < mjNGROUP; ++g) option_.geomgroup[g] = (hidden_groups >> g) & 1u ? 0 : 1;
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera_id;
  mjv_updateScene(model, data, &option_, &perturb_, &camera_, mjCAT_ALL, &scene_);
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(rgb_.data(), depth_.data(), viewport, &context_);

  // MuJoCo 2.2.2 uses standard depth in [0, 1]: z = zn zf / (zf - d (zf - zn)).
  const double extent = model->stat.extent;
  const double zn = model->vis.map.znear * extent;
  const double zf = model->vis.map.zfar * extent;
  RenderedImages& out = last_;  // reused between frames: no page faults per frame
  out.color_bgr.create(height_, width_, CV_8UC3);
  out.depth_m.create(height_, width_, CV_32FC1);
  for (int row = 0; row < height_; ++row) {
    const int src = height_ - 1 - row;  // rows come back bottom-up
    const unsigned char* s = rgb_.data() + static_cast<std::size_t>(3) * src * width_;
    unsigned char* c = out.color_bgr.ptr<unsigned char>(row);
    const float* ds = depth_.data() + static_cast<std::size_t>(src) * width_;
    float* d = out.depth_m.ptr<float>(row);
    for (int col = 0; col < width_; ++col) {
      c[3 * col + 0] = s[3 * col + 2];
      c[3 * col + 1] = s[3 * col + 1];
      c[3 * col + 2] = s[3 * col + 0];
      const double z = zn * zf / (zf - ds[col] * (zf - zn));
      d[col] = ds[col] >= 1.0f || z > 0.98 * zf ? 0.0f : static_cast<float>(z);
    }
  }
  return out;
}

}  // namespace ropewrap::sim::detail
