// Look-up tables: zipped keys, every combination checked before any work, lut.nc against the tables cell by
// cell through netCDF's C API, and a sweep resumed from its folder's record ending with the same bytes.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sylva/core/error.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/output/lut_netcdf.hpp>
#include <sylva/experiment/run/run.hpp>
#include <sylva/experiment/run/sweep.hpp>
#include <sylva/sensors/brf.hpp>

#include "support/experiments.hpp"
#include "support/nc_file.hpp"

using namespace sylva;
using sylva::test::NcFile;
namespace fs = std::filesystem;

namespace {

using test::replace_once;
const std::string small = test::small_canopy_yaml;

std::string text_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The cells of a CSV row, split at commas (the tables here hold no quoted cells).
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

std::vector<std::vector<std::string>> rows_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string l; std::getline(in, l);) rows.push_back(cells_of(l));
  return rows;
}

const std::string lai_by_zipped_sun =
    small + "sweep:\n  scene.random_leaves.lai: [0.5, 1.0]\n  zip:\n    sun.zenith: [20, 40]\n    sun.azimuth: [150, 170]\n";

}  // namespace

TEST(SweepPlan, ZippedKeysVaryTogetherAndEachCombinationIsItsOwnRun) {
  const ExperimentSpec spec = ExperimentSpec::parse(lai_by_zipped_sun, "x.yaml");
  const SweepPlan plan = SweepPlan::read(spec);
  ASSERT_EQ(plan.dimensions().size(), 2u);
  EXPECT_EQ(plan.dimensions()[1].name, "zip");
  EXPECT_EQ(plan.combinations(), 4u);
  EXPECT_EQ(plan.values(3), (std::vector<std::string>{"1.0", "40", "170"}));
  EXPECT_EQ(plan.describe(1), "scene.random_leaves.lai=0.5, sun.zenith=40, sun.azimuth=170");
  SweepResult counts;
  const std::vector<SweepRun> runs = solve_sweep(spec, &counts);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(counts.scenes_built, 2u);  // one a LAI; the sun's pairs reuse it
  EXPECT_EQ(counts.solvers_made, 1u);
  const std::string alone_text = replace_once(replace_once(small, "lai: 1.0", "lai: 1.0"), "zenith: 30, azimuth: 180", "zenith: 40, azimuth: 170");
  const RunResult alone = solve_experiment(parse_experiment(alone_text, "x.yaml"));
  const SolverRun& a = alone.primary();
  const SolverRun& b = runs[3].result.primary();
  ASSERT_EQ(a.brf.size(), b.brf.size());
  for (std::size_t v = 0; v < a.brf.size(); ++v) {
    EXPECT_EQ(a.brf[v].view.vaa_deg, b.brf[v].view.vaa_deg);
    for (std::size_t band = 0; band < 2; ++band) EXPECT_EQ(a.brf[v].bands[band].brf, b.brf[v].bands[band].brf) << v;
  }
  EXPECT_EQ(a.solution.energy.absorbed, b.solution.energy.absorbed);
}

TEST(SweepPlan, BadEntriesAndBadValuesAreNamedAtTheirLineBeforeAnyWork) {
  const fs::path dir = test::fresh_temp_dir("lut_bad");
  const fs::path file = dir / "s.yaml";
  const auto error = [&](const std::string& sweep) {
    std::ofstream(file) << small + "sweep:\n" + sweep;
    return test::error_of([&] { run_sweep(file, {dir / "out", false}); });
  };
  const std::string f = file.string();
  EXPECT_EQ(error("  zip:\n    sun.zenith: [20, 40]\n    sun.azimuth: [150]\n"),
            f + ":18:18: sweep.zip.sun.azimuth: has 1 values and sun.zenith has 2: the keys of zip vary together and "
                "need as many values each");
  EXPECT_EQ(error("  zip_dates:\n    sun.zenith: [20, 40]\n"),
            f + ":17:5: sweep.zip_dates: a zipped group varies two or more keys together");
  EXPECT_EQ(error("  sun.zenith: [20]\n  zip:\n    sun.zenith: [20, 40]\n    sun.azimuth: [150, 170]\n"),
            f + ":18:5: sweep: sun.zenith is swept twice");
  // A value out of range in one combination: its line and column in the sweep section, and which it is.
  EXPECT_EQ(error("  sun.zenith: [20, 95]\n"),
            f + ":16:20: sun.zenith: 95 is outside [0, 89] (sweep combination 2 of 2: sun.zenith=95)");
  EXPECT_EQ(error("  materials.leaf.reflectance: [\"[0.07, 0.51]\", \"[0.07, 1.3]\"]\n"),
            f + ":16:48: materials.leaf.reflectance[1] = 1.3 (nir (867 nm)) is outside [0, 1] (sweep combination 2 of "
                "2: materials.leaf.reflectance=[0.07, 1.3])");
  // One the scene reads: found after the first scene is built, before anything is solved or written.
  EXPECT_EQ(error("  scene.random_leaves.lai: [1, -2]\n"),
            f + ":16:32: scene.random_leaves.lai: -2 is outside [0, 100] (sweep combination 2 of 2: "
                "scene.random_leaves.lai=-2)");
  EXPECT_EQ(error("  sun.zenit: [20, 40]\n"),
            f + ":16:3: unknown key 'sun.zenit' in sun (did you mean 'zenith'? known keys: zenith, azimuth, irradiance) "
                "(sweep combination 1 of 2: sun.zenit=20)");
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// lut.nc read through netCDF's C API holds brf.csv's and energy.csv's numbers cell by cell (the tables print
// 6 and 7 decimals), with a coordinate per swept key and the zipped keys over their group's dimension.
TEST(Lut, TheCubeHoldsTheTablesCellByCell) {
  const fs::path dir = test::fresh_temp_dir("lut_cube");
  std::ofstream(dir / "s.yaml") << lai_by_zipped_sun;
  const SweepResult r = run_sweep(dir / "s.yaml", {dir / "out", false});
  ASSERT_TRUE(fs::exists(dir / "out" / "lut.nc"));
  const NcFile nc(dir / "out" / "lut.nc");
  EXPECT_EQ(nc.dimensions_of("brf"), (std::vector<std::string>{"scene_random_leaves_lai", "zip", "band", "view"}));
  EXPECT_EQ(nc.dimensions_of("absorbed"), (std::vector<std::string>{"scene_random_leaves_lai", "zip", "component", "band"}));
  EXPECT_EQ(nc.dimensions_of("sun_azimuth"), std::vector<std::string>{"zip"});
  EXPECT_EQ(nc.dimensions_of("vaa"), (std::vector<std::string>{"scene_random_leaves_lai", "zip", "view"}));  // follows the sun
  EXPECT_EQ(nc.doubles("scene_random_leaves_lai"), (std::vector<double>{0.5, 1.0}));
  EXPECT_EQ(nc.doubles("sun_azimuth"), (std::vector<double>{150, 170}));
  EXPECT_EQ(nc.text("sun_zenith", "units"), "degree");
  EXPECT_EQ(nc.text("scene_random_leaves_lai", "units"), "m2 m-2");
  EXPECT_EQ(nc.text("scene_random_leaves_lai", "sweep_key"), "scene.random_leaves.lai");
  EXPECT_EQ(nc.strings("band"), (std::vector<std::string>{"red", "nir"}));
  const std::size_t views = nc.dimension("view");
  ASSERT_EQ(views, 5u);
  const std::vector<double> brf = nc.doubles("brf"), err = nc.doubles("stderr"), vza = nc.doubles("vza");
  // brf.csv: lai,zenith,azimuth,band,wavelength,vza,vaa,brf,stderr,... in combination, band, view order.
  const auto table = rows_of(dir / "out" / "brf.csv");
  ASSERT_EQ(table.size(), 1 + 4 * 2 * views);
  for (std::size_t k = 1; k < table.size(); ++k) {
    const std::size_t i = k - 1, view = i % views, combination = i / (2 * views);
    EXPECT_NEAR(std::stod(table[k][5]), vza[combination * views + view], 1e-9) << k;
    EXPECT_NEAR(std::stod(table[k][7]), brf[i], 5e-7) << k;
    EXPECT_NEAR(std::stod(table[k][8]), err[i], 5e-7) << k;
  }
  // energy.csv: ...,albedo,absorbed_leaf,absorbed_soil,...; the canopy's and the ground's share from them.
  const std::vector<double> albedo = nc.doubles("albedo"), absorbed = nc.doubles("absorbed"),
                            canopy = nc.doubles("absorbed_canopy"), ground = nc.doubles("transmitted");
  const auto energy = rows_of(dir / "out" / "energy.csv");
  ASSERT_EQ(energy.size(), 1u + 4 * 2);
  ASSERT_EQ(energy[0][7], "albedo");
  for (std::size_t k = 1; k < energy.size(); ++k) {
    const std::size_t i = k - 1, c = i / 2, band = i % 2;
    EXPECT_NEAR(std::stod(energy[k][7]), albedo[i], 5e-8);
    EXPECT_NEAR(std::stod(energy[k][8]), absorbed[c * 4 + band], 5e-8);      // leaf
    EXPECT_NEAR(std::stod(energy[k][9]), absorbed[c * 4 + 2 + band], 5e-8);  // soil
    EXPECT_DOUBLE_EQ(canopy[i], absorbed[c * 4 + band]);
    EXPECT_DOUBLE_EQ(ground[i], absorbed[c * 4 + 2 + band] / (1 - (band ? 0.56 : 0.19)));
  }
  EXPECT_EQ(nc.doubles("seed"), std::vector<double>(4, 3.0));
  for (double s : nc.doubles("seconds")) EXPECT_GT(s, 0);
  EXPECT_EQ(r.files.size(), 4u);
  fs::remove_all(dir);
}

// A sweep stopped after some of its combinations (their records kept, the tables never written), resumed,
// ends with the tables of an uninterrupted run byte for byte, and lut.nc's numbers but the wall times.
TEST(Resume, AStoppedSweepEndsWithTheSameBytes) {
  const fs::path dir = test::fresh_temp_dir("lut_resume");
  std::ofstream(dir / "s.yaml") << lai_by_zipped_sun;
  run_sweep(dir / "s.yaml", {dir / "whole", false});
  run_sweep(dir / "s.yaml", {dir / "stopped", false});
  for (const char* f : {"brf.csv", "energy.csv", "lut.nc", "run.json", "combinations/000002.json", "combinations/000004.json"})
    fs::remove(dir / "stopped" / f);
  RunOptions resume{dir / "stopped", false};
  resume.resume = true;
  const SweepResult r = run_sweep(dir / "s.yaml", resume);
  EXPECT_EQ(r.resumed, 2u);
  EXPECT_EQ(r.scenes_built, 2u);  // each LAI's scene once more: combination 2 and 4 are one of each
  for (const char* f : {"brf.csv", "energy.csv"}) EXPECT_EQ(text_of(dir / "whole" / f), text_of(dir / "stopped" / f)) << f;
  const NcFile a(dir / "whole" / "lut.nc"), b(dir / "stopped" / "lut.nc");
  for (const char* v : {"brf", "stderr", "multiple", "albedo", "absorbed", "transmitted", "vaa", "sun_zenith", "seed"})
    EXPECT_EQ(a.doubles(v), b.doubles(v)) << v;
  // Resuming a finished sweep runs nothing and writes the same tables again.
  const SweepResult again = run_sweep(dir / "s.yaml", resume);
  EXPECT_EQ(again.resumed, 4u);
  EXPECT_EQ(again.scenes_built, 0u);
  EXPECT_EQ(text_of(dir / "whole" / "brf.csv"), text_of(dir / "stopped" / "brf.csv"));
  fs::remove_all(dir);
}

TEST(Resume, AChangedExperimentOrAFolderWithoutARecordIsRefused) {
  const fs::path dir = test::fresh_temp_dir("lut_changed");
  const fs::path file = dir / "s.yaml";
  std::ofstream(file) << lai_by_zipped_sun;
  run_sweep(file, {dir / "out", false});
  RunOptions resume{dir / "out", false};
  resume.resume = true;
  std::ofstream(file) << replace_once(replace_once(lai_by_zipped_sun, "rays: 256", "rays: 512"), "[0.5, 1.0]", "[0.5, 2.0]");
  EXPECT_EQ(test::error_of([&] { run_sweep(file, resume); }),
            "--resume: " + file.string() + " is not the experiment the sweep in '" + (dir / "out").string() +
                "' was started with: sensor.rays: 256 -> 512; sweep.scene.random_leaves.lai[1]: 1.0 -> 2.0; run without "
                "--resume (with --force) to start again");
  // Comments and layout are not the experiment: the same tree resumes.
  std::ofstream(file) << "# a comment\n" + lai_by_zipped_sun;
  EXPECT_EQ(run_sweep(file, resume).resumed, 4u);
  // A folder of a sweep not started, and a folder that holds something else, say so.
  EXPECT_EQ(test::error_of([&] { run_sweep(file, {dir / "other", false, std::nullopt, true}); }),
            "--resume: '" + (dir / "other").string() + "' is not a folder a sweep was started in");
  fs::create_directories(dir / "single");
  EXPECT_EQ(test::error_of([&] { run_sweep(file, {dir / "single", false, std::nullopt, true}); }),
            "--resume: '" + (dir / "single").string() + "' holds no record of a sweep (" +
                (dir / "single" / "combinations" / "sweep.json").string() +
                " is missing); run without --resume to start one");
  // Without --resume, a sweep's folder is not written over, and the message says how to continue it.
  EXPECT_EQ(test::error_of([&] { run_sweep(file, {dir / "out", false}); }),
            "output folder '" + (dir / "out").string() +
                "' exists and is not empty; use --force to write into it, or --resume to continue its sweep");
  fs::remove_all(dir);
}

TEST(Lut, NamesAreNetcdfNames) {
  EXPECT_EQ(lut_name("scene.plants[0].lai"), "scene_plants_0_lai");
  EXPECT_EQ(lut_name("sun.zenith"), "sun_zenith");
  EXPECT_EQ(lut_name("seed"), "sweep_seed");
  EXPECT_EQ(lut_name("materials.leaf-1.spectrum"), "materials_leaf_1_spectrum");
}

// The sensor's kept rays played back give the bits of tracing them again: under other optics (nothing
// traced), under another sun (the shadow rays traced again), and after a change of what the rays meet
// (another transmittance of zero: recorded anew).
TEST(SensorPaths, PlayedBackRaysGiveTheBitsOfTracingThemAgain) {
  const Experiment x = parse_experiment(small, "x.yaml");
  const auto solve = [&](const RadiativeScene& scene) {
    Experiment y = parse_experiment(small, "x.yaml");
    return make_solvers(y).front()->solve(scene, x.views);
  };
  const auto same = [](const std::vector<BrfView>& a, const std::vector<BrfView>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t v = 0; v < a.size(); ++v)
      for (std::size_t band = 0; band < a[v].bands.size(); ++band)
        if (a[v].bands[band].brf != b[v].bands[band].brf || a[v].bands[band].standard_error != b[v].bands[band].standard_error ||
            a[v].bands[band].single_canopy != b[v].bands[band].single_canopy)
          return false;
    return true;
  };
  BrfSensorPaths paths;
  const RadiativeSolution s0 = solve(x.world);
  const std::vector<BrfView> first = compute_brf(x.world, s0, x.views, x.sensor, {}, &paths);
  EXPECT_TRUE(same(first, compute_brf(x.world, s0, x.views, x.sensor)));
  EXPECT_EQ(paths.replays(), 0u);
  EXPECT_GT(paths.bytes(), 0u);
  // Other optics, the same sun: played back whole.
  OpticalTable brighter(x.bands);
  brighter.add(ComponentOptics::two_sided("leaf", {0.09, 0.45}, {0.05, 0.40}));
  brighter.add(ComponentOptics::ground("soil", {0.25, 0.6}));
  Illumination light = x.world.light();
  const RadiativeScene optics = x.world.with_sources(brighter, light);
  const RadiativeSolution s1 = solve(optics);
  EXPECT_TRUE(same(compute_brf(optics, s1, x.views, x.sensor, {}, &paths), compute_brf(optics, s1, x.views, x.sensor)));
  EXPECT_EQ(paths.replays(), 1u);
  // Another sun: the shadow rays traced again.
  light.sun_zenith_deg = 50;
  light.sun_azimuth_deg = 150;
  const RadiativeScene sun = x.world.with_sources(brighter, light);
  const RadiativeSolution s2 = solve(sun);
  EXPECT_TRUE(same(compute_brf(sun, s2, x.views, x.sensor, {}, &paths), compute_brf(sun, s2, x.views, x.sensor)));
  EXPECT_EQ(paths.replays(), 2u);
  // Opaque leaves: the rays choose otherwise (no gather behind the leaf), so they are recorded anew.
  OpticalTable opaque(x.bands);
  opaque.add(ComponentOptics::opaque("leaf", {0.09, 0.45}));
  opaque.add(ComponentOptics::ground("soil", {0.25, 0.6}));
  const RadiativeScene dark = x.world.with_sources(opaque, light);
  const RadiativeSolution s3 = solve(dark);
  EXPECT_TRUE(same(compute_brf(dark, s3, x.views, x.sensor, {}, &paths), compute_brf(dark, s3, x.views, x.sensor)));
  EXPECT_EQ(paths.replays(), 2u);
  // Too little room: nothing kept, every call traced.
  BrfSensorPaths none(1000);
  compute_brf(x.world, s0, x.views, x.sensor, {}, &none);
  compute_brf(x.world, s0, x.views, x.sensor, {}, &none);
  EXPECT_EQ(none.replays(), 0u);
  EXPECT_EQ(none.bytes(), 0u);
}
