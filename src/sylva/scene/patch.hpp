#pragma once
// Patches: the unit of radiosity. A patch is a planar element (or one organ of a few triangles) with an
// area, a unit normal whose side is the patch's front, a component (leaf, bark, soil, ...) and the organ
// it belongs to. Geometry is held by the Scene as triangles and discs that point back to their patch.

#include <array>
#include <cstdint>
#include <limits>

#include <sylva/core/vec.hpp>

namespace sylva {

using PatchId = std::uint32_t;
using ComponentId = std::uint16_t;
constexpr PatchId no_patch = std::numeric_limits<PatchId>::max();
constexpr std::uint32_t no_index = std::numeric_limits<std::uint32_t>::max();

// Which plant organ a patch is: plant index in the scene, branch order, organ index within the plant.
struct OrganId {
  std::uint32_t plant = no_index;
  std::uint32_t index = no_index;
  std::uint16_t branch_order = 0;
  friend bool operator==(const OrganId&, const OrganId&) = default;
};

enum class PatchShape : std::uint8_t {
  polygon,  // a planar polygon (triangle, quad, leaf outline), triangulated internally
  disc,     // a planar disc (RAMI-style leaves), an exact primitive
  mesh,     // an organ of several triangles, not necessarily coplanar (a curved blade)
};

enum class Side : std::uint8_t { front = 0, back = 1 };
inline Side opposite(Side s) { return s == Side::front ? Side::back : Side::front; }

struct Patch {
  PatchShape shape = PatchShape::polygon;
  ComponentId component = 0;
  OrganId organ;
  double area = 0;         // m^2, one side
  Vec3 normal{0, 0, 1};    // unit; the front side is the side it points to
  Vec3 centroid;           // m, area-weighted
  std::uint32_t first = 0; // polygon/mesh: first triangle in Scene::triangles(); disc: index in discs()
  std::uint32_t count = 0; // number of triangles (1 for a disc)
  std::uint32_t outline_first = 0, outline_count = 0;  // polygon: its vertex loop in Scene::outlines()
  // The back faces the inside of a closed solid (a side of a plant's internode, whose normal points out
  // of the tube). Set by the turtle only. With an opaque material no light reaches the inside but through
  // an open end, where it is absorbed: RadiativeScene::optics_of gives such a patch a black back that
  // casts no ray (ComponentOptics::interior_backed; a translucent tube keeps both sides).
  bool back_interior = false;
  // 0 for a patch whose geometry is its own. A patch of a repeated group (Scene::add_copies), the
  // prototype's or a copy's: 1 + the index of its copy in Scene::copies(). A copy's `first`, `count` and
  // outline are its prototype's: its geometry is theirs moved by the copy's placement.
  std::uint32_t copy = 0;

  bool planar() const { return shape != PatchShape::mesh; }
};

struct Triangle {
  std::array<std::uint32_t, 3> v;  // vertex indices, counter-clockwise seen from the front
  PatchId patch = no_patch;
};

struct Disc {
  Vec3f centre;   // m
  Vec3f normal;   // unit, front side
  float radius;   // m
  PatchId patch = no_patch;
};

// A point on a patch's surface with the primitive it lies on (for ray-origin exclusion).
struct SurfacePoint {
  Vec3 position;
  Vec3 normal;  // unit, front side of the primitive at that point
  PatchId patch = no_patch;
  std::uint32_t triangle = no_index;  // triangle index, or no_index on a disc
  // The point lies on the image of the patch shifted by (image_dx, image_dy) whole tiles: (0, 0) for
  // points of the patch as stored, else a periodic image (a wall-crossing patch hit across the wall).
  std::int16_t image_dx = 0, image_dy = 0;
};

}  // namespace sylva
