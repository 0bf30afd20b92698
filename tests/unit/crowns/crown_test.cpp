#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sylva/core/error.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/sampling.hpp>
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

TEST(Crown, WoodAddsToTheExtinctionAndMixesTheOptics) {
  Scene scene(Tile::centred(10, 10));
  CrownSet set;
  CrownSpec s;
  s.leaf_area = 10;
  s.wood_area = 2;
  const Crown& c = set.add(scene, s);
  const double v = c.envelope.volume();
  for (const Vec3& d : {Vec3{0, 0, 1}, normalize(Vec3{1, 0.3, 0.5})})
    EXPECT_NEAR(c.extinction(d), c.g(d) * 10 / v + 0.25 * 2 / v, 1e-12);  // Cauchy: a convex piece shows S / 4
  EXPECT_NEAR(set.wood_share(), 2.0 / (2 * 10 + 2), 1e-12);
  EXPECT_EQ(scene.component_name(scene.patch(c.first_facet).component), "crown_foliage");
  const auto leaf = ComponentOptics::two_sided("leaf", BandValues({0.1, 0.5}), BandValues({0.05, 0.4}));
  const auto bark = ComponentOptics::opaque("bark", BandValues({0.2, 0.6}));
  const ComponentOptics m = crown_foliage_optics(set, leaf, bark);
  const double f = 2.0 / 22;
  EXPECT_EQ(m.component, "crown_foliage");
  EXPECT_NEAR(m.front.reflectance[1], (1 - f) * 0.5 + f * 0.6, 1e-12);
  EXPECT_NEAR(m.back.transmittance[0], (1 - f) * 0.05, 1e-12);
  EXPECT_THROW(crown_foliage_optics(set, leaf, ComponentOptics::ground("bark", BandValues({0.2, 0.6}))), InputError);
  CrownSet paper;
  paper.scheme = CrownScheme::paper;
  EXPECT_THROW(paper.add(scene, s), InputError);
  s.wood_area = -1;
  EXPECT_THROW(set.add(scene, s), InputError);
}

TEST(Crown, ShellsNestAndTheirCrossingsMultiplyToBeersLaw) {
  // Along any line, the facets of M nested shells pass light with exp(-k chord) in all.
  for (int m : {1, 2, 3, 5}) {
    Scene scene(Tile::centred(10, 10));
    CrownSet set;
    CrownSpec s;
    s.leaf_area = 25;
    s.shells = m;
    const Crown& c = set.add(scene, s);
    ASSERT_EQ(c.inner.size(), std::size_t(m - 1));
    EXPECT_EQ(c.end_facet - c.first_facet, PatchId(m * s.rings * s.segments));
    Rng rng(5);
    int lines = 0;
    for (int k = 0; k < 300; ++k) {
      const Vec3 d = sample_uniform_sphere(rng.uniform(), rng.uniform());
      const Vec3 p =
          c.envelope.shape().centre + Vec3{rng.uniform() - 0.5, rng.uniform() - 0.5, 2 * rng.uniform() - 1} * 1.5;
      std::vector<double> t;
      double t0 = 0, t1 = 0;
      if (!c.envelope.crossing(p, d, t0, t1)) continue;
      t.push_back(t0), t.push_back(t1);
      for (const Ellipsoid& e : c.inner)
        if (e.crossing(p, d, t0, t1)) t.push_back(t0), t.push_back(t1);
      double pass = 1;
      for (double ti : t) pass *= 1 - c.interception(p + d * ti, d);
      EXPECT_NEAR(pass, c.gap(d, c.envelope.chord(p, d)), 1e-9) << "shells " << m;
      ++lines;
    }
    EXPECT_GT(lines, 100);
  }
  Scene scene(Tile::centred(10, 10));
  CrownSet set;
  CrownSpec s;
  s.shells = 17;
  EXPECT_THROW(set.add(scene, s), InputError);
  set.scheme = CrownScheme::paper;
  s.shells = 2;
  EXPECT_THROW(set.add(scene, s), InputError);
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

TEST(Crown, ConversionMeasuresTheClumpingOfTheRealTree) {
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
