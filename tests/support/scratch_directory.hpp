// A fresh directory per test and per process (other build trees may run the same tests). A test
// that passes leaves nothing behind: its directories are removed when it ends. Those of a failed
// test are kept for inspection, and their paths printed.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <ostream>
#include <random>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace otm::test {

// The scratch directories the running test has made.
class ScratchDirectories {
 public:
  void add(std::filesystem::path directory) { directories_.push_back(std::move(directory)); }

  // Removes them if the test passed, else names them on `log`; forgets them either way.
  void finish(bool passed, std::ostream& log) {
    for (const auto& directory : directories_) {
      if (passed) {
        std::error_code ignored;
        std::filesystem::remove_all(directory, ignored);
      } else {
        log << "kept the failed test's scratch directory " << directory.string() << '\n';
      }
    }
    directories_.clear();
  }

 private:
  std::vector<std::filesystem::path> directories_;
};

inline ScratchDirectories& scratch_directories() {
  static ScratchDirectories directories;
  return directories;
}

class ScratchCleanup : public ::testing::EmptyTestEventListener {
  void OnTestEnd(const ::testing::TestInfo& info) override {
    scratch_directories().finish(!info.result()->Failed(), std::cerr);
  }
};

// Installed once per test executable that makes scratch directories, before main runs.
inline const bool kScratchCleanupInstalled = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new ScratchCleanup);
  return true;
}();

inline std::filesystem::path scratch_directory() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() /
      ("otmsoil_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
       std::to_string(std::random_device{}()));
  std::filesystem::create_directories(directory);
  scratch_directories().add(directory);
  return directory;
}

}  // namespace otm::test
