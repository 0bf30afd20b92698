// Instanced leaf clouds: the same hits as the same leaves stored one by one, in a fraction of the memory.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include <sylva/core/error.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/raycast/ray_caster.hpp>
#include <sylva/scene/ground.hpp>
#include <sylva/scene/leaf_cloud.hpp>

using namespace sylva;

namespace {

// A spherical cloud of `n` randomly oriented discs of radius r within radius R of its centre.
std::vector<Disc> sphere_cloud(int n, double R, double r, std::uint64_t seed) {
  Rng rng(seed, 0);
  std::vector<Disc> out;
  while (int(out.size()) < n) {
    const Vec3 p{R * (2 * rng.uniform() - 1), R * (2 * rng.uniform() - 1), R * (2 * rng.uniform() - 1)};
    if (length(p) > R) continue;
    const Vec3 nrm = sample_uniform_sphere(rng.uniform(), rng.uniform());
    out.push_back({Vec3f(p), Vec3f(nrm), float(r), no_patch});
  }
  return out;
}

// The cloud at the positions, once as an instanced cloud and once leaf by leaf.
struct Pair {
  Scene instanced{Tile::centred(6, 6)}, flat{Tile::centred(6, 6)};
};

Pair make_scenes(const std::vector<Disc>& cloud, const std::vector<Vec3>& at) {
  Pair p;
  for (Scene* s : {&p.instanced, &p.flat}) add_ground(*s, s->add_component("soil"), 0.5);
  const ComponentId li = p.instanced.add_component("leaf"), lf = p.flat.add_component("leaf");
  p.instanced.add_disc_cloud(cloud, at, li);
  for (const Vec3& o : at)
    for (const Disc& d : cloud) p.flat.add_disc(o + Vec3(d.centre), Vec3(d.normal), d.radius, lf);
  return p;
}

}  // namespace

TEST(LeafCloud, InstancedHitsEqualTheLeavesStoredOneByOne) {
  // Five crowns, two of them across the tile's walls (their images must be hit too).
  const auto cloud = sphere_cloud(3000, 1.0, 0.05, 3);
  const std::vector<Vec3> at = {{0, 0, 2}, {-2.9, 0.5, 2.2}, {1.5, 2.8, 1.8}, {-1.5, -1.5, 2.5}, {2.0, -0.5, 3.0}};
  const Pair p = make_scenes(cloud, at);
  ASSERT_EQ(p.instanced.patch_count(), p.flat.patch_count());
  const auto a = make_ray_caster(p.instanced), b = make_ray_caster(p.flat);
  Rng rng(11, 0);
  int hits = 0, leaf_hits = 0;
  for (int i = 0; i < 20000; ++i) {
    Ray r;
    r.origin = {6 * rng.uniform() - 3, 6 * rng.uniform() - 3, 5.0};
    r.direction = sample_uniform_sphere(rng.uniform(), rng.uniform());
    if (r.direction.z > 0) r.direction.z = -r.direction.z;
    const Hit ha = a->intersect(r), hb = b->intersect(r);
    ASSERT_EQ(ha.kind, hb.kind) << i;
    if (!ha.hit()) continue;
    ++hits;
    leaf_hits += ha.patch >= p.flat.patch_count() - cloud.size() * at.size();
    ASSERT_EQ(ha.patch, hb.patch) << i;
    ASSERT_NEAR(ha.distance, hb.distance, 1e-4) << i;
    ASSERT_EQ(ha.image_dx, hb.image_dx) << i;
    ASSERT_EQ(ha.image_dy, hb.image_dy) << i;
    // Leaving the hit must not meet the same leaf again, in either.
    const Ray out = Ray::leaving(ha.surface_point(), -r.direction);
    const Hit back = a->intersect(out);
    ASSERT_FALSE(back.hit() && back.patch == ha.patch && back.image_dx == ha.image_dx && back.image_dy == ha.image_dy) << i;
    ASSERT_EQ(a->occluded(out), b->occluded(out)) << i;
  }
  EXPECT_GT(leaf_hits, 2000);
  EXPECT_GT(hits, 15000);
}

TEST(LeafCloud, LoneLeavesBesideAnInstancedCloudDoNotHitThemselves) {
  // Leaves added one by one after an instanced cloud are cast one by one, by their own index among the
  // discs: a ray leaving one must be found as it is in the scene stored leaf by leaf, and never hit its leaf
  // before it crosses a wall.
  const auto cloud = sphere_cloud(2000, 1.0, 0.05, 17);
  Pair p = make_scenes(cloud, {{0, 0, 2}, {-2.9, 0.5, 2.2}});
  const auto lone = sphere_cloud(300, 2.5, 0.05, 19);
  const PatchId first_lone = PatchId(p.flat.patch_count());
  for (const Disc& d : lone)
    for (Scene* s : {&p.instanced, &p.flat}) s->add_disc(Vec3(d.centre) + Vec3{0, 0, 2}, Vec3(d.normal), d.radius, ComponentId(1));
  ASSERT_EQ(p.instanced.instanced_clouds(), std::vector<std::uint8_t>{1});
  const auto a = make_ray_caster(p.instanced), b = make_ray_caster(p.flat);
  Rng rng(23, 0);
  int hits = 0, self_images = 0;
  for (int i = 0; i < 20000; ++i) {
    const PatchId from = first_lone + PatchId(i % lone.size());
    const SurfacePoint sp = p.flat.sample_point(from, rng.uniform(), rng.uniform());
    const Vec3 dir = sample_uniform_sphere(rng.uniform(), rng.uniform());
    const Hit ha = a->intersect(Ray::leaving(sp, dir)), hb = b->intersect(Ray::leaving(sp, dir));
    ASSERT_EQ(ha.kind, hb.kind) << i;
    if (!ha.hit()) continue;
    ++hits;
    ASSERT_EQ(ha.patch, hb.patch) << i;
    // A ray that crossed a wall may meet the leaf's image in the next tile; one that did not, never its leaf.
    if (ha.wraps == 0) ASSERT_NE(ha.patch, from) << i;
    else self_images += ha.patch == from;
  }
  EXPECT_GT(hits, 2000);
  std::printf("%d of %d hits on the leaf's own image in another tile\n", self_images, hits);
}

TEST(LeafCloud, InstancesAreStoredOnce) {
  // 20 instances of 5,000 leaves: Embree's memory must stay well below the leaf-by-leaf build.
  const auto cloud = sphere_cloud(5000, 0.8, 0.04, 5);
  std::vector<Vec3> at;
  for (int i = 0; i < 20; ++i) at.push_back({-2.5 + 0.25 * i, -2.0 + 0.2 * i, 2.0});
  const Pair p = make_scenes(cloud, at);
  const auto a = make_ray_caster(p.instanced), b = make_ray_caster(p.flat);
  ASSERT_GT(b->memory_bytes(), 0u);
  std::printf("Embree memory for 20 x 5,000 leaves: instanced %.1f MB, leaf by leaf %.1f MB\n", a->memory_bytes() / 1e6,
              b->memory_bytes() / 1e6);
  EXPECT_LT(a->memory_bytes() * 5, b->memory_bytes()) << a->memory_bytes() << " vs " << b->memory_bytes();
}

TEST(LeafCloud, ChangedInstancesFallBackToSingleLeaves) {
  // Moving one leaf of one instance breaks the copy: that cloud is then cast leaf by leaf, still right.
  const auto cloud = sphere_cloud(500, 0.5, 0.05, 7);
  Pair p = make_scenes(cloud, {{0, 0, 2}, {1.5, 1.5, 2}});
  const PatchId moved = PatchId(p.instanced.patch_count() - 1);
  p.instanced.map_patch(moved, [](const Vec3& v) { return v + Vec3{0, 0, 0.2}; });
  p.flat.map_patch(moved, [](const Vec3& v) { return v + Vec3{0, 0, 0.2}; });
  const auto a = make_ray_caster(p.instanced), b = make_ray_caster(p.flat);
  Rng rng(13, 0);
  for (int i = 0; i < 5000; ++i) {
    Ray r;
    r.origin = {6 * rng.uniform() - 3, 6 * rng.uniform() - 3, 5.0};
    r.direction = normalize(Vec3{rng.uniform() - 0.5, rng.uniform() - 0.5, -1});
    const Hit ha = a->intersect(r), hb = b->intersect(r);
    ASSERT_EQ(ha.patch, hb.patch) << i;
  }
}

TEST(LeafCloud, FilesAreReadAndBadLinesNamed) {
  std::istringstream good("# R Xc Yc Zc Dx Dy Dz\n0.1 0 0 0 0 0 2\n\n0.05, 1, 2, 3, 1, 0, 0  # a comment\n");
  const auto leaves = read_leaf_cloud(good, "leaves.txt");
  ASSERT_EQ(leaves.size(), 2u);
  EXPECT_FLOAT_EQ(leaves[0].normal.z, 1.0f);
  EXPECT_FLOAT_EQ(leaves[1].centre.z, 3.0f);
  auto msg = [](const std::string& text, bool positions) {
    std::istringstream in(text);
    try {
      if (positions) read_positions(in, "crowns.txt");
      else read_leaf_cloud(in, "leaves.txt");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(msg("0.1 0 0 0 0 0 1\n0.1 0 0 0 0 1\n", false), "leaves.txt:2: 6 numbers, expected 7 (R Xc Yc Zc Dx Dy Dz)");
  EXPECT_EQ(msg("0.1 0 0 x 0 0 1\n", false), "leaves.txt:1:9: 'x' is not a number");
  EXPECT_EQ(msg("0.1 0 0 nan 0 0 1\n", false), "leaves.txt:1:9: nan is not finite");
  EXPECT_EQ(msg("0 0 0 0 0 0 1\n", false), "leaves.txt:1: leaf radius 0 is not positive");
  EXPECT_EQ(msg("0.1 0 0 0 0 0 0\n", false), "leaves.txt:1: leaf normal (0, 0, 0) has no direction");
  EXPECT_EQ(msg("# nothing\n", false), "leaves.txt: the leaf cloud has no leaves");
  EXPECT_EQ(msg("1 2\n", true), "crowns.txt:1: 2 numbers, expected 3 (x y z)");
  EXPECT_EQ(msg("", true), "crowns.txt: the positions file has no positions");
}

TEST(LeafCloud, FarAwayLeavesAreAnInputError) {
  // A leaf 10^35 m away (found by fuzzing): its periodic images cannot be counted in whole tiles.
  Scene s(Tile::centred(2, 2));
  const std::vector<Disc> leaves = {{Vec3f{0, 0, 0}, Vec3f{0, 0, 1}, 4e35f, no_patch}};
  s.add_disc_cloud(leaves, std::vector<Vec3>{{0, 0, 1}}, s.add_component("leaf"));
  try {
    make_ray_caster(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lies more than 1000 tiles outside the tile"), std::string::npos) << e.what();
  }
}

TEST(LeafCloud, ALeafHundredsOfTilesWideIsAnInputError) {
  // A disc of radius 1896 m on a 2 m tile (found by fuzzing): an image per tile it overlaps would be 3.6 M
  // instances; beyond 10^4 images one primitive is refused instead.
  Scene s(Tile::centred(2, 2));
  const std::vector<Disc> leaves = {{Vec3f{0, 0, 0}, Vec3f{0, 0, 1}, 1896.1f, no_patch}};
  s.add_disc_cloud(leaves, std::vector<Vec3>{{0, 0, 1}}, s.add_component("leaf"));
  try {
    make_ray_caster(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tiles (at most 10^4 periodic images of one primitive or leaf cloud)"), std::string::npos)
        << e.what();
  }
}

TEST(LeafCloud, RaysLeavingDiscsFarFromTheOriginMissTheirOwnDiscAtEveryAngle) {
  // On a tile 270 m from the origin, where a float coordinate's last place is 30 um, a ray leaving a disc in
  // a direction down to a thousandth of a radian from its plane, on either side, never meets its own disc
  // before it wraps, and a neighbour 1 cm away along the normal is found at its distance.
  Scene s;
  s.set_tile(Tile{264, 270, 264, 270});
  const ComponentId leaf = s.add_component("leaf");
  Rng rng(29, 0);
  std::vector<PatchId> lone;
  for (int i = 0; i < 400; ++i) {
    const Vec3 c{264 + 6 * rng.uniform(), 264 + 6 * rng.uniform(), 1 + 4 * rng.uniform()};
    lone.push_back(s.add_disc(c, sample_uniform_sphere(rng.uniform(), rng.uniform()), 0.05, leaf));
  }
  // Two parallel discs 1 cm apart.
  const PatchId below = s.add_disc({267, 267, 0.50}, {0, 0, 1}, 0.05, leaf), above = s.add_disc({267, 267, 0.51}, {0, 0, 1}, 0.05, leaf);
  const auto caster = make_ray_caster(s);
  int checked = 0;
  for (int i = 0; i < 40000; ++i) {
    const PatchId from = lone[std::size_t(i) % lone.size()];
    const SurfacePoint sp = s.sample_point(from, rng.uniform(), rng.uniform());
    // Elevation above the plane from 1e-3 rad to 90 degrees, on either side.
    const double elev = std::exp(std::log(1e-3) * rng.uniform()), az = 2 * M_PI * rng.uniform();
    const Frame f = Frame::from_normal(i % 2 ? sp.normal : -sp.normal);
    const Vec3 dir = f.to_world({std::cos(elev) * std::cos(az), std::cos(elev) * std::sin(az), std::sin(elev)});
    const Ray r = Ray::leaving(sp, dir);
    const Hit h = caster->intersect(r);
    if (h.hit() && h.wraps == 0) ASSERT_NE(h.patch, from) << i << " elevation " << elev;
    if (!caster->occluded(r)) ASSERT_FALSE(h.hit() && h.distance < r.tmax) << i;
    ++checked;
  }
  EXPECT_EQ(checked, 40000);
  const SurfacePoint up = s.sample_point(below, 0.3, 0.6);
  const Hit h = caster->intersect(Ray::leaving(up, {0, 0, 1}));
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.patch, above);
  EXPECT_NEAR(h.distance, 0.01, 1e-5);
}
