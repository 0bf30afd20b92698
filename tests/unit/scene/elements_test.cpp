// Splitting large patches into elements: areas, normals, ids and the element map.

#include <gtest/gtest.h>

#include <cmath>

#include <sylva/core/error.hpp>
#include <sylva/scene/elements.hpp>
#include <sylva/scene/ground.hpp>

#include "support/fixtures.hpp"

using namespace sylva;

TEST(Elements, AQuadIsSplitIntoSimilarTrianglesThatKeepItsAreaAndNormal) {
  Scene s(Tile::centred(2, 2));
  const ComponentId soil = s.add_component("soil");
  const PatchId q = s.add_quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, soil);
  const Vec3 normal = s.patch(q).normal;
  // Each of its two 2 m^2 triangles into n x n with n = ceil(sqrt(2 / 0.01)) = 15.
  const std::size_t added = s.split_patch(q, 0.01);
  EXPECT_EQ(added, 2u * 15 * 15 - 1);
  ASSERT_EQ(s.patch_count(), 2u * 15 * 15);
  double area = 0;
  for (std::size_t i = 0; i < s.patch_count(); ++i) {
    const Patch& e = s.patch(PatchId(i));
    area += e.area;
    EXPECT_LE(e.area, 0.01 * (1 + 1e-5)) << i;
    EXPECT_NEAR(e.area, 2.0 / 225, 1e-6) << i;  // similar triangles of one size
    EXPECT_EQ(e.component, soil);
    EXPECT_EQ(e.count, 1u);
    EXPECT_EQ(e.outline_count, 3u);
    EXPECT_NEAR(length(e.normal - normal), 0.0, 1e-12) << i;
    EXPECT_EQ(s.triangles()[e.first].patch, PatchId(i));
  }
  EXPECT_NEAR(area, 4.0, 1e-5);
  EXPECT_NEAR(s.area_index(soil), 1.0, 1e-5);
  // Points sampled on an element lie in its triangle, on the ground.
  for (PatchId e : {PatchId(0), PatchId(100), PatchId(449)}) {
    const SurfacePoint p = s.sample_point(e, 0.3, 0.7);
    EXPECT_EQ(p.patch, e);
    EXPECT_NEAR(p.position.z, 0.0, 1e-9);
    EXPECT_LT(length(p.position - s.patch(e).centroid), 0.2);
  }
}

TEST(Elements, SmallPatchesDiscsAndExcludedPatchesStayWhole) {
  Scene s(Tile::centred(2, 2));
  const ComponentId leaf = s.add_component("leaf");
  s.add_triangle({0, 0, 1}, {0.05, 0, 1}, {0, 0.05, 1}, leaf);
  s.add_disc({0, 0, 2}, {0, 0, 1}, 1.0, leaf);                      // 3.1 m^2, but a disc
  const PatchId big = s.add_quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, leaf);
  EXPECT_EQ(s.split_patch(0, 0.01), 0u);
  EXPECT_EQ(s.split_patch(1, 0.01), 0u);
  const ElementMap none = make_elements(s, 0.1, [&](PatchId p) { return p != big; });
  EXPECT_FALSE(none.split());
  EXPECT_EQ(none.elements(), 3u);
  const ElementMap off = make_elements(s, 0);
  EXPECT_FALSE(off.split());
}

TEST(Elements, TheMapNamesTheInputPatchOfEveryElement) {
  Scene s(Tile::centred(2, 2));
  add_ground(s, s.add_component("soil"), 1.0);  // four 1 m^2 facets
  const ElementMap map = make_elements(s, 0.71);  // each facet: its two triangles of 0.5 m^2 < 0.71^2
  EXPECT_EQ(map.patches, 4u);
  EXPECT_EQ(map.elements(), 8u);
  EXPECT_EQ(map.split_patches(), 4u);
  for (PatchId p = 0; p < 4; ++p) EXPECT_EQ(map.patch_of(p), p);
  for (PatchId e = 4; e < 8; ++e) EXPECT_EQ(map.patch_of(e), e - 4);
  EXPECT_EQ(describe_elements(map, 0.71), "elements: 4 patches larger than 0.71 m x 0.71 m split, 8 elements in all");
  EXPECT_EQ(describe_elements(ElementMap::identity(4), 0.5), "");
}

TEST(Elements, TheAutomaticSizeIsTwiceTheLeafSizeOfAUnitOfLeafArea) {
  Scene s(Tile::centred(2, 2));
  const ComponentId leaf = s.add_component("leaf"), soil = s.add_component("soil");
  // 300 leaves of 1 cm^2 hold a quarter of the leaf area, 100 of 9 cm^2 the rest: the area-weighted median
  // is the large leaf (3 cm), the plain median the small one.
  for (int i = 0; i < 300; ++i) s.add_quad({0, 0, 1}, {0.01, 0, 1}, {0.01, 0.01, 1}, {0, 0.01, 1}, leaf);
  for (int i = 0; i < 100; ++i) s.add_quad({0, 0, 2}, {0.03, 0, 2}, {0.03, 0.03, 2}, {0, 0.03, 2}, leaf);
  s.add_quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, soil);
  EXPECT_NEAR(auto_element_size(s, [&](ComponentId c) { return c == leaf; }), 0.06, 1e-6);  // float vertices
  EXPECT_NEAR(auto_element_size(Scene(Tile::centred(1, 1))), 0.0, 0.0);
}

TEST(Elements, TooManyElementsIsALimitErrorBeforeAnythingIsSplit) {
  Scene s(Tile::centred(2, 2));
  s.add_quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, s.add_component("soil"));
  const std::string e = test::error_of([&] { make_elements(s, 0.001, {}, 1000); });
  EXPECT_EQ(e, "elements of 0.001 m would make 4004450 elements of the scene's 1 patches (at most 1000); set "
               "radiosity.element_size larger, or off");
  EXPECT_EQ(s.patch_count(), 1u);
}
