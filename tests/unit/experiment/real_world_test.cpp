// Real-world coordinates (docs/physics.md, "Frames and precision"): a tile at x0 = 500,000 m, y0 =
// 5,000,000 m (UTM-like) gives the structure and the BRF of the same tile at the origin, for grown plants
// and for an imported OBJ, because the geometry is stored relative to the tile's centre. Before that, the
// same aspen at UTM lost 91 of its 2166 leaves and 1019 bark faces, its leaf area grew from 4.46 to
// 7.13 m^2 (3 cm float spacing), the BRF in the NIR at vza -60 fell from 0.548 to 0.333, and grass
// stopped the run ("a polygon of 4 vertices has zero area"). What the turtle drops is counted in the notes.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/spec/outputs.hpp>
#include <sylva/experiment/run/run.hpp>
#include <sylva/scene/mesh_io.hpp>

#include "support/fixtures.hpp"

using namespace sylva;
namespace fs = std::filesystem;

namespace {

constexpr double east = 500'000, north = 5'000'000;

// Aspen and grass optics of the paper's Table 1 (red, NIR), sun at zenith 45, five views.
std::string experiment(const std::string& scene) {
  return "seed: 1\n"
         "bands:\n  - {name: red, nm: 671}\n  - {name: nir, nm: 867}\n"
         "materials:\n"
         "  soil: {reflectance: [0.1880, 0.5624]}\n"
         "  leaf: {reflectance: [0.0702, 0.5143], transmittance: [0.033, 0.4324]}\n"
         "  bark: {reflectance: [0.2215, 0.5434]}\n"
         "  grass: {reflectance: [0.07361, 0.47712], transmittance: [0.01142, 0.46115]}\n"
         "scene:\n" +
         scene +
         "sun: {zenith: 45, azimuth: 180}\n"
         "radiosity: {rays_per_side: 16}\n"
         "sensor: {zenith: {from: -60, to: 60, step: 30}, rays: 4096}\n";
}

// One aspen and grass at its foot, leaf area as grown (no lai: what is dropped would show in it).
std::string plants(const std::string& tile) {
  return "  tile: " + tile + "\n"
         "  plants:\n    - {model: aspen, count: 1, seed: 4, parameters: {height: 9.2, dbh: 0.10, crown_base: 4.7, crown_diameter: 2.8}}\n"
         "  understory:\n    - {model: grass, density: 10, seed: 5}\n"
         "  ground: {facet: 0.5}\n";
}

void expect_same_structure(const Scene& origin, const Scene& utm) {
  ASSERT_EQ(utm.patch_count(), origin.patch_count());
  ASSERT_EQ(utm.components().size(), origin.components().size());
  for (std::size_t c = 0; c < origin.components().size(); ++c) {
    const auto id = ComponentId(c);
    EXPECT_EQ(utm.component_name(id), origin.component_name(id));
    EXPECT_NEAR(utm.area(id), origin.area(id), 1e-9 * origin.area(id)) << origin.component_name(id);
    EXPECT_NEAR(utm.area_index(id), origin.area_index(id), 1e-9 * origin.area_index(id)) << origin.component_name(id);
  }
}

// brf.csv's numbers of both runs, view by view and band by band, within `tolerance`.
void expect_same_brf(const RunResult& origin, const RunResult& utm, double tolerance) {
  ASSERT_EQ(utm.primary().brf.size(), origin.primary().brf.size());
  for (std::size_t v = 0; v < origin.primary().brf.size(); ++v)
    for (std::size_t b = 0; b < origin.primary().brf[v].bands.size(); ++b) {
      const BrfBand& o = origin.primary().brf[v].bands[b];
      const BrfBand& u = utm.primary().brf[v].bands[b];
      EXPECT_NEAR(u.brf, o.brf, tolerance) << "view " << v << " band " << b;
      EXPECT_NEAR(u.standard_error, o.standard_error, tolerance) << "view " << v << " band " << b;
    }
}

RunResult run(const Experiment& x, const fs::path& out) { return run_experiment(x, {out, false, parse_output_flag("brf.csv")}); }

// The OBJ `in` moved by (east, north): vertices, disc centres and the tile, each a double sum written in
// full, as a GIS would write real-world coordinates.
void move_obj(const fs::path& in, const fs::path& out) {
  std::ifstream from(in);
  std::ofstream to(out);
  for (std::string line; std::getline(from, line);) {
    std::istringstream s(line);
    std::string key;
    s >> key;
    double a = 0, b = 0, c = 0, d = 0;
    if (key == "v" && s >> a >> b >> c) {
      to << fmt::format("v {} {} {}\n", a + east, b + north, c);
    } else if (key == "#" && line.starts_with("# sylva-tile") && (s >> key >> a >> b >> c >> d)) {
      to << fmt::format("# sylva-tile {} {} {} {}\n", a + east, b + east, c + north, d + north);
    } else if (key == "#" && line.starts_with("# sylva-disc") && (s >> key >> a >> b)) {
      std::string rest;
      std::getline(s, rest);
      to << fmt::format("# sylva-disc {} {}{}\n", a + east, b + north, rest);
    } else {
      to << line << "\n";
    }
  }
}

}  // namespace

TEST(RealWorld, GrownPlantsAtUtmHaveTheStructureAndBrfOfTheOrigin) {
  const fs::path dir = test::fresh_temp_dir("real_world_plants");
  const Experiment origin = parse_experiment(experiment(plants("[0, 4, 0, 4]")), "origin.yaml");
  const Experiment utm = parse_experiment(
      experiment(plants(fmt::format("[{}, {}, {}, {}]", east, east + 4, north, north + 4))), "utm.yaml");
  const Scene& o = origin.world.geometry();
  const Scene& u = utm.world.geometry();
  EXPECT_EQ(u.origin(), Vec3(east + 2, north + 2, 0));
  expect_same_structure(o, u);
  // The same local geometry, float for float: both tiles are [-2, 2) x [-2, 2) locally.
  ASSERT_EQ(u.vertices().size(), o.vertices().size());
  for (std::size_t i = 0; i < o.vertices().size(); ++i) ASSERT_EQ(u.vertices()[i], o.vertices()[i]) << i;
  // The trees stand at the same places of their tiles in the user's frame.
  const Vec3 ob = o.to_world(origin.scene_report.kinds[0].plants[0].base), ub = u.to_world(utm.scene_report.kinds[0].plants[0].base);
  EXPECT_NEAR(ub.x - east, ob.x, 1e-9);
  EXPECT_NEAR(ub.y - north, ob.y, 1e-9);
  // The same seeds on the same local scene: the same numbers.
  expect_same_brf(run(origin, dir / "origin"), run(utm, dir / "utm"), 0.0);
  fs::remove_all(dir);
}

TEST(RealWorld, AnImportedObjAtUtmHasTheStructureAndBrfOfTheOrigin) {
  // The grown scene, written at the origin as `sylva scene` writes it, and the same file moved to UTM.
  const fs::path dir = test::fresh_temp_dir("real_world_obj");
  const Experiment grown = parse_experiment(experiment(plants("[0, 4, 0, 4]")), "grown.yaml");
  write_obj(grown.world.geometry(), dir / "origin.obj");
  move_obj(dir / "origin.obj", dir / "utm.obj");
  const auto mesh = [&](const char* file) {
    return parse_experiment(experiment(fmt::format("  mesh: {{file: {}}}\n", (dir / file).string())), (dir / "x.yaml").string());
  };
  const Experiment origin = mesh("origin.obj"), utm = mesh("utm.obj");
  const Scene& o = origin.world.geometry();
  const Scene& u = utm.world.geometry();
  EXPECT_EQ(u.world_tile().x0, east);
  EXPECT_EQ(u.world_tile().y1, north + 4);
  EXPECT_EQ(o.patch_count(), grown.world.geometry().patch_count());
  expect_same_structure(o, u);
  // Every coordinate reads back to the same float but for a few within 10^-2 m of the tile's centre lines
  // (x or y = 2 m: their sums with 500,002 m round in double, then by a float): 292 of 235,092 vertices, by
  // at most 4.7e-10 m.
  std::size_t moved = 0;
  double most = 0;
  ASSERT_EQ(u.vertices().size(), o.vertices().size());
  for (std::size_t i = 0; i < o.vertices().size(); ++i) {
    moved += u.vertices()[i] != o.vertices()[i];
    most = std::max(most, length(Vec3(u.vertices()[i]) - Vec3(o.vertices()[i])));
  }
  EXPECT_LT(moved, o.vertices().size() / 200);
  EXPECT_LT(most, 1e-9);
  // The notes say the same but for the tile's place.
  const auto faces_line = [](const Experiment& x) {
    for (const std::string& l : x.scene_report.lines)
      if (l.starts_with("mesh ")) return l.substr(l.find(':'));
    return std::string("none");
  };
  EXPECT_EQ(faces_line(utm), faces_line(origin));
  EXPECT_NE(faces_line(utm).find(" 0 degenerate faces skipped"), std::string::npos) << faces_line(utm);
  // Those few change a ray here and there: the BRF within 10^-5, a hundredth of its error bars (0.001 to
  // 0.006); 1.0e-6 measured.
  expect_same_brf(run(origin, dir / "origin"), run(utm, dir / "utm"), 1e-5);
  fs::remove_all(dir);
}

TEST(RealWorld, WhatTheTurtleDropsIsCountedInTheSceneNotes) {
  // Hair-thin internodes (1e-12 m: no area in single precision) under a leaf, at two places of a UTM tile.
  const fs::path dir = test::fresh_temp_dir("real_world_turtle");
  std::ofstream(dir / "hair.lsys") << "derivation length: 0\nsides: 5\naxiom: !(1e-12) F(1) !(0.02) F(0.5) ~broadleaf(0.1)\n";
  const std::string scene = fmt::format("  tile: [{}, {}, {}, {}]\n  plants:\n    - {{model: grammar, grammar: hair.lsys, count: 2, placement: grid}}\n",
                                        east, east + 4, north, north + 4);
  const Experiment x = parse_experiment(experiment(scene), (dir / "x.yaml").string());
  const auto& plants = x.scene_report.kinds.at(0).plants;
  ASSERT_EQ(plants.size(), 2u);
  for (const PlantReport& p : plants) {
    EXPECT_EQ(p.dropped.internode_sides, 5u);  // the five sides of the hair
    EXPECT_EQ(p.dropped.total(), 5u);
  }
  std::string line;
  for (const std::string& l : x.scene_report.lines)
    if (l.starts_with("hair:")) line = l;  // a grammar plant is named by its file
  EXPECT_TRUE(line.ends_with("; 10 internode faces dropped (degenerate: no area in single precision)")) << line;
  EXPECT_EQ(x.world.geometry().patch_count(), 2u * (5 + 1));  // the thick internodes and the leaves
  fs::remove_all(dir);
}
