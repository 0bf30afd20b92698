#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <sylva/core/error.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/output/writers.hpp>
#include <sylva/experiment/run/run.hpp>
#include <sylva/experiment/run/sweep.hpp>

#include <fmt/format.h>

#include "support/experiments.hpp"

using namespace sylva;

namespace {
using test::replace_once;
const char* const base = test::small_canopy_yaml;
std::string error_of(const std::string& text) { return test::experiment_error(text); }
}  // namespace

TEST(Experiment, ParsesTheSketchOfTheDocs) {
  const Experiment x = parse_experiment(base, "x.yaml");
  EXPECT_EQ(x.seed, 3u);
  EXPECT_EQ(x.bands.size(), 2u);
  EXPECT_TRUE(x.world.optics().find("soil")->one_sided);  // the ground's material is one-sided
  EXPECT_FALSE(x.world.optics().find("leaf")->one_sided);
  EXPECT_EQ(x.views.size(), 5u);
  EXPECT_EQ(x.views[0].vaa_deg, 0.0);  // forward: opposite the sun's azimuth
  EXPECT_EQ(x.views[4].vaa_deg, 180.0);
  EXPECT_EQ(x.radiosity.form_factors.rays_per_side, 16);
  EXPECT_EQ(x.radiosity.form_factors.seed, 3u);
}

TEST(Experiment, BadInputNamesFileLineKeyAndValue) {
  EXPECT_EQ(error_of(replace_once(base, "sun: {zenith: 30", "sun: {zenit: 30")),
            "x.yaml:12:7: unknown key 'sun.zenit' in sun (did you mean 'zenith'? known keys: zenith, azimuth, irradiance)");
  EXPECT_EQ(error_of(replace_once(base, "[0.07, 0.51], trans", "[0.07, 1.3], trans")),
            "x.yaml:6:23: materials.leaf.reflectance[1] = 1.3 (nir (867 nm)) is outside [0, 1]");
  EXPECT_EQ(error_of(replace_once(base, "transmittance: [0.03, 0.43]", "transmittance: [0.03, 0.53]")),
            "x.yaml:6:9: materials.leaf: component 'leaf', band nir (867 nm): front reflectance 0.51 + transmittance 0.53 = "
            "1.04 is above 1");
  EXPECT_EQ(error_of(replace_once(base, "soil: {reflectance: [0.19, 0.56]}", "soil: {reflectance: [0.19]}")),
            "x.yaml:7:23: materials.soil.reflectance: has 1 values for 2 bands (red, nir)");
  EXPECT_EQ(error_of(replace_once(base, "zenith: 30", "zenith: 95")), "x.yaml:12:15: sun.zenith: 95 is outside [0, 89]");
  EXPECT_EQ(error_of(replace_once(base, "to: 60", "to: 90")), "x.yaml:14:34: sensor.zenith.to: 90 is outside [-89.9, 89.9]");
  EXPECT_EQ(error_of(replace_once(base, "  soil: {reflectance: [0.19, 0.56]}\n", "")),
            "x.yaml:6:3: materials: no entry for the scene's component 'soil'; defined: leaf");
  EXPECT_EQ(error_of(replace_once(base, "{name: nir, nm: 867}", "{name: red, nm: 867}")),
            "x.yaml:3:3: band 1: the name 'red' is used twice");
  EXPECT_EQ(error_of(replace_once(base, "{reflectance: [0.19, 0.56]}", "{kind: glass, reflectance: [0.19, 0.56]}")),
            "x.yaml:7:16: materials.soil.kind: 'glass' is not one of leaf, opaque, ground");
  EXPECT_EQ(error_of(replace_once(base, "seed: 3", "seed: three")), "x.yaml:1:7: seed: expected a whole number, found 'three'");
  // Keys that only another kind of material reads.
  EXPECT_EQ(error_of(replace_once(base, "soil: {reflectance: [0.19, 0.56]}",
                             "soil: {kind: opaque, reflectance: [0.19, 0.56], back_transmittance: [0.1, 0.1]}")),
            "x.yaml:7:71: materials.soil.back_transmittance: a opaque material transmits nothing; use kind: leaf");
  EXPECT_EQ(error_of(replace_once(base, "soil: {reflectance: [0.19, 0.56]}",
                             "soil: {reflectance: [0.19, 0.56], back_reflectance: [0.1, 0.1]}")),
            "x.yaml:7:55: materials.soil.back_reflectance: a ground material is one-sided (its back is black); use kind: "
            "opaque for two sides");
}

TEST(Experiment, EveryUnknownKeyIsReportedAtOnce) {
  std::string text = replace_once(base, "sun: {zenith: 30", "sun: {zenit: 30");
  text = replace_once(text, "rays: 256}", "rays: 256, ray: 3}");
  text = replace_once(text, "ground: {facet: 0.25}", "ground: {facet: 0.25, fcet: 1}");
  text = replace_once(text, "seed: 3", "seed: 3\nsed: 4");
  EXPECT_EQ(error_of(text),
            "x.yaml:2:1: unknown key 'sed' in the file (did you mean 'seed'? known keys: sweep, seed, bands, sun, sky, "
            "radiosity, solver, photon, sensor, images, outputs, scene, materials)\n"
            "x.yaml:13:7: unknown key 'sun.zenit' in sun (did you mean 'zenith'? known keys: zenith, azimuth, irradiance)\n"
            "x.yaml:15:60: unknown key 'sensor.ray' in sensor (did you mean 'rays'? known keys: type, fov, distance, rays, "
            "batches, final_gather, hemisphere, views, plane, zenith)");
  // The settings are checked before the scene is built, the scene's own keys after.
  EXPECT_EQ(error_of(replace_once(base, "ground: {facet: 0.25}", "ground: {facet: 0.25, fcet: 1}")),
            "x.yaml:11:25: unknown key 'scene.ground.fcet' in scene.ground (did you mean 'facet'? known keys: facet, z, "
            "component)");
}

TEST(Experiment, RunWritesEveryOutputAndRefusesToOverwrite) {
  namespace fs = std::filesystem;
  const fs::path out = test::fresh_temp_dir("run") / "out";
  const Experiment x = parse_experiment(base, "x.yaml");
  const RunResult r = run_experiment(x, {out, false});
  for (const char* f : {"brf.csv", "brf.nc", "fractions.csv", "energy.csv", "patches.csv", "scene.ply", "brf.png", "brf.svg", "run.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream in(out / "brf.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple");
  int rows = 0;
  for (std::string l; std::getline(in, l);) ++rows;
  EXPECT_EQ(rows, 2 * 5);
  try {
    run_experiment(x, {out, false});
    FAIL() << "overwrote a run";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exists and is not empty; use --force"), std::string::npos);
  }
  // Same file and seed: the same numbers.
  const RunResult again = run_experiment(x, {out, true});
  for (std::size_t v = 0; v < r.primary().brf.size(); ++v) EXPECT_EQ(r.primary().brf[v].bands[1].brf, again.primary().brf[v].bands[1].brf);
  fs::remove_all(out.parent_path());
}

TEST(Sweep, RunsEveryCombinationAndReusesTheScene) {
  namespace fs = std::filesystem;
  const fs::path dir = test::fresh_temp_dir("sweep");
  const std::string text = std::string(base) + "sweep:\n  scene.random_leaves.lai: [0.5, 1.0]\n  sun.zenith: [20, 30, 60]\n";
  std::ofstream(dir / "s.yaml") << text;
  const auto axes = read_sweep(dir / "s.yaml");
  ASSERT_EQ(axes.size(), 2u);
  const SweepResult r = run_sweep(dir / "s.yaml", {dir / "out", false});
  EXPECT_EQ(r.runs, 6u);
  EXPECT_EQ(r.scenes_built, 2u);
  // The run at lai 1.0, sun zenith 30 equals the plain run of the base file (same seed), though its
  // form factors were reused from the run at zenith 20.
  const RunResult single = run_experiment(parse_experiment(base, "x.yaml"), {dir / "single", false});
  std::ifstream in(dir / "out" / "brf.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("scene.random_leaves.lai,sun.zenith,band,", 0), 0u);
  int matched = 0;
  for (; std::getline(in, line);) {
    if (line.rfind("1.0,30,nir,867,-60,", 0) != 0) continue;
    EXPECT_NE(line.find(fmt::format(",{:.6f},", single.primary().brf[0].bands[1].brf)), std::string::npos) << line;
    ++matched;
  }
  EXPECT_EQ(matched, 1);
  std::ofstream(dir / "bad.yaml") << std::string(base) + "sweep:\n  sun.zenith: {from: 50, to: 10, step: 5}\n";
  try {
    read_sweep(dir / "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":16:15: sweep.sun.zenith: range from 50 to 10 by 5 is empty"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

namespace {

std::string with_sensor(const std::string& sensor) {
  std::string text = base;
  const std::size_t a = text.find("sensor:");
  const std::size_t b = text.find('\n', a);
  return text.substr(0, a) + "sensor: " + sensor + text.substr(b);
}

}  // namespace

TEST(Experiment, ViewZenithsAsAListOrOneAndSeveralPlanes) {
  // The sun's azimuth is 180: the principal plane at 180, the cross plane at 270.
  const Experiment x = parse_experiment(with_sensor("{plane: [principal, cross, 30], zenith: [0, 20, -40], rays: 256}"), "x.yaml");
  ASSERT_EQ(x.views.size(), 9u);
  EXPECT_EQ(x.view_layout, ViewLayout::plane);
  const double expect[9][2] = {{0, 180}, {20, 180}, {-40, 0}, {0, 270}, {20, 270}, {-40, 90}, {0, 30}, {20, 30}, {-40, 210}};
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(x.views[i].vza_deg, expect[i][0]) << i;
    EXPECT_EQ(x.views[i].vaa_deg, expect[i][1]) << i;
    const double planes[3] = {180, 270, 30};
    EXPECT_NEAR(plane_of(x.views[i]), planes[i / 3], 1e-12) << i;
  }
  const Experiment one = parse_experiment(with_sensor("{zenith: 35, rays: 256}"), "x.yaml");
  ASSERT_EQ(one.views.size(), 1u);
  EXPECT_EQ(one.views[0].vza_deg, 35);
}

TEST(Experiment, AnExplicitListOfViews) {
  const Experiment x = parse_experiment(with_sensor("{views: [{zenith: 10, azimuth: 45}, {zenith: 0, azimuth: 0}], rays: 256}"), "x.yaml");
  ASSERT_EQ(x.views.size(), 2u);
  EXPECT_EQ(x.view_layout, ViewLayout::list);
  EXPECT_EQ(x.views[0].vza_deg, 10);
  EXPECT_EQ(x.views[0].vaa_deg, 45);
  // No plane or grid to plot them on: brf.csv holds them, and no plot is planned.
  const std::vector<std::string> files = planned_outputs(x);
  EXPECT_EQ(std::count(files.begin(), files.end(), "brf.png"), 0);
  EXPECT_EQ(std::count(files.begin(), files.end(), "brf.csv"), 1);
}

TEST(Experiment, BadViewsNameTheirValue) {
  EXPECT_EQ(error_of(with_sensor("{zenith: [0, 95], rays: 256}")),
            "x.yaml:14:18: sensor.zenith: view zenith 95 degrees reaches the horizon (|vza| must be below 90)");
  EXPECT_EQ(error_of(with_sensor("{zenith: [], rays: 256}")), "x.yaml:14:18: sensor.zenith: an empty list of view zeniths");
  EXPECT_EQ(error_of(with_sensor("{zenith: [0, x], rays: 256}")), "x.yaml:14:22: sensor.zenith[1]: expected a number, found 'x'");
  EXPECT_EQ(error_of(with_sensor("{plane: [principal, diagonal], rays: 256}")),
            "x.yaml:14:17: sensor.plane: [1]: 'diagonal' is not principal, cross, or an azimuth in degrees");
  EXPECT_EQ(error_of(with_sensor("{plane: [180, principal], rays: 256}")),
            "x.yaml:14:17: sensor.plane: [1]: the plane of azimuth 180 is listed twice");
  EXPECT_EQ(error_of(with_sensor("{plane: [0, 400], rays: 256}")), "x.yaml:14:17: sensor.plane: [1]: azimuth 400 is outside [0, 360)");
  EXPECT_EQ(error_of(with_sensor("{views: [{zenith: 10, azimuth: 45}], plane: cross, rays: 256}")),
            "x.yaml:14:53: sensor.plane: sensor.views lists its views itself: leave out sensor.plane and sensor.zenith");
  EXPECT_EQ(error_of(with_sensor("{views: [{zenith: 10}], rays: 256}")), "x.yaml:14:18: sensor.views[0].azimuth is missing");
  EXPECT_EQ(error_of(with_sensor("{views: [{zenith: 95, azimuth: 0}], rays: 256}")),
            "x.yaml:14:27: sensor.views[0].zenith: 95 is outside [0, 89.9]");
  EXPECT_EQ(error_of(with_sensor("{views: [], rays: 256}")), "x.yaml:14:17: sensor.views: an empty list of views");
}

namespace {

// An experiment over a 2 m x 2 m soil mesh (two triangles, counter-clockwise from above unless `faces`
// says otherwise) with `obj_header` at the top of the OBJ file.
struct MeshTile {
  std::filesystem::path dir = test::fresh_temp_dir("mesh_tile");
  MeshTile(const std::string& obj_header, const std::string& faces = "usemtl soil\nf 1 2 3\nf 1 3 4\n") {
    std::ofstream(dir / "soil.obj") << obj_header << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n" << faces;
  }
  std::filesystem::path write(const std::string& scene) const {
    std::ofstream(dir / "x.yaml") << "bands: [{name: nir, nm: 867}]\nmaterials:\n  soil: {kind: ground, reflectance: [0.5]}\n"
                                     "scene:\n" << scene << "sun: {zenith: 30}\nsensor: {zenith: 0, rays: 64}\n";
    return dir / "x.yaml";
  }
  ~MeshTile() { std::filesystem::remove_all(dir); }
};

bool has_line(const Experiment& x, const std::string& part) {
  for (const std::string& l : x.scene_report.lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(Experiment, TheTileComesFromTheMeshsOwnLineWhenNotGiven) {
  const MeshTile m("# sylva-tile -1 1 -1 1\n");
  const Experiment x = load_experiment(m.write("  mesh: {file: soil.obj}\n"));
  EXPECT_EQ(x.world.geometry().tile().x0, -1);
  EXPECT_EQ(x.world.geometry().tile().x1, 1);
  EXPECT_FALSE(has_line(x, "warning"));
}

TEST(Experiment, AMeshThatDoesNotMatchTheTileIsNamed) {
  const MeshTile m("");
  const Experiment x = load_experiment(m.write("  tile: [3, 3]\n  mesh: {file: soil.obj}\n"));
  EXPECT_TRUE(has_line(x, "warning: mesh soil.obj spans x [-1, 1], y [-1, 1] m, the tile x [-1.5, 1.5], y [-1.5, 1.5] m"));
  const Experiment same = load_experiment(m.write("  tile: [2, 2]\n  mesh: {file: soil.obj}\n"));
  EXPECT_FALSE(has_line(same, "warning"));
}

TEST(Experiment, MeshFileErrorsNameTheExperimentsKey) {
  const MeshTile m("");
  const auto file = m.write("  mesh: {file: soil.obj}\n");
  const std::string e = test::error_of([&] { load_experiment(file); });
  EXPECT_NE(e.find("x.yaml:5:3: scene.tile: is missing, and the mesh has no '# sylva-tile x0 x1 y0 y1' line to take it from"),
            std::string::npos) << e;
  // A file that is not a name (found by fuzzing: it used to escape as a YAML exception).
  const std::string not_a_name = test::error_of([&] { load_experiment(m.write("  mesh: {file: {a: 1}}\n")); });
  EXPECT_NE(not_a_name.find("x.yaml:5:16: scene.mesh.file: expected a text value, found a mapping"), std::string::npos) << not_a_name;
  const std::string missing = test::error_of([&] { load_experiment(m.write("  tile: [2, 2]\n  mesh: {file: none.obj}\n")); });
  EXPECT_NE(missing.find("x.yaml:6:16: scene.mesh.file: cannot open '"), std::string::npos) << missing;
  EXPECT_NE(missing.find("none.obj': No such file or directory"), std::string::npos) << missing;
}

TEST(Experiment, OutputsChooseTheFilesOfARun) {
  namespace fs = std::filesystem;
  const fs::path out = test::fresh_temp_dir("outputs") / "out";
  const Experiment x = parse_experiment(std::string(base) + "outputs: [brf.csv, plots]\n", "x.yaml");
  EXPECT_EQ(planned_outputs(x), (std::vector<std::string>{"brf.csv", "brf.png", "brf.svg", "run.json"}));
  const RunResult r = run_experiment(x, {out, false});
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(out)) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"brf.csv", "brf.png", "brf.svg", "run.json"}));
  EXPECT_EQ(r.files.size(), 4u);
  EXPECT_TRUE(r.skipped.empty());
  const Experiment one = parse_experiment(std::string(base) + "outputs: energy.csv\n", "x.yaml");
  EXPECT_EQ(planned_outputs(one), (std::vector<std::string>{"energy.csv", "run.json"}));
  fs::remove_all(out.parent_path());
}

TEST(Experiment, BadOutputsAreNamed) {
  EXPECT_EQ(error_of(std::string(base) + "outputs: [brf.csv, scene.obj]\n"),
            "x.yaml:15:10: outputs[1] = 'scene.obj' is not an output (names: brf.csv, brf.nc, fractions.csv, energy.csv, "
            "patches.csv, scene.ply, compare.csv, plots, images, default, all)");
  EXPECT_EQ(error_of(std::string(base) + "outputs: {brf.csv: true}\n"),
            "x.yaml:15:10: outputs: expected a name or a list of names (brf.csv, plots, ...)");
  EXPECT_EQ(error_of(std::string(base) + "outputs: [[brf.csv]]\n"), "x.yaml:15:10: outputs: [0] is not a name (a file such as brf.csv, or plots)");
  EXPECT_EQ(error_of(std::string(base) + "outputs: []\n").substr(0, 34), "x.yaml:15:10: outputs: the list is");
}

TEST(Experiment, GroundFacesFacingDownAreTurnedUpAndSeenAsSoil) {
  namespace fs = std::filesystem;
  const MeshTile m("# sylva-tile -1 1 -1 1\n", "usemtl soil\nf 1 3 2\nf 1 4 3\n");  // clockwise from above
  const Experiment x = load_experiment(m.write("  mesh: {file: soil.obj}\n"));
  EXPECT_TRUE(has_line(x, "soil: 2 ground faces facing down turned up (a ground material is lit and seen from its front only)"));
  for (const Patch& p : x.world.geometry().patches()) EXPECT_NEAR(p.normal.z, 1.0, 1e-12);
  // A flat Lambertian soil's BRF is its reflectance, all of it single scattering by the soil.
  const RunResult r = run_experiment(x, {m.dir / "out", false, parse_output_flag("brf.csv")});
  const BrfBand& b = r.primary().brf.at(0).bands.at(0);
  EXPECT_NEAR(b.brf, 0.5, 1e-9);
  EXPECT_NEAR(b.single_ground, 0.5, 1e-9);
  EXPECT_EQ(b.single_canopy, 0.0);
}

TEST(Experiment, ObjectLinesNameComponentsAndAMissingMaterialIsTraced) {
  const MeshTile objects("# sylva-tile -1 1 -1 1\n", "o soil\nf 1 2 3\nf 1 3 4\n");
  const Experiment x = load_experiment(objects.write("  mesh: {file: soil.obj, components_from: group}\n"));
  const auto components = x.world.geometry().components();
  EXPECT_EQ(std::vector<std::string>(components.begin(), components.end()), (std::vector<std::string>{"soil"}));
  // Faces before any usemtl, g or o line go to 'default', which the materials do not name.
  const MeshTile bare("# sylva-tile -1 1 -1 1\n", "f 1 2 3\nf 1 3 4\n");
  EXPECT_EQ(test::error_of([&] { load_experiment(bare.write("  mesh: {file: soil.obj, components_from: group}\n")); }),
            (bare.dir / "x.yaml").string() +
                ":3:3: materials: no entry for the scene's component 'default' (its first face: soil.obj:6); defined: soil");
}
