#pragma once
// The tables of a run as text, with the columns the catalogue of a run folder gives them
// (formats/outputs.hpp): brf.csv, energy.csv and fractions.csv. A sweep starts the header and every row with
// its swept keys and values (`prefix`, ending in a comma).

#include <filesystem>
#include <string>
#include <vector>

#include <sylva/core/spectral.hpp>
#include <sylva/radiative/brf_view.hpp>
#include <sylva/radiative/energy.hpp>

namespace sylva {

// band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple (single_leaf holds the
// single scattering of everything that is not ground: leaves, bark, crown facets; multiple holds sky light
// scattered once too: radiative/brf_view.hpp).
std::string brf_csv_header(const std::string& prefix = "");
std::string brf_csv_rows(const BandSet& bands, const std::vector<BrfView>& brf, const std::string& prefix = "");
void write_brf_csv(const BandSet& bands, const std::vector<BrfView>& brf, const std::filesystem::path& path);

// band,wavelength_nm,incident_w,nominal_incident_w,albedo,absorbed_<component>...,lost,unconverged,closure,
// and with a Monte Carlo budget albedo_stderr and absorbed_<component>_stderr.
std::string energy_csv(const BandSet& bands, const EnergyBudget& energy);
std::string energy_csv_header(const EnergyBudget& energy, const std::string& prefix = "");
std::string energy_csv_rows(const BandSet& bands, const EnergyBudget& energy, const std::string& prefix = "");

// vza_deg,vaa_deg,sunlit_leaf,shaded_leaf,sunlit_soil,shaded_soil,other
std::string fractions_csv(const std::vector<BrfView>& brf);

// Writes `text` to `path` atomically (core/atomic_file.hpp).
void write_text(const std::filesystem::path& path, const std::string& text);

}  // namespace sylva
