#include <sylva/radiosity/solver.hpp>

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/radiosity/patch_terms.hpp>

namespace sylva {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

using radiosity_detail::PatchOptics;
using radiosity_detail::patch_optics;

// B from H for every patch (radiosity_detail::scatter_patch).
void scatter(const PatchOptics& o, std::size_t n, std::size_t nb, const std::vector<double>& h, std::vector<double>& b) {
  parallel_for_chunks(n, 4096, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t i = begin; i < end; ++i) radiosity_detail::scatter_patch(o, nb, i, h.data(), b.data());
  });
}

// Sums f(begin, end, partial) over chunks in a fixed order, so the total does not depend on threads.
template <typename Fn>
std::vector<double> reduce_chunks(std::size_t n, std::size_t nb, std::size_t grain, Fn&& fn) {
  const std::size_t chunks = (n + grain - 1) / grain;
  std::vector<double> partial(std::max<std::size_t>(1, chunks) * nb, 0.0);
  parallel_for_chunks(n, grain, [&](std::size_t begin, std::size_t end, std::size_t c) { fn(begin, end, &partial[c * nb]); });
  std::vector<double> total(nb, 0.0);
  for (std::size_t c = 0; c < chunks; ++c)
    for (std::size_t k = 0; k < nb; ++k) total[k] += partial[c * nb + k];
  return total;
}

}  // namespace

double EnergyBudget::closure(std::size_t b) const {
  double out = reflected[b] + lost[b] + unconverged[b];
  for (const auto& a : absorbed) out += a[b];
  return incident[b] - out;
}

double RadiositySolution::absorbed(const Scene& scene, const std::vector<const ComponentOptics*>& optics, PatchId p,
                                   std::size_t b) const {
  const ComponentOptics& c = *optics[scene.patch(p).component];
  const double af = 1 - c.front.reflectance[b] - c.front.transmittance[b];
  const double ab = 1 - c.back.reflectance[b] - c.back.transmittance[b];
  return scene.patch(p).area * (af * H(p, Side::front, b) + ab * H(p, Side::back, b));
}

RadiositySolver::RadiositySolver(const Scene& scene, const RayCaster& caster, RadiosityOptions options)
    : m_scene(scene), m_caster(caster), m_options(options) {
  if (!(options.tolerance > 0 && options.tolerance < 1))
    throw InputError(fmt::format("radiosity tolerance {} is outside (0, 1)", options.tolerance));
  if (options.max_iterations < 1) throw InputError(fmt::format("max iterations {} is not positive", options.max_iterations));
}

RadiositySolver::~RadiositySolver() = default;

RadiositySolution RadiositySolver::solve(const OpticalTable& table, const Illumination& light) {
  const BandSet& bands = table.bands();
  light.validate(bands);
  const auto optics = table.resolve(m_scene);
  const std::size_t n = m_scene.patch_count(), nb = bands.size(), sides = 2 * n;
  if (n == 0) throw InputError("the scene has no patches");
  if (nb == 0) throw InputError("no bands to solve");

  // Geometry-only work, done once per scene (and per sun position).
  std::vector<std::uint8_t> emits(sides, 1);
  for (std::size_t i = 0; i < n; ++i)
    if (optics[m_scene.patch(PatchId(i)).component]->one_sided) emits[2 * i + 1] = 0;
  if (!m_ff || emits != m_emits) {
    const auto t0 = Clock::now();
    Progress progress("form factors", std::uint64_t(sides) * m_options.form_factors.rays_per_side, "rays");
    m_ff = std::make_unique<FormFactors>(FormFactors::build(m_scene, m_caster, m_options.form_factors, emits, &progress));
    m_emits = emits;
    m_seconds_ff = seconds_since(t0);
  }
  const Vec3 sun = light.sun_direction();
  if (!m_sun || length(*m_sun - sun) > 1e-12) {
    const auto t0 = Clock::now();
    Progress progress("sunlit fractions", std::uint64_t(n) * m_options.sun_samples, "rays");
    m_direct = compute_direct_sun(m_scene, m_caster, sun, m_options.sun_samples, m_options.form_factors.seed, &progress);
    m_sun = sun;
    m_seconds_sun = seconds_since(t0);
  }
  const FormFactors& ff = *m_ff;
  const PatchOptics po = patch_optics(m_scene, optics, nb);

  RadiositySolution sol;
  sol.bands = bands;
  sol.patch_count = n;
  sol.direct = m_direct;
  sol.form_factor_rays = ff.total_rays();
  sol.sun_rays = m_direct.rays;
  sol.seconds_form_factors = m_seconds_ff;
  sol.seconds_sun = m_seconds_sun;
  sol.form_factor_bytes = ff.memory_bytes();
  const auto t0 = Clock::now();

  std::vector<double> area(n);
  for (std::size_t i = 0; i < n; ++i) area[i] = m_scene.patch(PatchId(i)).area;

  // Sources: the direct sun on each side, and the sky seen by each side.
  std::vector<double> dh;
  radiosity_detail::source_irradiance(
      n, nb, m_direct, light, [&](std::size_t s) { return ff.sky_fraction(std::uint32_t(s)); }, sol.direct_irradiance, dh);
  EnergyBudget& e = sol.energy;
  e.components.assign(m_scene.components().begin(), m_scene.components().end());
  e.nominal_incident.resize(nb);
  for (std::size_t k = 0; k < nb; ++k) e.nominal_incident[k] = light.horizontal(k) * m_scene.tile().area();
  e.incident = reduce_chunks(n, nb, 4096, [&](std::size_t b, std::size_t en, double* out) {
    for (std::size_t i = b; i < en; ++i)
      for (std::size_t k = 0; k < nb; ++k) out[k] += area[i] * (dh[(2 * i) * nb + k] + dh[(2 * i + 1) * nb + k]);
  });
  e.reflected.assign(nb, 0.0);
  e.lost.assign(nb, 0.0);

  sol.exitance_direct1.assign(sides * nb, 0.0);
  scatter(po, n, nb, sol.direct_irradiance, sol.exitance_direct1);

  sol.irradiance = dh;
  sol.exitance.assign(sides * nb, 0.0);
  std::vector<double> db(sides * nb, 0.0), flux(sides * nb, 0.0);
  // Rays returned to the side they left (porous crown facets, crowns/porous_caster.hpp) are emitted again
  // unchanged, a share f_s of every emission, so the side's exitance is what it scatters over (1 - f_s):
  // the geometric series of the returns summed at once. Only the rays that leave carry flux out.
  std::vector<double> re_emission;
  for (std::size_t s = 0; s < sides; ++s)
    if (ff.returned_hits(std::uint32_t(s)) > 0) {
      if (re_emission.empty()) re_emission.assign(sides, 1.0);
      re_emission[s] = 1.0 / (1.0 - ff.returned_fraction(std::uint32_t(s)));
    }
  const auto emit_again = [&](std::vector<double>& b) {
    if (re_emission.empty()) return;
    for (std::size_t s = 0; s < sides; ++s)
      for (std::size_t k = 0; k < nb; ++k) b[s * nb + k] *= re_emission[s];
  };
  sol.re_emission = re_emission;
  // The flux an order's exitance sends out of its sides (the returns stay), W per band.
  const auto leaving = [&](const std::vector<double>& b) {
    std::vector<double> out(nb, 0.0);
    for (std::size_t s = 0; s < sides; ++s) {
      const double a = area[s / 2] / (re_emission.empty() ? 1.0 : re_emission[s]);
      for (std::size_t k = 0; k < nb; ++k) out[k] += a * b[s * nb + k];
    }
    return out;
  };
  // exitance_direct1 stays the first emission (S_d): the BRF sensor's single scattering at a point; what
  // the returns add to it is counted with the multiple scattering.
  sol.residual.assign(nb, 1.0);
  Progress progress("radiosity", 0, "orders");
  for (int it = 1; it <= m_options.max_iterations; ++it) {
    scatter(po, n, nb, dh, db);
    emit_again(db);
    // Total exitance of this order and so far, per band (area-weighted).
    const auto order = reduce_chunks(sides, nb, 8192, [&](std::size_t b, std::size_t en, double* out) {
      for (std::size_t s = b; s < en; ++s) {
        const double a = area[s / 2];
        for (std::size_t k = 0; k < nb; ++k) {
          sol.exitance[s * nb + k] += db[s * nb + k];
          out[k] += a * db[s * nb + k];
        }
      }
    });
    const auto total = reduce_chunks(sides, nb, 8192, [&](std::size_t b, std::size_t en, double* out) {
      for (std::size_t s = b; s < en; ++s)
        for (std::size_t k = 0; k < nb; ++k) out[k] += area[s / 2] * sol.exitance[s * nb + k];
    });
    bool done = true;
    for (std::size_t k = 0; k < nb; ++k) {
      sol.residual[k] = total[k] > 0 ? order[k] / total[k] : 0.0;
      done = done && sol.residual[k] < m_options.tolerance;
    }
    sol.iterations = it;
    progress.add(1);
    if (done) {
      e.unconverged = leaving(db);
      sol.converged = true;
      break;
    }
    // Each ray of side s carries db_s A_s / K_s; the sky and the bottom take their share.
    parallel_for_chunks(sides, 8192, [&](std::size_t b, std::size_t en, std::size_t) {
      for (std::size_t s = b; s < en; ++s) {
        const std::uint32_t k_rays = ff.rays(std::uint32_t(s));
        const double w = k_rays ? area[s / 2] / k_rays : 0.0;
        for (std::size_t k = 0; k < nb; ++k) flux[s * nb + k] = w * db[s * nb + k];
      }
    });
    const auto out_sky = reduce_chunks(sides, 2 * nb, 8192, [&](std::size_t b, std::size_t en, double* out) {
      for (std::size_t s = b; s < en; ++s) {
        const double sky = ff.sky_hits(std::uint32_t(s)), lost = ff.lost_hits(std::uint32_t(s));
        for (std::size_t k = 0; k < nb; ++k) {
          out[k] += sky * flux[s * nb + k];
          out[nb + k] += lost * flux[s * nb + k];
        }
      }
    });
    for (std::size_t k = 0; k < nb; ++k) {
      e.reflected[k] += out_sky[k];
      e.lost[k] += out_sky[nb + k];
    }
    // Gather: every receiving side sums the flux of the rays that reached it.
    parallel_for_chunks(sides, 1024, [&](std::size_t b, std::size_t en, std::size_t) {
      std::vector<double> acc(nb);
      for (std::size_t s = b; s < en; ++s) {
        std::fill(acc.begin(), acc.end(), 0.0);
        for (std::uint32_t src : ff.incoming(std::uint32_t(s))) {
          const double* f = &flux[std::size_t(src) * nb];
          for (std::size_t k = 0; k < nb; ++k) acc[k] += f[k];
        }
        const double inv_a = 1.0 / area[s / 2];
        for (std::size_t k = 0; k < nb; ++k) {
          dh[s * nb + k] = acc[k] * inv_a;
          sol.irradiance[s * nb + k] += dh[s * nb + k];
        }
      }
    });
  }
  progress.finish();
  if (!sol.converged) {
    // The last order was received but not scattered on: what it would emit is unconverged.
    scatter(po, n, nb, dh, db);
    emit_again(db);
    e.unconverged = leaving(db);
  }
  e.absorbed.assign(m_scene.components().size(), std::vector<double>(nb, 0.0));
  for (std::size_t i = 0; i < n; ++i) {
    auto& a = e.absorbed[m_scene.patch(PatchId(i)).component];
    for (std::size_t k = 0; k < nb; ++k) {
      const std::size_t p = i * nb + k;
      a[k] += area[i] * ((1 - po.rf[p] - po.tf[p]) * sol.irradiance[(2 * i) * nb + k] +
                         (1 - po.rb[p] - po.tb[p]) * sol.irradiance[(2 * i + 1) * nb + k]);
    }
  }
  sol.seconds_iteration = seconds_since(t0);
  return sol;
}

}  // namespace sylva
