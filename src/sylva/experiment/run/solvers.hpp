#pragma once
// The solvers an experiment's `solver:` can name, in one table: each entry makes its solver from the
// experiment's options and adds its part to the run's estimate, from the estimate kept beside the solver's
// own code (radiosity/memory.hpp, photon/tracer.hpp). `solver: both` runs the radiosity, then the photons.

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/run/estimate.hpp>
#include <sylva/radiative/solver.hpp>

namespace sylva {

struct SolverEntry {
  std::string_view name;     // "radiosity", "photon"
  bool (*used)(SolverKind);  // whether a run of that kind runs it
  std::unique_ptr<Solver> (*make)(const Experiment& experiment);
  // Adds its bytes and rays (or photons) to the estimate.
  void (*estimate)(const Experiment& experiment, RunEstimate& estimate);
};

// In the order a run runs them: the primary solver first.
std::span<const SolverEntry> solver_entries();

// The solvers an experiment asks for (`solver:`), primary first.
std::vector<std::unique_ptr<Solver>> make_solvers(const Experiment& experiment);

}  // namespace sylva
