// The option tables: one rule for C++, YAML and the docs.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/spec/option_tables.hpp>
#include <sylva/photon/tracer.hpp>
#include <sylva/radiosity/solver.hpp>
#include <sylva/sensors/brf.hpp>

#include "support/experiments.hpp"

using namespace sylva;

namespace {

std::string docs() {
  std::ifstream in(std::string(SYLVA_SOURCE_DIR) + "/docs/experiment.md");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

// docs/experiment.md holds each section's table as the code generates it, between
// `<!-- options: NAME -->` and `<!-- end options -->`, with a blank line either side.
TEST(OptionTables, TheDocsShowTheTables) {
  const std::string text = docs();
  for (std::string_view section : option_sections()) {
    const std::string open = fmt::format("<!-- options: {} -->\n", section), close = "<!-- end options -->";
    const std::size_t a = text.find(open);
    ASSERT_NE(a, std::string::npos) << "docs/experiment.md has no " << open;
    const std::size_t b = text.find(close, a);
    ASSERT_NE(b, std::string::npos) << open;
    EXPECT_EQ(text.substr(a + open.size(), b - a - open.size()), "\n" + section_options_markdown(section) + "\n")
        << "docs/experiment.md's table of " << section << " differs from the code's; the code's is above";
  }
}

// The library's validate() and the file's reading accept the same values and name the same range.
TEST(OptionTables, TheLibraryAndTheFileShareTheirRanges) {
  RadiosityOptions r;
  r.form_factors.rays_per_side = 65026;
  EXPECT_EQ(test::error_of([&] { r.validate(); }), "radiosity.rays_per_side = 65026 is outside [1, 65025]");
  EXPECT_EQ(test::experiment_error(test::replace_once(test::small_canopy_yaml, "rays_per_side: 16", "rays_per_side: 65026")),
            "x.yaml:13:28: radiosity.rays_per_side: 65026 is outside [1, 65025]");
  BrfSensorOptions s;
  s.rays_per_view = 0;
  EXPECT_EQ(test::error_of([&] { s.validate(); }), "sensor.rays = 0 is outside [1, 67108864]");
  EXPECT_EQ(test::experiment_error(test::replace_once(test::small_canopy_yaml, "rays: 256", "rays: 0")),
            "x.yaml:14:55: sensor.rays: 0 is outside [1, 67108864]");
  PhotonOptions p;
  p.photons = 0;
  EXPECT_EQ(test::error_of([&] { p.validate(); }), "photon.photons = 0 is outside [1, 17179869184]");
  // Whole numbers, choices and keywords.
  EXPECT_EQ(test::experiment_error(test::replace_once(test::small_canopy_yaml, "rays_per_side: 16", "rays_per_side: 16.5")),
            "x.yaml:13:28: radiosity.rays_per_side: 16.5 is not a whole number");
  EXPECT_EQ(test::experiment_error(test::replace_once(test::small_canopy_yaml, "rays: 256", "rays: 256, type: fisheye")),
            "x.yaml:14:66: sensor.type: 'fisheye' is not one of orthographic, perspective");
  EXPECT_EQ(test::experiment_error(test::replace_once(test::small_canopy_yaml, "rays_per_side: 16", "element_size: big")),
            "x.yaml:13:27: radiosity.element_size: expected auto, off or [0.0001, 10000], found 'big'");
  EXPECT_EQ(test::experiment_error(test::replace_once(test::small_canopy_yaml, "azimuth: 180", "azimuth: 360")),
            "x.yaml:12:28: sun.azimuth: 360 is outside [0, 360)");
  const Experiment x = parse_experiment(test::replace_once(test::small_canopy_yaml, "rays_per_side: 16", "element_size: off"), "x.yaml");
  EXPECT_EQ(x.setup.element_size, 0);
  // A sensor with fewer rays than batches is named at its batches.
  EXPECT_EQ(test::experiment_error(test::replace_once(test::small_canopy_yaml, "rays: 256", "rays: 8")),
            "x.yaml:14:9: sensor.batches = 16 is more than sensor.rays = 8");
}

TEST(OptionTables, RowsShowDefaultsFromTheStructs) {
  const std::vector<OptionRow> rows = section_option_rows("radiosity");
  ASSERT_GE(rows.size(), 7u);
  EXPECT_EQ(rows[0].key, "rays_per_side");
  EXPECT_EQ(rows[0].default_value, "64");
  EXPECT_EQ(rows[0].range, "[1, 65025]");
  const auto size = std::find_if(rows.begin(), rows.end(), [](const OptionRow& r) { return r.key == "element_size"; });
  ASSERT_NE(size, rows.end());
  EXPECT_EQ(size->default_value, "auto");
  EXPECT_EQ(test::error_of([] { section_option_rows("materials"); }), "'materials' is not a section with an option table");
}
