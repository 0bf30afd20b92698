// Structure control on generated plant scenes, built from `scene:` text as users write it: LAI per
// component on 4 m and 27 m tiles, LAD imposed on the aspen's own leaves, and the gap fraction of a
// grass canopy against Beer's law.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/experiment/assembly/scene_file.hpp>
#include <sylva/plants/plant_model.hpp>
#include <sylva/plants/structure.hpp>
#include <sylva/raycast/ray_caster.hpp>

using namespace sylva;

namespace {

Scene scene_of(const std::string& text, SceneReport* report = nullptr) {
  return build_scene(YamlMap::load_string("scene:\n" + text, "test.yaml").map("scene"), report);
}

std::string aspen(double tile, int count, double lai, const std::string& extra = "") {
  return "  tile: [" + std::to_string(tile) + ", " + std::to_string(tile) + "]\n" +
         "  plants:\n    - {model: aspen, count: " + std::to_string(count) + ", placement: random, min_spacing: 1.8, seed: 4, lai: " +
         std::to_string(lai) + ", parameters: {height: 9.2, dbh: 0.10, crown_base: 4.7, crown_diameter: 2.8}" + extra + "}\n";
}

std::vector<PatchId> leaves_of(const Scene& s, const std::string& component) {
  const ComponentId c = *s.find_component(component);
  return patches_of(s, std::span(&c, 1));
}

}  // namespace

TEST(PlantScene, AspenLaiOnA4mTileIsWithinHalfAPercent) {
  for (double lai : {0.5, 1.26, 3.1}) {
    const Scene s = scene_of(aspen(4.0, 3, lai));
    EXPECT_NEAR(s.area_index(*s.find_component("leaf")), lai, 0.005 * lai) << lai;
  }
}

TEST(PlantScene, AspenLaiOnA27mTileIsWithinHalfAPercent) {
  // 27 m x 27 m with 40 trees: the file's LAI, then the two other targets imposed on the same leaves.
  SceneReport rep;
  Scene s = scene_of(aspen(27.0, 40, 3.1), &rep);
  const ComponentId leaf = *s.find_component("leaf");
  EXPECT_NEAR(s.area_index(leaf), 3.1, 0.005 * 3.1);
  ASSERT_EQ(rep.kinds.size(), 1u);
  EXPECT_EQ(rep.kinds[0].plants.size(), 40u);
  const auto leaves = leaves_of(s, "leaf");
  EXPECT_GT(leaves.size(), 80'000u);
  std::vector<Vec3> pivots;
  for (PatchId p : leaves) pivots.push_back(PlantModel::leaf_pivot(s, p));
  for (double lai : {0.5, 1.26}) {
    impose_lai(s, leaves, lai, pivots);
    EXPECT_NEAR(s.area_index(leaf), lai, 0.005 * lai) << lai;
  }
}

TEST(PlantScene, StructureControlDoesNotDependOnTheThreads) {
  // LAD and LAI imposed and crowns fitted leaf by leaf and plant by plant in parallel: every vertex and every
  // patch record the same, bit for bit, on one thread and on two.
  const std::string text = aspen(6.0, 5, 2.0, ", lad: planophile") +
                           "  understory:\n    - {model: grass, density: 40, seed: 5, lai: 0.3, lad: erectophile}\n";
  set_thread_count(1);
  const Scene one = scene_of(text);
  set_thread_count(2);
  const Scene two = scene_of(text);
  set_thread_count(0);
  ASSERT_EQ(one.patch_count(), two.patch_count());
  ASSERT_EQ(one.vertices().size(), two.vertices().size());
  for (std::size_t v = 0; v < one.vertices().size(); ++v) {
    const Vec3f a = one.vertices()[v], b = two.vertices()[v];
    ASSERT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z) << "vertex " << v;
  }
  for (PatchId p = 0; p < one.patch_count(); ++p) {
    ASSERT_EQ(one.patch(p).area, two.patch(p).area) << p;
    ASSERT_EQ(one.patch(p).normal, two.patch(p).normal) << p;
  }
  EXPECT_NEAR(one.area_index(*one.find_component("leaf")), 2.0, 0.005 * 2.0);
}

TEST(PlantScene, AspenAndGrassLaiPerComponentAndTotal) {
  const Scene s = scene_of(aspen(4.0, 3, 1.26) +
                           "  understory:\n    - {model: grass, density: 30, seed: 5, lai: 0.26, lad: erectophile}\n"
                           "  ground: {facet: 0.1}\n");
  const double aspen_lai = s.area_index(*s.find_component("leaf"));
  const double grass_lai = s.area_index(*s.find_component("grass"));
  EXPECT_NEAR(aspen_lai, 1.26, 0.005 * 1.26);
  EXPECT_NEAR(grass_lai, 0.26, 0.005 * 0.26);
  EXPECT_NEAR(aspen_lai + grass_lai, 1.52, 0.005 * 1.52);
}

TEST(PlantScene, LadImposedOnAspenLeavesMatchesInKsAndG) {
  // 6 trees on 6 m give about 1.3 x 10^4 leaves; each LAD re-orients the same leaves about their petioles.
  Scene s = scene_of(aspen(6.0, 6, 1.26));
  const auto leaves = leaves_of(s, "leaf");
  ASSERT_GE(leaves.size(), 10'000u);
  std::vector<Vec3> pivots;
  for (PatchId p : leaves) pivots.push_back(PlantModel::leaf_pivot(s, p));
  const ComponentId leaf = *s.find_component("leaf");
  const double area = s.area(leaf);
  for (const auto& lad : {LeafAngleDistribution::named("planophile"), LeafAngleDistribution::named("erectophile"),
                          LeafAngleDistribution::named("plagiophile"), LeafAngleDistribution::named("extremophile"),
                          LeafAngleDistribution::named("uniform"), LeafAngleDistribution::named("spherical"),
                          LeafAngleDistribution::ellipsoidal_mean(40), LeafAngleDistribution::beta(2.5, 1.5)}) {
    impose_lad(s, leaves, lad, 11, pivots);
    EXPECT_NEAR(s.area(leaf), area, 1e-5 * area);
    EXPECT_LT(ks_distance(s, leaves, lad), 0.02) << lad.describe();
    for (double z : {0.0, 30.0, 60.0, 80.0})
      EXPECT_NEAR(scene_g_function(s, leaves, radians(z)), lad.g_function(radians(z)), 0.01) << lad.describe() << " at " << z;
  }
  // The petiole ends stayed where they were.
  for (std::size_t i = 0; i < leaves.size(); i += 97) ASSERT_LT(length(PlantModel::leaf_pivot(s, leaves[i]) - pivots[i]), 1e-5);
}

TEST(PlantScene, GrassGapFractionFollowsBeersLaw) {
  // Single-blade plants (small leaves, random positions) at LAI 1 on a 2 m tile, no ground: the fraction of
  // parallel rays that pass the canopy at zenith theta is exp(-G(theta) LAI / cos theta), G of the blades.
  const double lai = 1.0;
  const Scene s = scene_of(
      "  tile: [2.0, 2.0]\n"
      "  understory:\n    - {model: grass, density: 2000, seed: 9, lai: 1.0, lad: spherical, wood_component: stem,\n"
      "       parameters: {tillers: 1, blades_per_tiller: 1, blade_length: 0.08, blade_width: 0.004, tiller_height: 0.3}}\n");
  const auto blades = leaves_of(s, "grass");
  const ComponentId blade = *s.find_component("grass");
  const double lai_real = s.area_index(*s.find_component("grass"));
  EXPECT_NEAR(lai_real, lai, 0.005);
  const auto rc = make_ray_caster(s);
  const Tile& t = s.tile();
  const double top = s.bounds().hi.z + 0.1;
  for (double z : {0.0, 30.0, 60.0}) {
    const double g = scene_g_function(s, blades, radians(z));
    const double expected = std::exp(-g * lai_real / std::cos(radians(z)));
    const int n = 40'000;
    std::vector<Point2> pts(n);
    Rng rng(3, std::uint64_t(z));
    stratified_2d(rng, 200, 200, pts);
    const Vec3 d{std::sin(radians(z)), 0, -std::cos(radians(z))};
    int gaps = 0;
    for (const Point2& u : pts) {
      Ray r;
      r.origin = {t.x0 + u.x * t.size_x(), t.y0 + u.y * t.size_y(), top};
      r.direction = d;
      // Only blades count in Beer's law: a ray that meets a stem (the thin internodes) goes on past it.
      Hit h = rc->intersect(r);
      while (h.hit() && s.patch(h.patch).component != blade) h = rc->intersect(Ray::leaving(h.surface_point(), d));
      gaps += h.hit() ? 0 : 1;
    }
    const double measured = double(gaps) / n;
    const double se = std::sqrt(expected * (1 - expected) / n);
    EXPECT_NEAR(measured, expected, std::max(0.02 * expected, 3 * se)) << "zenith " << z << " G " << g;
  }
}

TEST(PlantScene, AGrammarFileNeedsTheGrammarModel) {
  try {
    scene_of("  tile: [4, 4]\n  plants:\n    - {model: aspen, count: 1, grammar: my.lsys}\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "test.yaml:4:41: scene.plants[0].grammar: is read with model: grammar only; model aspen grows its built-in grammar");
  }
}

TEST(PlantScene, LeafCloudsFromFilesAreInstancedAtTheirCrowns) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sylva_leaf_cloud_test";
  fs::create_directories(dir);
  {
    std::ofstream l(dir / "leaves.txt");
    l << "# R Xc Yc Zc Dx Dy Dz\n0.1 0 0 0 0 0 1\n0.1 0.3 0 0.1 0 1 0\n0.05 -0.2 0.1 -0.1 1 0 1\n";
    std::ofstream c(dir / "crowns.txt");
    c << "0 0 2\n1 1 3\n-1 0.5 2.5\n";
    std::ofstream bad(dir / "bad.txt");
    bad << "0.1 0 0 0 0 0 1\n0.1 0 0\n";
  }
  const std::string tile = "  tile: [4, 4]\n";
  const auto scene_in = [&](const std::string& leaves) {
    const std::string text = "scene:\n" + tile + "  leaf_clouds:\n    - {leaves: " + leaves + ", crowns: crowns.txt, component: needle}\n";
    return build_scene(YamlMap::load_string(text, (dir / "exp.yaml").string()).map("scene"));
  };
  const Scene s = scene_in("leaves.txt");
  ASSERT_EQ(s.patch_count(), 9u);
  ASSERT_EQ(s.disc_clouds().size(), 1u);
  EXPECT_NEAR(s.area(*s.find_component("needle")), 3 * (2 * pi * 0.01 + pi * 0.0025), 1e-6);
  EXPECT_NEAR(s.discs()[3].centre.z, 3.0f, 1e-6);  // first leaf of the second crown
  auto error_of = [&](const std::string& leaves) {
    try {
      scene_in(leaves);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("bad.txt"), (dir / "bad.txt").string() + ":2: 3 numbers, expected 7 (R Xc Yc Zc Dx Dy Dz)");
  EXPECT_NE(error_of("missing.txt").find("exp.yaml:4:"), std::string::npos) << error_of("missing.txt");
  EXPECT_NE(error_of("missing.txt").find("cannot open"), std::string::npos);
  fs::remove_all(dir);
}

TEST(PlantScene, DistinctPlantsAreGrownAndTheOthersPlantedAsCopies) {
  // 8 aspens of which 3 are grown: the same positions as 8 grown ones, the LAI over every copy's leaves.
  SceneReport rep, all_rep;
  const Scene s = scene_of(aspen(12.0, 8, 1.5, ", distinct: 3"), &rep);
  const Scene all = scene_of(aspen(12.0, 8, 1.5), &all_rep);
  EXPECT_NEAR(s.area_index(*s.find_component("leaf")), 1.5, 0.005 * 1.5);
  ASSERT_EQ(rep.kinds.size(), 1u);
  const auto& plants = rep.kinds[0].plants;
  ASSERT_EQ(plants.size(), 8u);
  EXPECT_EQ(s.copy_groups().size(), 3u);
  EXPECT_EQ(s.copies().size(), 8u);  // 3 prototypes and 5 copies
  EXPECT_LT(2 * s.triangles().size(), all.triangles().size());  // 3 plants of 8 stored
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(plants[k].plant, all_rep.kinds[0].plants[k].plant) << k;
    EXPECT_LT(length(plants[k].base - all_rep.kinds[0].plants[k].base), 1e-9) << k;
    EXPECT_EQ(plants[k].leaves, plants[k % 3].leaves) << k;
    EXPECT_NEAR(plants[k].height, plants[k % 3].height, 1e-5) << k;
    EXPECT_NEAR(plants[k].leaf_area, plants[k % 3].leaf_area, 1e-9) << k;
    // A copy's patches are its own and carry its plant index; its crown is around its own base.
    const Patch& first = s.patch(plants[k].first_patch);
    EXPECT_EQ(first.organ.plant, plants[k].plant) << k;
    EXPECT_LT(std::hypot(s.patch(plants[k].end_patch - 1).centroid.x - plants[k].base.x,
                         s.patch(plants[k].end_patch - 1).centroid.y - plants[k].base.y), 3.0) << k;
  }
  EXPECT_NE(rep.lines[0].find("8 plants (3 grown, the others copies of them turned about the vertical)"), std::string::npos)
      << rep.lines[0];
  // The same file and seed give the same copies.
  const Scene again = scene_of(aspen(12.0, 8, 1.5, ", distinct: 3"));
  ASSERT_EQ(again.patch_count(), s.patch_count());
  for (PatchId id = 0; id < s.patch_count(); id += 97) EXPECT_EQ(again.patch(id).centroid, s.patch(id).centroid) << id;
}

TEST(PlantScene, DistinctBelowOneIsNamed) {
  try {
    scene_of(aspen(12.0, 4, 1.5, ", distinct: 0"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.plants[0].distinct: 0 plants to grow: at least 1"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("test.yaml:4:", 0), 0u) << e.what();
  }
}
