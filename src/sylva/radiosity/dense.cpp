#include <sylva/radiosity/dense.hpp>

#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include <sylva/core/cancel.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/radiosity/setup.hpp>

namespace sylva {
namespace {

using radiosity_detail::Clock;
using radiosity_detail::seconds_since;

std::uint64_t saturate(double bytes) {
  return bytes >= double(std::numeric_limits<std::uint64_t>::max()) ? std::numeric_limits<std::uint64_t>::max()
                                                                    : std::uint64_t(bytes);
}

// Two rows against one vector, s0 = g0 . x and s1 = g1 . x, reading x once for both (a patch's two sides):
// the matrix streams from memory, x stays in cache. Four partial sums per row, in a fixed order, so the
// result does not depend on threads.
void dot2(const float* g0, const float* g1, const double* x, std::size_t n, double& s0, double& s1) {
  double a0 = 0, a1 = 0, a2 = 0, a3 = 0, b0 = 0, b1 = 0, b2 = 0, b3 = 0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const double x0 = x[i], x1 = x[i + 1], x2 = x[i + 2], x3 = x[i + 3];
    a0 += double(g0[i]) * x0;
    a1 += double(g0[i + 1]) * x1;
    a2 += double(g0[i + 2]) * x2;
    a3 += double(g0[i + 3]) * x3;
    b0 += double(g1[i]) * x0;
    b1 += double(g1[i + 1]) * x1;
    b2 += double(g1[i + 2]) * x2;
    b3 += double(g1[i + 3]) * x3;
  }
  for (; i < n; ++i) {
    a0 += double(g0[i]) * x[i];
    b0 += double(g1[i]) * x[i];
  }
  s0 = (a0 + a1) + (a2 + a3);
  s1 = (b0 + b1) + (b2 + b3);
}

}  // namespace

std::uint64_t dense_matrix_bytes(std::size_t patches) {
  const double sides = 2.0 * double(patches);
  return saturate(sides * sides * sizeof(float));
}

std::uint64_t dense_memory_estimate(std::size_t patches, int rays_per_side) {
  const double lists = 2.0 * 2.0 * double(patches) * std::max(1, rays_per_side) * sizeof(std::uint32_t);
  return saturate(double(dense_matrix_bytes(patches)) + lists);
}

void check_dense_memory(std::size_t patches, int rays_per_side) {
  check_memory(
      dense_memory_estimate(patches, rays_per_side),
      fmt::format("dense view-factor matrix of {} patches ({} x {} sides, float)", patches, 2 * patches, 2 * patches));
}

DenseRadiositySolver::DenseRadiositySolver(RadiosityOptions options, DenseIteration iteration)
    : m_options(options), m_iteration(iteration), m_cache(std::make_unique<radiosity_detail::GeometryCache>()) {
  m_options.validate();
}

DenseRadiositySolver::~DenseRadiositySolver() = default;

void DenseRadiositySolver::Unmap::operator()(float* p) const {
  if (p) munmap(p, bytes);
}

namespace {

// A mapped, zeroed float matrix of `bytes`: a failure is a LimitError, not an OOM kill, and huge pages cut
// the cost of the page faults of the first touch, which on a virtual machine is most of the fill's time.
float* map_matrix(std::size_t bytes, std::size_t patches) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED)
    throw LimitError(fmt::format("dense view-factor matrix of {} patches: mapping {} failed: {}", patches,
                                 format_bytes(bytes), std::strerror(errno)));
  madvise(p, bytes, MADV_HUGEPAGE);  // advice only; without it the fill is slower, not wrong
  return static_cast<float*>(p);
}

}  // namespace

void DenseRadiositySolver::build_matrix(const RadiativeScene& scene, const std::vector<std::uint8_t>& emits) {
  const std::size_t n = scene.geometry().patch_count(), sides = 2 * n;
  const auto t0 = Clock::now();
  m_matrix.reset();
  Progress cast("form factors", std::uint64_t(sides) * m_options.form_factors.rays_per_side, "rays");
  const FormFactors ff = FormFactors::build(scene, m_options.form_factors, emits, &cast);
  cast.finish();
  const auto t1 = Clock::now();
  // Rays the caster returns to the side they left (porous crown facets) are emitted again by the hit-list
  // solver; the matrix has no term for them yet, so such scenes are refused rather than solved wrongly.
  for (std::size_t s = 0; s < sides; ++s)
    if (ff.returned_hits(std::uint32_t(s)) > 0)
      throw InputError(
          fmt::format("dense radiosity: side {} (patch {}) has {} of {} rays returned to it (a porous "
                      "crown facet); the dense solver does not model them, use the hit-list solver",
                      s, s / 2, ff.returned_hits(std::uint32_t(s)), ff.rays(std::uint32_t(s))));

  // Checked again here, now that the hit lists are held: the matrix alone must still fit.
  check_memory(dense_matrix_bytes(n),
               fmt::format("dense view-factor matrix of {} patches ({} x {} sides, float)", n, sides, sides));
  const std::size_t bytes = sides * sides * sizeof(float);
  m_matrix = std::unique_ptr<float[], Unmap>(map_matrix(bytes, n), Unmap{bytes});
  m_sides = sides;
  const std::vector<double> area = radiosity_detail::patch_areas(scene.geometry());
  // Row j of G from side j's incoming list; its sources are sorted, so each run of one source is one entry,
  // computed in double and rounded once. Every row is written, zeros included, though the mapping starts
  // zeroed: pages never touched would all map the kernel's one zero page and make the matrix sparse in disguise.
  float* g = m_matrix.get();
  parallel_for_chunks(sides, 64, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t j = begin; j < end; ++j) {
      float* row = g + j * sides;
      std::fill(row, row + sides, 0.f);
      const auto in = ff.incoming(std::uint32_t(j));
      const double inv_a = 1.0 / area[j / 2];
      for (std::size_t r = 0; r < in.size();) {
        const std::uint32_t src = in[r];
        std::size_t e = r + 1;
        while (e < in.size() && in[e] == src) ++e;
        row[src] = float(double(e - r) * area[src / 2] / ff.rays(src) * inv_a);
        r = e;
      }
    }
  });
  m_sky_share.assign(sides, 0.0);
  m_lost_share.assign(sides, 0.0);
  for (std::size_t s = 0; s < sides; ++s) {
    const std::uint32_t k = ff.rays(std::uint32_t(s));
    if (!k) continue;
    m_sky_share[s] = double(ff.sky_hits(std::uint32_t(s))) / k;
    m_lost_share[s] = double(ff.lost_hits(std::uint32_t(s))) / k;
  }
  m_ff_rays = ff.total_rays();
  m_buried_rays = ff.buried_rays();
  m_rays_per_side = ff.rays_per_side();
  m_seconds_fill = seconds_since(t1);
  m_seconds_ff = seconds_since(t0);
}

namespace {

// The dense iteration over one matrix: b the exitances per side and band, bt the same by band ([band][side],
// the vector every row is dotted with), h = h0 + G b.
class DenseIterationState {
 public:
  DenseIterationState(const float* g, std::size_t sides, const PatchOptics& optics, const std::vector<double>& area,
                      std::vector<double> h0)
      : m_g(g), m_sides(sides), m_n(sides / 2), m_nb(optics.bands), m_optics(optics), m_area(area), m_h0(std::move(h0)),
        m_b(sides * m_nb, 0.0), m_b_prev(sides * m_nb, 0.0), m_bt(m_nb * sides, 0.0), m_h(m_h0), m_change(m_nb),
        m_total(m_nb), m_stopped(m_nb, 0) {}

  // One Jacobi step over all sides: h = h0 + G b (b as in bt), then b = S h; b_prev keeps the old b. A band
  // that stopped keeps its h, b and b_prev, as the hit-list iteration stops it.
  void jacobi_step() {
    parallel_for_chunks(m_n, 32, [&](std::size_t begin, std::size_t end, std::size_t) {
      for (std::size_t i = begin; i < end; ++i) gather_patch(i);
    });
    m_b_prev.swap(m_b);
    for (std::size_t k = 0; k < m_nb; ++k)
      if (m_stopped[k])
        for (std::size_t s = 0; s < m_sides; ++s) std::swap(m_b[s * m_nb + k], m_b_prev[s * m_nb + k]);
    for (std::size_t i = 0; i < m_n; ++i) m_optics.scatter(i, m_h.data(), m_b.data());
    for (std::size_t s = 0; s < m_sides; ++s)
      for (std::size_t k = 0; k < m_nb; ++k) m_bt[k * m_sides + s] = m_b[s * m_nb + k];
  }

  // Gauss-Seidel: each patch from the newest exitances; bt is updated as the sweep goes.
  void gauss_seidel_step() {
    m_b_prev = m_b;
    for (std::size_t i = 0; i < m_n; ++i) {
      if ((i & 1023) == 0) throw_if_cancelled("dense radiosity");
      gather_patch(i);
      m_optics.scatter(i, m_h.data(), m_b.data());
      for (std::size_t s = 2 * i; s < 2 * i + 2; ++s)
        for (std::size_t k = 0; k < m_nb; ++k) m_bt[k * m_sides + s] = m_b[s * m_nb + k];
    }
  }

  // The area-weighted change of exitance over the last step and the total, per band still iterating; true
  // when the change relative to the total is below the tolerance in every band. With `stop`, a band below
  // it is not iterated further (Jacobi: the hit-list iteration's rule); Gauss-Seidel sweeps every band to the
  // end, since its h holds exactly only after the final Jacobi step.
  bool converged(double tolerance, std::vector<double>& residual, bool stop) {
    std::vector<double> change(m_nb, 0.0), total(m_nb, 0.0);
    for (std::size_t s = 0; s < m_sides; ++s)
      for (std::size_t k = 0; k < m_nb; ++k) {
        change[k] += m_area[s / 2] * (m_b[s * m_nb + k] - m_b_prev[s * m_nb + k]);
        total[k] += m_area[s / 2] * m_b[s * m_nb + k];
      }
    bool done = true;
    for (std::size_t k = 0; k < m_nb; ++k) {
      if (m_stopped[k]) continue;
      m_change[k] = change[k];
      m_total[k] = total[k];
      residual[k] = m_total[k] > 0 ? m_change[k] / m_total[k] : 0.0;
      if (residual[k] >= tolerance) done = false;
      else if (stop) m_stopped[k] = 1;
    }
    return done;
  }

  // b_prev is what was propagated (to the sides, the sky and the bottom); b - b_prev was emitted in the last
  // step and not followed further.
  void budget(const std::vector<double>& sky_share, const std::vector<double>& lost_share, EnergyBudget& e) const {
    for (std::size_t s = 0; s < m_sides; ++s)
      for (std::size_t k = 0; k < m_nb; ++k) {
        const double flux = m_area[s / 2] * m_b_prev[s * m_nb + k];
        e.reflected[k] += sky_share[s] * flux;
        e.lost[k] += lost_share[s] * flux;
      }
    e.unconverged = m_change;
  }

  std::vector<double>& h() { return m_h; }
  std::vector<double>& b() { return m_b; }

 private:
  // h of patch i's two sides: h0 + G b over their two rows.
  void gather_patch(std::size_t i) {
    const float* front = m_g + (2 * i) * m_sides;
    for (std::size_t k = 0; k < m_nb; ++k) {
      if (m_stopped[k]) continue;
      double sf = 0, sb = 0;
      dot2(front, front + m_sides, &m_bt[k * m_sides], m_sides, sf, sb);
      m_h[(2 * i) * m_nb + k] = m_h0[(2 * i) * m_nb + k] + sf;
      m_h[(2 * i + 1) * m_nb + k] = m_h0[(2 * i + 1) * m_nb + k] + sb;
    }
  }

  const float* m_g;
  std::size_t m_sides, m_n, m_nb;
  const PatchOptics& m_optics;
  const std::vector<double>& m_area;
  std::vector<double> m_h0, m_b, m_b_prev, m_bt, m_h, m_change, m_total;
  std::vector<std::uint8_t> m_stopped;  // per band: below the tolerance, no longer iterated (Jacobi)
};

}  // namespace

RadiativeSolution DenseRadiositySolver::solve(const RadiativeScene& scene, std::span<const ViewDirection>) {
  radiosity_detail::check_solvable(scene);
  const std::size_t n = scene.geometry().patch_count(), nb = scene.bands().size();
  check_dense_memory(n, m_options.form_factors.rays_per_side);
  const std::vector<std::uint8_t> emits = radiosity_detail::emitting_sides(scene);
  if (m_cache->needs_form_factors(scene, emits) || !m_matrix) build_matrix(scene, emits);
  const DirectSun& sun = m_cache->direct_sun(scene, m_options);
  const PatchOptics optics(scene);
  const auto t0 = Clock::now();

  // Sources, as the hit-list solver takes them: the direct sun on each side and the sky it sees.
  std::vector<double> h0;
  RadiativeSolution sol =
      radiosity_detail::begin_solution(scene, sun, [&](std::size_t s) { return m_sky_share[s]; }, h0);
  sol.solver = name();
  RadiosityReport& rep = sol.radiosity.emplace();
  rep.rays_per_side = m_rays_per_side;
  rep.form_factor_rays = m_ff_rays;
  rep.buried_rays = m_buried_rays;
  rep.sun_rays = sun.rays;
  rep.form_factor_bytes = matrix_bytes();
  rep.seconds_form_factors = m_seconds_ff;
  rep.seconds_sun = m_cache->seconds_sun();
  rep.residual.assign(nb, 1.0);

  const std::vector<double> area = radiosity_detail::patch_areas(scene.geometry());
  DenseIterationState state(m_matrix.get(), m_sides, optics, area, std::move(h0));
  Progress progress("dense radiosity", 0, "sweeps");
  for (int it = 1; it <= m_options.max_iterations; ++it) {
    if (m_iteration == DenseIteration::jacobi) state.jacobi_step();
    else state.gauss_seidel_step();
    const bool done = state.converged(m_options.tolerance, rep.residual, m_iteration == DenseIteration::jacobi);
    rep.iterations = it;
    progress.add(1);
    if (done) {
      rep.converged = true;
      break;
    }
  }
  // Gauss-Seidel's h was gathered from exitances of two sweeps: one Jacobi step makes h = h0 + G b_prev and
  // b = S h hold exactly, as they do after every Jacobi step.
  if (m_iteration == DenseIteration::gauss_seidel) {
    state.jacobi_step();
    std::vector<double> last(nb);
    state.converged(m_options.tolerance, last, false);
    ++rep.iterations;
  }
  progress.finish();
  state.budget(m_sky_share, m_lost_share, sol.energy);
  sol.irradiance = std::move(state.h());
  sol.exitance = std::move(state.b());
  radiosity_detail::end_solution(scene, optics, sun, sol);
  rep.seconds_iteration = seconds_since(t0);
  return sol;
}

}  // namespace sylva
