#pragma once
// The ray-casting interface every solver and sensor uses. Embree is hidden behind it (raycast/embree/).
//
// Periodic tile: a ray leaving the tile through a side wall re-enters through the opposite wall with
// the same direction, until it hits a patch, leaves through the top of the scene (sky) or its bottom, or
// has crossed `max_wraps` walls (HitKind::lost). Rays may start anywhere, also outside the tile or high
// above it: they are first moved along their direction to the top of the scene and into the tile.
// Geometry that crosses a wall is found from both sides (its images in the neighbouring tiles are part of
// the acceleration structure); every patch keeps one id and its area counts once.
//
// All queries are thread-safe and may run concurrently.

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include <sylva/raycast/ray.hpp>
#include <sylva/scene/scene.hpp>

namespace sylva {

struct RayCasterOptions {
  bool periodic = true;       // false: the scene is alone in empty space (no wrapping)
  std::uint32_t max_wraps = 1000;  // walls a ray may cross before it is given up as lost
};

// The bytes Embree's structures will take for the scene, estimated before they are built (the run's memory
// estimate): per primitive stored and per instance, from Embree's own counts (RayCaster::memory_bytes).
std::uint64_t estimate_caster_bytes(const Scene& scene);

class RayCaster {
 public:
  virtual ~RayCaster() = default;

  // Closest hit along the ray.
  virtual Hit intersect(const Ray& ray) const = 0;
  // True if any patch lies along the ray before tmax (and before it reaches the sky).
  virtual bool occluded(const Ray& ray) const = 0;

  // Batches: hits[i] for rays[i] (sizes must match).
  virtual void intersect(std::span<const Ray> rays, std::span<Hit> hits) const;
  virtual void occluded(std::span<const Ray> rays, std::span<std::uint8_t> blocked) const;

  virtual const RayCasterOptions& options() const = 0;
  // Primitives in the acceleration structure, the images of wall-crossing geometry included (an
  // instanced leaf cloud counts all its instances' leaves, although it is stored once).
  virtual std::size_t primitive_count() const = 0;
  // Bytes held by the acceleration structures and geometry copies (0 when the caster cannot tell).
  virtual std::size_t memory_bytes() const { return 0; }
};

// The default (Embree) ray caster over a scene. The scene must outlive it and must not change.
std::unique_ptr<RayCaster> make_ray_caster(const Scene& scene, const RayCasterOptions& options = {});

}  // namespace sylva
