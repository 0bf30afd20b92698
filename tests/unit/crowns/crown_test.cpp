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
