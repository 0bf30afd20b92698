#pragma once
// A fresh temporary folder per test (support/fixtures.hpp's fresh_temp_dir), removed at the end, with a
// writer of small files for the report's tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/fixtures.hpp"

namespace sylva::test {

class TempFolder {
 public:
  TempFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_path = fresh_temp_dir(std::string("report_") + info->test_suite_name() + "_" + info->name());
  }
  ~TempFolder() { std::filesystem::remove_all(m_path); }
  const std::filesystem::path& path() const { return m_path; }
  std::filesystem::path write(const std::string& name, const std::string& content) const {
    std::ofstream(m_path / name, std::ios::binary) << content;
    return m_path / name;
  }

 private:
  std::filesystem::path m_path;
};

}  // namespace sylva::test
