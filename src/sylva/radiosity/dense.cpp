#include <sylva/radiosity/dense.hpp>

#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <limits>

#include <fmt/format.h>

#include <sylva/core/cancel.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/radiosity/patch_terms.hpp>

namespace sylva {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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

DenseRadiositySolver::DenseRadiositySolver(const Scene& scene, const RayCaster& caster, RadiosityOptions options,
                                           DenseIteration iteration)
    : m_scene(scene), m_caster(caster), m_options(options), m_iteration(iteration) {
  if (!(options.tolerance > 0 && options.tolerance < 1))
    throw InputError(fmt::format("radiosity tolerance {} is outside (0, 1)", options.tolerance));
  if (options.max_iterations < 1)
    throw InputError(fmt::format("max iterations {} is not positive", options.max_iterations));
  check_dense_memory(scene.patch_count(), options.form_factors.rays_per_side);
}

DenseRadiositySolver::~DenseRadiositySolver() = default;

void DenseRadiositySolver::Unmap::operator()(float* p) const {
  if (p) munmap(p, bytes);
}

void DenseRadiositySolver::build_matrix(const std::vector<std::uint8_t>& emits) {
  const std::size_t n = m_scene.patch_count(), sides = 2 * n;
  const auto t0 = Clock::now();
  m_matrix.reset();
  Progress cast("form factors", std::uint64_t(sides) * m_options.form_factors.rays_per_side, "rays");
  const FormFactors ff = FormFactors::build(m_scene, m_caster, m_options.form_factors, emits, &cast);
  cast.finish();
  const auto t1 = Clock::now();
  // Rays a caster returns to the side they left (porous crown facets) are emitted again by the hit-list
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
  // Mapped rather than new'd: a failure is a LimitError, not an OOM kill, and huge pages cut the cost of the
  // page faults of the first touch, which on a virtual machine is most of the fill's time.
  const std::size_t bytes = sides * sides * sizeof(float);
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED)
    throw LimitError(fmt::format("dense view-factor matrix of {} patches: mapping {} failed: {}", n,
                                 format_bytes(bytes), std::strerror(errno)));
  madvise(p, bytes, MADV_HUGEPAGE);  // advice only; without it the fill is slower, not wrong
  m_matrix = std::unique_ptr<float[], Unmap>(static_cast<float*>(p), Unmap{bytes});
  m_sides = sides;
  std::vector<double> area(n);
  for (std::size_t i = 0; i < n; ++i) area[i] = m_scene.patch(PatchId(i)).area;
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
  m_emits = emits;
  m_seconds_fill = seconds_since(t1);
  m_seconds_ff = seconds_since(t0);
}

RadiositySolution DenseRadiositySolver::solve(const OpticalTable& table, const Illumination& light) {
  const BandSet& bands = table.bands();
  light.validate(bands);
  const auto optics = table.resolve(m_scene);
  const std::size_t n = m_scene.patch_count(), nb = bands.size(), sides = 2 * n;
  if (n == 0) throw InputError("the scene has no patches");
  if (nb == 0) throw InputError("no bands to solve");

  std::vector<std::uint8_t> emits(sides, 1);
  for (std::size_t i = 0; i < n; ++i)
    if (optics[m_scene.patch(PatchId(i)).component]->one_sided) emits[2 * i + 1] = 0;
  if (!m_matrix || emits != m_emits) build_matrix(emits);
  const Vec3 sun = light.sun_direction();
  if (!m_sun || length(*m_sun - sun) > 1e-12) {
    const auto t0 = Clock::now();
    Progress progress("sunlit fractions", std::uint64_t(n) * m_options.sun_samples, "rays");
    m_direct =
        compute_direct_sun(m_scene, m_caster, sun, m_options.sun_samples, m_options.form_factors.seed, &progress);
    m_sun = sun;
    m_seconds_sun = seconds_since(t0);
  }
  const radiosity_detail::PatchOptics so = radiosity_detail::patch_optics(m_scene, optics, nb);

  RadiositySolution sol;
  sol.bands = bands;
  sol.patch_count = n;
  sol.direct = m_direct;
  sol.form_factor_rays = m_ff_rays;
  sol.sun_rays = m_direct.rays;
  sol.seconds_form_factors = m_seconds_ff;
  sol.seconds_sun = m_seconds_sun;
  sol.form_factor_bytes = matrix_bytes();
  const auto t0 = Clock::now();

  std::vector<double> area(n);
  for (std::size_t i = 0; i < n; ++i) area[i] = m_scene.patch(PatchId(i)).area;

  // Sources, as the hit-list solver takes them: the direct sun on each side and the sky it sees.
  std::vector<double> h0;
  radiosity_detail::source_irradiance(n, nb, m_direct, light, [&](std::size_t s) { return m_sky_share[s]; },
                                      sol.direct_irradiance, h0);
  EnergyBudget& e = sol.energy;
  e.components.assign(m_scene.components().begin(), m_scene.components().end());
  e.nominal_incident.resize(nb);
  e.incident.assign(nb, 0.0);
  for (std::size_t k = 0; k < nb; ++k) e.nominal_incident[k] = light.horizontal(k) * m_scene.tile().area();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < nb; ++k) e.incident[k] += area[i] * (h0[(2 * i) * nb + k] + h0[(2 * i + 1) * nb + k]);

  auto scatter_patch = [&](std::size_t i, const double* h, double* b) { radiosity_detail::scatter_patch(so, nb, i, h, b); };
  sol.exitance_direct1.assign(sides * nb, 0.0);
  for (std::size_t i = 0; i < n; ++i) scatter_patch(i, sol.direct_irradiance.data(), sol.exitance_direct1.data());

  const float* g = m_matrix.get();
  // bt: the exitances by band, [band][side], the vector every row is dotted with.
  std::vector<double> b(sides * nb, 0.0), b_prev(sides * nb, 0.0), bt(nb * sides, 0.0), h(h0);
  // h of patch i's two sides: h0 + G b over their two rows.
  auto gather_patch = [&](std::size_t i) {
    const float* front = g + (2 * i) * sides;
    for (std::size_t k = 0; k < nb; ++k) {
      double sf = 0, sb = 0;
      dot2(front, front + sides, &bt[k * sides], sides, sf, sb);
      h[(2 * i) * nb + k] = h0[(2 * i) * nb + k] + sf;
      h[(2 * i + 1) * nb + k] = h0[(2 * i + 1) * nb + k] + sb;
    }
  };
  // One Jacobi step over all sides: h = h0 + G b (b as in bt), then b = S h; b_prev keeps the old b.
  auto jacobi_step = [&]() {
    parallel_for_chunks(n, 32, [&](std::size_t begin, std::size_t end, std::size_t) {
      for (std::size_t i = begin; i < end; ++i) gather_patch(i);
    });
    b_prev.swap(b);
    for (std::size_t i = 0; i < n; ++i) scatter_patch(i, h.data(), b.data());
    for (std::size_t s = 0; s < sides; ++s)
      for (std::size_t k = 0; k < nb; ++k) bt[k * sides + s] = b[s * nb + k];
  };
  std::vector<double> change(nb), total(nb);
  auto sums = [&]() {
    std::fill(change.begin(), change.end(), 0.0);
    std::fill(total.begin(), total.end(), 0.0);
    for (std::size_t s = 0; s < sides; ++s)
      for (std::size_t k = 0; k < nb; ++k) {
        change[k] += area[s / 2] * (b[s * nb + k] - b_prev[s * nb + k]);
        total[k] += area[s / 2] * b[s * nb + k];
      }
  };

  sol.residual.assign(nb, 1.0);
  Progress progress("dense radiosity", 0, "sweeps");
  for (int it = 1; it <= m_options.max_iterations; ++it) {
    if (m_iteration == DenseIteration::jacobi) {
      jacobi_step();
    } else {
      // Gauss-Seidel: each patch from the newest exitances; bt is updated as the sweep goes.
      b_prev = b;
      for (std::size_t i = 0; i < n; ++i) {
        if ((i & 1023) == 0) throw_if_cancelled("dense radiosity");
        gather_patch(i);
        scatter_patch(i, h.data(), b.data());
        for (std::size_t s = 2 * i; s < 2 * i + 2; ++s)
          for (std::size_t k = 0; k < nb; ++k) bt[k * sides + s] = b[s * nb + k];
      }
    }
    sums();
    bool done = true;
    for (std::size_t k = 0; k < nb; ++k) {
      sol.residual[k] = total[k] > 0 ? change[k] / total[k] : 0.0;
      done = done && sol.residual[k] < m_options.tolerance;
    }
    sol.iterations = it;
    progress.add(1);
    if (done) {
      sol.converged = true;
      break;
    }
  }
  // Gauss-Seidel's h was gathered from exitances of two sweeps: one Jacobi step makes h = h0 + G b_prev and
  // b = S h hold exactly, as they do after every Jacobi step.
  if (m_iteration == DenseIteration::gauss_seidel) {
    jacobi_step();
    sums();
    ++sol.iterations;
  }
  progress.finish();

  // b_prev is what was propagated (to the sides, the sky and the bottom); b - b_prev was emitted in the last
  // step and not followed further.
  e.reflected.assign(nb, 0.0);
  e.lost.assign(nb, 0.0);
  for (std::size_t s = 0; s < sides; ++s)
    for (std::size_t k = 0; k < nb; ++k) {
      const double flux = area[s / 2] * b_prev[s * nb + k];
      e.reflected[k] += m_sky_share[s] * flux;
      e.lost[k] += m_lost_share[s] * flux;
    }
  e.unconverged = change;
  e.absorbed.assign(m_scene.components().size(), std::vector<double>(nb, 0.0));
  for (std::size_t i = 0; i < n; ++i) {
    auto& a = e.absorbed[m_scene.patch(PatchId(i)).component];
    for (std::size_t k = 0; k < nb; ++k) {
      const std::size_t p = i * nb + k;
      a[k] += area[i] *
              ((1 - so.rf[p] - so.tf[p]) * h[(2 * i) * nb + k] + (1 - so.rb[p] - so.tb[p]) * h[(2 * i + 1) * nb + k]);
    }
  }
  sol.irradiance = std::move(h);
  sol.exitance = std::move(b);
  sol.seconds_iteration = seconds_since(t0);
  return sol;
}

}  // namespace sylva
