#include "core/rgbd_frame.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/atomic_file.hpp"

namespace ropewrap {
namespace fs = std::filesystem;

double RgbdFrame::depth_m(int u, int v) const { return depth.at<uint16_t>(v, u) * depth_scale_m; }

Status RgbdFrame::validate() const {
  auto bad = [](const std::string& what) { return make_error(ErrorCode::kInvalidArgument, what); };
  if (auto s = intrinsics.validate(); !s) return s;
  const std::string want =
      std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height);
  if (color.empty() || color.type() != CV_8UC3) {
    return bad("colour image must be 8-bit 3-channel BGR, got " +
               (color.empty() ? std::string("an empty image")
                              : "type " + std::to_string(color.type()) + " with " +
                                    std::to_string(color.channels()) + " channels"));
  }
  if (depth.empty() || depth.type() != CV_16UC1) {
    return bad(
        "depth image must be 16-bit single-channel, got " +
        (depth.empty() ? std::string("an empty image") : "type " + std::to_string(depth.type())));
  }
  if (color.cols != intrinsics.width || color.rows != intrinsics.height) {
    return bad("colour image is " + std::to_string(color.cols) + "x" + std::to_string(color.rows) +
               " but camera.yaml says " + want);
  }
  if (depth.cols != intrinsics.width || depth.rows != intrinsics.height) {
    return bad("depth image is " + std::to_string(depth.cols) + "x" + std::to_string(depth.rows) +
               " but the colour image and camera.yaml are " + want);
  }
  if (!std::isfinite(depth_scale_m) || depth_scale_m <= 0 || depth_scale_m > 1) {
    return bad("depth_scale_m " + std::to_string(depth_scale_m) + " must be in (0, 1] m");
  }
  if (T_world_camera && !T_world_camera->matrix().allFinite()) {
    return bad("T_world_camera holds a non-finite value");
  }
  return {};
}

namespace {

Result<double> read_number(const YAML::Node& root, const std::string& key, const fs::path& file) {
  const YAML::Node n = root[key];
  if (!n) {
    return make_error(ErrorCode::kParseError, file.string() + ": missing key '" + key + "'");
  }
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    return make_error(ErrorCode::kParseError,
                      file.string() + ": key '" + key + "' must be a number, got '" +
                          n.as<std::string>("<not a scalar>") + "'");
  }
  if (!std::isfinite(v)) {
    return make_error(ErrorCode::kParseError,
                      file.string() + ": key '" + key + "' is not finite (" + n.Scalar() + ")");
  }
  return v;
}

}  // namespace

Result<RgbdFrame> load_frame(const fs::path& dir) {
  if (!fs::is_directory(dir)) {
    return make_error(ErrorCode::kFileNotFound,
                      "frame folder '" + dir.string() + "' does not exist");
  }
  for (const char* name : {"color.png", "depth.png", "camera.yaml"}) {
    if (!fs::is_regular_file(dir / name)) {
      return make_error(ErrorCode::kFileNotFound,
                        "frame folder '" + dir.string() + "' has no " + name +
                            " (expected color.png, depth.png and camera.yaml)");
    }
  }
  RgbdFrame f;
  const fs::path cam = dir / "camera.yaml";
  YAML::Node root;
  try {
    root = YAML::LoadFile(cam.string());
  } catch (const YAML::Exception& e) {
    return make_error(ErrorCode::kParseError, cam.string() + ": " + e.what());
  }
  if (!root.IsMap()) {
    return make_error(ErrorCode::kParseError, cam.string() + ": expected a mapping of camera keys");
  }
  double* targets[] = {
      &f.intrinsics.fx, &f.intrinsics.fy, &f.intrinsics.cx, &f.intrinsics.cy, &f.depth_scale_m};
  const char* keys[] = {"fx", "fy", "cx", "cy", "depth_scale_m"};
  for (int i = 0; i < 5; ++i) {
    auto v = read_number(root, keys[i], cam);
    if (!v) return v.error();
    *targets[i] = v.value();
  }
  for (const char* key : {"width", "height"}) {
    auto v = read_number(root, key, cam);
    if (!v) return v.error();
    if (v.value() != std::floor(v.value()) || v.value() <= 0) {
      return make_error(ErrorCode::kParseError,
                        cam.string() + ": key '" + key + "' must be a positive integer");
    }
    (std::string(key) == "width" ? f.intrinsics.width : f.intrinsics.height) =
        static_cast<int>(v.value());
  }
  if (const YAML::Node t = root["T_world_camera"]) {
    if (!t.IsSequence() || t.size() != 16) {
      return make_error(
          ErrorCode::kParseError,
          cam.string() + ": T_world_camera must be a list of 16 numbers (4x4 row-major)");
    }
    Eigen::Matrix4d M;
    for (int i = 0; i < 16; ++i) {
      try {
        M(i / 4, i % 4) = t[i].as<double>();
      } catch (const YAML::Exception&) {
        return make_error(
            ErrorCode::kParseError,
            cam.string() + ": T_world_camera entry " + std::to_string(i) + " is not a number");
      }
    }
    if (!M.allFinite()) {
      return make_error(ErrorCode::kParseError,
                        cam.string() + ": T_world_camera holds a NaN or inf");
    }
    Pose T;
    T.matrix() = M;
    f.T_world_camera = T;
  }
  f.color = cv::imread((dir / "color.png").string(), cv::IMREAD_COLOR);
  if (f.color.empty()) {
    return make_error(ErrorCode::kParseError,
                      (dir / "color.png").string() + " is not a readable PNG");
  }
  f.depth = cv::imread((dir / "depth.png").string(), cv::IMREAD_ANYDEPTH);
  if (f.depth.empty()) {
    return make_error(ErrorCode::kParseError,
                      (dir / "depth.png").string() + " is not a readable PNG");
  }
  if (auto s = f.validate(); !s) return s.error();
  return f;
}

Status write_frame_files(const RgbdFrame& frame, const fs::path& dir) {
  if (auto s = frame.validate(); !s) return s;
  std::ostringstream yaml;
  yaml.precision(17);
  const CameraIntrinsics& k = frame.intrinsics;
  yaml << "width: " << k.width << "\nheight: " << k.height << "\nfx: " << k.fx << "\nfy: " << k.fy
       << "\ncx: " << k.cx << "\ncy: " << k.cy << "\ndepth_scale_m: " << frame.depth_scale_m
       << "\n";
  if (frame.T_world_camera) {
    yaml << "T_world_camera: [";
    for (int i = 0; i < 16; ++i)
      yaml << (i ? ", " : "") << frame.T_world_camera->matrix()(i / 4, i % 4);
    yaml << "]\n";
  }
  if (!cv::imwrite((dir / "color.png").string(), frame.color) ||
      !cv::imwrite((dir / "depth.png").string(), frame.depth)) {
    return make_error(ErrorCode::kIoError, "could not write PNGs into " + dir.string());
  }
  std::ofstream out(dir / "camera.yaml");
  out << yaml.str();
  if (!out)
    return make_error(ErrorCode::kIoError, "could not write " + (dir / "camera.yaml").string());
  return {};
}

Status save_frame(const RgbdFrame& frame, const fs::path& dir) {
  // write_frame_files validates; on failure the partial folder is removed and `dir` untouched
  return write_folder_atomically(
      dir, [&](const fs::path& tmp) { return write_frame_files(frame, tmp); });
}

}  // namespace ropewrap
