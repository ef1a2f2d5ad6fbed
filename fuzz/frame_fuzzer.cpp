// libFuzzer target: the frame loader and the perception entry points on arbitrary bytes.
//
// Input layout: [2 bytes yaml length][camera.yaml][4 bytes colour PNG length][color.png][depth.png]
// (lengths big-endian, clipped to what is there). The parts are written as a frame folder and
// loaded with load_frame; a frame that loads runs camera localisation, rod, rope, grasp and
// wrap-quality stages with default configuration. Every outcome must be a value or an Error:
// a crash, a sanitizer report or an uncaught exception is a bug.
//
// `frame_fuzzer --make-seed DIR` writes one valid seed (a small synthetic rod and rope frame).

#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/rgbd_frame.hpp"
#include "core/units.hpp"
#include "perception/camera_localisation.hpp"
#include "perception/grasp_selection.hpp"
#include "perception/rod_estimation.hpp"
#include "perception/rope_estimation.hpp"
#include "perception/wrap_quality.hpp"

namespace fs = std::filesystem;
using namespace ropewrap;

namespace {

const fs::path& scratch() {
  static const fs::path dir =
      fs::temp_directory_path() / ("ropewrap-fuzz-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

void write_bytes(const fs::path& p, const std::uint8_t* data, std::size_t n) {
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(n));
}

void run_perception(const RgbdFrame& frame) {
  FiducialMarker marker;
  const Pose T_world_marker = pose_from_xyz_rpy({0.0885, 0, 0.445}, {kPi / 2, 0, kPi / 2});
  auto camera = perception::localise_camera(frame, marker, T_world_marker);
  if (!camera) camera = perception::camera_from_frame(frame);
  if (!camera) return;
  const perception::PerceptionConfig config;
  auto rod = perception::estimate_rod(
      frame, camera->T_world_camera, T_world_marker.translation(), config.rod);
  if (!rod) return;
  auto rope = perception::estimate_rope(frame, rod.value(), config.rope);
  if (!rope) return;
  const perception::HueSegmenter segmenter(rope->hue, config.rope.gate);
  (void)perception::select_grasp(frame, rod.value(), rope.value(), {}, config.grasp, segmenter);
  (void)perception::check_wrap(frame, rod.value(), rope.value(), config.wrap);
}

std::vector<std::uint8_t> encode(const std::string& yaml,
                                 const std::vector<uchar>& color,
                                 const std::vector<uchar>& depth) {
  std::vector<std::uint8_t> out;
  out.push_back(static_cast<std::uint8_t>(yaml.size() >> 8));
  out.push_back(static_cast<std::uint8_t>(yaml.size() & 0xff));
  out.insert(out.end(), yaml.begin(), yaml.end());
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(color.size() >> s));
  out.insert(out.end(), color.begin(), color.end());
  out.insert(out.end(), depth.begin(), depth.end());
  return out;
}

int make_seed(const fs::path& dir) {
  // 160 x 120: a blue rod across the middle 0.6 m away, a red rope hanging over it
  const int W = 160, H = 120;
  cv::Mat color(H, W, CV_8UC3, cv::Scalar(200, 200, 200)), depth(H, W, CV_16UC1, cv::Scalar(1500));
  cv::rectangle(color, {30, 50}, {130, 62}, cv::Scalar(200, 70, 40), cv::FILLED);
  cv::rectangle(depth, {30, 50}, {130, 62}, cv::Scalar(600), cv::FILLED);
  cv::line(color, {80, 45}, {80, 119}, cv::Scalar(30, 30, 200), 2);
  cv::line(depth, {80, 45}, {80, 119}, cv::Scalar(590), 2);
  std::vector<uchar> c, d;
  cv::imencode(".png", color, c);
  cv::imencode(".png", depth, d);
  const std::string yaml =
      "width: 160\nheight: 120\nfx: 115\nfy: 115\ncx: 79.5\ncy: 59.5\ndepth_scale_m: 0.001\n"
      "T_world_camera: [0, 0, -1, 1.05, 1, 0, 0, 0.02, 0, -1, 0, 0.40, 0, 0, 0, 1]\n";
  const auto bytes = encode(yaml, c, d);
  fs::create_directories(dir);
  write_bytes(dir / "seed_rod_and_rope", bytes.data(), bytes.size());
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::size_t at = 0;
  const auto take = [&](std::size_t n) {
    n = std::min(n, size - at);
    const std::uint8_t* p = data + at;
    at += n;
    return std::make_pair(p, n);
  };
  if (size < 2) return 0;
  const std::size_t yaml_len = (std::size_t(data[0]) << 8) | data[1];
  at = 2;
  const auto yaml = take(yaml_len);
  std::size_t color_len = 0;
  for (int i = 0; i < 4 && at < size; ++i) color_len = (color_len << 8) | data[at++];
  const auto color = take(color_len);
  const auto depth = take(size - at);
  const fs::path dir = scratch() / "frame";
  fs::create_directories(dir);
  write_bytes(dir / "camera.yaml", yaml.first, yaml.second);
  write_bytes(dir / "color.png", color.first, color.second);
  write_bytes(dir / "depth.png", depth.first, depth.second);
  auto frame = load_frame(dir);
  if (frame) run_perception(frame.value());
  return 0;
}

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  for (int i = 1; i + 1 < *argc; ++i) {
    if (std::strcmp((*argv)[i], "--make-seed") == 0) std::exit(make_seed((*argv)[i + 1]));
  }
  cv::setNumThreads(1);
  return 0;
}
