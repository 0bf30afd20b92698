#include <gtest/gtest.h>

#include <cmath>
#include <sylva/core/error.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/plants/to_crowns.hpp>

using namespace sylva;

TEST(ToCrowns, ConversionKeepsTheEnvelopeAndTheLeafArea) {
  // A stand-in "realistic" tree: leaf triangles inside a crown from 4 to 8 m, 2 m wide, a trunk quad.
  Scene scene(Tile::centred(10, 10));
  const ComponentId leaf = scene.add_component("leaf"), bark = scene.add_component("bark");
  PlantReport t;
  t.base = {1, 1, 0};
  t.first_patch = 0;
  scene.add_quad({1, 1, 0}, {1.1, 1, 0}, {1.1, 1, 4}, {1, 1, 4}, bark);
  double area = 0;
  for (int i = 0; i < 50; ++i) {
    const double x = 0.3 + 1.4 * (i % 5) / 4.0, y = 0.3 + 1.4 * ((i / 5) % 5) / 4.0, z = 4.2 + 3.5 * (i / 25);
    scene.add_triangle({x, y, z}, {x + 0.05, y, z}, {x, y + 0.05, z + 0.01}, leaf);
    area += scene.patch(PatchId(scene.patch_count() - 1)).area;
  }
  t.end_patch = PatchId(scene.patch_count());
  t.height = 8;
  t.crown_base = 4;
  t.crown_diameter = 2;
  ConversionReport rep;
  const auto specs = simplify_trees(scene, {t}, "leaf", CrownSpec{}, {}, &rep);
  ASSERT_EQ(specs.size(), 1u);
  EXPECT_NEAR(specs[0].leaf_area, area, 1e-12);
  EXPECT_NEAR(rep.realistic_leaf_area, rep.simplified_leaf_area, 1e-12);
  EXPECT_EQ(specs[0].height, 8);
  EXPECT_EQ(specs[0].crown_base, 4);
  EXPECT_EQ(specs[0].horizontal_radius, 1);
  EXPECT_NEAR(specs[0].offset_x, 0.3 + 0.7 + 0.0125 - 1.0, 0.02);  // the leaves' middle, east of the trunk
  EXPECT_EQ(rep.realistic_patches, 51u);
  EXPECT_EQ(rep.simplified_patches, 134u);
  Scene simple(scene.tile());
  CrownSet set;
  set.add(simple, specs[0]);
  EXPECT_NEAR(set.leaf_area(), area, 1e-12);
}

namespace {
// A stand-in tree: disc leaves (radius 4 cm, random normals) in an ellipsoidal crown from 4 to 8 m, 1.5 m
// wide, at random positions, or in tight clusters of `per_cluster` leaves (shoots).
PlantReport disc_tree(Scene& scene, int per_cluster, double leaf_area) {
  const ComponentId leaf = scene.add_component("leaf");
  PlantReport t;
  t.base = {0, 0, 0};
  t.height = 8;
  t.crown_base = 4;
  t.crown_diameter = 3;
  t.first_patch = PatchId(scene.patch_count());
  Rng rng(17);
  const double r = 0.04;
  const int leaves = int(leaf_area / (3.141592653589793 * r * r));
  const auto inside = [&] {
    for (;;) {
      const Vec3 u{2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1};
      if (dot(u, u) <= 1) return Vec3{1.5 * u.x, 1.5 * u.y, 6 + 2 * u.z};
    }
  };
  Vec3 centre;
  for (int i = 0; i < leaves; ++i) {
    if (i % per_cluster == 0) centre = inside();
    const Vec3 at = per_cluster == 1 ? centre : centre + sample_uniform_sphere(rng.uniform(), rng.uniform()) * 0.08;
    scene.add_disc(at, sample_uniform_sphere(rng.uniform(), rng.uniform()), r, leaf);
  }
  t.end_patch = PatchId(scene.patch_count());
  return t;
}
}  // namespace

TEST(ToCrowns, ConversionMeasuresTheClumpingOfTheRealTree) {
  // Leaves at random in the crown follow Beer's law: the clumping index comes out near 1. The same
  // leaves in shoots of 40 let much more light through: well below 1.
  double random_clumping = 0, shoot_clumping = 0;
  for (int per : {1, 40}) {
    Scene scene(Tile::centred(10, 10));
    const PlantReport t = disc_tree(scene, per, 12.0);
    const auto caster = make_ray_caster(scene, {.periodic = false});
    ConversionOptions o;
    o.measure_gaps = caster.get();
    ConversionReport rep;
    const auto specs = simplify_trees(scene, {t}, "leaf", CrownSpec{}, o, &rep);
    ASSERT_EQ(specs.size(), 1u);
    EXPECT_GT(rep.gap_rays, 30000u);
    (per == 1 ? random_clumping : shoot_clumping) = specs[0].clumping;
    EXPECT_EQ(rep.clumping_mean, specs[0].clumping);
  }
  std::printf("clumping: random leaves %.3f, shoots of 40 %.3f\n", random_clumping, shoot_clumping);
  // The polyhedral envelope (8 x 16 facets) is a little smaller than the sphere the leaves fill.
  EXPECT_NEAR(random_clumping, 1.0, 0.1);
  EXPECT_LT(shoot_clumping, 0.75);
}
