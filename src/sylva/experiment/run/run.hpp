#pragma once
// Running an experiment: scene -> solver(s) -> BRF -> the files of its folder (output/writers.hpp).
//
// Output folder (docs/experiment.md): brf.csv, brf.nc (experiment/output/netcdf_output.hpp), fractions.csv,
// energy.csv, patches.csv, scene.ply (with per-patch results), brf.png and brf.svg, image_<n>_<band>.png,
// and run.json (inputs, version, seed, timings, ray counts). Every file is written whole or not at all.
// With `solver: photon` the BRF, energy and per-patch files come from photon tracing instead (no
// fractions.csv, no images); with `solver: both` from radiosity, plus brf_photon.csv, brf_photon.nc,
// energy_photon.csv, patches_photon.csv, compare.csv and compare.png (docs/photon.md).

#include <filesystem>
#include <optional>
#include <memory>
#include <vector>

#include <sylva/experiment/experiment.hpp>
#include <sylva/radiative/solver.hpp>

namespace sylva {

struct RunOptions {
  std::filesystem::path out;
  bool force = false;  // write into an existing, non-empty folder
  // The files to write, in place of the experiment's `outputs:` (the CLI's --outputs; Python's outputs=).
  std::optional<OutputSelection> outputs = std::nullopt;
  bool resume = false;  // a sweep: continue the one recorded in the folder (experiment/run/sweep_record.hpp)

  const OutputSelection& outputs_of(const Experiment& x) const { return outputs ? *outputs : x.outputs; }
};

// One solver's part of a run.
struct SolverRun {
  RadiativeSolution solution;
  std::vector<BrfView> brf;  // the BRF sensor's from the solution, or the solver's own estimates (photons)
  double seconds_brf = 0;    // of the BRF sensor; for photons, of the whole tracing
};

struct RunResult {
  // In the order they ran: the primary solver (radiosity, or photon tracing alone) first, then the
  // photons of `solver: both`.
  std::vector<SolverRun> runs;
  double seconds_total = 0, seconds_scene = 0;
  std::vector<std::filesystem::path> files;  // written
  std::vector<std::string> warnings;          // in the run summary and run.json (radiative/sun_check.hpp)
  std::vector<std::string> skipped;           // files the default output choice left out, and how to ask for them
  std::vector<std::string> removed;           // an earlier run's files this one did not write again, removed

  // Whose tables are brf.csv, energy.csv and patches.csv.
  const SolverRun& primary() const { return runs.front(); }
  // The photon tracer's run, if one ran (null otherwise).
  const SolverRun* photon() const;
};

// The solvers an experiment asks for (`solver:`), primary first (run/solvers.hpp).
std::vector<std::unique_ptr<Solver>> make_solvers(const Experiment& experiment);

// Solves the experiment's scene with `solver` and takes the BRF toward its views: the solver's own
// estimates when it makes them, else the BRF sensor's over the solution's radiance field, playing back the
// rays of `paths` where they are the same (a sweep's combinations; sensors/brf.hpp, BrfSensorPaths).
SolverRun solve_and_sense(Solver& solver, const Experiment& experiment, const RadiativeScene& scene,
                          BrfSensorPaths* paths = nullptr);

// Throws InputError if the folder exists and is not empty without `force`, LimitError before anything
// is done if the run's memory estimate (experiment/run/estimate.hpp) exceeds the limit, and Cancelled when
// interrupted (core/cancel.hpp): files written before then are complete, none is half-written.
RunResult run_experiment(const Experiment& experiment, const RunOptions& options);

// The same, in two steps: solve_experiment() solves and senses and writes nothing (Python's solve());
// write_run() then writes the folder from its result (refusing a non-empty one without `force`), recording
// the files in result.files. Over several ranks both are called by every rank; rank 0 writes.
RunResult solve_experiment(const Experiment& experiment);
void write_run(const Experiment& experiment, RunResult& result, const RunOptions& options);

}  // namespace sylva
