// The paper's Table 2 scheme: facet labels for the sun.

#include <gtest/gtest.h>

#include <cmath>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>
#include <sylva/crowns/paper_scheme.hpp>
#include <sylva/scene/ground.hpp>

using namespace sylva;

namespace {
struct Stand {
  Scene scene{Tile::centred(12, 12)};
  CrownSet set;
  ComponentId soil = 0;
  explicit Stand(double leaf_area) {
    set.scheme = CrownScheme::paper;
    CrownSpec s;
    s.leaf_area = leaf_area;
    set.add(scene, s);
    soil = scene.add_component("soil");
    add_ground(scene, soil, 0.25, 0.0);
  }
};
const Vec3 sun = direction_from_angles(radians(45), radians(180));
}  // namespace

TEST(PaperScheme, SunlitHalfIsLeafShadedHalfTransmittedOrAbsorbed) {
  Stand st(20.0);
  const PaperSchemeReport r = apply_paper_scheme(st.scene, st.set, sun, st.soil, 5);
  const Crown& c = st.set.crowns()[0];
  const ComponentId leaf = *st.scene.find_component("leaf"), tr = *st.scene.find_component("transmitted_leaf"),
                    ab = *st.scene.find_component("absorbed_leaf");
  double expected_transmitted = 0;
  for (PatchId p = c.first_facet; p < c.end_facet; ++p) {
    const Patch& f = st.scene.patch(p);
    if (dot(f.normal, sun) > 0) {
      EXPECT_EQ(f.component, leaf);
    } else {
      EXPECT_TRUE(f.component == tr || f.component == ab);
      expected_transmitted += c.gap(sun, c.envelope.chord(f.centroid, sun));
    }
  }
  EXPECT_EQ(r.sunlit + r.transmitted + r.absorbed, 128u);
  EXPECT_EQ(r.sunlit, 64u);  // the sun's half of a symmetric tessellation
  // Binomial: the count of transmitted facets about its mean, 4 sigma.
  EXPECT_NEAR(double(r.transmitted), expected_transmitted, 4 * std::sqrt(expected_transmitted) + 1);
  EXPECT_EQ(st.scene.patch(c.first_trunk).component, *st.scene.find_component("bark"));
}

TEST(PaperScheme, EmptyCrownTransmitsEverythingDenseCrownNothing) {
  Stand empty(0.0), dense(1e4);
  EXPECT_EQ(apply_paper_scheme(empty.scene, empty.set, sun, empty.soil, 1).absorbed, 0u);
  EXPECT_EQ(apply_paper_scheme(dense.scene, dense.set, sun, dense.soil, 1).transmitted, 0u);
}

TEST(PaperScheme, ShadedSoilIsTheCrownsShadow) {
  Stand st(20.0);
  const PaperSchemeReport r = apply_paper_scheme(st.scene, st.set, sun, st.soil, 1);
  // The shadow of a spheroid (a, a, c) along a sun at zenith t is an ellipse of area pi a sqrt(a^2 cos^2 t +
  // c^2 sin^2 t) / cos t on the ground; the facets' centres sample it at 0.25 m.
  const double a = 1.4, c = 2.25, t = radians(45);
  const double shadow = pi * a * std::sqrt(a * a * std::cos(t) * std::cos(t) + c * c * std::sin(t) * std::sin(t)) / std::cos(t);
  EXPECT_NEAR(r.shaded_soil * 0.0625, shadow, 0.05 * shadow);
  EXPECT_EQ(r.shaded_soil + r.sunlit_soil, 48u * 48u);
  // The shadow lies 6.95 m north of the crown's centre (the sun is in the south), y in about [4.3, 9.6] m,
  // and wraps through the tile's north wall to [-7.7, -2.4] m.
  const ComponentId shaded = *st.scene.find_component("shaded_soil");
  for (PatchId p = 0; p < st.scene.patch_count(); ++p)
    if (st.scene.patch(p).component == shaded) {
      const double y = st.scene.patch(p).centroid.y;
      EXPECT_FALSE(y > -2.2 && y < 4.1) << y;
    }
}

TEST(PaperScheme, NeedsItsComponents) {
  Scene scene;
  CrownSet set;  // porous: the paper's components were never added
  CrownSpec s;
  s.leaf_area = 1;
  set.add(scene, s);
  EXPECT_THROW(apply_paper_scheme(scene, set, sun, std::nullopt, 1), InputError);
}
