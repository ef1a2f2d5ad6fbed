#pragma once
// A fresh folder per test under the system temp dir, named after the test and removed after
// it (with the `.partial` sibling an interrupted atomic write may leave). A parameterised test's
// name ("Name/3") has its '/' replaced, so the folder is one level and nothing is left behind.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace ropewrap::testing {

class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = std::filesystem::temp_directory_path() /
           ("ropewrap_" + std::to_string(::getpid()) + "_" + name);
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
