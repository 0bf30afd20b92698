#include <sylva/sensors/radiance.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/core/sampling.hpp>

namespace sylva {

RadianceField::RadianceField(const RadiativeScene& scene, const RadiativeSolution& solution, int gather_rays)
    : RadianceField(scene, solution, gather_rays, {}) {}

RadianceField::RadianceField(const RadiativeScene& scene, const RadiativeSolution& solution, int gather_rays,
                             std::span<const RadiativeSolution> replicates)
    : m_scene(scene), m_caster(scene.caster()), m_sol(solution), m_reps(replicates), m_sun(scene.light().sun_direction()),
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
  for (const RadiativeSolution& r : replicates)
    SYLVA_CHECK(r.exitance.size() == values && r.first_exitance.size() == values,
                "a replicate of {} exitances for a solution of {} side-band values", r.exitance.size(), values);
  const Illumination& light = scene.light();
  for (std::size_t b = 0; b < m_nb; ++b) {
    m_sun_over_eh.push_back(light.sun_normal_irradiance(b) / light.horizontal(b));
    m_inv_eh.push_back(1.0 / light.horizontal(b));
    m_sky_over_eh.push_back(light.sky_irradiance(b) / light.horizontal(b));
  }
  const Bounds box = scene.geometry().bounds();
  m_z_top = box.empty() ? 1.0 : box.hi.z + 1.0;
}

void RayTape::rewind(Mode m) {
  mode = m;
  next_hit = next_lit = 0;
  if (m == Mode::record) {
    hits.clear();
    lit.clear();
    lit_hit.clear();
  }
}

void RadianceField::retrace_sun(RayTape& tape) const {
  thread_local std::vector<Ray> rays;
  thread_local std::vector<std::uint8_t> blocked;
  thread_local std::vector<std::size_t> which;
  rays.clear();
  which.clear();
  for (std::size_t i = 0; i < tape.lit.size(); ++i) {
    const Hit h = tape.hits[tape.lit_hit[i]].hit();
    tape.lit[i] = 0;
    if (dot(h.normal, m_sun) == 0) continue;  // grazing: unlit, no ray (sun_reaches)
    rays.push_back(Ray::leaving(h.surface_point(), m_sun));
    which.push_back(i);
  }
  blocked.assign(rays.size(), 0);
  m_caster.occluded(rays, blocked);
  for (std::size_t k = 0; k < which.size(); ++k) tape.lit[which[k]] = blocked[k] ? 0 : 1;
  tape.rewind(RayTape::Mode::replay);
}

Hit RadianceField::trace(const Ray& ray, RayTape* tape) const {
  if (tape && tape->mode != RayTape::Mode::record) {
    SYLVA_CHECK(tape->next_hit < tape->hits.size(), "a ray tape of {} hits played past its end", tape->hits.size());
    return tape->hits[tape->next_hit++].hit();
  }
  const Hit h = m_caster.intersect(ray);
  if (tape) tape->hits.push_back(RayTape::Met::of(h));
  return h;
}

bool RadianceField::sun_reaches(const Hit& h, double cn, RayTape* tape) const {
  if (tape && tape->mode == RayTape::Mode::replay) {
    SYLVA_CHECK(tape->next_lit < tape->lit.size(), "a ray tape of {} shadow rays played past its end", tape->lit.size());
    return tape->lit[tape->next_lit++] != 0;
  }
  const bool lit = cn != 0 && !m_caster.occluded(Ray::leaving(h.surface_point(), m_sun));
  if (tape && tape->mode == RayTape::Mode::record) {
    tape->lit.push_back(lit);
    tape->lit_hit.push_back(std::uint32_t(tape->hits.size() - 1));  // the hit just traced
  }
  SYLVA_CHECK(!tape || tape->mode == RayTape::Mode::record, "a tape whose sun moved is retraced before it is played");
  return lit;
}

bool RadianceField::direct(const Hit& h, std::span<double> out, RayTape* tape) const {
  const ComponentOptics& c = m_scene.optics_of(h.patch);
  // The side seen is the side the ray arrived on; the sun lights it, or the other side.
  const double cn = dot(h.normal, m_sun);
  const bool sun_on_seen_side = h.side == Side::front ? cn > 0 : cn < 0;
  const bool lit = sun_reaches(h, cn, tape);
  const SideOptics& seen = c.side(h.side);
  const SideOptics& other = c.side(opposite(h.side));
  for (std::size_t b = 0; b < m_nb; ++b) {
    const double chi = sun_on_seen_side ? seen.reflectance[b] : other.transmittance[b];
    out[b] = lit ? m_sun_over_eh[b] * std::abs(cn) * chi : 0.0;
  }
  return lit && sun_on_seen_side;
}

void RadianceField::patch_multiple(const RadiativeSolution& s, std::size_t idx, std::span<double> out) const {
  for (std::size_t b = 0; b < m_nb; ++b) out[b] = (s.exitance[idx + b] - s.first_exitance[idx + b]) * m_inv_eh[b];
}

void RadianceField::gather(const SurfacePoint& sp, const Vec3& n, Rng& rng, std::span<double> hd,
                           std::span<double> hd_reps, RayTape* tape) const {
  // Cosine-weighted directions: each ray's share of the irradiance is pi L / m = B / m for a Lambertian
  // side of exitance B, or E_sky / m for the isotropic sky (L = E_sky / pi). The light the sun scatters
  // once at the point a ray meets is that point's own (a shadow ray decides), not its patch's mean B1:
  // the sunlit parts of a leaf are its exposed ones, which the patch mean would spread over the leaf.
  // A ray returned to the point (HitKind::returned, a porous facet) brings nothing: the light from there
  // does not interact here; a side that re-emits keeps its patch mean B.
  const Frame f = Frame::from_normal(n);
  const double w = 1.0 / m_gather;
  thread_local std::vector<double> single, part;
  single.assign(m_nb, 0.0);
  part.assign(m_nb, 0.0);
  const auto add = [&](std::span<double> to, const RadiativeSolution& s, std::size_t idx, bool re_emits) {
    patch_multiple(s, idx, part);
    for (std::size_t b = 0; b < m_nb; ++b)
      to[b] += w * (re_emits ? s.exitance[idx + b] * m_inv_eh[b] : part[b] + single[b]);
  };
  for (int k = 0; k < m_gather; ++k) {
    const Vec3 d = f.to_world(sample_cosine_hemisphere(rng.uniform(), rng.uniform()));
    const Hit h = trace(Ray::leaving(sp, d), tape);
    if (h.hit()) {
      const std::size_t idx = m_sol.at(h.patch, h.side, 0);
      const std::size_t s = m_sol.side(h.patch, h.side);
      const bool re_emits = m_sol.re_emits(s) || m_sol.re_emits(s ^ 1u);
      if (!re_emits) direct(h, single, tape);
      add(hd, m_sol, idx, re_emits);
      for (std::size_t r = 0; r < m_reps.size(); ++r) add(hd_reps.subspan(r * m_nb, m_nb), m_reps[r], idx, re_emits);
    } else if (h.kind == HitKind::sky) {
      for (std::size_t b = 0; b < m_nb; ++b) hd[b] += w * m_sky_over_eh[b];
      for (std::size_t r = 0; r < m_reps.size(); ++r)
        for (std::size_t b = 0; b < m_nb; ++b) hd_reps[r * m_nb + b] += w * m_sky_over_eh[b];
    }
  }
}

void RadianceField::seen_mean(const RadiativeSolution& s, const Hit& h, std::span<const double> single, bool re_emits,
                              std::span<double> out) const {
  const std::size_t idx = s.at(h.patch, h.side, 0);
  patch_multiple(s, idx, out);
  // A side whose rays come back to it (a porous facet) emits its light again, r = f / (1 - f) times what
  // it first scatters. The gather would need the share returned at the point, which a ray or two cannot
  // tell, so the solution's patch mean is used there; but the single scattering emitted again is the
  // point's own, not the patch's mean (it is where the light was scattered).
  if (!re_emits) return;
  const double r = m_sol.re_emission[m_sol.side(h.patch, h.side)] - 1;
  for (std::size_t b = 0; b < m_nb; ++b)
    out[b] = std::max(0.0, out[b] + r * (single[b] - s.first_exitance[idx + b] * m_inv_eh[b]));
}

void RadianceField::gathered(const Hit& h, const ComponentOptics& c, Rng& rng, std::span<double> multiple,
                             std::span<double> reps, RayTape* tape) const {
  // B - B1 at the point: rho_s H_d(s) + tau H_d(-s), H_d the diffuse (sky and scattered) irradiance.
  const SurfacePoint sp = h.surface_point();
  const Vec3 n_seen = h.side == Side::front ? sp.normal : -sp.normal;
  const SideOptics& seen = c.side(h.side);
  const SideOptics& other = c.side(opposite(h.side));
  thread_local std::vector<double> hd, hd_reps;
  const auto side = [&](const Vec3& n, const BandValues& coefficient, bool first) {
    hd.assign(m_nb, 0.0);
    hd_reps.assign(reps.size(), 0.0);
    gather(sp, n, rng, hd, hd_reps, tape);
    for (std::size_t b = 0; b < m_nb; ++b) multiple[b] = (first ? 0.0 : multiple[b]) + coefficient[b] * hd[b];
    for (std::size_t i = 0; i < reps.size(); ++i) reps[i] = (first ? 0.0 : reps[i]) + coefficient[i % m_nb] * hd_reps[i];
  };
  side(n_seen, seen.reflectance, true);
  bool transmits = false;
  for (std::size_t b = 0; b < m_nb; ++b) transmits = transmits || other.transmittance[b] > 0;
  if (transmits) side(-n_seen, other.transmittance, false);
}

RadianceSample RadianceField::evaluate(const Ray& ray, std::span<double> single, std::span<double> multiple, Rng* rng,
                                       std::span<double> reps, RayTape* tape) const {
  SYLVA_CHECK(reps.size() == m_reps.size() * m_nb, "{} replicate values for {} replicates of {} bands", reps.size(),
              m_reps.size(), m_nb);
  RadianceSample out;
  const Hit h = trace(ray, tape);
  if (!h.hit()) {
    for (std::span<double> v : {single, multiple, reps}) std::fill(v.begin(), v.end(), 0.0);
    return out;
  }
  const ComponentOptics& c = m_scene.optics_of(h.patch);
  out.patch = h.patch;
  out.kind = c.one_sided ? RadianceSample::Kind::soil : RadianceSample::Kind::leaf;
  if (!c.emits(h.side)) {  // a black back (a soil's, a branch's inside seen through an open end): no ray
    for (std::span<double> v : {single, multiple, reps}) std::fill(v.begin(), v.end(), 0.0);
    return out;
  }
  out.sunlit = direct(h, single, tape);
  const std::size_t s_seen = m_sol.side(h.patch, h.side);
  const bool re_emits = m_sol.re_emits(s_seen) || m_sol.re_emits(s_seen ^ 1u);
  if (m_gather > 0 && rng && !re_emits) {
    gathered(h, c, *rng, multiple, reps, tape);
    return out;
  }
  seen_mean(m_sol, h, single, re_emits, multiple);
  for (std::size_t r = 0; r < m_reps.size(); ++r) seen_mean(m_reps[r], h, single, re_emits, reps.subspan(r * m_nb, m_nb));
  return out;
}

}  // namespace sylva
