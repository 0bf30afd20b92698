#pragma once
// A fresh temporary folder per test (support/fixtures.hpp's fresh_temp_dir), removed at the end, with a
// writer of small files for the report's tests, and a small sweep's folder.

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

// A sweep's folder as `sylva run` writes it: two swept keys, the second a list (a quoted CSV value), 2 x 2
// combinations, two bands, two views; energy.csv with leaf, bark and soil. `axes` replaces run.json's axes.
inline void write_sweep(const TempFolder& dir, const std::string& axes = "") {
  dir.write("run.json", R"({"sylva": {"version": "0.1.0", "git": "abc"},
    "experiment": {"file": "/x/lai sweep.yaml", "text": "sweep: ..."},
    "sweep": {"axes": )" + (axes.empty() ? R"([{"key": "scene.plants[0].lai", "values": ["0.5", "2"]},
      {"key": "materials.soil.reflectance", "values": ["[0.1, 0.5]", "[0.2, 0.6]"]}])" : axes) +
                             R"(, "runs": 4, "scenes_built": 2, "solvers_made": 1, "seconds": 0.5},
    "runs": []})");
  std::string brf = "scene.plants[0].lai,materials.soil.reflectance,band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,"
                    "single_leaf,single_soil,multiple\n";
  std::string energy = "scene.plants[0].lai,materials.soil.reflectance,band,wavelength_nm,incident_w,nominal_incident_w,"
                       "albedo,absorbed_leaf,absorbed_bark,absorbed_soil,lost,unconverged,closure\n";
  for (const char* lai : {"0.5", "2"})
    for (const char* soil : {"\"[0.1, 0.5]\"", "\"[0.2, 0.6]\""})
      for (const char* band : {"red,671", "nir,867"}) {
        for (const char* view : {"-30,0", "30,180"})
          brf += std::string(lai) + "," + soil + "," + band + "," + view + ",0.05,0.001,0.02,0.02,0.01\n";
        energy += std::string(lai) + "," + soil + "," + band + ",4,4,0.1,0.5,0.1,0.3,0,0,0\n";
      }
  dir.write("brf.csv", brf);
  dir.write("energy.csv", energy);
}

}  // namespace sylva::test
