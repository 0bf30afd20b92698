#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <sylva/core/error.hpp>
#include <sylva/raycast/embree/embree_caster.hpp>
#include <sylva/raycast/ray_caster.hpp>

namespace sylva {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The periodic ray caster: walks a ray through the lattice of tiles, one straight segment per tile
// column, each segment a query of the back end. Between walls the ray's origin is kept inside the
// tile, so the back end only holds the tile's own geometry and its wall-crossing images.
class PeriodicRayCaster final : public RayCaster {
 public:
  PeriodicRayCaster(const Scene& scene, const RayCasterOptions& options)
      : m_scene(scene), m_options(options), m_tile(scene.tile()),
        m_backend(embree::make_segment_caster(scene, options.periodic)) {
    const Bounds b = scene.bounds();
    const double extent = b.empty() ? 1.0 : std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z, 1.0});
    const double eps = 1e-5 * extent;
    m_zlo = b.empty() ? -eps : b.lo.z - eps;
    m_zhi = b.empty() ? eps : b.hi.z + eps;
  }

  const RayCasterOptions& options() const override { return m_options; }
  std::size_t primitive_count() const override { return m_backend->primitive_count(); }
  std::size_t memory_bytes() const override { return m_backend->memory_bytes(); }

  Hit intersect(const Ray& ray) const override {
    Hit hit;
    walk(ray, [&](const Vec3& o, double tfar, const Exclusion& ex, double t_acc, std::uint32_t wraps) {
      SegmentHit sh;
      if (!m_backend->intersect(o, ray.direction, tfar, ex, sh)) return false;
      hit = to_hit(sh, o, ray.direction, t_acc, wraps);
      return true;
    }, hit);
    return hit;
  }

  bool occluded(const Ray& ray) const override {
    Hit hit;
    bool blocked = false;
    walk(ray, [&](const Vec3& o, double tfar, const Exclusion& ex, double, std::uint32_t) {
      blocked = m_backend->occluded(o, ray.direction, tfar, ex);
      return blocked;
    }, hit);
    return blocked;
  }

  // The batches trace the rays' first segments in the tile in packets (for_each_packet); a ray that crosses a
  // wall without a hit is walked on its own from its start. The same answers as one ray at a time, up to the
  // back end's packet arithmetic.
  void intersect(std::span<const Ray> rays, std::span<Hit> hits) const override {
    if (!m_options.periodic) return RayCaster::intersect(rays, hits);
    SYLVA_CHECK(rays.size() == hits.size(), "{} rays but {} hits", rays.size(), hits.size());
    std::array<SegmentHit, SegmentCaster::kPacket> found_hits;
    std::array<std::uint8_t, SegmentCaster::kPacket> found;
    for_each_packet(rays, [&](std::size_t i, const Hit& end) { hits[i] = end; },
                    [&](std::span<const Segment> segments, std::span<const Lane> lanes, const Exclusion& shared) {
      const std::size_t n = segments.size();
      if (n == 1) found[0] = m_backend->intersect(segments[0].origin, segments[0].dir, segments[0].tfar, shared, found_hits[0]);
      else m_backend->intersect(segments, shared, std::span(found_hits.data(), n), std::span(found.data(), n));
      for (std::size_t q = 0; q < n; ++q) {
        const Ray& ray = rays[lanes[q].ray];
        Hit& h = hits[lanes[q].ray];
        if (found[q]) {
          h = to_hit(found_hits[q], segments[q].origin, ray.direction, lanes[q].t_acc, 0);
        } else {
          h = Hit{};
          if (!ended(lanes[q].exit, lanes[q].left, ray.direction, 0, h)) h = intersect(ray);
        }
      }
    });
  }

  void occluded(std::span<const Ray> rays, std::span<std::uint8_t> blocked) const override {
    if (!m_options.periodic) return RayCaster::occluded(rays, blocked);
    SYLVA_CHECK(rays.size() == blocked.size(), "{} rays but {} results", rays.size(), blocked.size());
    std::array<std::uint8_t, SegmentCaster::kPacket> out;
    for_each_packet(rays, [&](std::size_t i, const Hit&) { blocked[i] = 0; },
                    [&](std::span<const Segment> segments, std::span<const Lane> lanes, const Exclusion& shared) {
      const std::size_t n = segments.size();
      if (n == 1) out[0] = m_backend->occluded(segments[0].origin, segments[0].dir, segments[0].tfar, shared) ? 1 : 0;
      else m_backend->occluded(segments, shared, std::span(out.data(), n));
      for (std::size_t q = 0; q < n; ++q) {
        const Ray& ray = rays[lanes[q].ray];
        Hit end;
        blocked[lanes[q].ray] = out[q] ? 1 : (ended(lanes[q].exit, lanes[q].left, ray.direction, 0, end) ? 0 : (occluded(ray) ? 1 : 0));
      }
    });
  }

 private:
  // Where a ray inside the tile's column leaves it: t along d, and whether that ends the ray (through the top
  // or the bottom of the slab, or never: a ray parallel to every wall) rather than crossing a wall.
  struct TileExit {
    double t, tx, ty;
    bool ends;
  };
  TileExit exit_from(const Vec3& o, const Vec3& d) const {
    const double tx = d.x > 0 ? (m_tile.x1 - o.x) / d.x : (d.x < 0 ? (m_tile.x0 - o.x) / d.x : inf);
    const double ty = d.y > 0 ? (m_tile.y1 - o.y) / d.y : (d.y < 0 ? (m_tile.y0 - o.y) / d.y : inf);
    const double tz = d.z > 0 ? (m_zhi - o.z) / d.z : (d.z < 0 ? (m_zlo - o.z) / d.z : inf);
    const double t = std::max(0.0, std::min({tx, ty, tz}));
    return {t, tx, ty, t == tz || !std::isfinite(t)};
  }

  // The hit of a ray whose segment from o (t_acc along the ray, after `wraps` walls) met sh.
  static Hit to_hit(const SegmentHit& sh, const Vec3& o, const Vec3& d, double t_acc, std::uint32_t wraps) {
    Hit hit;
    hit.kind = HitKind::patch;
    hit.patch = sh.patch;
    hit.triangle = sh.triangle;
    hit.distance = t_acc + sh.t;
    hit.point = o + d * double(sh.t);
    hit.normal = normalize(Vec3(sh.ng));
    hit.side = dot(d, hit.normal) < 0 ? Side::front : Side::back;
    hit.wraps = wraps;
    hit.image_dx = std::int16_t(sh.dx);
    hit.image_dy = std::int16_t(sh.dy);
    return hit;
  }

  // A ray's first segment in the tile, in a packet: which ray, where its segment leaves the tile, what is left
  // of the ray there, and the distance it had come to the segment's start.
  struct Lane {
    std::size_t ray;
    TileExit exit;
    double left, t_acc;
  };

  // Calls outside(i, end) for each ray i that ends before it reaches the tile, and packet(segments, lanes,
  // exclusion) for its first segments in the tile, in packets of at most kPacket consecutive rays that share
  // an exclusion (one patch's rays: the same patch and image, and for a mesh patch the same triangle; a planar
  // patch is excluded whole).
  template <typename Outside, typename Packet>
  void for_each_packet(std::span<const Ray> rays, Outside&& outside, Packet&& packet) const {
    std::array<Segment, SegmentCaster::kPacket> segments;
    std::array<Lane, SegmentCaster::kPacket> lanes;
    std::size_t n = 0;
    Exclusion shared;
    const auto flush = [&] {
      packet(std::span<const Segment>(segments.data(), n), std::span<const Lane>(lanes.data(), n), shared);
      n = 0;
    };
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Ray& ray = rays[i];
      Vec3 o;
      Exclusion ex;
      double t_acc = 0;
      Hit end;
      if (!enter(ray, o, ex, t_acc, end)) {
        outside(i, end);
        continue;
      }
      const TileExit exit = exit_from(o, ray.direction);
      const double left = ray.tmax - t_acc;
      if (n == SegmentCaster::kPacket || (n > 0 && !same_exclusion(ex, shared))) flush();
      shared = ex;
      segments[n] = Segment{o, ray.direction, std::min(exit.t, left)};
      lanes[n] = Lane{i, exit, left, t_acc};
      ++n;
    }
    if (n > 0) flush();
  }

  // Whether two rays' exclusions ignore the same primitives (a planar patch's are all its triangles).
  bool same_exclusion(const Exclusion& a, const Exclusion& b) const {
    if (a.patch != b.patch || a.dx != b.dx || a.dy != b.dy) return false;
    return a.triangle == b.triangle || a.patch == no_patch || m_scene.patch(a.patch).planar();
  }

  // Whether a ray that met nothing on its segment up to `exit` (`left` m of it then left, after `wraps` walls)
  // ends there rather than crossing a wall, and how (end).
  static bool ended(const TileExit& exit, double left, const Vec3& d, std::uint32_t wraps, Hit& end) {
    if (left <= exit.t) end.kind = HitKind::none;
    else if (exit.ends) end.kind = !std::isfinite(exit.t) ? HitKind::lost : (d.z > 0 ? HitKind::sky : HitKind::bottom);
    else return false;
    end.wraps = wraps;
    return true;
  }

  // The periodic ray's start: moved along its direction into the slab of the scene's heights and into the
  // tile, the instance of the origin's primitive moved by the same whole tiles (o, ex, t_acc). False when
  // the ray ends first (how: end.kind).
  bool enter(const Ray& ray, Vec3& o, Exclusion& ex, double& t_acc, Hit& end) const {
    const Vec3& d = ray.direction;
    o = ray.origin;
    ex = Exclusion{ray.exclude_patch, ray.exclude_triangle, ray.exclude_dx, ray.exclude_dy};
    end.kind = HitKind::none;
    t_acc = 0;
    if (o.z > m_zhi) {
      if (d.z >= 0) { end.kind = HitKind::sky; return false; }
      t_acc = (m_zhi - o.z) / d.z;
    } else if (o.z < m_zlo) {
      if (d.z <= 0) { end.kind = HitKind::bottom; return false; }
      t_acc = (m_zlo - o.z) / d.z;
    }
    if (t_acc > ray.tmax) return false;
    o = o + d * t_acc;
    // A ray from a patch starts inside the tile: as it is (wrapping would round it).
    if (o.x >= m_tile.x0 && o.x < m_tile.x1 && o.y >= m_tile.y0 && o.y < m_tile.y1) return true;
    const Vec3 w = m_tile.wrap(o);
    ex.dx += int(std::lround((w.x - o.x) / m_tile.size_x()));
    ex.dy += int(std::lround((w.y - o.y) / m_tile.size_y()));
    o = w;
    return true;
  }

  // Calls segment(origin, tfar, exclusion, distance so far, wraps) for each straight piece of the ray
  // until it returns true (a hit); otherwise sets how the ray ended in `end`.
  template <typename SegmentFn>
  void walk(const Ray& ray, SegmentFn&& segment, Hit& end) const {
    const Vec3& d = ray.direction;
    Vec3 o;
    Exclusion ex;
    double t_acc = 0;
    if (!m_options.periodic) {
      ex = Exclusion{ray.exclude_patch, ray.exclude_triangle, ray.exclude_dx, ray.exclude_dy};
      end.kind = HitKind::none;
      if (!segment(ray.origin, ray.tmax, ex, 0.0, 0u))
        end.kind = ray.tmax < inf ? HitKind::none : (d.z >= 0 ? HitKind::sky : HitKind::bottom);
      return;
    }
    if (!enter(ray, o, ex, t_acc, end)) return;
    for (std::uint32_t wraps = 0;; ++wraps) {
      const TileExit exit = exit_from(o, d);
      const double texit = exit.t, tx = exit.tx, ty = exit.ty;
      const double left = ray.tmax - t_acc;
      if (segment(o, std::min(texit, left), ex, t_acc, wraps)) return;
      if (ended(exit, left, d, wraps, end)) return;
      if (wraps >= m_options.max_wraps) { end.kind = HitKind::lost; end.wraps = wraps; return; }
      t_acc += texit;
      o = o + d * texit;
      // Re-enter through the opposite wall(s); the image of the origin's primitive shifts with us.
      if (texit == tx) {
        if (d.x > 0) { o.x = m_tile.x0; --ex.dx; } else { o.x = m_tile.x1; ++ex.dx; }
      }
      if (texit == ty) {
        if (d.y > 0) { o.y = m_tile.y0; --ex.dy; } else { o.y = m_tile.y1; ++ex.dy; }
      }
      // Keep the origin exactly inside: rounding in o + d t may leave it a hair outside the other wall.
      o.x = std::clamp(o.x, m_tile.x0, m_tile.x1);
      o.y = std::clamp(o.y, m_tile.y0, m_tile.y1);
    }
  }

  const Scene& m_scene;
  RayCasterOptions m_options;
  Tile m_tile;
  std::unique_ptr<SegmentCaster> m_backend;
  double m_zlo = 0, m_zhi = 0;
};

}  // namespace

void RayCaster::intersect(std::span<const Ray> rays, std::span<Hit> hits) const {
  SYLVA_CHECK(rays.size() == hits.size(), "{} rays but {} hits", rays.size(), hits.size());
  for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = intersect(rays[i]);
}

void RayCaster::occluded(std::span<const Ray> rays, std::span<std::uint8_t> blocked) const {
  SYLVA_CHECK(rays.size() == blocked.size(), "{} rays but {} results", rays.size(), blocked.size());
  for (std::size_t i = 0; i < rays.size(); ++i) blocked[i] = occluded(rays[i]) ? 1 : 0;
}

std::unique_ptr<RayCaster> make_ray_caster(const Scene& scene, const RayCasterOptions& options) {
  return std::make_unique<PeriodicRayCaster>(scene, options);
}

namespace {
// Embree's structures per primitive it stores (its BVH nodes and its copy of the primitive), from Embree's own
// memory count (run.json memory.ray_caster_bytes; docs/performance.md, "Where a patch's bytes go"): 92.5 bytes a
// triangle on the 27 m stand, about 64 a disc of the HET04-sized clouds; an instance's node and transform.
constexpr std::uint64_t bvh_bytes_per_triangle = 96, bvh_bytes_per_disc = 64, bvh_bytes_per_instance = 512;
// Embree's bytes for the scene: an instanced leaf cloud stores its leaves once, and one instance per crown;
// a repeated group of patches its prototype's triangles once (the scene stores no others), one instance a copy.
}  // namespace

std::uint64_t estimate_caster_bytes(const Scene& s) {
  std::uint64_t discs = s.discs().size(), instances = s.copies().size();
  const std::vector<std::uint8_t> instanced = s.instanced_clouds();
  for (std::size_t c = 0; c < instanced.size(); ++c)
    if (instanced[c]) {
      const Scene::DiscCloud& cl = s.disc_clouds()[c];
      discs -= std::uint64_t(cl.leaves) * (cl.origins.size() - 1);
      instances += cl.origins.size();
    }
  return s.triangles().size() * bvh_bytes_per_triangle + discs * bvh_bytes_per_disc + instances * bvh_bytes_per_instance;
}


}  // namespace sylva
