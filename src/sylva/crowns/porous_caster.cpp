#include <sylva/crowns/porous_caster.hpp>

#include <bit>
#include <cmath>

#include <sylva/core/error.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/crowns/gap_field.hpp>

namespace sylva {
namespace {

std::uint64_t hash_ray(std::uint64_t seed, const Ray& r) {
  std::uint64_t h = mix64(seed ^ 0x706f726f7573ULL);
  for (double v : {r.origin.x, r.origin.y, r.origin.z, r.direction.x, r.direction.y, r.direction.z})
    h = mix64(h ^ std::bit_cast<std::uint64_t>(v));
  return h;
}

double uniform(std::uint64_t h, std::uint32_t k) {
  return double(mix64(h + 0x9e3779b97f4a7c15ULL * (k + 1)) >> 11) * 0x1.0p-53;
}

class PorousCaster final : public RayCaster {
 public:
  PorousCaster(std::unique_ptr<RayCaster> base, const Scene& scene, std::shared_ptr<const CrownSet> crowns,
               std::uint64_t seed)
      : m_base(std::move(base)),
        m_scene(scene),
        m_crowns(std::move(crowns)),
        m_seed(seed),
        m_tile(scene.tile()),
        m_field(*m_crowns, seed) {
    SYLVA_CHECK(m_base && m_crowns, "porous caster without a base caster or crowns");
  }

  const RayCasterOptions& options() const override { return m_base->options(); }
  std::size_t primitive_count() const override { return m_base->primitive_count(); }
  std::size_t memory_bytes() const override { return m_base->memory_bytes(); }

  Hit intersect(const Ray& ray) const override {
    const std::uint64_t h = hash_ray(m_seed, ray);
    // Light leaving a facet along d leaves with a(x, d), the share that light arriving along -d would be
    // intercepted with (reciprocity); the rest returns to the side it left, to be emitted again.
    if (const auto c = origin_crown(ray)) {
      if (uniform(h, 0) >= interception(m_crowns->crowns()[*c], ray.origin, ray.direction)) {
        const Patch& patch = m_scene.patch(ray.exclude_patch);
        Hit back;
        back.kind = HitKind::returned;
        back.patch = ray.exclude_patch;
        back.triangle = ray.exclude_triangle;
        back.side = dot(ray.direction, patch.normal) > 0 ? Side::front : Side::back;
        back.point = ray.origin;
        back.normal = patch.normal;
        back.image_dx = ray.exclude_dx;
        back.image_dy = ray.exclude_dy;
        return back;
      }
    }
    return walk(ray, h, 1);
  }

  bool occluded(const Ray& ray) const override {
    const std::uint64_t h = hash_ray(m_seed, ray);
    // From a facet, the light arriving along -d interacts with the point with a(x, d); the rest passes. With
    // Ray::realised_origin, as the gap field decides for the line (the direct sun a solver deposits on the
    // facet: then it is the light the field lets no further); otherwise by this ray's own trial.
    if (const auto c = origin_crown(ray)) {
      const bool interacts = ray.realised_origin ? !passes(*c, ray.origin, ray.direction, h, 0)
                                                 : uniform(h, 0) < interception(m_crowns->crowns()[*c], ray.origin, ray.direction);
      if (!interacts) return true;
    }
    if (!m_base->occluded(ray)) return false;
    return walk(ray, h, 1).hit();
  }

 private:
  std::optional<std::uint32_t> origin_crown(const Ray& ray) const {
    if (ray.exclude_patch == no_patch) return std::nullopt;
    return m_crowns->crown_of_facet(ray.exclude_patch);
  }

  // The image of a point of the tile nearest to the crown (crowns may cross the tile's walls).
  Vec3 local(const Vec3& p, const Crown& c) const {
    const Vec3& o = c.envelope.shape().centre;
    const double sx = m_tile.size_x(), sy = m_tile.size_y();
    return {p.x - std::round((p.x - o.x) / sx) * sx, p.y - std::round((p.y - o.y) / sy) * sy, p.z};
  }

  // a(x, d) for a facet point x of the crown (Crown::interception).
  double interception(const Crown& c, const Vec3& x, const Vec3& d) const {
    return c.interception(local(x, c), d);
  }

  // Whether the ray passes the facet of crown c it met at x: the frozen gap field's outcome for the line
  // (crowns/gap_field.hpp), or, for a crown without an element size, the ray's own k-th trial.
  bool passes(std::uint32_t c, const Vec3& x, const Vec3& d, std::uint64_t h, std::uint32_t k) const {
    const Crown& crown = m_crowns->crowns()[c];
    if (crown.element_size > 0) return !m_field.blocked(c, local(x, crown), d);
    return uniform(h, k) >= interception(crown, x, d);
  }

  Hit walk(const Ray& ray, std::uint64_t h, std::uint32_t k) const {
    Ray r = ray;
    const Vec3& d = ray.direction;
    double travelled = 0;
    std::uint32_t wraps = 0;
    for (;; ++k) {
      Hit hit = m_base->intersect(r);
      const auto c = hit.hit() ? m_crowns->crown_of_facet(hit.patch) : std::nullopt;
      const bool pass = c && passes(*c, hit.point, d, h, k);
      if (!pass || k > 100000) {
        hit.distance += travelled;
        hit.wraps += wraps;
        return hit;
      }
      travelled += hit.distance;
      wraps += hit.wraps;
      const double tmax = ray.tmax - travelled;
      r = Ray::leaving(hit.surface_point(), d);
      r.tmax = tmax;
      if (!(tmax > 0)) {
        Hit none;
        none.distance = travelled;
        none.wraps = wraps;
        return none;
      }
    }
  }

  std::unique_ptr<RayCaster> m_base;
  const Scene& m_scene;
  std::shared_ptr<const CrownSet> m_crowns;
  std::uint64_t m_seed;
  Tile m_tile;
  GapField m_field;
};

}  // namespace

std::unique_ptr<RayCaster> make_porous_caster(std::unique_ptr<RayCaster> base, const Scene& scene,
                                              std::shared_ptr<const CrownSet> crowns, std::uint64_t seed) {
  return std::make_unique<PorousCaster>(std::move(base), scene, std::move(crowns), seed);
}

}  // namespace sylva
