#pragma once
// What hit-list radiosity (solver.hpp, replicates.hpp) will hold beside the scene at its peak, estimated
// before it runs from the scene and the options, by the same layout the solver allocates: the run's memory
// estimate (experiment/run/estimate.hpp) and its refusal past the memory cap take it from here.

#include <cstdint>

#include <sylva/radiative/radiative_scene.hpp>
#include <sylva/radiosity/solver.hpp>

namespace sylva {

struct RadiosityMemory {
  std::uint64_t form_factors = 0;  // bytes at the peak: the rays' targets while casting, the coded lists
  std::uint64_t solution = 0;      // bytes at the peak: the per-side arrays, the sunlit fractions
  std::uint64_t form_factor_rays = 0, sun_rays = 0;  // cast in all (every replicate)
  // The coded lists of one replicate's form factors when built (with keep_form_factors, of every replicate):
  // above `form_factors` when the peak comes after they are released (many bands: the solution's arrays).
  std::uint64_t lists = 0;
};

// `replicate`: one replicate's options (its share of the rays); `replicates`: how many are solved one
// after the other; `ranks`: the processes the solve is split over (each holds 1/ranks of the lists).
RadiosityMemory estimate_radiosity_memory(const RadiativeScene& scene, const RadiosityOptions& replicate, int replicates,
                                          int ranks);

}  // namespace sylva
