#include <sylva/radiosity/replicates.hpp>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/radiative/replicates.hpp>

namespace sylva {

ReplicatedRadiositySolver::ReplicatedRadiositySolver(const std::vector<RadiosityOptions>& replicates) {
  if (replicates.size() < 2)
    throw InputError(fmt::format("radiosity replicates {} is fewer than 2", replicates.size()));
  for (const RadiosityOptions& o : replicates) m_solvers.push_back(std::make_unique<RadiositySolver>(o));
}

RadiativeSolution ReplicatedRadiositySolver::solve(const RadiativeScene& scene, std::span<const ViewDirection> views) {
  m_last.clear();
  SolutionAverage mean;
  for (const auto& solver : m_solvers) {
    RadiativeSolution r = solver->solve(scene, views);
    // What the sensor reads of a replicate: its exitances (and the re-emission shares); the irradiances
    // are in the mean only. The replicate goes into the mean without a copy of its irradiances.
    std::vector<double> irradiance = std::move(r.irradiance), direct = std::move(r.direct_irradiance);
    RadiativeSolution kept = r;
    r.irradiance = std::move(irradiance);
    r.direct_irradiance = std::move(direct);
    mean.add(std::move(r));
    m_last.push_back(std::move(kept));
  }
  return mean.take_mean();
}

}  // namespace sylva
