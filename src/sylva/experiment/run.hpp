#pragma once
// Running an experiment: scene -> solver(s) -> BRF -> tables, plots and pictures.
//
// Output folder (docs/experiment.md): brf.csv, brf.nc (experiment/netcdf_output.hpp), fractions.csv,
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

  // Whose tables are brf.csv, energy.csv and patches.csv.
  const SolverRun& primary() const { return runs.front(); }
  // The photon tracer's run, if one ran (null otherwise).
  const SolverRun* photon() const;
};

// The solvers an experiment asks for (`solver:`), primary first.
std::vector<std::unique_ptr<Solver>> make_solvers(const Experiment& experiment);

// Solves the experiment's scene with `solver` and takes the BRF toward its views: the solver's own
// estimates when it makes them, else the BRF sensor's over the solution's radiance field.
SolverRun solve_and_sense(Solver& solver, const Experiment& experiment, const RadiativeScene& scene);

// Throws InputError if the folder exists and is not empty without `force`, LimitError before anything
// is done if the run's memory estimate (experiment/estimate.hpp) exceeds the limit, and Cancelled when
// interrupted (core/cancel.hpp): files written before then are complete, none is half-written.
RunResult run_experiment(const Experiment& experiment, const RunOptions& options);

// The names of the files run_experiment writes in its folder, in the order it writes them: those of its
// output choice (`outputs:`, experiment/outputs.hpp), and run.json.
std::vector<std::string> planned_outputs(const Experiment& experiment, const RunOptions& options = {});

// The BRF table of a run: band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple
// (single_leaf holds the single scattering of everything that is not ground: leaves, bark, crown facets;
// multiple holds sky light scattered once too: radiative/brf_view.hpp). A sweep starts the header and every
// row with its swept keys and values (`prefix`, ending in a comma).
std::string brf_csv_header(const std::string& prefix = "");
std::string brf_csv_rows(const BandSet& bands, const std::vector<BrfView>& brf, const std::string& prefix = "");
void write_brf_csv(const Experiment& x, const std::vector<BrfView>& brf, const std::filesystem::path& path);

// The energy table of a run: band,wavelength_nm,incident_w,nominal_incident_w,albedo,absorbed_<component>...,
// lost,unconverged,closure, and with a Monte Carlo budget albedo_stderr and absorbed_<component>_stderr.
// A sweep starts the header and every row with its swept keys and values (`prefix`, ending in a comma).
std::string energy_csv(const BandSet& bands, const EnergyBudget& energy);
std::string energy_csv_header(const EnergyBudget& energy, const std::string& prefix = "");
std::string energy_csv_rows(const BandSet& bands, const EnergyBudget& energy, const std::string& prefix = "");

}  // namespace sylva
