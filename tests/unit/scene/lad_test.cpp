#include <gtest/gtest.h>

#include <cmath>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>
#include <sylva/scene/lad.hpp>
#include <sylva/plants/structure.hpp>
#include <sylva/scene/random_canopy.hpp>

#include "support/fixtures.hpp"

using namespace sylva;
using Kind = LeafAngleDistribution::Kind;

TEST(Lad, DeWitTypesHaveTheirKnownMeanAngles) {
  // Mean leaf angles of de Wit's distributions (e.g. Bunnik 1978; Goel & Strebel 1984).
  const std::pair<const char*, double> cases[] = {{"planophile", 26.76}, {"erectophile", 63.24}, {"plagiophile", 45.0},
                                                  {"extremophile", 45.0}, {"uniform", 45.0}, {"spherical", 57.30}};
  for (auto [name, mean] : cases) {
    const auto lad = LeafAngleDistribution::named(name);
    EXPECT_NEAR(lad.mean_angle_deg(), mean, 0.01) << name;
    EXPECT_NEAR(lad.cdf(pi / 2), 1.0, 1e-12);
  }
}

TEST(Lad, ProjectionIsExactAtGrazingViews) {
  // At a horizontal view the mean projection of a leaf of inclination tl is (2/pi) sin tl (the mean of
  // |sin tl cos(azimuth)|); erectophile G(90) is then (2/pi) E[sin tl].
  for (double tl : {0.1, 0.5, 1.0, 1.5})
    EXPECT_NEAR(projection_mean_over_azimuth(tl, pi / 2), 2 / pi * std::sin(tl), 1e-12) << tl;
  const auto e = LeafAngleDistribution::named("erectophile");
  double mean_sin = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) mean_sin += std::sin(e.inverse_cdf((i + 0.5) / n)) / n;
  EXPECT_NEAR(e.g_function(pi / 2), 2 / pi * mean_sin, 1e-3);
  EXPECT_NEAR(e.g_function(pi / 2), e.g_function(radians(89.99)), 1e-3);
}

TEST(Lad, GFunctionOfTheSphericalDistributionIsOneHalf) {
  const auto s = LeafAngleDistribution::named("spherical");
  for (double z : {0.0, 20.0, 45.0, 70.0, 89.0}) EXPECT_NEAR(s.g_function(radians(z)), 0.5, 1e-4) << z;
  // Horizontal-ish leaves project fully at nadir: G(0) = mean cos(theta_L).
  const auto p = LeafAngleDistribution::named("planophile");
  double mean_cos = 0;
  for (int i = 0; i < 10000; ++i) {
    const double t = (i + 0.5) * (pi / 2) / 10000;
    mean_cos += p.density(t) * std::cos(t) * (pi / 2) / 10000;
  }
  EXPECT_NEAR(p.g_function(0), mean_cos, 1e-4);
}

TEST(Lad, EveryGFunctionAveragesToOneHalfOverTheHemisphere) {
  // integral_0^{pi/2} G(theta) sin(theta) d theta = 1/2 for any leaf angle distribution (Ross 1981).
  for (const auto& lad : {LeafAngleDistribution::named("erectophile"), LeafAngleDistribution::named("plagiophile"),
                          LeafAngleDistribution::beta(2, 3), LeafAngleDistribution::ellipsoidal_mean(30)}) {
    double s = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) * (pi / 2) / n;
      s += lad.g_function(t) * std::sin(t) * (pi / 2) / n;
    }
    EXPECT_NEAR(s, 0.5, 2e-4) << lad.describe();
  }
}

TEST(Lad, EllipsoidalFromMeanAngle) {
  // Campbell's chi = 1 is the spherical distribution (mean 57.3 degrees).
  const auto e = LeafAngleDistribution::ellipsoidal_chi(1.0);
  EXPECT_NEAR(e.mean_angle_deg(), 57.30, 0.02);
  EXPECT_NEAR(e.g_function(radians(40)), 0.5, 1e-3);
  EXPECT_NEAR(LeafAngleDistribution::ellipsoidal_mean(30).mean_angle_deg(), 30, 1.5);
}

TEST(Lad, BadParametersAreRefused) {
  const auto msg = [](auto&& fn) { return test::error_of(fn); };
  EXPECT_EQ(msg([] { LeafAngleDistribution::named("droopy"); }).substr(0, 45), "'droopy' is not a leaf angle distribution (pl");
  EXPECT_EQ(msg([] { LeafAngleDistribution::beta(0, 2); }), "beta LAD parameters (0, 2) must be positive");
  EXPECT_EQ(msg([] { LeafAngleDistribution::histogram({1, -1}); }), "LAD histogram bin 1 = -1 is negative");
  EXPECT_EQ(msg([] { LeafAngleDistribution::ellipsoidal_mean(95); }), "mean leaf angle 95 degrees is outside (0, 90)");
}

TEST(Structure, ImposedLadMatchesTargetInKsAndG) {
  RandomCanopyParams p;
  p.tile = Tile::centred(10, 10);
  p.leaves = 10000;
  p.shape = LeafShape::square;
  p.leaf_size = 0.05;
  p.ground_facet = 0;
  const auto cases = {LeafAngleDistribution::named("planophile"), LeafAngleDistribution::named("erectophile"),
                      LeafAngleDistribution::named("plagiophile"), LeafAngleDistribution::named("extremophile"),
                      LeafAngleDistribution::named("uniform"), LeafAngleDistribution::named("spherical"),
                      LeafAngleDistribution::beta(2.5, 1.5)};
  for (const auto& lad : cases) {
    Scene s = make_random_canopy(p);
    const ComponentId leaf = *s.find_component("leaf");
    const auto leaves = patches_of(s, std::span(&leaf, 1));
    const double area = s.area(leaf);
    impose_lad(s, leaves, lad, 7);
    EXPECT_NEAR(s.area(leaf), area, 1e-5 * area);  // re-orientation keeps the area
    EXPECT_LT(ks_distance(s, leaves, lad), 0.02) << lad.describe();
    for (double z : {0.0, 30.0, 60.0, 80.0})
      EXPECT_NEAR(scene_g_function(s, leaves, radians(z)), lad.g_function(radians(z)), 0.01) << lad.describe() << " at " << z;
  }
}

TEST(Structure, ImposedLaiIsExactAndKeepsPivots) {
  RandomCanopyParams p;
  p.tile = Tile::centred(4, 4);
  p.leaves = 3000;
  p.shape = LeafShape::triangle;
  p.ground_facet = 0.5;
  Scene s = make_random_canopy(p);
  const ComponentId leaf = *s.find_component("leaf");
  const auto leaves = patches_of(s, std::span(&leaf, 1));
  std::vector<Vec3> pivots;
  for (PatchId id : leaves) pivots.push_back(Vec3(s.vertices()[s.outlines()[s.patch(id).outline_first]]));
  for (double target : {0.5, 1.26, 3.1}) {
    impose_lai(s, leaves, target, pivots);
    EXPECT_NEAR(s.area_index(leaf), target, 0.005 * target);
    EXPECT_NEAR(s.area_index(leaf), target, 1e-5 * target);
  }
  // Each leaf's first vertex (its pivot) did not move.
  for (std::size_t i = 0; i < leaves.size(); ++i)
    ASSERT_LT(length(Vec3(s.vertices()[s.outlines()[s.patch(leaves[i]).outline_first]]) - pivots[i]), 1e-6);
}
