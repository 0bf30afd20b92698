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
    // Held from one replicate to the next: the sum's irradiance, and each replicate's exitance (what the
    // sensor reads of it), from which the mean's is made at the end. The direct sun's terms are made again
    // at the end from each solver's sunlit fractions, so they are not held through the next replicate's form
    // factors and iteration.
    for (std::vector<double>* v : {&r.direct_irradiance, &r.first_exitance}) std::vector<double>().swap(*v);
    std::vector<double> irradiance = std::move(r.irradiance), exitance = std::move(r.exitance);
    RadiativeSolution kept = r;  // the replicate's small fields
    r.irradiance = std::move(irradiance);
    r.exitance.clear();
    kept.exitance = std::move(exitance);
    mean.add(std::move(r));
    m_last.push_back(std::move(kept));
  }
  for (std::size_t i = 0; i < m_solvers.size(); ++i) {
    RadiativeSolution terms;
    m_solvers[i]->add_direct_terms(scene, terms);
    mean.add_direct_terms(terms);
    m_last[i].first_exitance = std::move(terms.first_exitance);
    mean.add_exitance(m_last[i].exitance);
  }
  return mean.take_mean();
}

}  // namespace sylva
