#include "perception/debug_images.hpp"

#include <iostream>
#include <opencv2/imgcodecs.hpp>

namespace ropewrap::perception {

DebugWriter::DebugWriter(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) std::cerr << "debug images: cannot create " << dir_ << ": " << ec.message() << "\n";
}

void DebugWriter::write(const std::string& name, const cv::Mat& image) const {
  const auto path = dir_ / (name + ".png");
  try {
    if (!cv::imwrite(path.string(), image))
      std::cerr << "debug images: cannot write " << path << "\n";
  } catch (const cv::Exception& e) {
    std::cerr << "debug images: cannot write " << path << ": " << e.what() << "\n";
  }
}

}  // namespace ropewrap::perception
