// The GOMS file (docs/goms.md), the sweep it describes, and goms.csv.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sylva/core/error.hpp>
#include <sylva/models/goms_file.hpp>

#include "support/fixtures.hpp"

using namespace sylva;

namespace {

const std::string paper = SYLVA_SOURCE_DIR "/examples/goms_paper.yaml";

// A valid file, as lines, so that a test can replace one.
const char* const base_text =
    "sun: {zenith_deg: 45, azimuth_deg: 180}\n"
    "view: {plane_azimuth_deg: 180, zenith_deg: [-65, 65, 5]}\n"
    "goms:\n"
    "  lambda_r2: 0.08\n"
    "  b_over_r: 3\n"
    "  h_over_b: 2.6\n"
    "  dh_over_b: 0.01\n"
    "  bands:\n"
    "    - {name: visible, rc: 0.09, rg: 0.10, rz: 0.015}\n"
    "    - {name: nir, rc: 0.46, rg: 0.15, rz: 0.05}\n";

using test::replace_once;

std::string error_of(const std::string& text) {
  return test::error_of([&] { load_goms_string(text, "g.yaml"); });
}

std::string error_of(const std::string& from, const std::string& to) { return error_of(replace_once(base_text, from, to)); }

}  // namespace

TEST(GomsFile, ThePapersCaseReadsAsTable3) {
  const GomsSweep s = load_goms_file(paper);
  EXPECT_EQ(s.sun_zenith_deg, 45);
  EXPECT_EQ(s.sun_azimuth_deg, 180);
  EXPECT_EQ(s.plane_azimuth_deg, 180);
  ASSERT_EQ(s.views.size(), 27u);
  EXPECT_EQ(s.views.front().vza_deg, -65);
  EXPECT_EQ(s.views.back().vza_deg, 65);
  EXPECT_EQ(s.parameters.lambda_r2, 0.08);
  EXPECT_EQ(s.parameters.b_over_r, 3);
  EXPECT_EQ(s.parameters.h_over_b, 2.6);
  EXPECT_EQ(s.parameters.dh_over_b, 0.01);
  EXPECT_TRUE(s.parameters.mutual_shadowing);
  ASSERT_EQ(s.bands.size(), 2u);
  EXPECT_EQ(s.bands[0].name, "visible");
  EXPECT_EQ(s.bands[0].signatures.c, 0.09);
  EXPECT_EQ(s.bands[0].signatures.g, 0.10);
  EXPECT_EQ(s.bands[0].signatures.z, 0.015);
  EXPECT_EQ(s.bands[0].signatures.t, 0.015);  // the shaded crown takes Rz
  EXPECT_EQ(s.bands[1].name, "nir");
  EXPECT_EQ(s.bands[1].signatures.c, 0.46);
}

TEST(GomsFile, OptionalKeysHaveTheirDefaults) {
  const GomsSweep s = load_goms_string(
      "sun: {zenith_deg: 30, azimuth_deg: 90}\nview: {zenith_deg: [0, 10, 5]}\n"
      "goms: {lambda_r2: 0.1, b_over_r: 1, h_over_b: 2, mutual_shadowing: false,\n"
      "       bands: [{name: red, rc: 0.1, rt: 0.02, rg: 0.2, rz: 0.03}]}\n",
      "g.yaml");
  EXPECT_EQ(s.plane_azimuth_deg, 90);  // the principal plane
  EXPECT_EQ(s.parameters.dh_over_b, 0);
  EXPECT_FALSE(s.parameters.mutual_shadowing);
  EXPECT_EQ(s.bands[0].signatures.t, 0.02);
  ASSERT_EQ(s.views.size(), 3u);
  EXPECT_EQ(s.views[2].vaa_deg, 90);
}

TEST(GomsFile, TheSweepFollowsTheConventions) {
  const std::vector<GomsRow> rows = run_goms(load_goms_file(paper));
  ASSERT_EQ(rows.size(), 54u);
  double brightest = -1, at = 0;
  for (const GomsRow& r : rows) {
    // Signed view zenith: vza > 0 toward the plane's azimuth (the sun's side, 180), vza < 0 opposite (0).
    EXPECT_EQ(r.vaa_deg, r.vza_deg >= 0 ? 180 : 0) << r.vza_deg;
    EXPECT_NEAR(r.k.kc + r.k.kt + r.k.kg + r.k.kz, 1, 1e-12);
    if (r.band == "visible" && r.brf > brightest) brightest = r.brf, at = r.vza_deg;
    if (r.vza_deg == 45) {  // the hotspot: view = sun
      EXPECT_NEAR(r.k.kt, 0, 1e-14);
      EXPECT_NEAR(r.k.kz, 0, 1e-14);
    }
  }
  EXPECT_EQ(at, 45);  // the visible BRF peaks at the hotspot
  // BRF = Kc Rc + Kt Rz + Kg Rg + Kz Rz for the visible band at nadir.
  const GomsRow& nadir = rows[13];
  ASSERT_EQ(nadir.vza_deg, 0);
  EXPECT_DOUBLE_EQ(nadir.brf, nadir.k.kc * 0.09 + (nadir.k.kt + nadir.k.kz) * 0.015 + nadir.k.kg * 0.10);
}

TEST(GomsFile, CsvHasTheDocumentedColumns) {
  const auto dir = std::filesystem::temp_directory_path() / "sylva_goms_csv_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::vector<GomsRow> rows = run_goms(load_goms_file(paper));
  write_goms_csv(rows, dir / "goms.csv");
  std::ifstream in(dir / "goms.csv");
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header, "band,vza_deg,vaa_deg,kc,kt,kg,kz,brf");
  EXPECT_EQ(first.substr(0, 16), "visible,-65,0,0.");
  int lines = 2;
  for (std::string l; std::getline(in, l);) ++lines;
  EXPECT_EQ(lines, 55);
  // Written whole: no temporary left beside it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  EXPECT_THROW(write_goms_csv(rows, dir / "missing" / "goms.csv"), IoError);
  std::filesystem::remove_all(dir);
}

TEST(GomsFile, ErrorsNameFileLineKeyAndValue) {
  EXPECT_EQ(error_of(base_text), "no error");
  // sun
  EXPECT_EQ(error_of("azimuth_deg: 180}", "azimuth_deg: 180, extra: 1}"),
            "g.yaml:1:41: unknown key 'sun.extra' in sun (known keys: zenith_deg, azimuth_deg)");
  EXPECT_EQ(error_of("sun: {zenith_deg: 45,", "sun: {zenith_deg: 90,"),
            "g.yaml:1:19: sun.zenith_deg: 90 deg puts the sun on the horizon: it must be below 90");
  EXPECT_EQ(error_of("azimuth_deg: 180}", "azimuth_deg: 400}"),
            "g.yaml:1:36: sun.azimuth_deg: 400 is outside [0, 360]");
  EXPECT_EQ(error_of("sun: {zenith_deg: 45, azimuth_deg: 180}", "sun: {zenith_deg: 45}"),
            "g.yaml:1:6: sun.azimuth_deg is missing");
  // view
  EXPECT_EQ(error_of("[-65, 65, 5]", "[-90, 65, 5]"),
            "g.yaml:2:44: view.zenith_deg: [-90, 65, 5] (from, to, step): view zeniths must lie in (-90, 90) deg");
  EXPECT_EQ(error_of("[-65, 65, 5]", "[65, -65, 5]"),
            "g.yaml:2:44: view.zenith_deg: [65, -65, 5] (from, to, step): 'to' is below 'from'");
  EXPECT_EQ(error_of("[-65, 65, 5]", "[-65, 65, 0]"),
            "g.yaml:2:44: view.zenith_deg: [-65, 65, 0] (from, to, step): the step must be > 0 deg");
  EXPECT_EQ(error_of("[-65, 65, 5]", "[-65, 65, 1e-5]"),
            "g.yaml:2:44: view.zenith_deg: [-65, 65, 1e-05] (from, to, step): more than 100000 view directions");
  EXPECT_EQ(error_of("[-65, 65, 5]", "[-65, 65]"), "g.yaml:2:44: view.zenith_deg: expected 3 numbers, found 2");
  EXPECT_EQ(error_of("[-65, 65, 5]", "[-65, x, 5]"), "g.yaml:2:50: view.zenith_deg[1]: expected a number, found 'x'");
  EXPECT_EQ(error_of("plane_azimuth_deg: 180", "plane_azimuth_deg: -1"),
            "g.yaml:2:27: view.plane_azimuth_deg: -1 is outside [0, 360]");
  EXPECT_EQ(error_of("view: {", "vue: {"), "g.yaml:1:1: view is missing");
  // goms
  EXPECT_EQ(error_of("lambda_r2: 0.08", "lambda_r2: -0.08"), "g.yaml:4:14: goms.lambda_r2: -0.08 is outside [0, 1000]");
  EXPECT_EQ(error_of("lambda_r2: 0.08", "lamda_r2: 0.08"), "g.yaml:4:3: goms.lambda_r2 is missing");
  EXPECT_EQ(error_of("  dh_over_b: 0.01\n", "  dh_over_b: 0.01\n  dh: 1\n"),
            "g.yaml:8:3: unknown key 'goms.dh' in goms (known keys: lambda_r2, b_over_r, h_over_b, dh_over_b, "
            "mutual_shadowing, bands)");
  EXPECT_EQ(error_of("b_over_r: 3", "b_over_r: 0"), "g.yaml:5:13: goms.b_over_r: 0 must be > 0");
  EXPECT_EQ(error_of("h_over_b: 2.6", "h_over_b: 0.9"), "g.yaml:6:13: goms.h_over_b: 0.9 is outside [1, 1000]");
  EXPECT_EQ(error_of("dh_over_b: 0.01", "dh_over_b: 4"),
            "g.yaml:7:14: goms.dh_over_b: h_over_b 2.6 and dh_over_b 4 put the lowest crown centres at 0.6 b: crowns "
            "would reach into the ground (need h_over_b - dh_over_b / 2 >= 1)");
  EXPECT_EQ(error_of("  dh_over_b: 0.01\n", "  dh_over_b: 0.01\n  mutual_shadowing: maybe\n"),
            "g.yaml:8:21: goms.mutual_shadowing: expected true or false, found 'maybe'");
  EXPECT_EQ(error_of("goms:\n", "goms: 3\ngomz:\n"), "g.yaml:3:7: goms: expected a mapping, found '3'");
  // bands
  EXPECT_EQ(error_of("  bands:\n    - {name: visible, rc: 0.09, rg: 0.10, rz: 0.015}\n"
                     "    - {name: nir, rc: 0.46, rg: 0.15, rz: 0.05}\n",
                     ""),
            "g.yaml:4:3: goms.bands is missing: give a list of {name, rc, rg, rz} mappings");
  EXPECT_EQ(error_of("  bands:\n    - {name: visible, rc: 0.09, rg: 0.10, rz: 0.015}\n"
                     "    - {name: nir, rc: 0.46, rg: 0.15, rz: 0.05}\n",
                     "  bands: []\n"),
            "g.yaml:8:10: goms.bands: expected a non-empty list of {name, rc, rg, rz} mappings");
  EXPECT_EQ(error_of("    - {name: nir, rc: 0.46, rg: 0.15, rz: 0.05}", "    - 3"),
            "g.yaml:10:7: goms.bands[1]: expected a mapping, found '3'");
  EXPECT_EQ(error_of("name: nir", "name: 'n ir'"),
            "g.yaml:10:14: goms.bands[1].name: 'n ir' is not a band name (letters, digits, '_', '-', '.', '+')");
  EXPECT_EQ(error_of("name: nir", "name: visible"), "g.yaml:10:14: goms.bands[1].name: band 'visible' is given twice");
  EXPECT_EQ(error_of("rc: 0.46", "rc: 1.46"), "g.yaml:10:23: goms.bands[1].rc: 1.46 is outside [0, 1]");
  EXPECT_EQ(error_of("rc: 0.46, ", ""), "g.yaml:10:7: goms.bands[1].rc is missing");
  EXPECT_EQ(error_of("rz: 0.05}", "rz: 0.05, rx: 1}"),
            "g.yaml:10:49: unknown key 'goms.bands[1].rx' in goms.bands[1] (did you mean 'rc'? known keys: name, rc, rg, rz, rt)");
  // the file
  EXPECT_EQ(error_of(std::string(base_text) + "extra: 1\n"),
            "g.yaml:11:1: unknown key 'extra' in the file (known keys: sun, view, goms)");
  EXPECT_EQ(error_of("[-65, 65, 5]}", "[-65, 65, 5]"), "g.yaml:3:1: YAML syntax: end of map flow not found");
  try {
    load_goms_file("/nonexistent/goms.yaml");
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), "cannot open '/nonexistent/goms.yaml'");
  }
}
