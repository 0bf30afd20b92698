#include <sylva/sensors/radiance.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/core/sampling.hpp>

namespace sylva {

RadianceField::RadianceField(const RadiativeScene& scene, const RadiativeSolution& solution, int gather_rays)
    : m_scene(scene), m_caster(scene.caster()), m_sol(solution), m_sun(scene.light().sun_direction()),
      m_nb(scene.bands().size()), m_gather(gather_rays) {
  if (gather_rays < 0 || gather_rays > 4096)
    throw InputError(fmt::format("final gather rays {} is outside [0, 4096]", gather_rays));
  SYLVA_CHECK(solution.patch_count == scene.geometry().patch_count() && solution.bands.size() == m_nb,
              "a solution of {} patches and {} bands for a scene of {} and {}", solution.patch_count,
              solution.bands.size(), scene.geometry().patch_count(), m_nb);
  const std::size_t values = 2 * solution.patch_count * m_nb;
  SYLVA_CHECK(solution.exitance.size() == values && solution.first_exitance.size() == values,
              "a solution of {} side-band values with {} exitances and {} first exitances", values,
              solution.exitance.size(), solution.first_exitance.size());
  const Illumination& light = scene.light();
  for (std::size_t b = 0; b < m_nb; ++b) {
    m_sun_over_eh.push_back(light.sun_normal_irradiance(b) / light.horizontal(b));
    m_inv_eh.push_back(1.0 / light.horizontal(b));
    m_sky_over_eh.push_back(light.sky_irradiance(b) / light.horizontal(b));
  }
  const Bounds box = scene.geometry().bounds();
  m_z_top = box.empty() ? 1.0 : box.hi.z + 1.0;
}

void RadianceField::gather(const SurfacePoint& sp, const Vec3& n, Rng& rng, std::span<double> hd) const {
  // Cosine-weighted directions: each ray's share of the irradiance is pi L / m = B / m for a Lambertian
  // side of exitance B, or E_sky / m for the isotropic sky (L = E_sky / pi). A ray returned to the point
  // (HitKind::returned, a porous facet) brings nothing: the light from there does not interact here.
  const Frame f = Frame::from_normal(n);
  const double w = 1.0 / m_gather;
  for (int k = 0; k < m_gather; ++k) {
    const Vec3 d = f.to_world(sample_cosine_hemisphere(rng.uniform(), rng.uniform()));
    const Hit h = m_caster.intersect(Ray::leaving(sp, d));
    if (h.hit()) {
      const std::size_t idx = m_sol.at(h.patch, h.side, 0);
      for (std::size_t b = 0; b < m_nb; ++b) hd[b] += w * m_sol.exitance[idx + b] * m_inv_eh[b];
    } else if (h.kind == HitKind::sky) {
      for (std::size_t b = 0; b < m_nb; ++b) hd[b] += w * m_sky_over_eh[b];
    }
  }
}

RadianceSample RadianceField::evaluate(const Ray& ray, std::span<double> single, std::span<double> multiple, Rng* rng) const {
  RadianceSample out;
  const Hit h = m_caster.intersect(ray);
  if (!h.hit()) {
    std::fill(single.begin(), single.end(), 0.0);
    std::fill(multiple.begin(), multiple.end(), 0.0);
    return out;
  }
  const ComponentOptics& c = m_scene.optics_of(h.patch);
  out.patch = h.patch;
  out.kind = c.one_sided ? RadianceSample::Kind::soil : RadianceSample::Kind::leaf;
  // The side seen is the side the view ray arrived on; the sun lights it, or the other side.
  const double cn = dot(h.normal, m_sun);
  const bool sun_on_seen_side = h.side == Side::front ? cn > 0 : cn < 0;
  const SurfacePoint sp = h.surface_point();
  const bool lit = cn != 0 && !m_caster.occluded(Ray::leaving(sp, m_sun));
  out.sunlit = lit && sun_on_seen_side;
  const std::size_t idx = m_sol.at(h.patch, h.side, 0);
  const SideOptics& seen = c.side(h.side);
  const SideOptics& other = c.side(opposite(h.side));
  for (std::size_t b = 0; b < m_nb; ++b) {
    const double chi = sun_on_seen_side ? seen.reflectance[b] : other.transmittance[b];
    single[b] = lit ? m_sun_over_eh[b] * std::abs(cn) * chi : 0.0;
    multiple[b] = (m_sol.exitance[idx + b] - m_sol.first_exitance[idx + b]) * m_inv_eh[b];
  }
  // A side whose rays come back to it (a porous facet) emits its light again, r = f / (1 - f) times what
  // it first scatters. The gather would need the share returned at the point, which a ray or two cannot
  // tell, so the solution's patch mean is used there; but the single scattering emitted again is the
  // point's own, not the patch's mean (it is where the light was scattered).
  const std::size_t s_seen = m_sol.side(h.patch, h.side);
  const bool re_emits = m_sol.re_emits(s_seen) || m_sol.re_emits(s_seen ^ 1u);
  if (re_emits) {
    const double r = m_sol.re_emission[s_seen] - 1;
    for (std::size_t b = 0; b < m_nb; ++b)
      multiple[b] = std::max(0.0, multiple[b] + r * (single[b] - m_sol.first_exitance[idx + b] * m_inv_eh[b]));
  }
  if (m_gather > 0 && rng && !re_emits) {
    // B - B1 at the point: rho_s H_d(s) + tau H_d(-s), H_d the diffuse (sky and scattered) irradiance.
    const Vec3 n_seen = h.side == Side::front ? sp.normal : -sp.normal;
    thread_local std::vector<double> hd;
    hd.assign(m_nb, 0.0);
    gather(sp, n_seen, *rng, hd);
    for (std::size_t b = 0; b < m_nb; ++b) multiple[b] = seen.reflectance[b] * hd[b];
    bool transmits = false;
    for (std::size_t b = 0; b < m_nb; ++b) transmits = transmits || other.transmittance[b] > 0;
    if (transmits) {
      hd.assign(m_nb, 0.0);
      gather(sp, -n_seen, *rng, hd);
      for (std::size_t b = 0; b < m_nb; ++b) multiple[b] += other.transmittance[b] * hd[b];
    }
  }
  return out;
}

}  // namespace sylva
