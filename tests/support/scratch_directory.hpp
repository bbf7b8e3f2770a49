// A fresh directory per test and per process (other build trees may run the same tests).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

namespace otm::test {

inline std::filesystem::path scratch_directory() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() /
      ("otmsoil_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
       std::to_string(std::random_device{}()));
  std::filesystem::create_directories(directory);
  return directory;
}

}  // namespace otm::test
