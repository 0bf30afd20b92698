#pragma once
// brf.nc: one solver's BRF and energy budget as a CF-1.10 netCDF file (netCDF-4, classic model), the
// numbers of brf.csv and energy.csv at full precision with their coordinates, units and the run's
// metadata (docs/formats.md lists every dimension, variable and attribute).
//
// Dimensions band, view and component. Coordinates: band (names), wavelength (band, nm), vza (view,
// signed view zenith, degrees) and vaa (view, the sensor's azimuth clockwise from north, degrees),
// component (names). Data: brf, stderr, single_leaf, single_soil, multiple (band, view), dimensionless;
// incident and nominal_incident (band, W); albedo, lost, unconverged, closure (band) and absorbed
// (component, band) as fractions of the incident flux; with a Monte Carlo budget albedo_stderr and
// absorbed_stderr.

#include <filesystem>

#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/run/run.hpp>

namespace sylva {

// Writes `run`'s results, from the experiment `x`, to `path`, whole or not at all (core/atomic_file.hpp).
// Throws IoError naming the path and netCDF's message when the file cannot be made or written.
void write_brf_netcdf(const Experiment& x, const SolverRun& run, const std::filesystem::path& path);

}  // namespace sylva
