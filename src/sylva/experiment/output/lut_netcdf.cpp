#include <sylva/experiment/output/lut_netcdf.hpp>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <map>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/experiment/output/netcdf_dataset.hpp>
#include <sylva/experiment/spec/option_tables.hpp>
#include <sylva/version_info.hpp>

namespace sylva {
namespace {

// The flux arriving on the ground components (one-sided, opaque) per band, as a fraction of the incident:
// what a Lambertian ground absorbs is (1 - rho) of it. NaN for a ground that reflects everything.
std::vector<double> transmitted_to_ground(const Experiment& x, const EnergyBudget& e) {
  std::vector<double> out(x.bands.size(), 0.0);
  for (std::size_t c = 0; c < e.components.size(); ++c) {
    const ComponentOptics* o = x.world.optics().find(e.components[c]);
    if (!o || !o->one_sided) continue;
    for (std::size_t b = 0; b < out.size(); ++b) {
      const double absorbing = 1 - o->front.reflectance[b];
      out[b] += absorbing > 0 ? e.absorbed_fraction(c, b) / absorbing : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return out;
}

std::vector<double> absorbed_by_canopy(const Experiment& x, const EnergyBudget& e) {
  std::vector<double> out(x.bands.size(), 0.0);
  for (std::size_t c = 0; c < e.components.size(); ++c) {
    const ComponentOptics* o = x.world.optics().find(e.components[c]);
    if (o && o->one_sided) continue;
    for (std::size_t b = 0; b < out.size(); ++b) out[b] += e.absorbed_fraction(c, b);
  }
  return out;
}

void add_brf(LutCell& c, const std::vector<BrfView>& brf, std::size_t bands) {
  for (std::size_t b = 0; b < bands; ++b)
    for (const BrfView& v : brf) {
      c.brf.push_back(v.bands[b].brf);
      c.brf_stderr.push_back(v.bands[b].standard_error);
      c.single_leaf.push_back(v.bands[b].single_canopy);
      c.single_soil.push_back(v.bands[b].single_ground);
      c.multiple.push_back(v.bands[b].multiple_and_sky);
    }
  for (const BrfView& v : brf) {
    c.vza.push_back(v.view.vza_deg);
    c.vaa.push_back(v.view.vaa_deg);
  }
}

void add_energy(LutCell& c, const Experiment& x, const EnergyBudget& e) {
  c.components = e.components;
  c.incident = e.incident;
  c.nominal_incident = e.nominal_incident;
  for (std::size_t b = 0; b < x.bands.size(); ++b) {
    c.albedo.push_back(e.albedo(b));
    c.lost.push_back(e.lost[b] / e.incident[b]);
    c.unconverged.push_back(e.unconverged[b] / e.incident[b]);
    c.closure.push_back(e.closure(b) / e.incident[b]);
  }
  for (std::size_t k = 0; k < e.components.size(); ++k)
    for (std::size_t b = 0; b < x.bands.size(); ++b) {
      c.absorbed.push_back(e.absorbed_fraction(k, b));
      if (e.has_stderr()) c.absorbed_stderr.push_back(e.absorbed_stderr[k][b]);
    }
  c.albedo_stderr = e.albedo_stderr;
  c.absorbed_canopy = absorbed_by_canopy(x, e);
  c.transmitted = transmitted_to_ground(x, e);
}

// A coordinate's long_name and units: an option table's row for the key, else by the key's last name.
std::pair<std::string, std::string> describe_key(const std::string& key) {
  const std::size_t dot = key.find('.');
  if (dot != std::string::npos && key.find('.', dot + 1) == std::string::npos) {
    const std::string section = key.substr(0, dot), name = key.substr(dot + 1);
    for (std::string_view s : option_sections())
      if (s == section)
        for (const OptionRow& row : section_option_rows(s))
          if (row.key == name) {
            const std::map<std::string, std::string> cf{{"degrees", "degree"}, {"W/m^2", "W m-2"}, {"m", "m"}};
            const auto u = cf.find(row.unit);
            return {row.doc, u == cf.end() ? "1" : u->second};
          }
  }
  const std::string last = key.substr(key.rfind('.') == std::string::npos ? 0 : key.rfind('.') + 1);
  static const std::map<std::string, std::pair<std::string, std::string>> by_name{
      {"lai", {"leaf area index", "m2 m-2"}},
      {"density", {"plants per unit ground area", "m-2"}},
      {"height", {"height", "m"}},
      {"dbh", {"trunk diameter at breast height", "m"}},
      {"crown_base", {"height of the crown's base", "m"}},
      {"crown_diameter", {"crown diameter", "m"}},
      {"size", {"leaf size", "m"}},
      {"reflectance", {"reflectance", "1"}},
      {"transmittance", {"transmittance", "1"}},
      {"seed", {"random seed", "1"}},
  };
  const auto it = by_name.find(last);
  if (it != by_name.end()) return {it->second.first + " (" + key + ")", it->second.second};
  return {key, ""};
}

bool all_numbers(const std::vector<std::string>& values) {
  for (const std::string& v : values) {
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size()) return false;
  }
  return true;
}

// The cube's dimensions: the sweep's, then band, view, component.
struct CubeDims {
  std::vector<int> sweep;
  int band = -1, view = -1, component = -1;
};

void write_sweep_coordinates(NetcdfDataset& nc, const SweepPlan& plan, const CubeDims& d) {
  for (std::size_t k = 0; k < plan.dimensions().size(); ++k)
    for (std::size_t a : plan.dimensions()[k].axes) {
      const SweepAxis& axis = plan.axes()[a];
      auto [long_name, units] = describe_key(axis.key);
      TextAttributes attributes{{"long_name", long_name}, {"sweep_key", axis.key}};
      if (all_numbers(axis.values)) {
        if (!units.empty()) attributes.emplace_back("units", units);
        std::vector<double> v;
        for (const std::string& s : axis.values) v.push_back(std::strtod(s.c_str(), nullptr));
        nc.variable(lut_name(axis.key), {d.sweep[k]}, v, attributes);
      } else {
        nc.labels(lut_name(axis.key), d.sweep[k], axis.values, attributes);
      }
    }
}

// The views' angles: over (view) when every combination has the same, else over (sweep..., view) (a
// principal plane that follows a swept sun azimuth).
void write_view_coordinates(NetcdfDataset& nc, const std::vector<LutCell>& cells, const CubeDims& d) {
  bool same = true;
  for (const LutCell& c : cells) same = same && c.vza == cells.front().vza && c.vaa == cells.front().vaa;
  std::vector<int> dims = same ? std::vector<int>{} : d.sweep;
  dims.push_back(d.view);
  std::vector<double> vza, vaa;
  for (const LutCell& c : same ? std::vector<LutCell>{cells.front()} : cells) {
    vza.insert(vza.end(), c.vza.begin(), c.vza.end());
    vaa.insert(vaa.end(), c.vaa.begin(), c.vaa.end());
  }
  nc.variable("vza", dims, vza,
              {{"long_name", "signed view zenith angle (> 0 toward the azimuth of the view's plane, < 0 opposite); the "
                             "sensor's azimuth is vaa"},
               {"units", "degree"}});
  nc.variable("vaa", dims, vaa,
              {{"long_name", "sensor azimuth angle, clockwise from north (+y) toward east (+x), in [0, 360)"},
               {"standard_name", "sensor_azimuth_angle"},
               {"units", "degree"}});
}

void write_cell_coordinates(NetcdfDataset& nc, const std::vector<LutCell>& cells, const CubeDims& d) {
  const LutCell& c = cells.front();
  nc.labels("band", d.band, c.bands, {{"long_name", "spectral band"}});
  nc.variable("wavelength", {d.band}, c.wavelength,
              {{"long_name", "centre wavelength of the band"}, {"standard_name", "radiation_wavelength"}, {"units", "nm"}});
  write_view_coordinates(nc, cells, d);
  nc.labels("component", d.component, c.components, {{"long_name", "scene component"}});
}

// Variable `member` of every cell, in combination order: the cube's values, row-major.
std::vector<double> gathered(const std::vector<LutCell>& cells, std::vector<double> LutCell::*member) {
  std::vector<double> out;
  for (const LutCell& c : cells) out.insert(out.end(), (c.*member).begin(), (c.*member).end());
  return out;
}

// The coordinates of the data variables that are not dimensions of their own: the zipped keys'.
std::string zipped_coordinates(const SweepPlan& plan) {
  std::string s;
  for (const SweepPlan::Dimension& dim : plan.dimensions())
    if (dim.axes.size() > 1)
      for (std::size_t a : dim.axes) s += lut_name(plan.axes()[a].key) + " ";
  return s;
}

void write_cube(NetcdfDataset& nc, const SweepPlan& plan, const std::vector<LutCell>& cells, const CubeDims& d) {
  const std::string zipped = zipped_coordinates(plan);
  std::vector<int> bv = d.sweep, b = d.sweep, cb = d.sweep;
  bv.insert(bv.end(), {d.band, d.view});
  b.push_back(d.band);
  cb.insert(cb.end(), {d.component, d.band});
  const auto put = [&](const char* name, std::vector<double> LutCell::*m, const std::vector<int>& dims,
                       const std::string& long_name, const char* units) {
    const std::string coordinates = zipped + (dims == bv ? "wavelength vza vaa" : "wavelength");
    nc.variable(name, dims, gathered(cells, m), {{"long_name", long_name}, {"units", units}, {"coordinates", coordinates}});
  };
  put("brf", &LutCell::brf, bv, "canopy reflectance factor: pi L / E_h (an HDRF under a sky)", "1");
  put("stderr", &LutCell::brf_stderr, bv, "standard error of brf", "1");
  put("single_leaf", &LutCell::single_leaf, bv, "part of brf: the direct sun scattered once by anything but the ground", "1");
  put("single_soil", &LutCell::single_soil, bv, "part of brf: the direct sun scattered once by the ground", "1");
  put("multiple", &LutCell::multiple, bv, "part of brf: light scattered two or more times, and sky light scattered once", "1");
  put("incident", &LutCell::incident, b, "flux reaching the scene's surfaces from the sun and sky", "W");
  put("nominal_incident", &LutCell::nominal_incident, b, "horizontal irradiance at the top of the canopy times the tile's area", "W");
  put("albedo", &LutCell::albedo, b, "flux leaving through the top of the canopy / incident", "1");
  put("absorbed", &LutCell::absorbed, cb, "flux absorbed by the component / incident", "1");
  put("absorbed_canopy", &LutCell::absorbed_canopy, b,
      "flux absorbed by every component but the ground / incident (the fAPAR of a PAR band)", "1");
  put("transmitted", &LutCell::transmitted, b,
      "flux arriving on the ground from the sun, the sky and the scene (all orders) / incident", "1");
  put("lost", &LutCell::lost, b, "flux leaving through the bottom of the scene / incident", "1");
  put("unconverged", &LutCell::unconverged, b, "flux not followed further / incident", "1");
  put("closure", &LutCell::closure, b, "(incident - absorbed - reflected - lost - unconverged) / incident", "1");
  if (!cells.front().albedo_stderr.empty()) {
    put("albedo_stderr", &LutCell::albedo_stderr, b, "standard error of albedo", "1");
    put("absorbed_stderr", &LutCell::absorbed_stderr, cb, "standard error of absorbed", "1");
  }
  std::vector<double> seeds, seconds;
  for (const LutCell& c : cells) {
    seeds.push_back(double(c.seed));
    seconds.push_back(c.seconds);
  }
  TextAttributes seed{{"long_name", "the combination's seed (exact below 2^53)"}, {"units", "1"}};
  TextAttributes time{{"long_name", "the combination's wall time"}, {"units", "s"}};
  if (!zipped.empty()) {
    seed.emplace_back("coordinates", zipped);
    time.emplace_back("coordinates", zipped);
  }
  nc.variable("seed", d.sweep, seeds, seed);
  nc.variable("seconds", d.sweep, seconds, time);
}

}  // namespace

std::string lut_name(const std::string& key) {
  static const std::vector<std::string> taken{
      "band", "band_strlen", "view", "component", "component_strlen", "wavelength", "vza", "vaa", "brf", "stderr",
      "single_leaf", "single_soil", "multiple", "incident", "nominal_incident", "albedo", "absorbed", "absorbed_canopy",
      "transmitted", "lost", "unconverged", "closure", "albedo_stderr", "absorbed_stderr", "seed", "seconds", "zip"};
  std::string out;
  for (char ch : key) {
    const char c = std::isalnum((unsigned char)ch) ? ch : '_';
    if (c == '_' && !out.empty() && out.back() == '_') continue;
    out += c;
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  if (out.empty() || std::isdigit((unsigned char)out.front()) || std::find(taken.begin(), taken.end(), out) != taken.end())
    out = "sweep_" + out;
  return out;
}

LutCell lut_cell(const Experiment& x, const SolverRun& run, double seconds) {
  LutCell c;
  for (const Band& b : x.bands) {
    c.bands.push_back(b.name);
    c.wavelength.push_back(b.centre_nm);
  }
  add_brf(c, run.brf, x.bands.size());
  add_energy(c, x, run.solution.energy);
  c.seed = x.seed;
  c.seconds = seconds;
  return c;
}

std::string lut_mismatch(const SweepPlan& plan, const std::vector<LutCell>& cells) {
  if (cells.size() != plan.combinations())
    return fmt::format("{} combinations of {} are done", cells.size(), plan.combinations());
  const LutCell& first = cells.front();
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const LutCell& c = cells[i];
    const char* what = c.bands != first.bands || c.wavelength != first.wavelength ? "bands"
                       : c.vza.size() != first.vza.size()                          ? "numbers of views"
                       : c.components != first.components                          ? "components"
                       : c.albedo_stderr.size() != first.albedo_stderr.size()      ? "kinds of budget"
                                                                                   : nullptr;
    if (what) return fmt::format("combination {} ({}) has other {} than combination 1", i + 1, plan.describe(i), what);
  }
  return "";
}

void write_lut_netcdf(const SweepPlan& plan, const ExperimentSpec& base, const std::vector<LutCell>& cells,
                      const std::filesystem::path& path) {
  const std::string mismatch = lut_mismatch(plan, cells);
  if (!mismatch.empty()) throw InternalError("lut.nc: " + mismatch);
  NetcdfDataset nc(path);
  CubeDims d;
  for (const SweepPlan::Dimension& dim : plan.dimensions())
    d.sweep.push_back(nc.dimension(dim.axes.size() == 1 ? lut_name(plan.axes()[dim.axes.front()].key) : dim.name, dim.size));
  const LutCell& first = cells.front();
  d.band = nc.dimension("band", first.bands.size());
  d.view = nc.dimension("view", first.vza.size());
  d.component = nc.dimension("component", first.components.size());
  nc.attribute("Conventions", "CF-1.10");
  nc.attribute("title", (base.name().empty() ? std::string() : base.name() + ": ") + "look-up table of canopy reflectance and energy budget");
  nc.attribute("source", fmt::format("sylva {} (git {})", SYLVA_VERSION_STRING, SYLVA_GIT_REVISION));
  nc.attribute("history", fmt::format("{:%Y-%m-%dT%H:%M:%SZ} written by sylva {}", fmt::gmtime(std::time(nullptr)), SYLVA_VERSION_STRING));
  nc.attribute("experiment", base.path.empty() ? base.file : base.path.string());
  nc.attribute("experiment_text", base.text);
  write_sweep_coordinates(nc, plan, d);
  write_cell_coordinates(nc, cells, d);
  write_cube(nc, plan, cells, d);
  nc.save();
}

}  // namespace sylva
