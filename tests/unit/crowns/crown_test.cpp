#include <gtest/gtest.h>

#include <cmath>

#include <sylva/core/error.hpp>
#include <sylva/crowns/crown.hpp>

using namespace sylva;

TEST(Crown, EnvelopeTrunkAndFavd) {
  Scene scene(Tile::centred(27, 27));
  CrownSet set;
  CrownSpec s;
  s.base = {1, 2, 0};
  s.leaf_area = 75.0;
  const Crown& c = set.add(scene, s);
  EXPECT_EQ(c.end_facet - c.first_facet, 128u);
  EXPECT_EQ(c.end_trunk - c.first_trunk, 6u);
  EXPECT_EQ(scene.patch_count(), 134u);
  EXPECT_NEAR(c.envelope.shape().vertical, 2.25, 1e-12);
  EXPECT_NEAR(c.envelope.shape().centre.z, 4.7 + 2.25, 1e-12);
  EXPECT_NEAR(c.favd, 75.0 / c.envelope.volume(), 1e-12);
  EXPECT_NEAR(c.g({0, 0, 1}), 0.5, 1e-3);  // spherical LAD
  EXPECT_NEAR(c.gap({0, 0, -1}, 2.0), std::exp(-0.5 * c.favd * 2.0), 1e-3);
  // Facet patches carry the crown's index; trunks and anything else do not.
  EXPECT_EQ(set.crown_of_facet(c.first_facet), 0u);
  EXPECT_FALSE(set.crown_of_facet(c.first_trunk).has_value());
  EXPECT_FALSE(set.crown_of_facet(100000).has_value());
  // The facet patches' fronts face out of the crown.
  for (PatchId p = c.first_facet; p < c.end_facet; ++p)
    EXPECT_GT(dot(scene.patch(p).normal, scene.patch(p).centroid - c.envelope.shape().centre), 0);
  // Trunk faces out of its axis, up to the crown base.
  for (PatchId p = c.first_trunk; p < c.end_trunk; ++p) {
    const Patch& t = scene.patch(p);
    EXPECT_GT(dot(t.normal, t.centroid - Vec3{1, 2, t.centroid.z}), 0);
    EXPECT_NEAR(t.centroid.z, 2.35, 1e-5);
  }
  EXPECT_NEAR(set.leaf_area(), 75.0, 1e-12);
}

TEST(Crown, ErectophileCrownsAreMoreOpaqueSideways) {
  Scene scene;
  CrownSet set;
  CrownSpec s;
  s.leaf_area = 10;
  s.lad = LeafAngleDistribution::named("erectophile");
  const Crown& c = set.add(scene, s);
  EXPECT_LT(c.g({0, 0, 1}), c.g({1, 0, 0}));
}

TEST(Crown, RefusesBadSizes) {
  Scene scene;
  CrownSet set;
  const auto bad = [&](auto change) {
    CrownSpec s;
    s.leaf_area = 1;
    change(s);
    return [&set, &scene, s] { set.add(scene, s); };
  };
  EXPECT_THROW(bad([](CrownSpec& s) { s.horizontal_radius = -1.4; })(), InputError);
  EXPECT_THROW(bad([](CrownSpec& s) { s.crown_base = 9.2; })(), InputError);
  EXPECT_THROW(bad([](CrownSpec& s) { s.leaf_area = -1; })(), InputError);
  EXPECT_THROW(bad([](CrownSpec& s) { s.trunk_radius = -0.1; })(), InputError);
  EXPECT_THROW(crown_scheme_from_name("opaque"), InputError);
  EXPECT_EQ(crown_scheme_from_name("paper"), CrownScheme::paper);
  EXPECT_EQ(scene.patch_count(), 0u);
}

TEST(Crown, ConversionKeepsTheEnvelopeAndTheLeafArea) {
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
  const auto specs = simplify_trees(scene, {t}, "leaf", CrownSpec{}, &rep);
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
