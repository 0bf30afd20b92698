#pragma once
// Independent replicates of a stochastic solution (radiosity's form factors and sunlit fractions drawn
// from other streams, each with its share of the run's rays) and their combination: the mean solution,
// and a BRF whose standard error covers the solution's own noise as well as the sensor's
// (docs/physics.md, "The error bars of the solution").

#include <cstdint>
#include <optional>
#include <vector>

#include <sylva/radiative/solution.hpp>

namespace sylva {

// The seed of replicate r: the given one for r = 0 (one replicate is the run without replicates).
std::uint64_t replicate_seed(std::uint64_t seed, int replicate);

// The mean of solutions of the same scene, added one at a time so that only the running sum and the
// solution being added are held: every per-side field, the sunlit fractions and the energy budget are
// averaged (a budget that closes for each closes for the mean). The radiosity report sums the replicates'
// rays, rays per side and seconds; its iterations and hit-list bytes are the largest replicate's.
class SolutionAverage {
 public:
  // The first solution added becomes the sum, moved or copied; the others are added to it. A per-side field
  // a solution lacks (empty) adds nothing.
  void add(RadiativeSolution&& solution);
  void add(const RadiativeSolution& solution);
  // Adds the direct sun's terms (direct_irradiance and first_exitance) of a solution added without them: one
  // call per solution added, in the order they were added, so that the sums are those add() would make.
  void add_direct_terms(const RadiativeSolution& terms);
  // Adds the exitance of a solution added without it (its field empty), under the same rule: one call per
  // solution, in their order. A caller that keeps each solution's exitance anyway need not hold a sum of
  // them beside it until the end.
  void add_exitance(const std::vector<double>& exitance);
  std::size_t count() const { return m_count; }
  // The mean, taken out of the average (which is empty after it, so that the sum is not copied). Throws
  // InternalError when nothing was added.
  RadiativeSolution take_mean();

 private:
  std::optional<RadiativeSolution> m_sum;
  std::size_t m_count = 0, m_direct_terms = 0, m_exitances = 0;
};

// Puts the solution's noise into BRFs taken from the mean of R >= 2 replicates, each band carrying the
// replicates' multiple scattering along the same rays (BrfBand::replicate_multiple). The solution enters
// the BRF only through the multiple scattering M (the single scattering is the sensor's own shadow rays),
// and along the same rays the replicates differ by the solution's noise alone; its variance, as a share
// phi of M^2, is pooled over the views of each band: phi = sum_v var_r(M_r,v) / R over sum_v M_v^2. The
// standard error becomes sqrt(se_sensor^2 + phi M^2). Views without replicate values are left as they are.
void add_solution_noise(std::vector<BrfView>& brf);

}  // namespace sylva
