#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <sylva/core/angles.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/raycast/ray_caster.hpp>
#include <sylva/scene/ground.hpp>

using namespace sylva;

namespace {
Ray ray(Vec3 o, Vec3 d, double tmax = INFINITY) {
  Ray r;
  r.origin = o;
  r.direction = normalize(d);
  r.tmax = tmax;
  return r;
}
}  // namespace

TEST(RayCaster, AnalyticHitOnAQuadFromBothSides) {
  Scene s(Tile::centred(10, 10));
  const PatchId q = s.add_quad({-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}, s.add_component("leaf"));
  const auto rc = make_ray_caster(s, {.periodic = false});
  Hit h = rc->intersect(ray({0.2, 0.3, 5}, {0, 0, -1}));
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.patch, q);
  EXPECT_EQ(h.side, Side::front);
  EXPECT_NEAR(h.distance, 4.0, 1e-6);
  EXPECT_NEAR(length(h.point - Vec3(0.2, 0.3, 1)), 0, 1e-6);
  h = rc->intersect(ray({0.5, -0.5, -2}, {0, 0, 1}));
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.side, Side::back);
  EXPECT_NEAR(h.distance, 3.0, 1e-6);
  // Oblique: from (0,0,3) toward (0.5,0.5,1).
  h = rc->intersect(ray({0, 0, 3}, {0.5, 0.5, -2}));
  EXPECT_NEAR(h.distance, std::sqrt(4.5), 1e-6);
  EXPECT_EQ(rc->intersect(ray({1.5, 0, 5}, {0, 0, -1})).kind, HitKind::bottom);
  EXPECT_EQ(rc->intersect(ray({0, 0, 5}, {0, 0, 1})).kind, HitKind::sky);
}

TEST(RayCaster, DiscIsAnExactPrimitive) {
  Scene s(Tile::centred(10, 10));
  const PatchId d = s.add_disc({0, 0, 1}, {0, 0, 1}, 0.5, s.add_component("leaf"));
  const auto rc = make_ray_caster(s, {.periodic = false});
  EXPECT_TRUE(rc->intersect(ray({0.49, 0, 3}, {0, 0, -1})).hit());
  EXPECT_TRUE(rc->intersect(ray({0.35, 0.35, 3}, {0, 0, -1})).hit());  // r = 0.495
  EXPECT_FALSE(rc->intersect(ray({0.36, 0.36, 3}, {0, 0, -1})).hit());  // r = 0.509
  const Hit h = rc->intersect(ray({0, 0, 0}, {0, 0, 1}));
  EXPECT_EQ(h.patch, d);
  EXPECT_EQ(h.side, Side::back);
  EXPECT_NEAR(h.distance, 1.0, 1e-6);
  EXPECT_EQ(h.triangle, no_index);
}

TEST(RayCaster, PeriodicWrapHitsAfterThePredictedNumberOfWraps) {
  // Unit tile, ground at z = 0, a marker at z = 1 (out of the ray's way) so the scene spans [0, 1] m,
  // and a small target square at z = 0.5 around (0.5, 0.5). A shallow ray along +x from x = 0.05,
  // dropping s per metre, crosses z = 0.5 at x = 0.5 + N: it must hit the target after N wraps.
  // Coordinates of the tile's frame [0, 1) (w), the scene's local frame centred on it.
  Scene s(Tile{0, 1, 0, 1});
  const auto w = [&](double x, double y, double z) { return s.to_local({x, y, z}); };
  add_ground(s, s.add_component("soil"), 1.0);
  const auto leaf = s.add_component("leaf");
  s.add_quad(w(0.9, 0.9, 1), w(0.95, 0.9, 1), w(0.95, 0.95, 1), w(0.9, 0.95, 1), leaf);
  const PatchId target = s.add_quad(w(0.45, 0.45, 0.5), w(0.55, 0.45, 0.5), w(0.55, 0.55, 0.5), w(0.45, 0.55, 0.5), leaf);
  const auto rc = make_ray_caster(s);
  for (int n : {0, 1, 7, 40}) {
    const double slope = 0.001;
    const Ray r = ray(w(0.05, 0.5, 0.5 + slope * (0.45 + n)), {1, 0, -slope});
    const Hit h = rc->intersect(r);
    ASSERT_TRUE(h.hit()) << n;
    EXPECT_EQ(h.patch, target) << n;
    EXPECT_EQ(h.wraps, std::uint32_t(n));
    EXPECT_NEAR(h.distance, (0.45 + n) * std::sqrt(1 + slope * slope), 1e-4);
    EXPECT_NEAR(s.to_world(h.point).x, 0.5, 1e-4);
    EXPECT_TRUE(s.tile().contains(h.point.x, h.point.y));
  }
  // Diagonal wraps (through corners) too: along (1, 1, -s) from (0.05, 0.05).
  const double slope = 0.002;
  const Hit h = rc->intersect(ray(w(0.05, 0.05, 0.5 + slope * std::sqrt(2.0) * (0.45 + 3)), {1, 1, -slope * std::sqrt(2.0)}));
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.patch, target);
  EXPECT_EQ(h.wraps, 3u);
}

TEST(RayCaster, HorizontalRayIsLostAfterTheWrapLimit) {
  Scene s(Tile{0, 1, 0, 1});
  const auto w = [&](double x, double y, double z) { return s.to_local({x, y, z}); };
  add_ground(s, s.add_component("soil"), 1.0);
  s.add_quad(w(0.9, 0.9, 1), w(0.95, 0.9, 1), w(0.95, 0.95, 1), w(0.9, 0.95, 1), 0);
  const auto rc = make_ray_caster(s, {.periodic = true, .max_wraps = 50});
  const Hit h = rc->intersect(ray(w(0.5, 0.5, 0.5), {1, 0.1, 0}));
  EXPECT_EQ(h.kind, HitKind::lost);
  EXPECT_EQ(h.wraps, 50u);
}

TEST(RayCaster, RaysFromFarAboveAndOutsideTheTileLandInIt) {
  Scene s(Tile::centred(4, 4));
  const PatchId g = s.add_quad({-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}, s.add_component("soil"));
  s.add_disc({0, 0, 2}, {0, 0, 1}, 0.1, s.add_component("leaf"));
  const auto rc = make_ray_caster(s);
  const Hit h = rc->intersect(ray({103.3, -57.1, 1000}, direction_from_angles(radians(60), radians(30)) * -1.0));
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.patch, g);
  EXPECT_TRUE(s.tile().contains(h.point.x, h.point.y));
  EXPECT_NEAR(h.distance, 1000 / std::cos(radians(60)), 1e-3);
}

TEST(RayCaster, InfiniteGroundHasNoLeaks) {
  // Ground facets with shared edges: rays in every downward direction hit, upward ones reach the sky.
  Scene s(Tile::centred(2, 2));
  add_ground(s, s.add_component("soil"), 0.1);
  s.add_disc({0, 0, 1}, {0, 0, 1}, 0.01, s.add_component("leaf"));
  const auto rc = make_ray_caster(s);
  Rng rng(3, 0);
  int miss = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec3 d = sample_uniform_sphere(rng.uniform(), rng.uniform());
    if (std::abs(d.z) < 1e-3) continue;
    const Hit h = rc->intersect(ray({rng.uniform(-1, 1), rng.uniform(-1, 1), 0.5}, d));
    if (d.z < 0) miss += !h.hit() || s.component_name(s.patch(h.patch).component) != "soil";
    else miss += h.kind != HitKind::sky && !(h.hit() && s.patch(h.patch).component == 1);
  }
  EXPECT_EQ(miss, 0);
}

TEST(RayCaster, RaysExactlyOnEdgesAndVerticesHit) {
  // Points on the facets' shared edges and corners, and on each quad's internal diagonal.
  Scene s(Tile::centred(1, 1));
  add_ground(s, s.add_component("soil"), 0.25);
  s.add_disc({0, 0, 1}, {0, 0, 1}, 0.01, s.add_component("leaf"));
  const auto rc = make_ray_caster(s);
  int miss = 0, n = 0;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 4; ++j) {
      const double a = -0.5 + i * 0.025, b = -0.5 + j * 0.25;
      for (const Vec3& o : {Vec3(a, b, 0.5), Vec3(b, a, 0.5), Vec3(a, a, 0.5), Vec3(a, -a, 0.5)}) {
        if (std::abs(o.x) < 0.02 && std::abs(o.y) < 0.02) continue;  // under the leaf
        ++n;
        miss += !rc->intersect(ray(o, {0, 0, -1})).hit();
      }
    }
  EXPECT_GT(n, 600);
  EXPECT_EQ(miss, 0);
}

TEST(RayCaster, Occlusion) {
  Scene s(Tile::centred(4, 4));
  add_ground(s, s.add_component("soil"), 1.0);
  s.add_quad({-0.5, -0.5, 1}, {0.5, -0.5, 1}, {0.5, 0.5, 1}, {-0.5, 0.5, 1}, s.add_component("leaf"));
  const auto rc = make_ray_caster(s);
  EXPECT_TRUE(rc->occluded(ray({0, 0, 0.5}, {0, 0, 1})));
  EXPECT_FALSE(rc->occluded(ray({0, 0, 0.5}, {0, 0, 1}, 0.4)));
  EXPECT_FALSE(rc->occluded(ray({1, 1, 0.5}, {0, 0, 1})));
  // Toward a low sun in the east, across the east wall: shaded by the leaf in the next tile.
  EXPECT_TRUE(rc->occluded(ray({1.8, 0, 0.5}, {1, 0, 0.5 / 2.2})));
  EXPECT_FALSE(rc->occluded(ray({1.8, 0, 0.5}, {1, 0, 0.5 / 1.5})));
}

TEST(RayCaster, TransmittedAndReflectedRaysDoNotReHitTheirPatch) {
  Scene s(Tile::centred(2, 2));
  add_ground(s, s.add_component("soil"), 0.5);
  const auto leaf = s.add_component("leaf");
  const PatchId tilted = s.add_quad({-0.2, -0.2, 1}, {0.2, -0.2, 1.1}, {0.2, 0.2, 1.2}, {-0.2, 0.2, 1.1}, leaf);
  const PatchId disc = s.add_disc({0.5, 0.5, 0.6}, {0.3, -0.2, 0.9}, 0.15, leaf);
  const auto rc = make_ray_caster(s);
  Rng rng(7, 0);
  int self = 0;
  for (PatchId id : {tilted, disc}) {
    const Vec3 n = s.patch(id).normal;
    const Frame f = Frame::from_normal(n);
    for (int i = 0; i < 20000; ++i) {
      const SurfacePoint p = s.sample_point(id, rng.uniform(), rng.uniform());
      const Vec3 local = sample_cosine_hemisphere(rng.uniform(), rng.uniform());
      // Half transmitted (back side), half reflected (front side).
      const Vec3 d = (i % 2 ? f.to_world(local) : f.to_world({local.x, local.y, -local.z}));
      const Hit h = rc->intersect(Ray::leaving(p, d));
      self += h.hit() && h.patch == id && h.wraps == 0;
    }
  }
  EXPECT_EQ(self, 0);
}

TEST(RayCaster, MeshPatchShadesItself) {
  // A folded organ: two triangles facing each other; a ray from one reaches the other, same patch.
  Scene s(Tile::centred(10, 10));
  const std::vector<Vec3> v = {{0, 0, 0}, {0, 1, 0}, {1, 0.5, 1}, {-1, 0.5, 1}};
  const std::vector<std::array<std::uint32_t, 3>> t = {{0, 1, 2}, {1, 0, 3}};
  const PatchId id = s.add_mesh(v, t, s.add_component("grass"));
  const auto rc = make_ray_caster(s, {.periodic = false});
  const SurfacePoint p = s.sample_point(id, 0.25, 0.5);  // on the first triangle
  ASSERT_EQ(p.triangle, s.patch(id).first);
  const Hit h = rc->intersect(Ray::leaving(p, normalize(Vec3(-1, 0, 0.3))));
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.patch, id);
  EXPECT_EQ(h.triangle, s.patch(id).first + 1);
}

TEST(RayCaster, GeometryAcrossAWallIsFoundFromBothSidesAndCountsOnce) {
  // A quad straddling the east wall of a unit tile: hits on either side report the same patch.
  Scene s(Tile{0, 1, 0, 1});
  const auto w = [&](double x, double y, double z) { return s.to_local({x, y, z}); };  // the tile's frame [0, 1)
  add_ground(s, s.add_component("soil"), 1.0);
  const PatchId q = s.add_quad(w(0.8, 0.4, 0.5), w(1.2, 0.4, 0.5), w(1.2, 0.6, 0.5), w(0.8, 0.6, 0.5), s.add_component("leaf"));
  EXPECT_NEAR(s.area(1), 0.08, 1e-6 * 0.08);  // single-precision vertices
  const auto rc = make_ray_caster(s);
  EXPECT_GT(rc->primitive_count(), s.triangles().size());
  for (double x : {0.85, 0.95, 0.05, 0.15}) {
    const Hit h = rc->intersect(ray(w(x, 0.5, 0.9), {0, 0, -1}));
    ASSERT_TRUE(h.hit()) << x;
    EXPECT_EQ(h.patch, q) << x;
  }
  EXPECT_NE(rc->intersect(ray(w(0.25, 0.5, 0.9), {0, 0, -1})).patch, q);
  // Leaving a hit on the image across the wall (x = 0.05), the ray does not find its own patch again.
  const Hit across = rc->intersect(ray(w(0.05, 0.5, 0.9), {0, 0, -1}));
  ASSERT_EQ(across.patch, q);
  EXPECT_EQ(across.image_dx, -1);  // the quad shifted one tile west
  for (const Vec3& d : {Vec3(0, 0, 1), normalize(Vec3(0.3, 0.1, 1)), normalize(Vec3(-0.5, 0, 0.2))})
    EXPECT_EQ(rc->intersect(Ray::leaving(across.surface_point(), d)).kind, HitKind::sky) << d.x;
  // A ray leaving the part of the quad outside the tile, toward its image, is not excluded there:
  // leaving (1.1, 0.5) upward-west it reaches nothing of itself; downward it reaches the ground.
  SurfacePoint p{w(1.1, 0.5, 0.5), {0, 0, 1}, q, s.patch(q).first};
  EXPECT_NE(rc->intersect(Ray::leaving(p, normalize(Vec3(-0.1, 0, -1)))).patch, q);
  EXPECT_EQ(rc->intersect(Ray::leaving(p, normalize(Vec3(-0.1, 0, 1)))).kind, HitKind::sky);
}

TEST(RayCaster, BatchesMatchSingleQueries) {
  Scene s(Tile::centred(2, 2));
  add_ground(s, s.add_component("soil"), 0.2);
  Rng rng(9, 0);
  const auto leaf = s.add_component("leaf");
  for (int i = 0; i < 200; ++i)
    s.add_disc({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.2, 1)}, sample_uniform_sphere(rng.uniform(), rng.uniform()), 0.05, leaf);
  const auto rc = make_ray_caster(s);
  std::vector<Ray> rays;
  for (int i = 0; i < 1000; ++i) rays.push_back(ray({rng.uniform(-1, 1), rng.uniform(-1, 1), 2}, {rng.uniform(-1, 1), rng.uniform(-1, 1), -1}));
  std::vector<Hit> hits(rays.size());
  std::vector<std::uint8_t> blocked(rays.size());
  rc->intersect(rays, hits);
  rc->occluded(rays, blocked);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Hit h = rc->intersect(rays[i]);
    ASSERT_EQ(h.patch, hits[i].patch);
    ASSERT_EQ(h.distance, hits[i].distance);
    ASSERT_EQ(bool(blocked[i]), rc->occluded(rays[i]));
    ASSERT_EQ(bool(blocked[i]), h.hit());
  }
}

TEST(RayCaster, BatchesOfRaysLeavingPatchesMatchSingleQueries) {
  // Rays leaving discs, 40 per disc (packets of 16, 16 and 8 sharing one exclusion), some of them across the
  // walls of a small tile, some to the sky: the batch finds what each ray finds alone, the disc left excluded.
  Scene s(Tile::centred(1, 1));
  add_ground(s, s.add_component("soil"), 0.3);
  Rng rng(11, 0);
  const auto leaf = s.add_component("leaf");
  for (int i = 0; i < 300; ++i)
    s.add_disc({rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(0.1, 1)}, sample_uniform_sphere(rng.uniform(), rng.uniform()),
               0.04, leaf);
  const auto rc = make_ray_caster(s);
  std::vector<Ray> rays;
  for (PatchId p = 1; p < s.patch_count(); ++p)
    for (int r = 0; r < 40; ++r) {
      const SurfacePoint sp = s.sample_point(p, rng.uniform(), rng.uniform());
      const Vec3 n = r % 2 ? -sp.normal : sp.normal;
      rays.push_back(Ray::leaving(sp, Frame::from_normal(n).to_world(sample_cosine_hemisphere(rng.uniform(), rng.uniform()))));
    }
  // A vector that held other hits before: every field of every result is this batch's.
  Hit stale;
  stale.kind = HitKind::patch;
  stale.patch = 7;
  stale.distance = 3;
  stale.wraps = 5;
  std::vector<Hit> hits(rays.size(), stale);
  rc->intersect(rays, hits);
  std::map<HitKind, int> kinds;
  int wrapped = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Hit h = rc->intersect(rays[i]);
    ASSERT_EQ(h.kind, hits[i].kind) << i;
    ASSERT_EQ(h.patch, hits[i].patch) << i;
    // Its own disc only as an image in another tile, reached across a wall.
    if (h.patch == rays[i].exclude_patch) ASSERT_GT(h.wraps, 0u) << i;
    ASSERT_EQ(h.side, hits[i].side) << i;
    ASSERT_EQ(h.wraps, hits[i].wraps) << i;
    ASSERT_EQ(h.image_dx, hits[i].image_dx) << i;
    ASSERT_EQ(h.image_dy, hits[i].image_dy) << i;
    ASSERT_NEAR(h.distance, hits[i].distance, 1e-6 * (1 + h.distance)) << i;
    ASSERT_EQ(h.point.x, hits[i].point.x) << i;
    ++kinds[h.kind];
    wrapped += h.wraps > 0;
  }
  // Not trivially one kind of ending: hits, escapes to the sky, and walls crossed.
  EXPECT_GT(kinds[HitKind::patch], 1000);
  EXPECT_GT(kinds[HitKind::sky], 1000);
  EXPECT_GT(wrapped, 100);
}
