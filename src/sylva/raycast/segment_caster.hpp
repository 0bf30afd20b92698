#pragma once
// What a ray-casting back end provides: queries on one straight segment inside the tile's column.
// The periodic logic (raycast/ray_caster.cpp) is written once on top of it.

#include <cstdint>
#include <span>

#include <sylva/core/vec.hpp>
#include <sylva/scene/patch.hpp>

namespace sylva {

// Which instance of which primitive the segment must ignore: the image at tile offset (dx, dy) of the
// patch (or of one triangle of a mesh patch) the ray starts on.
struct Exclusion {
  PatchId patch = no_patch;
  std::uint32_t triangle = no_index;
  int dx = 0, dy = 0;
};

// One straight piece of a ray, for the batch queries: from origin along dir (unit) to tfar, m.
struct Segment {
  Vec3 origin, dir;
  double tfar = 0;
};

struct SegmentHit {
  float t = 0;                        // m along the segment
  Vec3f ng;                           // geometric normal of the primitive, front side, not normalised
  PatchId patch = no_patch;
  std::uint32_t triangle = no_index;  // or no_index for a disc
  std::uint32_t disc = no_index;
  int dx = 0, dy = 0;                 // the periodic image hit, in whole tiles
};

class SegmentCaster {
 public:
  virtual ~SegmentCaster() = default;
  // Closest hit with t in [0, tfar]; false if none.
  virtual bool intersect(const Vec3& origin, const Vec3& dir, double tfar, const Exclusion& ex, SegmentHit& hit) const = 0;
  virtual bool occluded(const Vec3& origin, const Vec3& dir, double tfar, const Exclusion& ex) const = 0;
  // At most kPacket segments that share one exclusion, traced together (rays from one patch toward the
  // sun: near each other and parallel, they meet the same nodes): blocked[i] 1 when segment i is occluded.
  // The default asks one at a time.
  static constexpr std::size_t kPacket = 16;
  virtual void occluded(std::span<const Segment> segments, const Exclusion& ex, std::span<std::uint8_t> blocked) const {
    for (std::size_t i = 0; i < segments.size(); ++i)
      blocked[i] = occluded(segments[i].origin, segments[i].dir, segments[i].tfar, ex) ? 1 : 0;
  }
  // The closest hits of at most kPacket segments that share one exclusion (one patch's rays, from points
  // near each other): found[i] 1 and hits[i] set when segment i hits. The default asks one at a time.
  virtual void intersect(std::span<const Segment> segments, const Exclusion& ex, std::span<SegmentHit> hits,
                         std::span<std::uint8_t> found) const {
    for (std::size_t i = 0; i < segments.size(); ++i)
      found[i] = intersect(segments[i].origin, segments[i].dir, segments[i].tfar, ex, hits[i]) ? 1 : 0;
  }
  virtual std::size_t primitive_count() const = 0;
  // Bytes the back end holds for its acceleration structures and geometry copies (0 if unknown).
  virtual std::size_t memory_bytes() const { return 0; }
};

}  // namespace sylva
