#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <sylva/core/error.hpp>
#include <sylva/photon/compare.hpp>

namespace sylva {

double SolverComparison::sigmas() const {
  if (combined_stderr > 0) return std::abs(difference) / combined_stderr;
  return difference == 0 ? 0.0 : std::numeric_limits<double>::infinity();
}

std::vector<SolverComparison> compare_solvers(const std::vector<BrfView>& rad, const std::vector<BrfView>& pho) {
  SYLVA_CHECK(rad.size() == pho.size(), "{} radiosity views but {} photon views", rad.size(), pho.size());
  std::vector<SolverComparison> out;
  if (rad.empty()) return out;
  const std::size_t nb = rad[0].bands.size();
  for (std::size_t b = 0; b < nb; ++b)
    for (std::size_t v = 0; v < rad.size(); ++v) {
      SYLVA_CHECK(rad[v].view.vza_deg == pho[v].view.vza_deg && rad[v].view.vaa_deg == pho[v].view.vaa_deg,
                  "view {} differs between the solvers", v);
      SYLVA_CHECK(rad[v].bands.size() == nb && pho[v].bands.size() == nb, "band counts differ at view {}", v);
      const BrfBand& r = rad[v].bands[b];
      const BrfBand& p = pho[v].bands[b];
      out.push_back({b, rad[v].view, r.brf, p.brf, r.brf - p.brf, std::hypot(r.standard_error, p.standard_error)});
    }
  return out;
}

std::string comparison_csv(const BandSet& bands, const std::vector<SolverComparison>& rows) {
  std::string s = "band,vza_deg,vaa_deg,brf_radiosity,brf_photon,difference,combined_stderr\n";
  for (const SolverComparison& c : rows)
    fmt::format_to(std::back_inserter(s), "{},{:g},{:g},{:.6f},{:.6f},{:.6f},{:.6f}\n", bands[c.band].name, c.view.vza_deg,
                   c.view.vaa_deg, c.brf_radiosity, c.brf_photon, c.difference, c.combined_stderr);
  return s;
}

}  // namespace sylva
