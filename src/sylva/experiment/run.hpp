#pragma once
// Running an experiment: scene -> radiosity -> BRF sensor -> tables, plots and pictures.
//
// Output folder (docs/experiment.md): brf.csv, fractions.csv, energy.csv, patches.csv, scene.ply (with
// per-patch results), brf.png and brf.svg, image_<n>_<band>.png, and run.json (inputs, version, seed,
// timings, ray counts). Every file is written whole or not at all.
// With `solver: photon` the BRF, energy and per-patch files come from photon tracing instead (no
// fractions.csv, no images); with `solver: both` from radiosity, plus brf_photon.csv, energy_photon.csv,
// patches_photon.csv, compare.csv and compare.png (docs/photon.md).

#include <filesystem>
#include <optional>
#include <vector>

#include <sylva/experiment/experiment.hpp>

namespace sylva {

struct RunOptions {
  std::filesystem::path out;
  bool force = false;  // write into an existing, non-empty folder
};

struct RunResult {
  // With `solver: photon` only its budget (the photons') and zero residuals are set, for callers that print it.
  RadiositySolution radiosity;
  std::optional<PhotonSolution> photon;  // solver photon or both
  std::vector<BrfView> brf;              // of the radiosity solver, or of the photons with `solver: photon`
  double seconds_total = 0, seconds_scene = 0, seconds_brf = 0;
  std::vector<std::filesystem::path> files;  // written
};

// Throws InputError if the folder exists and is not empty without `force`, LimitError before anything
// is done if the run's memory estimate (experiment/estimate.hpp) exceeds the limit, and Cancelled when
// interrupted (core/cancel.hpp): files written before then are complete, none is half-written.
RunResult run_experiment(const Experiment& experiment, const RunOptions& options);

// The names of the files run_experiment writes in its folder, in the order it writes them.
std::vector<std::string> planned_outputs(const Experiment& experiment);

// The BRF table of a run: band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple.
void write_brf_csv(const Experiment& x, const std::vector<BrfView>& brf, const std::filesystem::path& path);

}  // namespace sylva
