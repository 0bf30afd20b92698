#include <gtest/gtest.h>

#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/experiment/output/netcdf_output.hpp>
#include <sylva/experiment/output/writers.hpp>
#include <sylva/experiment/run/run.hpp>

#include "support/experiments.hpp"
#include "support/nc_file.hpp"

using namespace sylva;
using sylva::test::NcFile;
namespace fs = std::filesystem;

namespace {

// The rows of a CSV file after its header, split at commas.
std::vector<std::vector<std::string>> csv_rows(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

struct SmallRun {
  fs::path dir;
  Experiment x;
  RunResult result;
};

SmallRun small_run(const std::string& tag, const std::string& extra = "") {
  const fs::path dir = test::fresh_temp_dir(tag);
  Experiment x = parse_experiment(std::string(test::small_canopy_yaml) + extra, "x.yaml");
  x.path = "x.yaml";  // as load_experiment sets them
  x.name = "x";
  RunOptions options;
  options.out = dir / "out";
  RunResult r = run_experiment(x, options);
  return {dir, std::move(x), std::move(r)};
}

// The small experiment run once by radiosity, for the tests that only read its files.
const SmallRun& radiosity_run() {
  static const SmallRun run = small_run("netcdf_radiosity");
  return run;
}

}  // namespace

TEST(BrfNetcdf, HoldsBrfCsvWithItsCoordinatesAndUnits) {
  const SmallRun& run = radiosity_run();
  const NcFile nc(run.dir / "out" / "brf.nc");
  EXPECT_EQ(nc.format(), NC_FORMAT_NETCDF4_CLASSIC);
  EXPECT_EQ(nc.dimension("band"), 2u);
  EXPECT_EQ(nc.dimension("view"), 5u);
  EXPECT_EQ(nc.strings("band"), (std::vector<std::string>{"red", "nir"}));
  EXPECT_EQ(nc.doubles("wavelength"), (std::vector<double>{671, 867}));
  EXPECT_EQ(nc.text("wavelength", "units"), "nm");
  EXPECT_EQ(nc.doubles("vza"), (std::vector<double>{-60, -30, 0, 30, 60}));
  EXPECT_EQ(nc.doubles("vaa"), (std::vector<double>{0, 0, 180, 180, 180}));  // sun in the south: forward is north
  for (const char* angle : {"vza", "vaa"}) EXPECT_EQ(nc.text(angle, "units"), "degree");
  EXPECT_NE(nc.text("vza", "long_name").find("signed view zenith"), std::string::npos);
  EXPECT_NE(nc.text("vaa", "long_name").find("clockwise from north"), std::string::npos);

  // Every value of brf.csv, at the digits it prints; row (b, v) of the file is brf[b][v].
  const auto rows = csv_rows(run.dir / "out" / "brf.csv");
  ASSERT_EQ(rows.size(), 2u * 5u);
  const char* const columns[] = {"brf", "stderr", "single_leaf", "single_soil", "multiple"};
  for (std::size_t c = 0; c < 5; ++c) {
    const std::string name = columns[c];
    EXPECT_EQ(nc.dimensions_of(name), (std::vector<std::string>{"band", "view"})) << name;
    EXPECT_EQ(nc.text(name, "units"), "1") << name;
    EXPECT_EQ(nc.text(name, "coordinates"), "band wavelength vza vaa plane") << name;
    EXPECT_FALSE(nc.text(name, "long_name").empty()) << name;
    const std::vector<double> values = nc.doubles(name);
    for (std::size_t i = 0; i < rows.size(); ++i)
      EXPECT_EQ(fmt::format("{:.6f}", values[i]), rows[i][4 + c]) << name << " row " << i;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], nc.strings("band")[i / 5]);
    EXPECT_EQ(rows[i][2], fmt::format("{:g}", nc.doubles("vza")[i % 5]));
  }
}

TEST(BrfNetcdf, HoldsTheEnergyBudgetOfEnergyCsv) {
  const SmallRun& run = radiosity_run();
  const NcFile nc(run.dir / "out" / "brf.nc");
  const EnergyBudget& e = run.result.primary().solution.energy;
  ASSERT_EQ(nc.strings("component"), e.components);
  EXPECT_EQ(nc.dimensions_of("absorbed"), (std::vector<std::string>{"component", "band"}));
  EXPECT_EQ(nc.text("incident", "units"), "W");
  EXPECT_EQ(nc.text("albedo", "units"), "1");
  // band,wavelength_nm,incident_w,nominal_incident_w,albedo,absorbed_<component>...
  const auto rows = csv_rows(run.dir / "out" / "energy.csv");
  ASSERT_EQ(rows.size(), 2u);
  const std::vector<double> incident = nc.doubles("incident"), albedo = nc.doubles("albedo"),
                            absorbed = nc.doubles("absorbed");
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_EQ(fmt::format("{:.9g}", incident[b]), rows[b][2]);
    EXPECT_EQ(fmt::format("{:.9g}", nc.doubles("nominal_incident")[b]), rows[b][3]);
    EXPECT_EQ(fmt::format("{:.7f}", albedo[b]), rows[b][4]);
    for (std::size_t c = 0; c < e.components.size(); ++c)
      EXPECT_EQ(fmt::format("{:.7f}", absorbed[c * 2 + b]), rows[b][5 + c]) << e.components[c];
  }
  EXPECT_FALSE(nc.has_variable("albedo_stderr"));  // radiosity: no Monte Carlo errors
}

TEST(BrfNetcdf, NamesTheRunInItsAttributes) {
  const SmallRun& run = radiosity_run();
  const NcFile nc(run.dir / "out" / "brf.nc");
  EXPECT_EQ(nc.text("", "Conventions"), "CF-1.10");
  EXPECT_EQ(nc.text("", "title"), "x: canopy BRF and energy budget, radiosity");
  EXPECT_EQ(nc.text("", "source").rfind("sylva ", 0), 0u);
  EXPECT_NE(nc.text("", "source").find("(git "), std::string::npos);
  EXPECT_NE(nc.text("", "history").find("Z written by sylva"), std::string::npos);
  EXPECT_EQ(nc.text("", "experiment"), "x.yaml");
  EXPECT_EQ(nc.text("", "experiment_text"), test::small_canopy_yaml);
  EXPECT_EQ(nc.text("", "solver"), "radiosity");
  EXPECT_EQ(nc.text("", "seed"), "3");
  EXPECT_EQ(nc.number("sun_zenith_deg"), 30);
  EXPECT_EQ(nc.number("sun_azimuth_deg"), 180);
  EXPECT_EQ(nc.number("diffuse_fraction"), 0);
  // In the run's list of files, where planned_outputs puts it.
  const auto planned = planned_outputs(run.x);
  ASSERT_GE(planned.size(), 2u);
  EXPECT_EQ(planned[1], "brf.nc");
  EXPECT_EQ(run.result.files.at(1).filename(), "brf.nc");
}

TEST(BrfNetcdf, OutputsCanChooseItAlone) {
  const SmallRun run =
      small_run("netcdf_alone", "solver: both\nphoton: {photons: 4096, photons_per_batch: 512}\noutputs: brf.nc\n");
  const std::vector<std::string> expected{"brf.nc", "brf_photon.nc", "run.json"};
  EXPECT_EQ(planned_outputs(run.x), expected);
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(run.dir / "out")) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, expected);
  EXPECT_EQ(NcFile(run.dir / "out" / "brf_photon.nc").text("", "solver"), "photon");
}

TEST(BrfNetcdf, PhotonsAddTheirStandardErrors) {
  const SmallRun run = small_run("netcdf_photon", "solver: photon\nphoton: {photons: 4096, photons_per_batch: 512}\n");
  const NcFile nc(run.dir / "out" / "brf.nc");
  EXPECT_EQ(nc.text("", "solver"), "photon");
  const EnergyBudget& e = run.result.primary().solution.energy;
  EXPECT_EQ(nc.doubles("albedo_stderr"), e.albedo_stderr);
  EXPECT_EQ(nc.dimensions_of("absorbed_stderr"), (std::vector<std::string>{"component", "band"}));
  EXPECT_EQ(nc.doubles("absorbed_stderr")[1], e.absorbed_stderr[0][1]);
}

TEST(BrfNetcdf, AnUnwritablePathIsAnIoErrorNamingIt) {
  const SmallRun& run = radiosity_run();
  const fs::path missing = run.dir / "no such folder" / "brf.nc";
  const std::string message = test::error_of([&] { write_brf_netcdf(run.x, run.result.primary(), missing); });
  EXPECT_EQ(message, "cannot write '" + missing.string() + "': No such file or directory");
  EXPECT_THROW(write_brf_netcdf(run.x, run.result.primary(), missing), IoError);
  // A folder standing at the target: refused, nothing left beside it.
  fs::create_directories(run.dir / "taken" / "brf.nc");
  const std::string taken =
      test::error_of([&] { write_brf_netcdf(run.x, run.result.primary(), run.dir / "taken" / "brf.nc"); });
  EXPECT_NE(taken.find((run.dir / "taken" / "brf.nc").string()), std::string::npos) << taken;
  EXPECT_EQ(std::distance(fs::directory_iterator(run.dir / "taken"), fs::directory_iterator()), 1);
}

// The views' planes, the sun, the bands' widths and responses and what the views saw are in the file too:
// a plane is chosen by its coordinate, not by filtering vaa.
TEST(BrfNetcdf, HoldsThePlanesTheSunTheBandResponsesAndTheViewFractions) {
  const SmallRun& run = radiosity_run();
  const NcFile nc(run.dir / "out" / "brf.nc");
  EXPECT_EQ(nc.doubles("plane"), std::vector<double>(5, 180.0));  // the principal plane: the sun's azimuth
  EXPECT_EQ(nc.text("plane", "units"), "degree");
  EXPECT_EQ(nc.doubles("sun_zenith"), std::vector<double>{30});
  EXPECT_EQ(nc.doubles("sun_azimuth"), std::vector<double>{180});
  EXPECT_EQ(nc.text("sun_zenith", "standard_name"), "solar_zenith_angle");
  EXPECT_EQ(nc.doubles("diffuse_fraction"), std::vector<double>{0});
  // Bands seen at their centres: no width, one sample of 1 at the centre.
  for (double w : nc.doubles("width")) EXPECT_TRUE(std::isnan(w));
  EXPECT_EQ(nc.dimension("response_sample"), 1u);
  EXPECT_EQ(nc.doubles("response_wavelength"), (std::vector<double>{671, 867}));
  EXPECT_EQ(nc.doubles("response"), (std::vector<double>{1, 1}));
  // fractions.csv: vza_deg,vaa_deg,sunlit_leaf,shaded_leaf,sunlit_soil,shaded_soil,other
  const auto rows = csv_rows(run.dir / "out" / "fractions.csv");
  ASSERT_EQ(rows.size(), 5u);
  const char* const seen[] = {"seen_sunlit_leaf", "seen_shaded_leaf", "seen_sunlit_soil", "seen_shaded_soil", "seen_other"};
  for (std::size_t c = 0; c < 5; ++c) {
    const std::vector<double> v = nc.doubles(seen[c]);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(std::stod(rows[i][2 + c]), v[i], 5e-7) << seen[c] << " " << i;
  }
}

TEST(BrfNetcdf, GaussianBandsKeepTheirWidthAndResponseAndListedViewsHaveNoPlane) {
  std::string text = test::replace_once(test::small_canopy_yaml, "  - {name: red, nm: 671}\n  - {name: nir, nm: 867}\n",
                                        "  - {name: red, nm: 671, width_nm: 30}\n  - {name: nir, nm: 867}\n");
  text = test::replace_once(text, "sensor: {zenith: {from: -60, to: 60, step: 30}, rays: 256}",
                            "sensor: {views: [{zenith: 20, azimuth: 45}, {zenith: 40, azimuth: 300}], rays: 256}");
  const fs::path dir = test::fresh_temp_dir("netcdf_views");
  run_experiment(parse_experiment(text, "x.yaml"), {dir / "out", false});
  const NcFile nc(dir / "out" / "brf.nc");
  EXPECT_FALSE(nc.has_variable("plane"));
  EXPECT_EQ(nc.text("vza", "long_name"), "view zenith angle (the sensor's azimuth is vaa)");
  EXPECT_EQ(nc.text("brf", "coordinates"), "band wavelength vza vaa");
  const std::vector<double> width = nc.doubles("width");
  EXPECT_EQ(width[0], 30);
  EXPECT_TRUE(std::isnan(width[1]));
  const std::size_t n = nc.dimension("response_sample");
  EXPECT_EQ(n, 121u);  // the Gaussian's table
  const std::vector<double> nm = nc.doubles("response_wavelength"), r = nc.doubles("response");
  EXPECT_NEAR(nm[60], 671, 1e-9);
  EXPECT_NEAR(r[60], 1, 1e-12);
  EXPECT_EQ(nm[n], 867);  // the centre band: one sample, the rest NaN
  EXPECT_TRUE(std::isnan(nm[n + 1]));
  fs::remove_all(dir);
}
