// Repeated groups of patches (a tree planted many times): every copy is a patch of its own, placed
// rigidly; ray casting hits the copies exactly where it hits the same patches stored one by one.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/raycast/ray_caster.hpp>
#include <sylva/scene/ground.hpp>
#include <sylva/scene/mesh_io.hpp>

#include "support/copies.hpp"

using namespace sylva;

using test::make_copied_pair;
using test::Pair;

TEST(Copies, PatchRecordsArePlacedPrototypes) {
  const Pair p = make_copied_pair(200);
  ASSERT_EQ(p.copied.patch_count(), p.flat.patch_count());
  ASSERT_EQ(p.copied.copy_groups().size(), 1u);
  EXPECT_EQ(p.copied.copies().size(), 5u);  // the prototype is copy 0
  Scene ground(Tile::centred(6, 6));
  add_ground(ground, ground.add_component("soil"), 0.5);
  const std::size_t own = p.copied.triangles().size() - ground.triangles().size();  // the prototype's
  EXPECT_EQ(p.flat.triangles().size(), ground.triangles().size() + 5 * own);
  for (PatchId id = 0; id < p.copied.patch_count(); ++id) {
    const Patch &a = p.copied.patch(id), &b = p.flat.patch(id);
    ASSERT_NEAR(a.area, b.area, 1e-5 * b.area) << id;  // b's placed vertices are rounded to float
    ASSERT_NEAR(dot(a.normal, b.normal), 1.0, 1e-6) << id;
    ASSERT_LT(length(a.centroid - b.centroid), 1e-5) << id;
    ASSERT_EQ(a.component, b.component) << id;
    if (a.shape == PatchShape::polygon) {
      const auto la = p.copied.outline(id), lb = p.flat.outline(id);
      ASSERT_EQ(la.size(), lb.size());
      for (std::size_t i = 0; i < la.size(); ++i) ASSERT_LT(length(la[i] - lb[i]), 1e-5) << id;
    }
  }
  const Bounds ba = p.copied.bounds(), bb = p.flat.bounds();
  EXPECT_LT(length(ba.lo - bb.lo) + length(ba.hi - bb.hi), 1e-5);
  // A sample point of a copy lies on the copy, with the copy's normal.
  const PatchId last = PatchId(p.copied.patch_count() - 2);  // a leaf of the last copy
  const SurfacePoint sp = p.copied.sample_point(last, 0.3, 0.6);
  EXPECT_NEAR(dot(sp.position - p.copied.patch(last).centroid, p.copied.patch(last).normal), 0.0, 1e-6);
  EXPECT_NEAR(dot(sp.normal, p.copied.patch(last).normal), 1.0, 1e-6);
  EXPECT_EQ(sp.patch, last);
}

TEST(Copies, HitsEqualThePatchesStoredOneByOne) {
  const Pair p = make_copied_pair(1500);
  const auto a = make_ray_caster(p.copied), b = make_ray_caster(p.flat);
  Rng rng(11, 0);
  int hits = 0, copy_hits = 0, differ = 0;
  const int n = 20000;
  const std::size_t first_copy = p.copied.patch_count() - 4 * p.plant_patches;
  for (int i = 0; i < n; ++i) {
    Ray r;
    r.origin = {6 * rng.uniform() - 3, 6 * rng.uniform() - 3, 4.0};
    r.direction = sample_uniform_sphere(rng.uniform(), rng.uniform());
    if (r.direction.z > 0) r.direction.z = -r.direction.z;
    const Hit ha = a->intersect(r), hb = b->intersect(r);
    // Single-precision vertices against a single-precision instance transform: a ray grazing an edge may
    // go either way.
    if (ha.kind != hb.kind || ha.patch != hb.patch) {
      ++differ;
      continue;
    }
    if (!ha.hit()) continue;
    ++hits;
    copy_hits += ha.patch >= first_copy;
    ASSERT_NEAR(ha.distance, hb.distance, 1e-4) << i;
    ASSERT_EQ(ha.side, hb.side) << i;
    ASSERT_EQ(ha.image_dx, hb.image_dx) << i;
    ASSERT_EQ(ha.image_dy, hb.image_dy) << i;
    ASSERT_NEAR(dot(ha.normal, hb.normal), 1.0, 1e-5) << i;
    // Leaving the hit must not meet the same patch again.
    const Ray out = Ray::leaving(ha.surface_point(), -r.direction);
    const Hit back = a->intersect(out);
    ASSERT_FALSE(back.hit() && back.patch == ha.patch && back.image_dx == ha.image_dx && back.image_dy == ha.image_dy) << i;
    // (each from its own hit: a mesh patch's exclusion names its triangle, numbered in its own scene)
    ASSERT_EQ(a->occluded(out), b->occluded(Ray::leaving(hb.surface_point(), -r.direction))) << i;
  }
  std::printf("%d of %d rays hit, %d of them a copy; %d differ\n", hits, n, copy_hits, differ);
  EXPECT_LE(differ, n / 1000);
  EXPECT_GT(copy_hits, 1500);
  EXPECT_EQ(a->primitive_count() >= b->primitive_count() - 50, true);  // the images of the wall-crossing copies
}

TEST(Copies, RaysLeavingACopyGoWhereTheySameRaysGoInTheFlatScene) {
  // Sampling a copy's patch places the prototype's point: rays from it meet what they meet from the
  // patch stored on its own.
  const Pair p = make_copied_pair(800);
  const auto a = make_ray_caster(p.copied), b = make_ray_caster(p.flat);
  Rng rng(5, 0);
  int same = 0, total = 0;
  for (PatchId id = PatchId(p.copied.patch_count() - 4 * p.plant_patches); id < p.copied.patch_count(); id += 7) {
    const SurfacePoint sa = p.copied.sample_point(id, 0.37, 0.71), sb = p.flat.sample_point(id, 0.37, 0.71);
    const Vec3 d = Frame::from_normal(sa.normal).to_world(sample_cosine_hemisphere(rng.uniform(), rng.uniform()));
    const Hit ha = a->intersect(Ray::leaving(sa, d)), hb = b->intersect(Ray::leaving(sb, d));
    ++total;
    same += ha.kind == hb.kind && ha.patch == hb.patch;
  }
  EXPECT_GE(same, total - total / 100 - 1) << same << " of " << total;
}

TEST(Copies, ChangesToARepeatedPatchAreRefusedByName) {
  Pair p = make_copied_pair(20);
  const auto copy = PatchId(p.copied.patch_count() - 1);
  const auto proto = PatchId(p.copied.patch_count() - 5 * p.plant_patches);
  const auto says = [](auto&& fn, const std::string& what) {
    try {
      fn();
      FAIL() << "no error";
    } catch (const InputError& e) {
      std::printf("%s\n", e.what());
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  says([&] { p.copied.transform_patch(copy, Mat3{}, Vec3{}, 2.0); }, "is a copy of a repeated group (placed 5 times");
  says([&] { p.copied.flip_patch(proto); }, "in the prototype");
  says([&] { p.copied.map_patch(proto, [](const Vec3& x) { return x; }); }, "cannot be moved");
  says([&] { p.copied.split_patch(proto, 1e-6); }, "cannot be split");
  Scene::Placement skew;
  skew.rotation.m[0][1] = 0.5;
  says([&] { p.copied.add_copies(0, 1, std::vector<Scene::Placement>{Scene::Placement{}, skew}); }, "placement 2: its matrix is no rotation");
  says([&] { p.copied.add_copies(proto, 2, std::vector<Scene::Placement>{Scene::Placement{}}); }, "already in a repeated group");
  Scene d;
  d.add_disc({0, 0, 1}, {0, 0, 1}, 0.1, d.add_component("leaf"));
  says([&] { d.add_copies(0, 1, std::vector<Scene::Placement>{Scene::Placement{}}); }, "repeat disc leaves as a leaf cloud");
  says([&] { d.add_copies(0, 3, std::vector<Scene::Placement>{Scene::Placement{}}); }, "the scene has 1 patches");
}

TEST(Copies, AppendAndAMovedTileKeepTheCopiesInPlace) {
  Pair p = make_copied_pair(50);
  Scene moved(Tile{10, 16, -3, 3});  // centre (13, 0): the copies' shifts change with the local frame
  moved.append(p.copied);
  ASSERT_EQ(moved.patch_count(), p.copied.patch_count());
  for (PatchId id = 0; id < moved.patch_count(); ++id)
    ASSERT_LT(length(moved.to_world(moved.patch(id).centroid) - p.copied.to_world(p.copied.patch(id).centroid)), 1e-4) << id;
  const PatchId last = PatchId(moved.patch_count() - 2);
  const auto ca = moved.triangle_corners(last, 0), cb = p.copied.triangle_corners(last, 0);
  for (int k = 0; k < 3; ++k) EXPECT_LT(length(moved.to_world(ca[k]) - p.copied.to_world(cb[k])), 1e-4);
}

TEST(Copies, ExportsWriteEveryCopy) {
  const Pair p = make_copied_pair(30);
  const auto dir = std::filesystem::temp_directory_path() / "sylva_copies_test";
  std::filesystem::create_directories(dir);
  write_obj(p.copied, dir / "a.obj");
  write_obj(p.flat, dir / "b.obj");
  Scene ra, rb;
  read_obj(dir / "a.obj", ra);
  read_obj(dir / "b.obj", rb);
  ASSERT_EQ(ra.patch_count(), rb.patch_count());
  EXPECT_NEAR(ra.area(*ra.find_component("leaf")), rb.area(*rb.find_component("leaf")), 1e-6);
  EXPECT_LT(length(ra.bounds().hi - rb.bounds().hi), 1e-5);
  std::filesystem::remove_all(dir);
}
