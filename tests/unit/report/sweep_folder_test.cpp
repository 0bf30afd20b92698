#include <gtest/gtest.h>

#include <sylva/core/error.hpp>
#include <sylva/report/run_folder.hpp>

#include "test_folder.hpp"

using namespace sylva;
using sylva::test::error_of;

namespace {
using Coordinates = std::vector<std::vector<std::uint32_t>>;
}  // namespace

TEST(SweepFolder, ReadsTheAxesAndWhereEachRowSits) {
  const sylva::test::TempFolder dir;
  sylva::test::write_sweep(dir);
  const RunFolder f = read_run_folder(dir.path());
  ASSERT_TRUE(f.sweep.has_value());
  const SweepFolder& s = *f.sweep;
  EXPECT_EQ(s.keys, (std::vector<std::string>{"scene.plants[0].lai", "materials.soil.reflectance"}));
  ASSERT_EQ(s.dimensions.size(), 2u);
  EXPECT_EQ(s.dimensions[0].name, "scene.plants[0].lai");
  EXPECT_EQ(s.dimensions[1].values[0], (std::vector<std::string>{"[0.1, 0.5]", "[0.2, 0.6]"}));
  EXPECT_EQ(s.combinations, 4u);
  // brf.csv: 2 x 2 combinations, each 2 bands x 2 views, the last key fastest.
  const Coordinates& brf = s.coordinates.at("brf");
  ASSERT_EQ(brf.size(), 16u);
  EXPECT_EQ(brf[0], (std::vector<std::uint32_t>{0, 0}));
  EXPECT_EQ(brf[4], (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(brf[15], (std::vector<std::uint32_t>{1, 1}));
  EXPECT_EQ(s.coordinates.at("energy").size(), 8u);
  // The swept keys' columns are text, the quoted value read whole; the run's own columns are numbers.
  const CsvTable& t = f.tables.at("brf");
  EXPECT_EQ(t.cells[0][1], "[0.1, 0.5]");
  EXPECT_EQ(t.cells[4][1], "[0.2, 0.6]");
  EXPECT_TRUE(t.text[0] && t.text[1] && t.text[2]);
  EXPECT_DOUBLE_EQ(t.numbers[0][t.column("brf")], 0.05);
  EXPECT_FALSE(f.scene_ply.has_value());
}

TEST(SweepFolder, KeysOfOneDimensionVaryTogether) {
  const sylva::test::TempFolder dir;
  // lai and the soil's reflectance are one dimension: (0.5, [0.1, 0.5]) and (2, [0.2, 0.6]); a third key, its own.
  dir.write("run.json", R"({"sylva": {}, "sweep": {"axes": [
    {"key": "lai", "values": ["0.5", "2"], "dimension": "canopy"},
    {"key": "soil", "values": ["[0.1, 0.5]", "[0.2, 0.6]"], "dimension": "canopy"},
    {"key": "sun.zenith", "values": [20, 40, 60]}], "runs": 6}})");
  std::string brf =
      "lai,soil,sun.zenith,band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple\n";
  for (const char* pair : {"0.5,\"[0.1, 0.5]\"", "2,\"[0.2, 0.6]\""})
    for (const char* sun : {"20", "40", "60.0"})
      brf += std::string(pair) + "," + sun + ",red,671,0,0,0.05,0.001,0,0,0\n";
  dir.write("brf.csv", brf);
  const RunFolder f = read_run_folder(dir.path());
  const SweepFolder& s = *f.sweep;
  ASSERT_EQ(s.dimensions.size(), 2u);
  EXPECT_EQ(s.dimensions[0].name, "canopy");
  EXPECT_EQ(s.dimensions[0].keys, (std::vector<std::string>{"lai", "soil"}));
  EXPECT_EQ(s.dimensions[1].values[0], (std::vector<std::string>{"20", "40", "60"}));  // JSON numbers, as text
  EXPECT_EQ(s.combinations, 6u);
  EXPECT_EQ(s.coordinates.at("brf"), (Coordinates{{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}}));
}

TEST(SweepFolder, AxesThatDoNotMatchTheTablesAreAnInputErrorNamingTheFileAndColumn) {
  const sylva::test::TempFolder dir;
  const std::string d = dir.path().string(), brf = d + "/brf.csv", run = d + "/run.json";
  const auto read = [&](const std::string& axes) {
    sylva::test::write_sweep(dir, axes);
    return error_of([&] { read_run_folder(dir.path()); });
  };
  const std::string lai = R"({"key": "scene.plants[0].lai", "values": ["0.5", "2"]})";
  const std::string soil = R"({"key": "materials.soil.reflectance", "values": ["[0.1, 0.5]", "[0.2, 0.6]"]})";
  ASSERT_EQ(read("[" + lai + ", " + soil + "]"), "no error");
  // In another order than the tables' columns.
  EXPECT_EQ(
      read("[" + soil + ", " + lai + "]"),
      brf +
          ":1: column 1 is 'scene.plants[0].lai' where run.json's sweep has the key 'materials.soil.reflectance' (a "
          "sweep's table starts with one column per swept key, in run.json's order: "
          "materials.soil.reflectance,scene.plants[0].lai)");
  // A key the tables do not have; one they have that run.json does not list.
  const std::string sun = R"({"key": "sun.zenith", "values": ["20"]})";
  EXPECT_EQ(
      read("[" + lai + ", " + soil + ", " + sun + "]"),
      brf +
          ":1: column 3 is 'band' where run.json's sweep has the key 'sun.zenith' (a sweep's table starts with "
          "one column per swept key, in run.json's order: scene.plants[0].lai,materials.soil.reflectance,sun.zenith)");
  EXPECT_EQ(read(R"([{"key": "scene.plants[0].lai", "values": ["0.5", "2", "3", "4"]}])"),
            brf +
                ":1: column 2 is 'materials.soil.reflectance' where 'band' follows run.json's 1 "
                "swept keys (is it a swept key that run.json does not list?)");
  // A value in the table that run.json does not list.
  EXPECT_EQ(read(R"([{"key": "scene.plants[0].lai", "values": ["0.5", "3"]}, )" + soil + "]"),
            brf + ":10: column 'scene.plants[0].lai' = '2' is not one of its values in run.json (0.5, 3)");
  // Keys of one dimension whose values in the table are not run.json's pairs.
  EXPECT_EQ(read(R"([{"key": "scene.plants[0].lai", "values": ["0.5", "2"], "dimension": "d"},
                      {"key": "materials.soil.reflectance", "values": ["[0.1, 0.5]", "[0.2, 0.6]"], "dimension": "d"}])"),
            run + ": sweep.runs = 4, but its axes make 2 combinations (2)");
  EXPECT_EQ(read(R"([{"key": "scene.plants[0].lai", "values": ["0.5", "2"], "dimension": "d"},
                      {"key": "materials.soil.reflectance", "values": ["[0.1, 0.5]"], "dimension": "d"}])"),
            run +
                ": the keys 'scene.plants[0].lai' (2 values) and 'materials.soil.reflectance' (1 values) vary together "
                "(dimension 'd') but have different numbers of values");
  EXPECT_EQ(read("[]"), run + ": sweep.axes is missing or empty (a list of {key, values})");
  EXPECT_EQ(read(R"([{"key": "lai"}])"), run + ": sweep.axes[0] ('lai') has no values");
  EXPECT_EQ(read("[" + lai + ", " + lai + "]"), run + ": sweep.axes[1]: the key 'scene.plants[0].lai' is swept twice");
}

TEST(SweepFolder, PairsThatDoNotGoTogetherNameTheLineAndColumn) {
  const sylva::test::TempFolder dir;
  dir.write("run.json", R"({"sylva": {}, "sweep": {"axes": [
    {"key": "a", "values": ["1", "2"], "dimension": "d"}, {"key": "b", "values": ["x", "y"], "dimension": "d"}]}})");
  dir.write("brf.csv",
            "a,b,band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple\n"
            "1,x,red,671,0,0,0.05,0.001,0,0,0\n2,x,red,671,0,0,0.05,0.001,0,0,0\n");
  EXPECT_EQ(error_of([&] { read_run_folder(dir.path()); }),
            dir.path().string() +
                "/brf.csv:3: column 'b' = 'x' does not go with 'a' = '2': they vary together (dimension "
                "'d') and run.json pairs '2' with 'y'");
}
