#include <sylva/radiosity/solver.hpp>

#include <algorithm>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/radiosity/partition.hpp>
#include <sylva/radiosity/setup.hpp>

namespace sylva {
namespace {

using radiosity_detail::Clock;
using radiosity_detail::seconds_since;

// The order-by-order sum over the hit lists. Per side and band: dh the irradiance an order brings, db the
// exitance it makes, flux what each of the side's rays carries. The work is over the partition's patches
// that this rank owns (all of them on one rank), in chunks of its spatial order; every sum over the sides is
// taken per chunk and the chunks added in order (Ranks::ordered_sum), so the result does not depend on the
// threads or the ranks. After each order the ranks share their sides' flux (the one exchange per order);
// at the end, their exitance and irradiance, so that every rank holds the whole solution.
class HitListIteration {
 public:
  HitListIteration(const FormFactors& ff, const PatchOptics& optics, const std::vector<double>& area,
                   const PatchPartition& part, RadiativeSolution& sol, std::vector<double> h0)
      : m_ff(ff), m_optics(optics), m_area(area), m_part(part), m_sol(sol), m_sides(ff.side_count()), m_nb(optics.bands),
        m_dh(std::move(h0)), m_db(m_sides * m_nb, 0.0), m_flux(m_sides * m_nb, 0.0) {
    m_sol.irradiance = m_dh;
    m_sol.exitance.assign(m_sides * m_nb, 0.0);
    // Rays returned to the side they left (porous crown facets) are emitted again unchanged, a share f_s
    // of every emission, so the side's exitance is what it scatters over (1 - f_s): the geometric series of
    // the returns summed at once. Only the rays that leave carry flux out.
    for (std::size_t s = 0; s < m_sides; ++s)
      if (ff.returned_hits(std::uint32_t(s)) > 0) {
        if (m_sol.re_emission.empty()) m_sol.re_emission.assign(m_sides, 1.0);
        m_sol.re_emission[s] = 1.0 / (1.0 - ff.returned_fraction(std::uint32_t(s)));
      }
  }

  // The exitance of the order whose irradiance is in dh, with what its sides emit again.
  void scatter() {
    for_own_patches([&](std::size_t i, double*) {
      m_optics.scatter(i, m_dh.data(), m_db.data());
      if (m_sol.re_emission.empty()) return;
      for (std::size_t s = 2 * i; s < 2 * i + 2; ++s)
        for (std::size_t k = 0; k < m_nb; ++k) m_db[s * m_nb + k] *= m_sol.re_emission[s];
    });
  }

  // Adds the order's exitance to the solution; true when its relative size is below the tolerance in every
  // band (the residuals are the solution's).
  bool add_order(double tolerance) {
    const auto sums = sum_own_patches(2 * m_nb, [&](std::size_t i, double* out) {
      const double a = m_area[i];
      for (std::size_t s = 2 * i; s < 2 * i + 2; ++s)
        for (std::size_t k = 0; k < m_nb; ++k) {
          m_sol.exitance[s * m_nb + k] += m_db[s * m_nb + k];
          out[k] += a * m_db[s * m_nb + k];
          out[m_nb + k] += a * m_sol.exitance[s * m_nb + k];
        }
    });
    bool done = true;
    for (std::size_t k = 0; k < m_nb; ++k) {
      m_residual[k] = sums[m_nb + k] > 0 ? sums[k] / sums[m_nb + k] : 0.0;
      done = done && m_residual[k] < tolerance;
    }
    return done;
  }

  // Sends the order's exitance along the rays: to the sky and the bottom (the budget), and to every side
  // they reached (the next order's irradiance).
  void propagate() {
    // Each ray of side s carries db_s A_s / K_s.
    const auto escaped = sum_own_patches(2 * m_nb, [&](std::size_t i, double* out) {
      for (std::size_t s = 2 * i; s < 2 * i + 2; ++s) {
        const std::uint32_t k_rays = m_ff.rays(std::uint32_t(s));
        const double w = k_rays ? m_area[i] / k_rays : 0.0;
        const double sky = m_ff.sky_hits(std::uint32_t(s)), lost = m_ff.lost_hits(std::uint32_t(s));
        for (std::size_t k = 0; k < m_nb; ++k) {
          m_flux[s * m_nb + k] = w * m_db[s * m_nb + k];
          out[k] += sky * m_flux[s * m_nb + k];
          out[m_nb + k] += lost * m_flux[s * m_nb + k];
        }
      }
    });
    for (std::size_t k = 0; k < m_nb; ++k) {
      m_sol.energy.reflected[k] += escaped[k];
      m_sol.energy.lost[k] += escaped[m_nb + k];
    }
    m_received += m_part.share(std::span<double>(m_flux), 2 * m_nb);
    gather();
  }

  // The flux the current order's exitance sends out of its sides (the returns stay), W per band.
  std::vector<double> leaving() {
    return sum_own_patches(m_nb, [&](std::size_t i, double* out) {
      for (std::size_t s = 2 * i; s < 2 * i + 2; ++s) {
        const double a = m_area[i] / (m_sol.re_emission.empty() ? 1.0 : m_sol.re_emission[s]);
        for (std::size_t k = 0; k < m_nb; ++k) out[k] += a * m_db[s * m_nb + k];
      }
    });
  }

  // Every rank's exitance and irradiance on every rank.
  void share_solution() {
    m_received += m_part.share(std::span<double>(m_sol.exitance), 2 * m_nb);
    m_received += m_part.share(std::span<double>(m_sol.irradiance), 2 * m_nb);
  }

  std::vector<double>& residual() { return m_residual; }
  // Bytes this rank received from the others.
  std::uint64_t received_bytes() const { return m_received; }

 private:
  // fn(patch, partial) for this rank's patches, in parallel over chunks of the spatial order.
  template <typename Fn>
  void for_own_patches(Fn&& fn) {
    parallel_for_chunks(m_part.last_chunk() - m_part.first_chunk(), 8, [&](std::size_t b, std::size_t e, std::size_t) {
      for (std::size_t c = m_part.first_chunk() + b; c < m_part.first_chunk() + e; ++c) chunk(c, fn, nullptr);
    });
  }
  // The sums of fn's `width` partials over this rank's patches, each chunk's added in chunk order over all
  // ranks: the same doubles on every rank, for any number of ranks and threads.
  template <typename Fn>
  std::vector<double> sum_own_patches(std::size_t width, Fn&& fn) {
    std::vector<double> partials(m_part.blocks().chunks() * width, 0.0);
    parallel_for_chunks(m_part.last_chunk() - m_part.first_chunk(), 8, [&](std::size_t b, std::size_t e, std::size_t) {
      for (std::size_t c = m_part.first_chunk() + b; c < m_part.first_chunk() + e; ++c) chunk(c, fn, &partials[c * width]);
    });
    return ranks().ordered_sum(partials, m_part.blocks(), width);
  }
  template <typename Fn>
  void chunk(std::size_t c, Fn& fn, double* partial) {
    const std::size_t n = m_part.blocks().chunk();
    const std::size_t end = std::min(m_part.patch_count(), (c + 1) * n);
    for (std::size_t at = c * n; at < end; ++at) fn(std::size_t(m_part.patch_at(at)), partial);
  }

  // Every receiving side of this rank sums the flux of the rays that reached it.
  void gather() {
    parallel_for_chunks(m_part.last_chunk() - m_part.first_chunk(), 8, [&](std::size_t b, std::size_t e, std::size_t) {
      std::vector<double> acc(m_nb);
      const auto receive = [&](std::size_t i, double*) {
        for (std::size_t s = 2 * i; s < 2 * i + 2; ++s) {
          std::fill(acc.begin(), acc.end(), 0.0);
          for (std::uint32_t src : m_ff.incoming(std::uint32_t(s))) {
            const double* f = &m_flux[std::size_t(src) * m_nb];
            for (std::size_t k = 0; k < m_nb; ++k) acc[k] += f[k];
          }
          const double inv_a = 1.0 / m_area[i];
          for (std::size_t k = 0; k < m_nb; ++k) {
            m_dh[s * m_nb + k] = acc[k] * inv_a;
            m_sol.irradiance[s * m_nb + k] += m_dh[s * m_nb + k];
          }
        }
      };
      for (std::size_t c = m_part.first_chunk() + b; c < m_part.first_chunk() + e; ++c) chunk(c, receive, nullptr);
    });
  }

  const FormFactors& m_ff;
  const PatchOptics& m_optics;
  const std::vector<double>& m_area;
  const PatchPartition& m_part;
  RadiativeSolution& m_sol;
  std::size_t m_sides, m_nb;
  std::vector<double> m_dh, m_db, m_flux;
  std::vector<double> m_residual = std::vector<double>(m_nb, 1.0);
  std::uint64_t m_received = 0;
};

}  // namespace

void RadiosityOptions::validate() const {
  if (!(tolerance > 0 && tolerance < 1)) throw InputError(fmt::format("radiosity tolerance {} is outside (0, 1)", tolerance));
  if (max_iterations < 1) throw InputError(fmt::format("max iterations {} is not positive", max_iterations));
}

RadiositySolver::RadiositySolver(RadiosityOptions options)
    : m_options(options), m_cache(std::make_unique<radiosity_detail::GeometryCache>()) {
  m_options.validate();
}

RadiositySolver::~RadiositySolver() = default;

RadiativeSolution RadiositySolver::solve(const RadiativeScene& scene, std::span<const ViewDirection>) {
  radiosity_detail::check_solvable(scene);

  // Geometry-only work, done once per geometry (and per sun position).
  const std::vector<std::uint8_t> emits = radiosity_detail::emitting_sides(scene);
  const PatchPartition& part = m_cache->partition(scene);
  if (m_cache->needs_form_factors(scene, emits) || m_ff_parts != part.parts()) {
    const auto t0 = Clock::now();
    Progress progress("form factors",
                      std::uint64_t(2 * part.own_patches()) * std::min(65535, stratified_count(m_options.form_factors.rays_per_side)),
                      "rays");
    m_ff = std::make_unique<FormFactors>(FormFactors::build(scene, m_options.form_factors, emits, &progress, &part));
    m_ff_parts = part.parts();
    m_seconds_ff = seconds_since(t0);
  }
  const DirectSun& sun = m_cache->direct_sun(scene, m_options);
  const FormFactors& ff = *m_ff;
  const PatchOptics optics(scene);
  const auto t0 = Clock::now();

  std::vector<double> h0;
  RadiativeSolution sol = radiosity_detail::begin_solution(
      scene, optics, sun, [&](std::size_t s) { return ff.sky_fraction(std::uint32_t(s)); }, h0);
  sol.solver = name();
  RadiosityReport& rep = sol.radiosity.emplace();
  rep.rays_per_side = ff.rays_per_side();
  rep.form_factor_rays = ff.total_rays();
  rep.buried_rays = ff.buried_rays();
  rep.sun_rays = sun.rays;
  rep.form_factor_bytes = ff.memory_bytes();
  rep.seconds_form_factors = m_seconds_ff;
  rep.seconds_sun = m_cache->seconds_sun();

  const std::vector<double> area = radiosity_detail::patch_areas(scene.geometry());
  HitListIteration orders(ff, optics, area, part, sol, std::move(h0));
  // first_exitance stays the first emission (the BRF sensor's single scattering at a point); what the
  // returns add to it is counted with the multiple scattering.
  Progress progress("radiosity", 0, "orders");
  for (int it = 1; it <= m_options.max_iterations; ++it) {
    orders.scatter();
    const bool done = orders.add_order(m_options.tolerance);
    rep.iterations = it;
    progress.add(1);
    if (done) {
      rep.converged = true;
      break;
    }
    orders.propagate();
  }
  progress.finish();
  // The last order received and not yet scattered (not converged), or scattered and not propagated, is
  // what the iteration did not follow further.
  if (!rep.converged) orders.scatter();
  sol.energy.unconverged = orders.leaving();
  rep.residual = orders.residual();
  orders.share_solution();
  rep.ranks = part.parts();
  rep.exchanged_bytes_form_factors = ff.exchanged_bytes();
  rep.exchanged_bytes_iteration = orders.received_bytes();
  radiosity_detail::end_solution(scene, optics, sol);
  rep.seconds_iteration = seconds_since(t0);
  return sol;
}

}  // namespace sylva
