#pragma once
// Debug overlays: written only when a caller asks for them (`--debug DIR`), never to the
// working directory. They are how a user sees why perception decided something.

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>

namespace ropewrap::perception {

class DebugWriter {
 public:
  //! Creates `dir` if needed. Failures to write are logged to stderr, never fatal: a debug
  //! image must not change what perception returns.
  explicit DebugWriter(std::filesystem::path dir);

  //! Writes `<dir>/<name>.png`.
  void write(const std::string& name, const cv::Mat& image) const;

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

}  // namespace ropewrap::perception
