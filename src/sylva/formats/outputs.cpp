#include <sylva/formats/outputs.hpp>

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include <sylva/core/error.hpp>

namespace sylva {
namespace {

constexpr ColumnFormat band_column{"band", "", "the band's name, as in `bands`", true, true};
constexpr ColumnFormat wavelength_column{"wavelength_nm", "nm", "the band's centre wavelength", false, true};
constexpr ColumnFormat vza_column{"vza_deg", "degrees",
                                  "signed view zenith: > 0 toward the azimuth of the view's plane (in the principal "
                                  "plane the sun's side), < 0 opposite",
                                  false, true};
constexpr ColumnFormat vaa_column{"vaa_deg", "degrees", "the sensor's azimuth, clockwise from north, in [0, 360)", false, true};

constexpr ColumnFormat brf_columns[] = {
    band_column,
    wavelength_column,
    vza_column,
    vaa_column,
    {"brf", "1", "the canopy BRF, pi L / E_h (the HDRF with a diffuse sky)", false, true},
    {"stderr", "1", "standard error of `brf`: the sensor's batches, and with replicates the solution's noise", false, true},
    {"single_leaf", "1", "the direct sun scattered once by any canopy element, bark and crown facets included", false, false},
    {"single_soil", "1", "the direct sun scattered once by the ground", false, false},
    {"multiple", "1", "the rest: multiple scattering, and the sky's light scattered once", false, false},
};

constexpr ColumnFormat fraction_columns[] = {
    {"vza_deg", "degrees", "signed view zenith, as in brf.csv", false, true},
    {"vaa_deg", "degrees", "the sensor's azimuth, as in brf.csv", false, true},
    {"sunlit_leaf", "1", "fraction of the view seeing sunlit canopy elements", false, false},
    {"shaded_leaf", "1", "fraction of the view seeing shaded canopy elements", false, false},
    {"sunlit_soil", "1", "fraction of the view seeing sunlit ground", false, false},
    {"shaded_soil", "1", "fraction of the view seeing shaded ground", false, false},
    {"other", "1", "fraction of the view's rays that meet no surface (the sky, or lost)", false, false},
};

constexpr ColumnFormat energy_columns[] = {
    band_column,
    wavelength_column,
    {"incident_w", "W", "flux reaching the surfaces from the sun and the sky", false, true},
    {"nominal_incident_w", "W", "E_h times the tile's area: what the sources send", false, false},
    {"albedo", "1", "flux out through the top / incident", false, true},
    {"absorbed_<component>", "1", "flux absorbed by the component / incident, one column per component", false, false},
    {"lost", "1", "flux out through the bottom of the scene (no ground below) / incident", false, false},
    {"unconverged", "1", "flux left in the series when the iteration stopped (photons: cut paths) / incident", false, false},
    {"closure", "1", "incident - (absorbed + reflected + lost + unconverged), / incident: zero to round-off for radiosity, "
                     "within the noise for photons", false, false},
    {"albedo_stderr", "1", "photon tracing only: standard error of `albedo`", false, false},
    {"absorbed_<component>_stderr", "1", "photon tracing only: standard error of each absorbed fraction", false, false},
};

constexpr ColumnFormat patch_columns[] = {
    {"patch", "", "the input patch's index, in the scene's order (elements of a split patch summed)", false, true},
    {"component", "", "the patch's component", true, true},
    {"plant", "", "the plant it belongs to (empty: none)", false, false},
    {"organ", "", "its organ within the plant (empty: none)", false, false},
    {"area_m2", "m^2", "one-sided area", false, true},
    {"sunlit_fraction", "1", "fraction of its area in the direct sun", false, true},
    {"h_front_<band>", "W/m^2", "irradiance on the front (the side the normal points to), all orders, per band", false, false},
    {"h_back_<band>", "W/m^2", "irradiance on the back, per band", false, false},
    {"absorbed_<band>", "W", "flux absorbed by both sides, per band", false, false},
};

constexpr ColumnFormat compare_columns[] = {
    {"band", "", "the band's name", true, true},
    {"vza_deg", "degrees", "signed view zenith, as in brf.csv", false, true},
    {"vaa_deg", "degrees", "the sensor's azimuth, as in brf.csv", false, true},
    {"brf_radiosity", "1", "the radiosity BRF", false, true},
    {"brf_photon", "1", "the photons' BRF", false, true},
    {"difference", "1", "radiosity - photon", false, true},
    {"combined_stderr", "1", "the root sum of squares of the two BRFs' standard errors", false, true},
};

constexpr ColumnFormat nd_columns[] = {
    band_column,
    wavelength_column,
    vza_column,
    vaa_column,
    {"brf_a", "1", "the BRF of the first run", false, true},
    {"brf_b", "1", "the BRF of the second run", false, true},
    {"nd", "1", "the normalised difference (b - a) / (b + a), the study's eq. 3", false, true},
    {"nd_stderr", "1", "its standard error from the two BRFs'", false, true},
};

constexpr OutputFormat formats[] = {
    {"brf.csv", "brf.csv", OutputKind::table, "the BRF toward every view and band, and its parts", brf_columns, false, true},
    {"brf.nc", "brf.nc", OutputKind::netcdf, "the BRF and the energy budget as CF-1.10 netCDF-4 (docs/formats.md)", {}, false, true},
    {"fractions.csv", "fractions.csv", OutputKind::table, "what each view sees, as fractions of the view (radiosity only)",
     fraction_columns},
    {"energy.csv", "energy.csv", OutputKind::table, "the energy budget per band", energy_columns, false, true},
    {"patches.csv", "patches.csv", OutputKind::table, "per input patch: irradiance, sunlit fraction and absorbed flux",
     patch_columns, true, true},
    {"scene.ply", "scene.ply", OutputKind::mesh, "the scene with the per-patch values as face properties", {}, true},
    {"compare.csv", "compare.csv", OutputKind::table, "with `solver: both`: the two solvers' BRFs side by side", compare_columns},
    {"compare.png", "plots", OutputKind::plot, "with `solver: both` in planes: their relative difference per band"},
    {"brf.png", "plots", OutputKind::plot, "BRF against view zenith per band (and plane), with standard errors"},
    {"brf.svg", "plots", OutputKind::plot, "the same as a vector drawing"},
    {"brf_polar_<band>.png", "plots", OutputKind::plot, "hemispherical grids: a polar map of the BRF per band"},
    {"image_<n>_<band>.png", "images", OutputKind::picture, "the pictures of `images`"},
    {"run.json", "", OutputKind::record, "inputs, version, seed, every option used, counts, timings, memory"},
    {"nd.csv", "", OutputKind::table, "written by `sylva compare`: the normalised difference of two runs' BRFs", nd_columns},
};

// Whether `file` is what `pattern` names: <band> and <n> stand for any non-empty text without a dot.
bool matches(std::string_view pattern, std::string_view file) {
  std::size_t p = 0, f = 0;
  while (p < pattern.size()) {
    if (pattern[p] == '<') {
      const std::size_t close = pattern.find('>', p);
      const char next = close + 1 < pattern.size() ? pattern[close + 1] : '\0';
      const std::size_t start = f;
      while (f < file.size() && file[f] != next && file[f] != '.') ++f;
      if (f == start) return false;
      p = close + 1;
      continue;
    }
    if (f >= file.size() || file[f] != pattern[p]) return false;
    ++p;
    ++f;
  }
  return f == file.size();
}

}  // namespace

std::span<const OutputFormat> output_formats() { return formats; }

const OutputFormat* format_of_file(std::string_view file) {
  const std::size_t at = file.find("_photon.");
  const bool twin = at != std::string_view::npos;
  const std::string name = twin ? std::string(file.substr(0, at)).append(file.substr(at + 7)) : std::string(file);
  for (const OutputFormat& f : formats)
    if (matches(f.name, name) && (!twin || f.photon_twin)) return &f;
  return nullptr;
}

const OutputFormat& output_format(std::string_view name) {
  for (const OutputFormat& f : formats)
    if (f.name == name) return f;
  throw InternalError(fmt::format("no output format '{}'", name));
}

std::vector<std::string> output_selections() {
  std::vector<std::string> out;
  for (const OutputFormat& f : formats)
    if (!f.selection.empty() && std::find(out.begin(), out.end(), f.selection) == out.end()) out.emplace_back(f.selection);
  return out;
}

std::string output_columns_markdown() {
  std::string s;
  for (const OutputFormat& f : formats) {
    if (f.columns.empty()) continue;
    s += fmt::format("{}### {}\n\n{}{}.\n\n| column | unit | meaning |\n| --- | --- | --- |\n", s.empty() ? "" : "\n", f.name,
                     char(std::toupper(static_cast<unsigned char>(f.doc[0]))), f.doc.substr(1));
    for (const ColumnFormat& c : f.columns)
      s += fmt::format("| `{}` | {} | {} |\n", c.name, c.unit.empty() ? "-" : c.unit, c.doc);
  }
  return s;
}

}  // namespace sylva
