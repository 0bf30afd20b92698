#pragma once
// The radiosity and photon solutions of one scene side by side: per band and view, the two BRFs, their
// difference and its combined standard error (compare.csv of `solver: both`, docs/photon.md).

#include <string>
#include <sylva/core/spectral.hpp>
#include <sylva/radiative/brf_view.hpp>
#include <vector>

namespace sylva {

struct SolverComparison {
  std::size_t band = 0;
  ViewDirection view;
  double brf_radiosity = 0, brf_photon = 0;
  double difference = 0;       // brf_radiosity - brf_photon
  double combined_stderr = 0;  // sqrt(se_radiosity^2 + se_photon^2)
  // |difference| in units of combined_stderr (infinite when that is 0 and they differ).
  double sigmas() const;
};

// One row per band and view, bands outermost. The two lists must hold the same views in the same order;
// throws InternalError otherwise.
std::vector<SolverComparison> compare_solvers(const std::vector<BrfView>& radiosity,
                                              const std::vector<BrfView>& photon);

// CSV with the columns band,vza_deg,vaa_deg,brf_radiosity,brf_photon,difference,combined_stderr (as brf.csv:
// vza signed, degrees).
std::string comparison_csv(const BandSet& bands, const std::vector<SolverComparison>& rows);

}  // namespace sylva
