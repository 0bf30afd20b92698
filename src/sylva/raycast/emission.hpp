#pragma once
// Emission from a surface: the one place that applies the rule of HitKind::returned (ray.hpp). A ray a
// caster returns to the side it left carries light that does not leave along that direction (a porous
// crown facet's emission that its foliage would not send); it is no interaction, so the light is emitted
// again, along a new ray, until a ray leaves or the draws run out.

#include <cstdint>

#include <sylva/raycast/ray_caster.hpp>

namespace sylva {

struct Emission {
  Hit hit;                     // what the ray that left met; kind returned if none left
  std::uint32_t returns = 0;   // rays returned before it
  bool left() const { return hit.kind != HitKind::returned; }
};

// Casts draw(t) for t = 0, 1, ... until a ray is not returned, at most max_draws rays; returned(ray) is
// called for each returned ray (a photon's local estimates of that emission, say).
template <typename Draw, typename OnReturn>
Emission cast_emission(const RayCaster& caster, std::uint32_t max_draws, Draw&& draw, OnReturn&& returned) {
  Emission e;
  for (std::uint32_t t = 0; t < max_draws; ++t) {
    const Ray ray = draw(t);
    e.hit = caster.intersect(ray);
    if (e.hit.kind != HitKind::returned) return e;
    ++e.returns;
    returned(ray);
  }
  return e;
}

template <typename Draw>
Emission cast_emission(const RayCaster& caster, std::uint32_t max_draws, Draw&& draw) {
  return cast_emission(caster, max_draws, std::forward<Draw>(draw), [](const Ray&) {});
}

}  // namespace sylva
