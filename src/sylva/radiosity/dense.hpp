#pragma once
// Dense-matrix radiosity: the classical formulation, with the full view-factor matrix over patch sides held
// in memory, kept beside the hit-list solver (radiosity/solver.hpp) as a reference and to measure what the
// hit lists save (docs/performance.md, "Dense-matrix radiosity side by side").
//
// Sides, not patches: a side is index 2*patch + side (0 = front, the side the normal points to; 1 = back).
// A leaf transmits, and its two sides see different hemispheres, so the matrix is 2N x 2N for N patches;
// an N x N matrix holds only for opaque one-sided patches.
//
// The matrix is filled from the same Monte Carlo hit lists as the hit-list solver (radiosity/form_factors.hpp:
// same rays per side, same seed, so the same rays), one float per pair of sides:
//   G[j][i] = n(i -> j) A_i / (K_i A_j),
// n(i -> j) the rays of side i that reached side j, K_i the rays side i cast, A the patch areas (m^2). By
// reciprocity (A_i F_ij = A_j F_ji) G[j][i] is the view factor F(j -> i) as the rays estimate it. The
// irradiance on side j (W/m^2, per band) is then, as in the hit-list solver,
//   H_j = E_dir,j + E_sky V_j + sum_i G[j][i] B_i,
// with E_dir, V_j (sky view) and the optics exactly as the hit-list solver takes them (radiosity/setup.hpp),
// and
//   B_front = rho_front H_front + tau_back H_back,   B_back = rho_back H_back + tau_front H_front.
// Both solvers therefore solve the same discrete system; the only difference in the numbers is the float
// rounding of G (relative 2^-24 per entry), so the solutions agree per side and band to about 1e-7 relative
// (the unit test allows 1e-6). With Jacobi iteration the orders, and the iteration count, are the same too.
//
// Iteration (all bands together; vectors in double, the matrix in float):
//   - jacobi: B <- S (H0 + G B) over all sides at once, rows in parallel: the same order-by-order sum as the
//     hit-list solver;
//   - gauss_seidel: patch by patch in index order, each patch's two sides from the newest exitances (Cohen &
//     Greenberg 1985's choice; serial by nature, fewer sweeps), then one Jacobi step so that the reported H
//     and B are consistent with each other.
// Both stop with the hit-list solver's rule: the area-weighted change of total exitance over a sweep,
// relative to the total, is below the tolerance in every band. Jacobi, like the hit-list solver, stops each
// band as it gets there; Gauss-Seidel sweeps all bands until the last one does. The energy budget closes to float round-off
// of G (about 1e-7 of the incident flux): absorbed + reflected + lost + unconverged = incident.
//
// Not modelled: rays that the caster returns to the side they left (porous crown facets, crowns/): solve()
// throws InputError for such a scene.
//
// Memory: 16 N^2 bytes for the matrix (1.6e9 bytes at 10,000 patches, 6.4e9 at 20,000); solve()
// refuses, with LimitError and the estimate, a scene whose matrix does not fit the memory limit
// (core/resources.hpp) before anything is cast or allocated.

#include <cstdint>
#include <memory>
#include <vector>

#include <sylva/radiosity/solver.hpp>

namespace sylva {

enum class DenseIteration { jacobi, gauss_seidel };

// Bytes the dense solver asks for a scene of `patches` patches: the 2N x 2N float matrix plus, while it is
// filled, the hit lists it is filled from (an upper bound of 2 x 4 bytes per ray, K rays per side).
std::uint64_t dense_matrix_bytes(std::size_t patches);
std::uint64_t dense_memory_estimate(std::size_t patches, int rays_per_side);
// Throws LimitError ("dense view-factor matrix of N patches (2N x 2N sides, float) needs about ...") if the
// estimate exceeds memory_limit(). Allocates nothing.
void check_dense_memory(std::size_t patches, int rays_per_side);

// Holds what depends on geometry only (the matrix, the sides' sky and bottom ray counts, sunlit fractions
// for a sun), so that several bands, optical properties or sun positions reuse it.
class DenseRadiositySolver final : public Solver {
 public:
  // Throws InputError for the options (as RadiositySolver).
  explicit DenseRadiositySolver(RadiosityOptions options, DenseIteration iteration = DenseIteration::jacobi);
  ~DenseRadiositySolver() override;

  const char* name() const override { return "dense radiosity"; }
  // As RadiositySolver::solve; LimitError, before anything is cast, if the matrix would not fit. In the
  // report, seconds_form_factors is the ray casting plus the matrix fill, form_factor_bytes the matrix's
  // bytes, iterations the sweeps (Gauss-Seidel: including the final Jacobi step).
  RadiativeSolution solve(const RadiativeScene& scene, std::span<const ViewDirection> views = {}) override;

  std::size_t side_count() const { return m_sides; }
  // G[to][from] as stored (float), see above; 0 before the first solve.
  float entry(std::uint32_t to, std::uint32_t from) const {
    return m_matrix ? m_matrix[std::size_t(to) * m_sides + from] : 0.f;
  }
  std::uint64_t matrix_bytes() const { return m_matrix ? std::uint64_t(m_sides) * m_sides * sizeof(float) : 0; }
  // Seconds of the matrix fill alone (included in seconds_form_factors), 0 before the first solve.
  double seconds_fill() const { return m_seconds_fill; }
  const RadiosityOptions& options() const { return m_options; }

 private:
  void build_matrix(const RadiativeScene& scene, const std::vector<std::uint8_t>& emits);

  RadiosityOptions m_options;
  DenseIteration m_iteration;
  std::unique_ptr<radiosity_detail::GeometryCache> m_cache;
  std::size_t m_sides = 0;
  // Anonymous memory mapped for the matrix (transparent huge pages asked for), unmapped by the deleter.
  struct Unmap {
    std::size_t bytes;
    void operator()(float* p) const;
  };
  std::unique_ptr<float[], Unmap> m_matrix;       // row-major, [to][from]
  std::vector<double> m_sky_share, m_lost_share;  // per side: rays to the sky, to the bottom, over rays cast
  std::uint64_t m_ff_rays = 0, m_buried_rays = 0;
  int m_rays_per_side = 0;
  double m_seconds_ff = 0, m_seconds_fill = 0;
};

}  // namespace sylva
