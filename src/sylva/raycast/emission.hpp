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

// The emission whose first ray, draw(0), met `first` (a batch cast it): draws t = 1, 2, ... while the rays
// are returned, at most max_draws rays in all; returned(ray) is called for each returned ray (a photon's
// local estimates of that emission, say).
template <typename Draw, typename OnReturn>
Emission continue_emission(const RayCaster& caster, std::uint32_t max_draws, Draw&& draw, OnReturn&& returned,
                           const Ray& first_ray, const Hit& first) {
  Emission e;
  e.hit = first;
  Ray ray = first_ray;
  for (std::uint32_t t = 1; e.hit.kind == HitKind::returned; ++t) {
    ++e.returns;
    returned(ray);
    if (t >= max_draws) break;
    ray = draw(t);
    e.hit = caster.intersect(ray);
  }
  return e;
}

// Casts draw(t) for t = 0, 1, ... until a ray is not returned, at most max_draws rays (at least one).
template <typename Draw, typename OnReturn>
Emission cast_emission(const RayCaster& caster, std::uint32_t max_draws, Draw&& draw, OnReturn&& returned) {
  const Ray ray = draw(0);
  return continue_emission(caster, max_draws, draw, returned, ray, caster.intersect(ray));
}

template <typename Draw>
Emission cast_emission(const RayCaster& caster, std::uint32_t max_draws, Draw&& draw) {
  return cast_emission(caster, max_draws, std::forward<Draw>(draw), [](const Ray&) {});
}

template <typename Draw>
Emission continue_emission(const RayCaster& caster, std::uint32_t max_draws, Draw&& draw, const Ray& first_ray, const Hit& first) {
  return continue_emission(caster, max_draws, std::forward<Draw>(draw), [](const Ray&) {}, first_ray, first);
}

}  // namespace sylva
