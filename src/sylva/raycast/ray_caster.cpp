#include <algorithm>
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
      hit.kind = HitKind::patch;
      hit.patch = sh.patch;
      hit.triangle = sh.triangle;
      hit.distance = t_acc + sh.t;
      hit.point = o + ray.direction * double(sh.t);
      hit.normal = normalize(Vec3(sh.ng));
      hit.side = dot(ray.direction, hit.normal) < 0 ? Side::front : Side::back;
      hit.wraps = wraps;
      hit.image_dx = std::int16_t(sh.dx);
      hit.image_dy = std::int16_t(sh.dy);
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

 private:
  // Calls segment(origin, tfar, exclusion, distance so far, wraps) for each straight piece of the ray
  // until it returns true (a hit); otherwise sets how the ray ended in `end`.
  template <typename Segment>
  void walk(const Ray& ray, Segment&& segment, Hit& end) const {
    const Vec3& d = ray.direction;
    Vec3 o = ray.origin;
    Exclusion ex{ray.exclude_patch, ray.exclude_triangle, ray.exclude_dx, ray.exclude_dy};
    end.kind = HitKind::none;
    if (!m_options.periodic) {
      if (!segment(o, ray.tmax, ex, 0.0, 0u)) end.kind = ray.tmax < inf ? HitKind::none : (d.z >= 0 ? HitKind::sky : HitKind::bottom);
      return;
    }
    double t_acc = 0;
    // Into the slab of the scene's heights.
    if (o.z > m_zhi) {
      if (d.z >= 0) { end.kind = HitKind::sky; return; }
      t_acc = (m_zhi - o.z) / d.z;
    } else if (o.z < m_zlo) {
      if (d.z <= 0) { end.kind = HitKind::bottom; return; }
      t_acc = (m_zlo - o.z) / d.z;
    }
    if (t_acc > ray.tmax) return;
    o = o + d * t_acc;
    // Into the tile: the instance of the origin's primitive moves by the same whole tiles.
    const Vec3 w = m_tile.wrap(o);
    ex.dx += int(std::lround((w.x - o.x) / m_tile.size_x()));
    ex.dy += int(std::lround((w.y - o.y) / m_tile.size_y()));
    o = w;
    for (std::uint32_t wraps = 0;; ++wraps) {
      const double tx = d.x > 0 ? (m_tile.x1 - o.x) / d.x : (d.x < 0 ? (m_tile.x0 - o.x) / d.x : inf);
      const double ty = d.y > 0 ? (m_tile.y1 - o.y) / d.y : (d.y < 0 ? (m_tile.y0 - o.y) / d.y : inf);
      const double tz = d.z > 0 ? (m_zhi - o.z) / d.z : (d.z < 0 ? (m_zlo - o.z) / d.z : inf);
      const double texit = std::max(0.0, std::min({tx, ty, tz}));
      const double left = ray.tmax - t_acc;
      if (segment(o, std::min(texit, left), ex, t_acc, wraps)) return;
      if (left <= texit) { end.kind = HitKind::none; end.wraps = wraps; return; }
      if (texit == tz || !std::isfinite(texit)) {
        end.kind = !std::isfinite(texit) ? HitKind::lost : (d.z > 0 ? HitKind::sky : HitKind::bottom);
        end.wraps = wraps;
        return;
      }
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

}  // namespace sylva
