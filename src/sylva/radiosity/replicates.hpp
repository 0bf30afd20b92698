#pragma once
// Radiosity in independent replicates: R hit-list solvers, each with its own options (its share of the
// rays and streams of its own: Experiment::radiosity_replicate), whose mean is the solution. Each keeps its
// geometry-only work (form factors, sunlit fractions) for the next solve of the same geometry, as one
// RadiositySolver does, so a sweep over optics or sources pays for it once. The replicates' solutions of
// the last solve stay available for the BRF sensor, which follows them along its rays to measure the
// solution's noise (radiative/replicates.hpp, sensors/brf.hpp).

#include <memory>
#include <vector>

#include <sylva/radiosity/solver.hpp>

namespace sylva {

class ReplicatedRadiositySolver final : public Solver {
 public:
  // Throws InputError for fewer than two replicates or invalid options.
  explicit ReplicatedRadiositySolver(const std::vector<RadiosityOptions>& replicates);
  const char* name() const override { return "radiosity"; }
  // The mean of the replicates' solutions (radiative/replicates.hpp, SolutionAverage).
  RadiativeSolution solve(const RadiativeScene& scene, std::span<const ViewDirection> views = {}) override;
  // The replicates' solutions of the last solve (empty before it), without their irradiances (held by the
  // mean): what the sensor reads of them, their exitances.
  std::span<const RadiativeSolution> replicates() const override { return m_last; }

 private:
  std::vector<std::unique_ptr<RadiositySolver>> m_solvers;
  std::vector<RadiativeSolution> m_last;
};

}  // namespace sylva
