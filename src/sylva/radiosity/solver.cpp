#include <sylva/radiosity/solver.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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

// The Chebyshev acceleration of one band's series (Golub and Varga's semi-iterative method). The plain
// series x_(m+1) = x_m + r_m (r the residual: what the next order adds) converges as the spectral radius rho
// of the one-order transport T; the steps d_(m+1) = w_(m+1) r_m + (w_(m+1) - 1) d_m, with w_1 = 1,
// w_2 = 1 / (1 - rho^2 / 2), w_(m+1) = 1 / (1 - rho^2 w_m / 4), make the error after m steps the Chebyshev
// polynomial of degree m on [-rho, rho] that is 1 at 1: it shrinks about rho / (1 + sqrt(1 - rho^2)) a step
// (0.45 for rho = 0.74) instead of rho. The residual follows as r_(m+1) = r_m - d_(m+1) + T d_(m+1): one
// transport a step, as before, and every flux still goes out along the rays (the budget is unchanged).
// rho is read from the plain orders: the ratio of successive orders' sum(A |r|) rises to it; once its rise has
// slowed to 5% of (1 - ratio) an order and the signed sums give the same ratio (one mode of one sign), the
// ratio's limit is extrapolated (Aitken) and raised by a tenth of what is left to 1, since the polynomial
// damps what lies inside [-rho, rho] and only slowly what lies beyond. A band whose limit is below 0.5 stays
// plain.
class ChebyshevSteps {
 public:
  // This band's sums over the order's residual, signed and absolute; returns w for its step.
  double next(double signed_sum, double abs_sum) {
    if (m_rho > 0) return m_w = m_step++ == 0 ? 1.0 : 1.0 / (1.0 - m_rho * m_rho * (m_step == 2 ? 0.5 : 0.25 * m_w));
    const double ratio = m_abs > 0 ? abs_sum / m_abs : 0.0, signed_ratio = m_signed != 0 ? signed_sum / m_signed : 0.0;
    const double rise = ratio - m_ratio[1], before = m_ratio[1] - m_ratio[0];
    m_abs = abs_sum;
    m_signed = signed_sum;
    m_ratio[0] = m_ratio[1];
    m_ratio[1] = ratio;
    if (++m_seen < 4 || !(ratio > 0 && ratio < kLargest)) return 1.0;
    const double settled = 0.05 * (1 - ratio);
    if (std::abs(rise) > settled || std::abs(signed_ratio - ratio) > settled) return 1.0;
    const double limit = before > rise && rise > 0 ? ratio + rise * rise / (before - rise) : ratio;
    if (limit < kSmallest) {  // a fast series: plain orders to the end
      m_seen = std::numeric_limits<int>::min();
      return 1.0;
    }
    m_rho = std::min(kLargest, limit + 0.1 * (1 - limit));
    m_step = 1;
    return m_w = 1.0;
  }
  // The spectral radius the steps use; 0 while the series is plain.
  double rho() const { return m_rho; }

 private:
  // Below kSmallest the plain orders already shrink at least as fast as Chebyshev steps would after their
  // start (0.5 against 0.27 a step), so the series stays plain; kLargest keeps the weights finite.
  static constexpr double kSmallest = 0.5, kLargest = 0.999;
  double m_abs = 0, m_signed = 0, m_ratio[2] = {0, 0};
  int m_seen = 0;
  double m_rho = 0, m_w = 1;
  int m_step = 0;
};

// The order-by-order sum over the hit lists, in slot space (FormFactors: slot 2 * position + side bit, the
// patches in the partition's spatial order). Per side and band: db the exitance an order makes, flux what each
// of the side's rays carries; the irradiance an order brings is scattered as it is gathered, a patch at a
// time, so four arrays are held (with the solution's irradiance and exitance). A rank works on its own patches, whose
// slots are consecutive: every loop streams through its arrays, and a receiver's sources, nearby in space,
// are nearby in the flux array. Every sum over the sides is taken per chunk of the spatial order and the
// chunks added in order (Ranks::ordered_sum), so the result does not depend on the threads or the ranks.
// After each order the ranks share their sides' flux (the one exchange per order); at the end, their
// exitance and irradiance, so that every rank holds the whole solution.
class HitListIteration {
 public:
  // h0: the sources' irradiance per side, which the first order scatters. accelerate: whether each band's
  // series takes Chebyshev steps once its spectral radius is known (ChebyshevSteps).
  HitListIteration(const FormFactors& ff, const PatchOptics& optics, const Scene& scene, const PatchPartition& part,
                   RadiativeSolution& sol, std::vector<double> h0, bool accelerate)
      : m_ff(ff), m_optics(optics), m_part(part), m_sol(sol), m_first(part.begin()), m_n(part.own_patches()),
        m_nb(optics.bands), m_accelerate(accelerate), m_area(m_n), m_irradiance(2 * m_n * m_nb) {
    for (std::size_t j = 0; j < m_n; ++j) m_area[j] = scene.patch(part.patch_at(m_first + j)).area;
    for (std::size_t l = 0; l < 2 * m_n; ++l)
      std::copy_n(&h0[std::size_t(side_of(l)) * m_nb], m_nb, &m_irradiance[l * m_nb]);
    std::vector<double>().swap(h0);
    m_db.assign(2 * m_n * m_nb, 0.0);
    m_exitance.assign(2 * m_n * m_nb, 0.0);
    m_flux.assign(2 * part.patch_count() * m_nb, 0.0);
    for (std::uint32_t k = 0; k < m_nb; ++k) m_active.push_back(k);
    // Rays returned to the side they left (porous crown facets) are emitted again unchanged, a share f_s
    // of every emission, so the side's exitance is what it scatters over (1 - f_s): the geometric series of
    // the returns summed at once. Only the rays that leave carry flux out.
    const std::size_t sides = ff.side_count();
    for (std::size_t s = 0; s < sides; ++s)
      if (ff.returned_hits(std::uint32_t(s)) > 0) {
        if (m_sol.re_emission.empty()) m_sol.re_emission.assign(sides, 1.0);
        m_sol.re_emission[s] = 1.0 / (1.0 - ff.returned_fraction(std::uint32_t(s)));
      }
    if (!m_sol.re_emission.empty()) {
      m_re.resize(2 * m_n);
      for (std::size_t l = 0; l < 2 * m_n; ++l) m_re[l] = m_sol.re_emission[side_of(l)];
    }
    // The first order: the sources scattered.
    for_own_patches(nullptr, 0, [&](std::size_t j, double*) { scatter(j, &m_irradiance[2 * j * m_nb]); });
  }

  // Ends the bands whose residual (what their next plain order would add), relative to their total exitance
  // (sum(A |r|) / sum(A (x + r))), is below the tolerance: the residual is added to the solution, what it
  // would send out is the band's unconverged flux, and the next orders carry only the bands still active
  // (a band that stopped has no irradiance and no exitance from then on). Each active band gets its step's
  // weight w (1: a plain order; ChebyshevSteps). True when every band is done. The residuals are the
  // solution's.
  bool add_order(double tolerance) {
    const auto sums = sum_own_patches(3 * m_nb, [&](std::size_t j, double* out) {
      for (std::size_t l = 2 * j; l < 2 * j + 2; ++l)
        for (std::size_t k = 0; k < m_nb; ++k) {
          const double r = m_db[l * m_nb + k];
          out[k] += m_area[j] * r;
          out[m_nb + k] += m_area[j] * m_exitance[l * m_nb + k];
          out[2 * m_nb + k] += m_area[j] * std::abs(r);
        }
    });
    std::vector<std::uint32_t> active;
    std::vector<std::uint8_t> ends(m_nb, 0);
    std::vector<double> leaves;
    for (const std::uint32_t k : m_active) {
      const double total = sums[m_nb + k] + sums[k];
      m_residual[k] = total > 0 ? sums[2 * m_nb + k] / total : 0.0;
      if (m_residual[k] >= tolerance) {
        active.push_back(k);
        m_w[k] = m_accelerate ? m_steps[k].next(sums[k], sums[2 * m_nb + k]) : 1.0;
        if (m_steps[k].rho() > 0 && m_d[k].empty()) {
          m_d[k].assign(2 * m_n, 0.0f);
          m_stepping = true;
        }
        continue;
      }
      if (leaves.empty()) leaves = leaving();
      m_unconverged[k] = leaves[k];
      ends[k] = 1;
    }
    if (!leaves.empty())
      for_own_patches(nullptr, 0, [&](std::size_t j, double*) {
        for (std::size_t i = 2 * j * m_nb; i < 2 * (j + 1) * m_nb; ++i)
          if (ends[i % m_nb]) m_exitance[i] += m_db[i];
      });
    m_active = std::move(active);
    return m_active.empty();
  }

  // Sends the order's exitance along the rays: to the sky and the bottom (the budget), and to every side
  // they reached, which scatters it: the next order's irradiance and exitance.
  // Only the active bands travel: the flux holds them side by side (na a slot), so that the gather reads no
  // more than it adds.
  void propagate() {
    const std::size_t na = m_active.size();
    // The step d = w r + (w - 1) d_before (d = r for a plain order) is added to the solution, and r - d kept
    // for the next residual (gather); each ray of side s carries d_s A_s / K_s. The step is kept for the next
    // in a float: any d_before keeps the residual exact, as long as the d added is the d sent.
    const bool steps = m_stepping;
    const auto escaped = sum_own_patches(2 * na, [&](std::size_t j, double* out) {
      for (std::size_t l = 2 * j; l < 2 * j + 2; ++l) {
        const std::size_t slot = 2 * m_first + l;
        const std::uint32_t k_rays = m_ff.rays_at(slot);
        const double w = k_rays ? m_area[j] / k_rays : 0.0;
        const double sky = m_ff.sky_at(slot), lost = m_ff.lost_at(slot);
        for (std::size_t a = 0; a < na; ++a) {
          const std::uint32_t k = m_active[a];
          const std::size_t i = l * m_nb + k;
          const double omega = m_w[k];
          const double d = omega == 1.0 ? m_db[i] : omega * m_db[i] + (omega - 1) * double(m_d[k][l]);
          if (steps) {
            if (!m_d[k].empty()) m_d[k][l] = float(d);
            m_db[i] -= d;
          }
          m_exitance[i] += d;
          const double f = w * d;
          m_flux[slot * na + a] = f;
          out[a] += sky * f;
          out[na + a] += lost * f;
        }
      }
    });
    for (std::size_t a = 0; a < na; ++a) {
      m_sol.energy.reflected[m_active[a]] += escaped[a];
      m_sol.energy.lost[m_active[a]] += escaped[na + a];
    }
    share(std::span<double>(m_flux.data(), 2 * m_part.patch_count() * na), na);
    gather();
  }

  // The flux the iteration did not follow, W per band: for a band that stopped, what its last order would
  // have sent out; for one still active (the iteration ran out of orders), what the current order sends.
  std::vector<double> unconverged() {
    std::vector<double> u = m_unconverged;
    if (!m_active.empty()) {
      const std::vector<double> leaves = leaving();
      for (const std::uint32_t k : m_active) u[k] = leaves[k];
    }
    return u;
  }

  // The solution's exitance and irradiance, per side (2 * patch + side bit), of every rank's patches. The
  // iteration's arrays are released first, so that the peak stays the iteration's.
  void finish() {
    // A band still active (the orders ran out) keeps its last residual too, so that its exitance is what its
    // irradiance scatters.
    if (!m_active.empty())
      for_own_patches(nullptr, 0, [&](std::size_t j, double*) {
        for (std::size_t l = 2 * j; l < 2 * j + 2; ++l)
          for (const std::uint32_t k : m_active) m_exitance[l * m_nb + k] += m_db[l * m_nb + k];
      });
    for (std::vector<double>* v : {&m_db, &m_flux}) std::vector<double>().swap(*v);
    for (std::vector<float>& d : m_d) std::vector<float>().swap(d);
    m_sol.exitance = to_sides(std::move(m_exitance));
    m_sol.irradiance = to_sides(std::move(m_irradiance));
  }

  std::vector<double>& residual() { return m_residual; }
  // The largest spectral radius a band's Chebyshev steps used (0: none took them).
  double chebyshev_rho() const {
    double rho = 0;
    for (const ChebyshevSteps& c : m_steps) rho = std::max(rho, c.rho());
    return rho;
  }
  // Bytes this rank received from the others.
  std::uint64_t received_bytes() const { return m_received; }

 private:
  // The flux the current order's exitance sends out of its sides (the returns stay), W per band.
  std::vector<double> leaving() {
    return sum_own_patches(m_nb, [&](std::size_t j, double* out) {
      for (std::size_t l = 2 * j; l < 2 * j + 2; ++l) {
        const double a = m_area[j] / (m_re.empty() ? 1.0 : m_re[l]);
        for (std::size_t k = 0; k < m_nb; ++k) out[k] += a * m_db[l * m_nb + k];
      }
    });
  }

  // After a step with Chebyshev weights: patch j's residual, scattered from the step's transport, plus what
  // the step left of the residual before it (before: r - d, kept by propagate), for the active bands.
  void add_left(std::size_t j, const double* before) {
    for (const std::uint32_t k : m_active)
      for (std::size_t side = 0; side < 2; ++side) m_db[(2 * j + side) * m_nb + k] += before[side * m_nb + k];
  }

  std::uint32_t side_of(std::size_t local_slot) const { return m_ff.side_at(std::uint32_t(2 * m_first + local_slot)); }

  // Every slot of all patches (2 * patches * width values), this rank's filled, on every rank.
  void share(std::span<double> all, std::size_t width) {
    if (!m_part.distributed()) return;
    ranks().share_blocks(all, m_part.blocks(), 2 * width);
    m_received += (m_part.patch_count() - m_n) * 2 * width * sizeof(double);
  }

  // This rank's per-slot values as the solution's per-side array of all patches.
  std::vector<double> to_sides(std::vector<double> own) {
    if (m_part.distributed()) {
      std::vector<double> all(2 * m_part.patch_count() * m_nb, 0.0);
      std::copy(own.begin(), own.end(), all.begin() + std::ptrdiff_t(2 * m_first * m_nb));
      own = std::move(all);
      share(own, m_nb);
    }
    std::vector<double> sides(own.size());
    parallel_for_chunks(own.size() / m_nb, 4096, [&](std::size_t b, std::size_t e, std::size_t) {
      for (std::size_t slot = b; slot < e; ++slot)
        std::copy_n(&own[slot * m_nb], m_nb, &sides[std::size_t(m_ff.side_at(std::uint32_t(slot))) * m_nb]);
    });
    return sides;
  }

  // fn(j, partial) for this rank's patches (j counted from its first), in parallel over chunks of the
  // spatial order; partial is the chunk's `width` sums (none when partials is null).
  template <typename Fn>
  void for_own_patches(std::vector<double>* partials, std::size_t width, Fn&& fn) {
    const std::size_t first = m_part.first_chunk(), chunk = m_part.blocks().chunk();
    parallel_for_chunks(m_part.last_chunk() - first, 8, [&](std::size_t b, std::size_t e, std::size_t) {
      for (std::size_t c = first + b; c < first + e; ++c) {
        double* partial = partials ? &(*partials)[c * width] : nullptr;
        const std::size_t end = std::min(m_part.patch_count(), (c + 1) * chunk);
        for (std::size_t at = c * chunk; at < end; ++at) fn(at - m_first, partial);
      }
    });
  }
  // The sums of fn's `width` partials over this rank's patches, each chunk's added in chunk order over all
  // ranks: the same doubles on every rank, for any number of ranks and threads.
  template <typename Fn>
  std::vector<double> sum_own_patches(std::size_t width, Fn&& fn) {
    std::vector<double> partials(m_part.blocks().chunks() * width, 0.0);
    for_own_patches(&partials, width, fn);
    return ranks().ordered_sum(partials, m_part.blocks(), width);
  }

  // The exitance of patch j (counted from this rank's first) from the irradiance dh an order brings to its two
  // sides (its front's bands, then its back's), with what its sides emit again.
  void scatter(std::size_t j, const double* dh) {
    m_optics.scatter_sides(m_part.patch_at(m_first + j), dh, &m_db[2 * j * m_nb]);
    if (m_re.empty()) return;
    for (std::size_t l = 2 * j; l < 2 * j + 2; ++l)
      for (std::size_t k = 0; k < m_nb; ++k) m_db[l * m_nb + k] *= m_re[l];
  }

  // Every receiving side of this rank sums the flux of the rays that reached it (the order's irradiance,
  // added to the solution's), and its patch scatters it at once: the order's irradiance is never stored
  // whole, and the exitance it makes replaces the last order's, which the flux already carries. The bands
  // that stopped receive nothing, so their exitance from this order is zero.
  void gather() {
    switch (m_active.size()) {
      case 1: return gather<1>();
      case 2: return gather<2>();
      case 3: return gather<3>();
      case 4: return gather<4>();
      default: return gather<0>();
    }
  }

  // NA: the active bands, or 0 for any number.
  template <std::size_t NA>
  void gather() {
    const std::size_t first = m_part.first_chunk(), chunk = m_part.blocks().chunk(), na = m_active.size();
    const bool steps = m_stepping;
    parallel_for_chunks(m_part.last_chunk() - first, 8, [&](std::size_t b, std::size_t e, std::size_t) {
      std::vector<double> dh(2 * m_nb, 0.0), acc(na), before(steps ? 2 * m_nb : 0);
      const std::size_t lo = std::max(m_first, (first + b) * chunk) - m_first;
      const std::size_t hi = std::min(m_part.patch_count(), (first + e) * chunk) - m_first;
      for (std::size_t j = lo; j < hi; ++j) {
        const double inv_a = 1.0 / m_area[j];
        for (std::size_t side = 0; side < 2; ++side) {
          const std::size_t l = 2 * j + side;
          sum_sources<NA>(2 * m_first + l, acc.data());
          for (std::size_t a = 0; a < na; ++a) {
            const std::size_t k = m_active[a];
            dh[side * m_nb + k] = acc[a] * inv_a;
            m_irradiance[l * m_nb + k] += dh[side * m_nb + k];
          }
        }
        if (steps) std::copy_n(&m_db[2 * j * m_nb], 2 * m_nb, before.data());
        scatter(j, dh.data());
        if (steps) add_left(j, before.data());
      }
    });
  }

  // The flux of the sources of the receiver at `slot`, per active band, into out. With NA fixed the sums
  // stay in registers (a sum held in memory adds a store-to-load wait to every entry of the lists); either
  // way the same additions in the same order.
  template <std::size_t NA>
  void sum_sources(std::size_t slot, double* out) const {
    if constexpr (NA > 0) {
      std::array<double, NA> sum{};
      m_ff.for_each_source(slot, [&](std::uint32_t src) {
        const double* f = &m_flux[std::size_t(src) * NA];
        for (std::size_t a = 0; a < NA; ++a) sum[a] += f[a];
      });
      std::copy(sum.begin(), sum.end(), out);
    } else {
      const std::size_t na = m_active.size();
      std::fill_n(out, na, 0.0);
      m_ff.for_each_source(slot, [&](std::uint32_t src) {
        const double* f = &m_flux[std::size_t(src) * na];
        for (std::size_t a = 0; a < na; ++a) out[a] += f[a];
      });
    }
  }

  const FormFactors& m_ff;
  const PatchOptics& m_optics;
  const PatchPartition& m_part;
  RadiativeSolution& m_sol;
  std::size_t m_first, m_n, m_nb;  // this rank's first position and patches; bands
  bool m_accelerate;
  std::vector<ChebyshevSteps> m_steps = std::vector<ChebyshevSteps>(m_nb);
  std::vector<double> m_w = std::vector<double>(m_nb, 1.0);  // per band, the current step's weight
  // Per band, once it takes Chebyshev steps, per own slot: its last step (a band that stays plain holds none).
  std::vector<std::vector<float>> m_d = std::vector<std::vector<float>>(m_nb);
  bool m_stepping = false;  // whether any band takes steps: then every band's residual is kept apart from its step
  std::vector<double> m_area;      // of this rank's patches
  std::vector<double> m_re;        // per own slot, 1 / (1 - returned fraction), or empty
  // Per own slot and band: the solution's irradiance and exitance, and the current order's exitance.
  std::vector<double> m_irradiance, m_db, m_exitance;
  std::vector<double> m_flux;            // per slot of all patches and active band
  std::vector<std::uint32_t> m_active;   // the bands still iterating, ascending
  std::vector<double> m_unconverged = std::vector<double>(m_nb, 0.0);  // of the bands that stopped
  std::vector<double> m_residual = std::vector<double>(m_nb, 1.0);
  std::uint64_t m_received = 0;
};

}  // namespace

std::span<const Option<RadiosityOptions>> radiosity_options() {
  using O = RadiosityOptions;
  static const Option<O> rows[] = {
      {{"rays_per_side", OptionKind::integer, 1, max_rays_per_side, "rays",
        "form-factor rays from each patch side (rounded up to a full stratification grid)"},
       SYLVA_OPTION_FIELD(O, form_factors.rays_per_side)},
      {{"sun_samples", OptionKind::integer, 1, 1 << 20, "rays",
        "shadow rays per patch (element) for its sunlit fraction, stratified, shared by the replicates"},
       SYLVA_OPTION_FIELD(O, sun_samples)},
      {{"tolerance", OptionKind::real, 1e-14, 0.1, "", "relative change of the total exitance that ends the iteration, band by band"},
       SYLVA_OPTION_FIELD(O, tolerance)},
      {{"max_iterations", OptionKind::integer, 1, 1e7, "orders", "orders of scattering at most"},
       SYLVA_OPTION_FIELD(O, max_iterations)},
      {{"accelerate", OptionKind::boolean, 0, 1, "",
        "Chebyshev steps once the plain orders have shown the series' spectral radius (docs/physics.md, \"Chebyshev "
        "steps\"): the same solution in about half the orders; `false` sums the plain series order by order"},
       SYLVA_OPTION_FIELD(O, accelerate)},
  };
  return rows;
}

void RadiosityOptions::validate() const { check_options(*this, radiosity_options(), "radiosity"); }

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
    m_ff.reset();  // not held beside the new ones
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
  RadiativeSolution sol =
      radiosity_detail::begin_solution(scene, sun, [&](std::size_t s) { return ff.sky_fraction(std::uint32_t(s)); }, h0);
  sol.solver = name();
  RadiosityReport& rep = sol.radiosity.emplace();
  rep.rays_per_side = ff.rays_per_side();
  rep.form_factor_rays = ff.total_rays();
  rep.buried_rays = ff.buried_rays();
  rep.sun_rays = sun.rays;
  rep.form_factor_bytes = ff.memory_bytes();
  rep.seconds_form_factors = m_seconds_ff;
  rep.seconds_inversion = ff.seconds_inversion();
  rep.seconds_sun = m_cache->seconds_sun();
  rep.exchanged_bytes_form_factors = ff.exchanged_bytes();

  HitListIteration orders(ff, optics, scene.geometry(), part, sol, std::move(h0), m_options.accelerate);
  // first_exitance stays the first emission (the BRF sensor's single scattering at a point); what the
  // returns add to it is counted with the multiple scattering.
  Progress progress("radiosity", 0, "orders");
  for (int it = 1; it <= m_options.max_iterations; ++it) {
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
  // Each band's last order, scattered and not propagated (or, without convergence, the current one), is
  // what the iteration did not follow further.
  sol.energy.unconverged = orders.unconverged();
  rep.residual = orders.residual();
  rep.chebyshev_rho = orders.chebyshev_rho();
  orders.finish();
  rep.ranks = part.parts();
  rep.exchanged_bytes_iteration = orders.received_bytes();
  if (!m_options.keep_form_factors) release_form_factors();
  radiosity_detail::end_solution(scene, optics, sun, sol);
  rep.seconds_iteration = seconds_since(t0);
  return sol;
}

void RadiositySolver::release_form_factors() {
  m_ff.reset();
  m_ff_parts = 0;
}

void RadiositySolver::add_direct_terms(const RadiativeScene& scene, RadiativeSolution& solution) {
  radiosity_detail::add_direct_terms(scene, PatchOptics(scene), m_cache->direct_sun(scene, m_options), solution);
}

}  // namespace sylva
