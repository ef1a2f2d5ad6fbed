#include "perception/rope_segmenter.hpp"

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/rope_estimation.hpp"

namespace ropewrap::perception {

Result<cv::Mat> HueSegmenter::segment(const cv::Mat& bgr) const {
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::Mat m = hue_range_mask(hsv, hue_, gate_);
  cv::morphologyEx(m, m, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  return m;
}

struct OnnxSegmenter::Net {
  mutable cv::dnn::Net net;
};

OnnxSegmenter::OnnxSegmenter() : net_(std::make_unique<Net>()) {}
OnnxSegmenter::~OnnxSegmenter() = default;

Result<std::unique_ptr<OnnxSegmenter>> OnnxSegmenter::load(const std::filesystem::path& model,
                                                           int input_width,
                                                           int input_height) {
  if (!std::filesystem::exists(model)) {
    return make_error(ErrorCode::kFileNotFound,
                      "no model: segmentation model " + model.string() +
                          " does not exist (no weights ship with ropewrap; "
                          "leave it unset to use the hue segmenter)");
  }
  std::unique_ptr<OnnxSegmenter> s(new OnnxSegmenter());
  try {
    s->net_->net = cv::dnn::readNetFromONNX(model.string());
  } catch (const cv::Exception& e) {
    return make_error(
        ErrorCode::kParseError,
        "segmentation model " + model.string() + " is not a readable ONNX file: " + e.what());
  }
  if (s->net_->net.empty()) {
    return make_error(ErrorCode::kParseError,
                      "segmentation model " + model.string() + " holds no network");
  }
  s->path_ = model.string();
  s->width_ = input_width;
  s->height_ = input_height;
  return s;
}

Result<cv::Mat> OnnxSegmenter::segment(const cv::Mat& bgr) const {
  cv::Mat out;
  try {
    const cv::Mat blob = cv::dnn::blobFromImage(
        bgr, 1.0 / 255, cv::Size(width_, height_), cv::Scalar(), true, false);
    net_->net.setInput(blob);
    out = net_->net.forward();
  } catch (const cv::Exception& e) {
    return make_error(ErrorCode::kInvalidArgument,
                      "segmentation model " + path_ + " failed on a " + std::to_string(bgr.cols) +
                          "x" + std::to_string(bgr.rows) + " image: " + e.what());
  }
  if (out.dims != 4 || out.size[0] != 1 || out.size[1] != 1) {
    return make_error(ErrorCode::kInvalidArgument,
                      "segmentation model " + path_ + " must output 1x1xHxW (one rope map), got " +
                          std::to_string(out.dims) + " dimensions");
  }
  cv::Mat map(out.size[2], out.size[3], CV_32F, out.ptr<float>());
  // logits or probabilities: >= 0.5 after a sigmoid is logit >= 0; probabilities are in [0, 1]
  double lo, hi;
  cv::minMaxLoc(map, &lo, &hi);
  const bool probabilities = lo >= 0 && hi <= 1;
  cv::Mat mask = probabilities ? (map >= 0.5) : (map >= 0.0);
  cv::resize(mask, mask, bgr.size(), 0, 0, cv::INTER_NEAREST);
  return mask;
}

}  // namespace ropewrap::perception
