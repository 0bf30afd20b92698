#pragma once
// A small plant (random quad leaves and a bent stem mesh) with four copies of it placed about the tile, two
// across its walls: once as a repeated group (Scene::add_copies), once patch by patch at the placed vertices,
// with the same patch ids. Units: metres.

#include <array>
#include <vector>

#include <sylva/core/rng.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/scene/ground.hpp>
#include <sylva/scene/scene.hpp>

namespace sylva::test {

// A small "plant": n random quads (leaves) within radius R of (0, 0, z0), and a bent three-triangle
// mesh (a stem piece): polygons and a mesh, like a grown tree's leaves and internodes.
inline void add_plant(Scene& s, ComponentId leaf, ComponentId bark, int n, double R, double z0, std::uint64_t seed) {
  Rng rng(seed, 0);
  for (int i = 0; i < n; ++i) {
    const Vec3 c{R * (2 * rng.uniform() - 1), R * (2 * rng.uniform() - 1), z0 + R * (2 * rng.uniform() - 1)};
    const Frame f = Frame::from_normal(sample_uniform_sphere(rng.uniform(), rng.uniform()));
    const double h = 0.03 + 0.02 * rng.uniform();
    s.add_quad(c + f.to_world({-h, -h, 0}), c + f.to_world({h, -h, 0}), c + f.to_world({h, h, 0}), c + f.to_world({-h, h, 0}), leaf);
  }
  const std::vector<Vec3> v = {{0, 0, 0}, {0.05, 0, 0}, {0, 0, 1}, {0.05, 0.02, 1}, {0.02, 0.05, 1.5}};
  const std::vector<std::array<std::uint32_t, 3>> t = {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}};
  s.add_mesh(v, t, bark);
}

inline std::vector<Scene::Placement> placements() {
  // Four copies: turned about the vertical, one tilted, two across the tile's walls (their images count).
  std::vector<Scene::Placement> out;
  const double turns[4] = {0.7, 2.1, 3.9, 5.3};
  const Vec3 at[4] = {{1.5, 1.2, 0}, {-2.9, 0.4, 0}, {0.3, 2.85, 0.2}, {-1.4, -1.6, 0}};
  for (int k = 0; k < 4; ++k) {
    Scene::Placement p;
    p.rotation = Mat3::rotation({0, 0, 1}, turns[k]);
    if (k == 3) p.rotation = Mat3::rotation(normalize(Vec3{1, 1, 0}), 0.3);
    p.shift = at[k];
    out.push_back(p);
  }
  return out;
}

// The plant and its copies: once as a repeated group, once patch by patch at the placed vertices.
struct Pair {
  Scene copied{Tile::centred(6, 6)}, flat{Tile::centred(6, 6)};
  std::size_t plant_patches = 0;
};

inline Pair make_copied_pair(int leaves) {
  Pair p;
  for (Scene* s : {&p.copied, &p.flat}) {
    add_ground(*s, s->add_component("soil"), 0.5);
    add_plant(*s, s->add_component("leaf"), s->add_component("bark"), leaves, 0.6, 1.6, 7);
  }
  const auto first = PatchId(p.copied.patch_count() - std::size_t(leaves) - 1);
  p.plant_patches = std::size_t(leaves) + 1;
  const auto pl = placements();
  p.copied.add_copies(first, std::uint32_t(p.plant_patches), pl);
  for (const Scene::Placement& at : pl)
    for (PatchId id = first; id < first + p.plant_patches; ++id) {
      const Patch& q = p.flat.patch(id);
      if (q.shape == PatchShape::polygon) {
        std::vector<Vec3> loop = p.flat.outline(id);
        for (Vec3& x : loop) x = at.apply(x);
        p.flat.add_polygon(loop, q.component);
      } else {
        std::vector<Vec3> v;
        std::vector<std::array<std::uint32_t, 3>> t;
        for (std::uint32_t k = 0; k < q.count; ++k) {
          for (const Vec3& x : p.flat.triangle_corners(id, k)) v.push_back(at.apply(x));
          t.push_back({3 * k, 3 * k + 1, 3 * k + 2});
        }
        p.flat.add_mesh(v, t, q.component);
      }
    }
  return p;
}


}  // namespace sylva::test
