#pragma once
// Rays and hits of sylva's ray-casting interface. Metres, scene frame (x east, y north, z up).

#include <cstdint>
#include <limits>

#include <sylva/core/vec.hpp>
#include <sylva/scene/patch.hpp>

namespace sylva {

struct Ray {
  Vec3 origin;     // m
  Vec3 direction;  // unit vector
  double tmax = std::numeric_limits<double>::infinity();  // m along the ray, across wraps
  // The patch the ray leaves, which it must not hit again at its origin. On a mesh patch (several
  // non-coplanar triangles) only `exclude_triangle` is excluded, so the organ can still shade itself.
  PatchId exclude_patch = no_patch;
  std::uint32_t exclude_triangle = no_index;
  std::int16_t exclude_dx = 0, exclude_dy = 0;  // which periodic image of it (SurfacePoint::image_dx)
  // For occluded() from a stochastic surface (a porous crown facet, crowns/porous_caster.hpp): whether the
  // light arriving along -direction interacts at the origin as the scene's one realisation of that surface
  // decides (the direct sun a solver deposits there, which must be what the light passing it misses), or by a
  // draw of this ray (a sensor's single scattering, whose expected value the surface's exitance already holds).
  bool realised_origin = false;

  // A ray leaving a surface point in direction dir (either side of the patch).
  static Ray leaving(const SurfacePoint& p, const Vec3& dir) {
    Ray r;
    r.origin = p.position;
    r.direction = dir;
    r.exclude_patch = p.patch;
    r.exclude_triangle = p.triangle;
    r.exclude_dx = p.image_dx;
    r.exclude_dy = p.image_dy;
    return r;
  }
};

enum class HitKind : std::uint8_t {
  patch,   // hit a patch
  sky,     // left the tile through the top of the scene
  bottom,  // left through the bottom of the scene (below the lowest geometry)
  none,    // nothing before tmax
  lost,    // still inside after the wrap limit (a ray parallel to the ground, say)
  // Returned to the side of the point it left: light leaving there along this direction does not leave
  // (a porous crown facet's emission that its foliage would not send, crowns/porous_caster.hpp). It is
  // no interaction: the light is emitted again (raycast/emission.hpp is where that rule is applied).
  // patch, triangle, side, point, normal and image name the point and side the ray left.
  returned,
};

struct Hit {
  HitKind kind = HitKind::none;
  PatchId patch = no_patch;
  std::uint32_t triangle = no_index;  // triangle index in Scene::triangles(), no_index on a disc
  Side side = Side::front;            // the side of the patch the ray arrived on
  double distance = 0;                // m from the ray origin, across wraps
  Vec3 point;                         // hit point, wrapped into the tile
  Vec3 normal;                        // unit front normal of the primitive hit
  std::uint32_t wraps = 0;            // side walls crossed before the hit or escape
  // The periodic image of the patch that was hit, in whole tiles (0, 0: the patch as stored).
  std::int16_t image_dx = 0, image_dy = 0;

  bool hit() const { return kind == HitKind::patch; }
  // The hit as a point to leave from (a reflected, transmitted or shadow ray).
  SurfacePoint surface_point() const { return {point, normal, patch, triangle, image_dx, image_dy}; }
};

}  // namespace sylva
