#pragma once
// lut.nc: a sweep's results as one CF-1.10 netCDF cube (netCDF-4, classic model; docs/formats.md).
//
// Dimensions: one per sweep dimension (sweep_plan.hpp), in the section's order, then band, view and
// component. A swept key's coordinate is a variable over its dimension (a zipped key's over its group's),
// named like a dimension of its own would be (lut_name), doubles when its values are numbers, else
// strings, with long_name, units when known, and sweep_key (the key as written); vza and vaa over (view),
// or over (sweep..., view) when the views move with a swept sun azimuth. The BRF's parts over
// (sweep..., band, view); the energy budget's fractions over (sweep..., band) and absorbed over
// (sweep..., component, band), as brf.nc holds them; absorbed_canopy (everything but the ground) and
// transmitted (the flux arriving on the ground) over (sweep..., band); each combination's seed and
// seconds over (sweep...).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/run/run.hpp>
#include <sylva/experiment/run/sweep_plan.hpp>

namespace sylva {

// One combination's numbers, in the cube's layouts: (band, view) row-major for the BRF's parts,
// (component, band) for absorbed, per band for the rest. Empty *_stderr: the solver gives none.
struct LutCell {
  std::vector<std::string> bands, components;
  std::vector<double> wavelength, vza, vaa;
  std::vector<double> brf, brf_stderr, single_leaf, single_soil, multiple;
  std::vector<double> incident, nominal_incident, albedo, lost, unconverged, closure, absorbed_canopy, transmitted;
  std::vector<double> absorbed;
  std::vector<double> albedo_stderr, absorbed_stderr;
  std::uint64_t seed = 0;
  double seconds = 0;
};

LutCell lut_cell(const Experiment& x, const SolverRun& run, double seconds);

// "" when the cells make one cube, else why not ("combination 3 has other views than combination 1").
std::string lut_mismatch(const SweepPlan& plan, const std::vector<LutCell>& cells);

// A netCDF name from a key: every character but letters, digits and '_' made '_', runs of '_' made one,
// a trailing '_' dropped ("scene.plants[0].lai" -> "scene_plants_0_lai"); "sweep_" put before a name
// the cube's own variables take (a swept `seed` is "sweep_seed").
std::string lut_name(const std::string& key);

// Writes the cube of `cells` (one per combination, in order) to `path`, whole or not at all. Throws
// InternalError if lut_mismatch() is not empty, IoError naming the path when it cannot be written.
void write_lut_netcdf(const SweepPlan& plan, const ExperimentSpec& base, const std::vector<LutCell>& cells,
                      const std::filesystem::path& path);

}  // namespace sylva
