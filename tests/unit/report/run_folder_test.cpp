#include <gtest/gtest.h>

#include <sylva/core/error.hpp>
#include <sylva/report/run_folder.hpp>

#include "test_folder.hpp"

using namespace sylva;
using sylva::test::error_of;

namespace {
const std::string run_json =
    R"({"sylva": {"version": "0.1.0", "git": "abc"}, "experiment": {"file": "x.yaml", "seed": 1}})";
// The smallest PNG header: signature, then an IHDR chunk of 3 x 2 pixels (the rest is not read).
std::string png_header(std::uint32_t w, std::uint32_t h) {
  std::string s = "\x89PNG\r\n\x1a\n";
  s += std::string("\0\0\0\x0dIHDR", 8);
  for (std::uint32_t v : {w, h})
    for (int b = 3; b >= 0; --b) s += char((v >> (8 * b)) & 0xff);
  return s + std::string(17, '\0');
}
}  // namespace

TEST(RunFolder, ReadsTheTablesAndPicturesThatArePresent) {
  const sylva::test::TempFolder dir;
  dir.write("run.json", run_json);
  dir.write("brf.csv",
            "band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple\nred,671,0,0,0.03,0.001,0."
            "01,0.01,0.01\n");
  dir.write("energy.csv",
            "band,wavelength_nm,incident_w,nominal_incident_w,albedo,absorbed_leaf\nred,671,1,1,0.05,0.9\n");
  dir.write("image_10_nir.png", png_header(3, 2));
  dir.write("image_2_rgb.png", png_header(5, 4));
  dir.write("scene_top.png", png_header(1, 1));
  dir.write("brf.png", png_header(1, 1));  // a plot: the report draws its own
  const RunFolder f = read_run_folder(dir.path());
  EXPECT_EQ(f.run_json, run_json);
  EXPECT_EQ(f.tables.size(), 2u);
  EXPECT_EQ(f.tables.at("brf").cells.size(), 1u);
  ASSERT_EQ(f.pictures.size(), 3u);
  EXPECT_EQ(f.pictures[0].name, "image_2_rgb.png");
  EXPECT_EQ(f.pictures[0].width, 5u);
  EXPECT_EQ(f.pictures[0].height, 4u);
  EXPECT_EQ(f.pictures[1].name, "image_10_nir.png");
  EXPECT_EQ(f.pictures[2].name, "scene_top.png");
  EXPECT_FALSE(f.scene_ply.has_value());
}

TEST(RunFolder, AComparisonFolderNeedsNoRunJson) {
  const sylva::test::TempFolder dir;
  dir.write("nd.csv", "band,wavelength_nm,vza_deg,vaa_deg,brf_a,brf_b,nd,nd_stderr\nred,671,0,0,0.05,0.03,0.25,0.01\n");
  const RunFolder f = read_run_folder(dir.path());
  EXPECT_TRUE(f.run_json.empty());
  EXPECT_EQ(f.tables.count("nd"), 1u);
}

TEST(RunFolder, WhatIsNotARunFolderIsAnInputErrorNamingIt) {
  const sylva::test::TempFolder dir;
  const std::string d = dir.path().string();
  const auto read = [&](const std::filesystem::path& p) { return error_of([&] { read_run_folder(p); }); };
  EXPECT_EQ(read(dir.path() / "none"), "'" + d + "/none' does not exist");
  dir.write("file", "x");
  EXPECT_EQ(read(dir.path() / "file"), "'" + d + "/file' is not a folder");
  EXPECT_EQ(read(dir.path()),
            "'" + d + "' is not a sylva run folder: it has no run.json (nor the nd.csv of sylva compare)");
  dir.write("run.json", "{\"sylva\": ");
  EXPECT_EQ(read(dir.path()).substr(0, d.size() + 27), d + "/run.json: not valid JSON: ");
  dir.write("run.json", "[1, 2]");
  EXPECT_EQ(read(dir.path()), d + "/run.json: not a sylva run.json (no 'sylva' key at the top)");
  dir.write("run.json", R"({"sylva": {}, "sweep": {}})");
  EXPECT_EQ(read(dir.path()), d + "/run.json: sweep.axes is missing or empty (a list of {key, values})");
  dir.write("run.json", run_json);
  dir.write("energy.csv", "band,wavelength_nm,incident_w,albedo\nred,671,1,0..5\n");
  EXPECT_EQ(read(dir.path()), d + "/energy.csv:2: column 'albedo' = '0..5' is not a number");
  std::filesystem::remove(dir.path() / "energy.csv");
  dir.write("image_0_rgb.png", "GIF89a");
  EXPECT_EQ(read(dir.path()), d + "/image_0_rgb.png: not a PNG file (no PNG signature and IHDR chunk)");
}
