#pragma once
// A fresh folder per test under the system temp dir, named after the test and removed after
// it (with the `.partial` sibling an interrupted atomic write may leave).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace ropewrap::testing {

class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("ropewrap_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    std::filesystem::remove_all(dir_.string() + ".partial");
  }
  std::filesystem::path dir_;
};

}  // namespace ropewrap::testing
