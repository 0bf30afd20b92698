#pragma once
// The interface every solver of a scene's radiation regime implements: hit-list radiosity and dense
// radiosity (radiosity/), photon tracing (photon/). A solver holds its options and what depends on the
// geometry only (form factors, sunlit fractions), reused by the next solve() of a scene that
// shares_geometry() with the last one (a sweep over the sun, the sky or the materials).

#include <span>

#include <sylva/radiative/solution.hpp>
#include <sylva/radiative/view.hpp>

namespace sylva {

class Solver {
 public:
  virtual ~Solver() = default;
  // "radiosity", "dense radiosity", "photon".
  virtual const char* name() const = 0;
  // The solution for the scene's optics and light. `views` are the directions toward which a solver that
  // estimates the BRF as it goes does so (RadiativeSolution::brf_estimates); others ignore them.
  // Throws InputError for invalid options or a scene it cannot solve, LimitError past a memory limit,
  // Cancelled when interrupted.
  virtual RadiativeSolution solve(const RadiativeScene& scene, std::span<const ViewDirection> views = {}) = 0;
  // The independent solutions whose mean the last solve() returned (replicated radiosity), which the BRF
  // sensor follows along its rays for the solution's noise (sensors/brf.hpp); empty for a solver whose
  // solution is one estimate.
  virtual std::span<const RadiativeSolution> replicates() const { return {}; }
};

}  // namespace sylva
