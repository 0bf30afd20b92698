#pragma once
// Independent replicates of a stochastic solution (radiosity's form factors and sunlit fractions drawn
// from other streams) and their combination: the mean solution and a BRF whose standard error is the
// spread of the replicates' BRFs, so that it covers the solution's own noise as well as the sensor's.

#include <cstdint>
#include <vector>

#include <sylva/radiative/solution.hpp>

namespace sylva {

// The seed of replicate r: the given one for r = 0 (one replicate is the run without replicates).
std::uint64_t replicate_seed(std::uint64_t seed, int replicate);

// The mean of solutions of the same scene: every per-side field, the sunlit fractions and the energy
// budget averaged (a budget that closes for each closes for the mean); the first's report and name.
RadiativeSolution mean_solution(const std::vector<RadiativeSolution>& replicates);

// Per view and band: the mean BRF and parts, and the standard error of the mean over the replicates
// (n >= 2; one replicate is returned as it is, its error the sensor's alone).
std::vector<BrfView> combine_brf(const std::vector<std::vector<BrfView>>& replicates);

}  // namespace sylva
