#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/spec/outputs.hpp>
#include <sylva/experiment/run/run.hpp>
#include <sylva/experiment/run/sweep.hpp>
#include <sylva/formats/outputs.hpp>

#include "support/experiments.hpp"
#include "support/fixtures.hpp"

using namespace sylva;

namespace {
OutputSelection selection(std::vector<std::string> names) { return parse_output_selection(std::move(names), {"x.yaml", 3, 10}); }
}  // namespace

TEST(Outputs, TheDefaultLeavesOutPerPatchFilesOfLargeScenesAndSaysHowToAsk) {
  const OutputPlan small({}, per_patch_output_limit);
  for (std::string_view n : output_names()) EXPECT_TRUE(small.has(n)) << n;
  EXPECT_TRUE(small.skipped().empty());

  const OutputPlan large({}, per_patch_output_limit + 1);
  EXPECT_FALSE(large.has("patches.csv"));
  EXPECT_FALSE(large.has("scene.ply"));
  EXPECT_TRUE(large.has("brf.csv"));
  EXPECT_TRUE(large.has("plots"));
  ASSERT_EQ(large.skipped().size(), 1u);
  EXPECT_EQ(large.skipped()[0],
            "patches.csv and scene.ply not written: 100001 patches, above 100000 (ask for them with "
            "`outputs: [default, patches.csv, scene.ply]` or --outputs default,patches.csv,scene.ply)");
}

TEST(Outputs, AListIsExactlyWhatIsWrittenAndAllOrDefaultAddTheirs) {
  const OutputPlan only(selection({"brf.csv", "plots"}), 10);
  EXPECT_TRUE(only.has("brf.csv"));
  EXPECT_TRUE(only.has("plots"));
  EXPECT_FALSE(only.has("energy.csv"));
  EXPECT_FALSE(only.has("scene.ply"));
  EXPECT_TRUE(only.skipped().empty());  // nothing left out by the default: the user chose

  const OutputPlan more(selection({"default", "scene.ply"}), 10'000'000);
  EXPECT_TRUE(more.has("scene.ply"));
  EXPECT_TRUE(more.has("energy.csv"));
  EXPECT_FALSE(more.has("patches.csv"));
  ASSERT_EQ(more.skipped().size(), 1u);
  EXPECT_EQ(more.skipped()[0].substr(0, 28), "patches.csv not written: 100");

  const OutputPlan all(selection({"all"}), 10'000'000);
  for (std::string_view n : output_names()) EXPECT_TRUE(all.has(n)) << n;
}

TEST(Outputs, FilesAreSelectedByTheirOutputsName) {
  EXPECT_EQ(output_of("brf_photon.csv"), "brf.csv");
  EXPECT_EQ(output_of("patches_photon.csv"), "patches.csv");
  EXPECT_EQ(output_of("brf_photon.nc"), "brf.nc");
  EXPECT_EQ(output_of("brf_polar_nir.png"), "plots");
  EXPECT_EQ(output_of("compare.png"), "plots");
  EXPECT_EQ(output_of("image_0_rgb.png"), "images");
  EXPECT_EQ(output_of("scene.ply"), "scene.ply");
  const OutputPlan plan(selection({"brf.csv"}), 10);
  EXPECT_TRUE(plan.writes("brf_photon.csv"));
  EXPECT_FALSE(plan.writes("brf.svg"));
}

TEST(Outputs, BadNamesAreNamedWithTheAcceptedOnes) {
  EXPECT_EQ(test::error_of([] { selection({"brf.csv", "plot"}); }),
            "x.yaml:3:10: outputs[1] = 'plot' is not an output (names: brf.csv, brf.nc, fractions.csv, energy.csv, "
            "patches.csv, scene.ply, compare.csv, plots, images, default, all)");
  EXPECT_EQ(test::error_of([] { selection({}); }).substr(0, 34), "x.yaml:3:10: outputs: the list is ");
  EXPECT_EQ(test::error_of([] { parse_output_flag("brf.csv, ,scene.plyy"); }).substr(0, 50),
            "--outputs: outputs[1] = 'scene.plyy' is not an out");
  EXPECT_EQ(test::error_of([] { parse_output_flag(" , "); }).substr(0, 30), "--outputs: outputs: the list i");
  const OutputSelection s = parse_output_flag(" brf.csv ,plots");
  EXPECT_EQ(s.names, (std::vector<std::string>{"brf.csv", "plots"}));
}

// docs/formats.md holds the columns of every table as the catalogue generates them, between
// `<!-- columns -->` and `<!-- end columns -->`, with a blank line either side.
TEST(OutputFormats, TheDocsShowEveryColumn) {
  std::ifstream in(std::string(SYLVA_SOURCE_DIR) + "/docs/formats.md");
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str(), open = "<!-- columns -->\n", close = "<!-- end columns -->";
  const std::size_t a = text.find(open), b = text.find(close);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(text.substr(a + open.size(), b - a - open.size()), "\n" + output_columns_markdown() + "\n")
      << "docs/formats.md's columns differ from the catalogue's (sylva options --columns prints them)";
}

// The tables a run writes have the catalogue's columns, in its order (patterns expanded).
TEST(OutputFormats, TheWritersWriteTheCataloguesColumns) {
  namespace fs = std::filesystem;
  const fs::path out = test::fresh_temp_dir("formats") / "out";
  const Experiment x = parse_experiment(test::small_canopy_yaml, "x.yaml");
  run_experiment(x, {out, false});
  for (const char* file : {"brf.csv", "fractions.csv", "energy.csv", "patches.csv"}) {
    std::ifstream t(out / file);
    std::string header;
    std::getline(t, header);
    std::string expected;
    for (const ColumnFormat& c : format_of_file(file)->columns) {
      std::string name(c.name);
      std::vector<std::string> names;
      if (const auto at = name.find('<'); at != std::string::npos) {
        const std::string what = name.substr(at, name.find('>') - at + 1);
        const std::vector<std::string> values = what == "<band>" ? std::vector<std::string>{"red", "nir"}
                                                                 : std::vector<std::string>{"leaf", "soil"};
        for (const std::string& v : values) names.push_back(name.substr(0, at) + v + name.substr(at + what.size()));
      } else {
        names.push_back(name);
      }
      if (name.find("stderr") != std::string::npos && name != "stderr") continue;  // photon tracing only
      for (const std::string& n : names) expected += (expected.empty() ? "" : ",") + n;
    }
    if (std::string(file) == "patches.csv") {
      // One group of three columns per band: h_front, h_back, absorbed.
      expected = "patch,component,plant,organ,area_m2,sunlit_fraction,h_front_red,h_back_red,absorbed_red,h_front_nir,"
                 "h_back_nir,absorbed_nir";
    }
    EXPECT_EQ(header, expected) << file;
  }
  EXPECT_EQ(format_of_file("brf_photon.csv"), &output_format("brf.csv"));
  EXPECT_EQ(format_of_file("brf_polar_nir.png"), &output_format("brf_polar_<band>.png"));
  EXPECT_EQ(format_of_file("image_0_rgb.png"), &output_format("image_<n>_<band>.png"));
  EXPECT_EQ(format_of_file("fractions_photon.csv"), nullptr);  // photons write no fractions
  EXPECT_EQ(format_of_file("notes.txt"), nullptr);
  fs::remove_all(out.parent_path());
}

// --force over an earlier run's folder: it ends holding the files of the run that wrote it, and what is not
// sylva's is left (the stale brf.csv, scene.ply and plots beside a new brf.nc were a report of two runs).
TEST(Outputs, AFolderWrittenOverHoldsTheFilesOfTheRunThatWroteItAlone) {
  namespace fs = std::filesystem;
  const fs::path dir = test::fresh_temp_dir("outputs_stale");
  const Experiment x = parse_experiment(test::small_canopy_yaml, "x.yaml");
  const auto names = [&] {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(dir / "out")) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  };
  run_experiment(x, {dir / "out", false});
  std::ofstream(dir / "out" / "notes.txt") << "mine\n";
  std::ofstream(dir / "out" / "report.html") << "an earlier report\n";
  const RunResult r = run_experiment(x, {dir / "out", true, selection({"brf.nc", "energy.csv"})});
  EXPECT_EQ(names(), (std::vector<std::string>{"brf.nc", "energy.csv", "notes.txt", "run.json"}));
  EXPECT_EQ(r.removed, (std::vector<std::string>{"brf.csv", "brf.png", "brf.svg", "fractions.csv", "patches.csv",
                                                 "report.html", "scene.ply"}));
  // A sweep written over it keeps its record and drops the single run's brf.nc; a run over the sweep drops
  // the record.
  std::ofstream(dir / "s.yaml") << std::string(test::small_canopy_yaml) + "sweep:\n  sun.zenith: [20, 40]\n";
  const SweepResult s = run_sweep(dir / "s.yaml", {dir / "out", true});
  EXPECT_EQ(names(), (std::vector<std::string>{"brf.csv", "combinations", "energy.csv", "lut.nc", "notes.txt", "run.json"}));
  EXPECT_EQ(s.removed, std::vector<std::string>{"brf.nc"});
  run_experiment(x, {dir / "out", true, selection({"brf.csv"})});
  EXPECT_EQ(names(), (std::vector<std::string>{"brf.csv", "notes.txt", "run.json"}));
  fs::remove_all(dir);
}
