#include <sylva/experiment/output/tables.hpp>

#include <iterator>

#include <fmt/format.h>

#include <sylva/core/atomic_file.hpp>

namespace sylva {

void write_text(const std::filesystem::path& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}


std::string fractions_csv(const std::vector<BrfView>& brf) {
  std::string s = "vza_deg,vaa_deg,sunlit_leaf,shaded_leaf,sunlit_soil,shaded_soil,other\n";
  for (const BrfView& v : brf)
    fmt::format_to(std::back_inserter(s), "{:g},{:g},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", v.view.vza_deg, v.view.vaa_deg,
                   v.fractions.sunlit_leaf, v.fractions.shaded_leaf, v.fractions.sunlit_soil, v.fractions.shaded_soil,
                   v.fractions.other);
  return s;
}


std::string brf_csv_header(const std::string& prefix) {
  return prefix + "band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple\n";
}

std::string brf_csv_rows(const BandSet& bands, const std::vector<BrfView>& brf, const std::string& prefix) {
  std::string s;
  for (std::size_t b = 0; b < bands.size(); ++b)
    for (const BrfView& v : brf) {
      const BrfBand& r = v.bands[b];
      fmt::format_to(std::back_inserter(s), "{}{},{:g},{:g},{:g},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", prefix,
                     bands[b].name, bands[b].centre_nm, v.view.vza_deg, v.view.vaa_deg, r.brf, r.standard_error,
                     r.single_canopy, r.single_ground, r.multiple_and_sky);
    }
  return s;
}

void write_brf_csv(const BandSet& bands, const std::vector<BrfView>& brf, const std::filesystem::path& path) {
  write_text(path, brf_csv_header() + brf_csv_rows(bands, brf));
}

std::string energy_csv_header(const EnergyBudget& e, const std::string& prefix) {
  std::string s = prefix + "band,wavelength_nm,incident_w,nominal_incident_w,albedo";
  for (const auto& c : e.components) s += ",absorbed_" + c;
  s += ",lost,unconverged,closure";
  if (e.has_stderr()) {
    s += ",albedo_stderr";
    for (const auto& c : e.components) s += ",absorbed_" + c + "_stderr";
  }
  return s + "\n";
}

std::string energy_csv(const BandSet& bands, const EnergyBudget& e) { return energy_csv_header(e) + energy_csv_rows(bands, e); }

std::string energy_csv_rows(const BandSet& bands, const EnergyBudget& e, const std::string& prefix) {
  std::string s;
  for (std::size_t b = 0; b < bands.size(); ++b) {
    fmt::format_to(std::back_inserter(s), "{}{},{:g},{:.9g},{:.9g},{:.7f}", prefix, bands[b].name, bands[b].centre_nm, e.incident[b],
                   e.nominal_incident[b], e.albedo(b));
    for (std::size_t c = 0; c < e.components.size(); ++c) fmt::format_to(std::back_inserter(s), ",{:.7f}", e.absorbed_fraction(c, b));
    fmt::format_to(std::back_inserter(s), ",{:.3e},{:.3e},{:.3e}", e.lost[b] / e.incident[b], e.unconverged[b] / e.incident[b],
                   e.closure(b) / e.incident[b]);
    if (e.has_stderr()) {
      fmt::format_to(std::back_inserter(s), ",{:.7f}", e.albedo_stderr[b]);
      for (std::size_t c = 0; c < e.components.size(); ++c) fmt::format_to(std::back_inserter(s), ",{:.7f}", e.absorbed_stderr[c][b]);
    }
    s += "\n";
  }
  return s;
}

}  // namespace sylva
