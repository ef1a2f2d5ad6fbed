#pragma once
// Rope segmentation for grasp point selection (paper §IV-A): the strict mask M1.
//
// The paper ran Ariadne+'s DeepLabV3+ for M1; its weights cannot be obtained here, so the
// default `HueSegmenter` is the classical strict mask (the rope's hue range, chroma-gated,
// opened). `OnnxSegmenter` runs any ONNX model through OpenCV's dnn module when a model file
// is configured (none ships): input a 1x3xHxW float RGB blob in [0, 1], output 1x1xHxW logits
// or probabilities; a pixel is rope where the sigmoid is >= 0.5.

#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

#include "core/result.hpp"
#include "perception/estimates.hpp"
#include "perception/perception_config.hpp"

namespace ropewrap::perception {

class RopeSegmenter {
 public:
  virtual ~RopeSegmenter() = default;
  //! CV_8UC1 mask (255 = rope) of a BGR image region.
  virtual Result<cv::Mat> segment(const cv::Mat& bgr) const = 0;
  virtual std::string name() const = 0;
};

class HueSegmenter final : public RopeSegmenter {
 public:
  HueSegmenter(HueRange hue, ChromaGate gate) : hue_(hue), gate_(gate) {}
  Result<cv::Mat> segment(const cv::Mat& bgr) const override;
  std::string name() const override { return "hue"; }

 private:
  HueRange hue_;
  ChromaGate gate_;
};

class OnnxSegmenter final : public RopeSegmenter {
 public:
  //! Errors: kFileNotFound ("no model": the file does not exist), kParseError (OpenCV cannot
  //! read it as ONNX, with its message).
  static Result<std::unique_ptr<OnnxSegmenter>> load(const std::filesystem::path& model,
                                                     int input_width = 640,
                                                     int input_height = 480);
  ~OnnxSegmenter() override;
  //! Errors: kInvalidArgument (the model's output is not one map per pixel, or inference throws).
  Result<cv::Mat> segment(const cv::Mat& bgr) const override;
  std::string name() const override { return "onnx:" + path_; }

 private:
  OnnxSegmenter();
  struct Net;
  std::unique_ptr<Net> net_;
  std::string path_;
  int width_{640}, height_{480};
};

}  // namespace ropewrap::perception
