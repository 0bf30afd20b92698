#include <sylva/crowns/paper_scheme.hpp>

#include <sylva/core/error.hpp>
#include <sylva/core/rng.hpp>

namespace sylva {

PaperSchemeReport apply_paper_scheme(Scene& scene, const CrownSet& crowns, const Vec3& sun,
                                     std::optional<ComponentId> ground, std::uint64_t seed) {
  const CrownComponents& names = crowns.components;
  const auto find = [&](const std::string& n) {
    const auto id = scene.find_component(n);
    if (!id) throw InputError(fmt::format("the paper scheme needs the component '{}' in the scene", n));
    return *id;
  };
  const ComponentId leaf = find(names.leaf), transmitted = find(names.transmitted), absorbed = find(names.absorbed);
  PaperSchemeReport rep;
  for (const Crown& c : crowns.crowns()) {
    Rng rng = Rng::for_task(seed ^ 0x7061706572ULL, c.plant);
    for (PatchId p = c.first_facet; p < c.end_facet; ++p) {
      const Patch& patch = scene.patch(p);
      if (dot(patch.normal, sun) > 0) {
        scene.set_component(p, leaf);
        ++rep.sunlit;
        continue;
      }
      // The sun's chord through the crown along the line through the facet's centre.
      const double s = c.envelope.chord(patch.centroid, sun);
      const bool through = rng.uniform() < c.gap(sun, s);
      scene.set_component(p, through ? transmitted : absorbed);
      ++(through ? rep.transmitted : rep.absorbed);
    }
  }
  if (!ground) return rep;
  const ComponentId shaded = find(names.shaded_soil);
  const Tile& tile = scene.tile();
  for (PatchId p = 0; p < scene.patch_count(); ++p) {
    const Patch& patch = scene.patch(p);
    if (patch.component != *ground) continue;
    bool shadow = false;
    for (const Crown& c : crowns.crowns()) {
      // Crowns stand above the ground, so any crossing of the line toward the sun is in front of it.
      for (int ix = -1; ix <= 1 && !shadow; ++ix)
        for (int iy = -1; iy <= 1 && !shadow; ++iy) {
          const Vec3 q = patch.centroid - Vec3{ix * tile.size_x(), iy * tile.size_y(), 0.0};
          shadow = c.envelope.chord(q, sun) > 0;
        }
      if (shadow) break;
    }
    if (shadow) {
      scene.set_component(p, shaded);
      ++rep.shaded_soil;
    } else {
      ++rep.sunlit_soil;
    }
  }
  return rep;
}

}  // namespace sylva
