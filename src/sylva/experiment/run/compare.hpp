#pragma once
// Comparing two runs: the normal difference of the paper's eq. 3, nd = (r_max - r) / (r_max + r), per band
// and view, with run A taken as r_max (the paper: the aspen + grass scene) and run B as r.

#include <filesystem>
#include <string>
#include <vector>

namespace sylva {

struct BrfRow {
  std::string band;
  double wavelength_nm = 0, vza_deg = 0, vaa_deg = 0, brf = 0, standard_error = 0;
};

// Reads a run's brf.csv (the columns `sylva run` writes); InputError names file:line on a bad row.
std::vector<BrfRow> read_brf_csv(const std::filesystem::path& path);

struct NdRow {
  std::string band;
  double wavelength_nm = 0, vza_deg = 0, vaa_deg = 0, brf_a = 0, brf_b = 0, nd = 0, nd_stderr = 0;
};

// Rows of A and B matched by (band, vza, vaa); InputError if a row of A has no match in B.
std::vector<NdRow> normal_difference(const std::vector<BrfRow>& a, const std::vector<BrfRow>& b);

// Writes nd.csv (band,wavelength_nm,vza_deg,vaa_deg,brf_a,brf_b,nd,nd_stderr), nd.png and nd.svg.
void write_comparison(const std::vector<NdRow>& rows, const std::string& title, const std::filesystem::path& out);

}  // namespace sylva
