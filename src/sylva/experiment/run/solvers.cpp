#include <sylva/experiment/run/solvers.hpp>

#include <sylva/core/distributed.hpp>
#include <sylva/photon/tracer.hpp>
#include <sylva/radiosity/memory.hpp>
#include <sylva/radiosity/replicates.hpp>
#include <sylva/radiosity/solver.hpp>

namespace sylva {
namespace {

bool uses_radiosity(SolverKind k) { return k != SolverKind::photon; }
bool uses_photons(SolverKind k) { return k != SolverKind::radiosity; }

// One solution, or R replicates from streams of their own whose spread is the solution's noise.
std::unique_ptr<Solver> make_radiosity(const Experiment& x) {
  if (x.setup.replicates < 2) return std::make_unique<RadiositySolver>(x.radiosity);
  std::vector<RadiosityOptions> replicates;
  for (int r = 0; r < x.setup.replicates; ++r) replicates.push_back(x.radiosity_replicate(r));
  return std::make_unique<ReplicatedRadiositySolver>(replicates);
}

void estimate_radiosity(const Experiment& x, RunEstimate& e) {
  const RadiosityMemory m = estimate_radiosity_memory(x.world, x.radiosity_replicate(0), x.setup.replicates, int(ranks().size()));
  e.form_factor_bytes = m.form_factors;
  e.form_factor_list_bytes = m.lists;
  e.solution_bytes = m.solution;
  e.form_factor_rays = m.form_factor_rays;
  e.sun_rays = m.sun_rays;
  e.brf_rays = std::uint64_t(x.views.size()) * std::uint64_t(x.sensor.rays_per_view) * 2;  // a ray and its shadow ray
}

std::unique_ptr<Solver> make_photons(const Experiment& x) { return std::make_unique<PhotonTracer>(x.photon); }

void estimate_photons(const Experiment& x, RunEstimate& e) {
  e.photons = x.photon.traced();
  e.photon_bytes = estimate_photon_bytes(x.world, x.views.size(), x.photon);
}

constexpr SolverEntry entries[] = {
    {"radiosity", uses_radiosity, make_radiosity, estimate_radiosity},
    {"photon", uses_photons, make_photons, estimate_photons},
};

}  // namespace

std::span<const SolverEntry> solver_entries() { return entries; }

std::vector<std::unique_ptr<Solver>> make_solvers(const Experiment& x) {
  std::vector<std::unique_ptr<Solver>> out;
  for (const SolverEntry& s : entries)
    if (s.used(x.solver)) out.push_back(s.make(x));
  return out;
}

}  // namespace sylva
