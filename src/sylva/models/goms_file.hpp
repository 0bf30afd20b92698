#pragma once
// GOMS over a sweep of view directions in one plane, as `sylva goms FILE` runs it: the input file (its
// keys are listed in docs/goms.md), the table of proportions and BRF, and that table as CSV.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <sylva/models/goms.hpp>
#include <sylva/radiative/view.hpp>

namespace sylva {

// One band: a name (letters, digits, '_', '-', '.', '+') and the four signatures.
struct GomsBand {
  std::string name;
  GomsSignatures signatures;
};

// A view sweep in one plane (radiative/view.hpp: signed view zeniths, vza > 0 at the plane's azimuth).
struct GomsSweep {
  double sun_zenith_deg = 45, sun_azimuth_deg = 180;  // degrees, azimuth clockwise from north
  double plane_azimuth_deg = 180;                     // degrees
  std::vector<ViewDirection> views;
  GomsParameters parameters;
  std::vector<GomsBand> bands;
};

// One line of the table: a band and a view direction.
struct GomsRow {
  std::string band;
  double vza_deg = 0;  // signed view zenith
  double vaa_deg = 0;  // the sensor's azimuth, [0, 360)
  GomsProportions k;
  double brf = 0;
};

// Reads a GOMS file. Throws InputError naming file:line:column, the key and the value for any bad or
// unknown key, IoError if the file cannot be read.
GomsSweep load_goms_file(const std::filesystem::path& file);
GomsSweep load_goms_string(const std::string& text, const std::string& name);

// Every band at every view direction, band by band in file order, view zenith ascending.
std::vector<GomsRow> run_goms(const GomsSweep& sweep);

// Writes the table as CSV with the header `band,vza_deg,vaa_deg,kc,kt,kg,kz,brf` (angles in degrees), whole or
// not at all (AtomicFile). Throws IoError if it cannot be written.
void write_goms_csv(std::span<const GomsRow> rows, const std::filesystem::path& file);

}  // namespace sylva
