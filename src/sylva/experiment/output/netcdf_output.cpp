#include <sylva/experiment/output/netcdf_output.hpp>

#include <sylva/experiment/output/netcdf_dataset.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/version_info.hpp>

namespace sylva {
namespace {

struct Dimensions {
  int band = -1, view = -1, component = -1;
};

const char* const brf_coordinates = "band wavelength vza vaa";
const char* const band_coordinates = "band wavelength";

TextAttributes described(const std::string& long_name, const std::string& units, const std::string& coordinates) {
  return {{"long_name", long_name}, {"units", units}, {"coordinates", coordinates}};
}

// The views' angles; for views in planes, each one's plane too (its azimuth: vza > 0 toward it), so that a
// plane is chosen by its coordinate rather than by vaa.
void write_view_coordinates(NetcdfDataset& nc, const Experiment& x, const SolverRun& run, const Dimensions& d) {
  std::vector<double> vza, vaa, plane;
  for (const BrfView& v : run.brf) {
    vza.push_back(v.view.vza_deg);
    vaa.push_back(v.view.vaa_deg);
    plane.push_back(v.view.vza_deg >= 0 ? v.view.vaa_deg : std::fmod(v.view.vaa_deg + 180, 360));
  }
  const bool planes = x.view_layout == ViewLayout::plane;
  nc.variable("vza", {d.view}, vza,
              {{"long_name", planes ? "signed view zenith angle: > 0 toward the azimuth of the view's plane (in the principal "
                                      "plane the sun's side, backscatter), < 0 opposite"
                                    : "view zenith angle (the sensor's azimuth is vaa)"},
               {"units", "degree"}});
  nc.variable("vaa", {d.view}, vaa,
              {{"long_name", "sensor azimuth angle, clockwise from north (+y) toward east (+x), in [0, 360)"},
               {"standard_name", "sensor_azimuth_angle"},
               {"units", "degree"}});
  if (planes)
    nc.variable("plane", {d.view}, plane,
                {{"long_name", "azimuth of the view's plane, clockwise from north: vza > 0 toward it (the principal plane's "
                               "is the sun's azimuth)"},
                 {"units", "degree"}});
}

// The bands' widths and responses: a width (NaN where the response is not a Gaussian of one), and each
// band's response as (wavelength, relative response) samples padded with NaN (a centre band: one sample).
void write_band_responses(NetcdfDataset& nc, const Experiment& x, const Dimensions& d) {
  std::size_t samples = 1;
  for (const Band& b : x.bands) samples = std::max(samples, b.response.curve.size());
  const int dim = nc.dimension("response_sample", samples);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> width, nm(x.bands.size() * samples, nan), response(x.bands.size() * samples, nan);
  for (std::size_t i = 0; i < x.bands.size(); ++i) {
    const Band& b = x.bands[i];
    width.push_back(b.width_nm.value_or(nan));
    const SampledCurve& c = b.response.curve;
    if (c.empty()) {
      nm[i * samples] = b.centre_nm;
      response[i * samples] = 1;
    }
    for (std::size_t k = 0; k < c.size(); ++k) {
      nm[i * samples + k] = c.wavelength_nm[k];
      response[i * samples + k] = c.value[k];
    }
  }
  nc.variable("width", {d.band}, width,
              {{"long_name", "full width at half maximum of the band's Gaussian response (NaN: not a Gaussian)"}, {"units", "nm"}});
  nc.variable("response_wavelength", {d.band, dim}, nm,
              {{"long_name", "wavelengths of the band's response samples (NaN past its last)"}, {"units", "nm"}});
  nc.variable("response", {d.band, dim}, response,
              {{"long_name", "relative spectral response of the band at response_wavelength, linear between samples and 0 "
                             "outside (a band seen at its centre only: one sample of 1)"},
               {"units", "1"}});
}

void write_coordinates(NetcdfDataset& nc, const Experiment& x, const SolverRun& run, const Dimensions& d) {
  std::vector<std::string> names;
  std::vector<double> wavelength;
  for (const Band& b : x.bands) {
    names.push_back(b.name);
    wavelength.push_back(b.centre_nm);
  }
  nc.labels("band", d.band, names, {{"long_name", "spectral band"}});
  nc.variable(
      "wavelength", {d.band}, wavelength,
      {{"long_name", "centre wavelength of the band"}, {"standard_name", "radiation_wavelength"}, {"units", "nm"}});
  write_view_coordinates(nc, x, run, d);
  nc.labels("component", d.component, run.solution.energy.components, {{"long_name", "scene component"}});
  write_band_responses(nc, x, d);
}

// What the views' rays saw (fractions.csv), where the estimator traces it (not photon tracing).
void write_fractions(NetcdfDataset& nc, const SolverRun& run, const Dimensions& d) {
  if (run.solution.photon) return;
  const std::pair<const char*, double ViewFractions::*> parts[] = {
      {"sunlit_leaf", &ViewFractions::sunlit_leaf}, {"shaded_leaf", &ViewFractions::shaded_leaf},
      {"sunlit_soil", &ViewFractions::sunlit_soil}, {"shaded_soil", &ViewFractions::shaded_soil},
      {"other", &ViewFractions::other}};
  for (const auto& [name, member] : parts) {
    std::vector<double> v;
    for (const BrfView& b : run.brf) v.push_back(b.fractions.*member);
    nc.variable(std::string("seen_") + name, {d.view}, v,
                {{"long_name", fmt::format("fraction of the view's rays that see {} (fractions.csv)",
                                           std::string(name) == "other" ? "neither leaf nor soil (the sky, a lost ray)"
                                                                        : std::string(name).replace(std::string(name).find('_'), 1, " "))},
                 {"units", "1"},
                 {"coordinates", "vza vaa"}});
  }
}

// The sun and the sky as variables (they are global attributes too).
void write_light(NetcdfDataset& nc, const Experiment& x) {
  const Illumination& light = x.world.light();
  nc.variable("sun_zenith", {}, {light.sun_zenith_deg}, {{"long_name", "solar zenith angle"}, {"standard_name", "solar_zenith_angle"}, {"units", "degree"}});
  nc.variable("sun_azimuth", {}, {light.sun_azimuth_deg},
              {{"long_name", "solar azimuth angle, clockwise from north"}, {"standard_name", "solar_azimuth_angle"}, {"units", "degree"}});
  nc.variable("diffuse_fraction", {}, {light.diffuse_fraction},
              {{"long_name", "share of the horizontal irradiance that comes from the sky: E_sky / E_h"}, {"units", "1"}});
}

// One part of the BRF over (band, view), row-major: the order of brf.csv's rows.
std::vector<double> per_band_and_view(const std::vector<BrfView>& brf, std::size_t bands, double BrfBand::*part) {
  std::vector<double> out;
  for (std::size_t b = 0; b < bands; ++b)
    for (const BrfView& v : brf) out.push_back(v.bands[b].*part);
  return out;
}

void write_brf(NetcdfDataset& nc, const Experiment& x, const SolverRun& run, const Dimensions& d) {
  const std::size_t nb = x.bands.size();
  const std::string kind = x.world.light().diffuse_fraction > 0 ? "hemispherical-directional reflectance factor (HDRF)"
                                                                : "bidirectional reflectance factor (BRF)";
  const std::string coordinates = x.view_layout == ViewLayout::plane ? std::string(brf_coordinates) + " plane" : brf_coordinates;
  const auto part = [&](const std::string& name, double BrfBand::*member, const std::string& long_name) {
    nc.variable(name, {d.band, d.view}, per_band_and_view(run.brf, nb, member), described(long_name, "1", coordinates));
  };
  part("brf", &BrfBand::brf, "canopy " + kind + ": pi L / E_h");
  part("stderr", &BrfBand::standard_error, "standard error of brf");
  part("single_leaf", &BrfBand::single_canopy,
       "part of brf: the direct sun scattered once by anything that is not ground (leaves, bark, crown facets)");
  part("single_soil", &BrfBand::single_ground, "part of brf: the direct sun scattered once by the ground");
  part("multiple", &BrfBand::multiple_and_sky,
       "part of brf: light scattered two or more times, and sky light scattered once");
}

// The energy budget as energy.csv gives it: fluxes in W, the rest as fractions of the incident flux.
void write_energy(NetcdfDataset& nc, const Experiment& x, const EnergyBudget& e, const Dimensions& d) {
  const std::size_t nb = x.bands.size(), ncomp = e.components.size();
  std::vector<double> albedo, lost, unconverged, closure, absorbed, absorbed_stderr;
  for (std::size_t b = 0; b < nb; ++b) {
    albedo.push_back(e.albedo(b));
    lost.push_back(e.lost[b] / e.incident[b]);
    unconverged.push_back(e.unconverged[b] / e.incident[b]);
    closure.push_back(e.closure(b) / e.incident[b]);
  }
  for (std::size_t c = 0; c < ncomp; ++c)
    for (std::size_t b = 0; b < nb; ++b) {
      absorbed.push_back(e.absorbed_fraction(c, b));
      if (e.has_stderr()) absorbed_stderr.push_back(e.absorbed_stderr[c][b]);
    }
  nc.variable("incident", {d.band}, e.incident,
              described("flux reaching the scene's surfaces from the sun and sky", "W", band_coordinates));
  nc.variable("nominal_incident", {d.band}, e.nominal_incident,
              described("horizontal irradiance at the top of the canopy times the tile's area", "W", band_coordinates));
  nc.variable("albedo", {d.band}, albedo,
              described("flux leaving through the top of the canopy / incident", "1", band_coordinates));
  nc.variable("absorbed", {d.component, d.band}, absorbed,
              described("flux absorbed by the component / incident", "1", "component band wavelength"));
  nc.variable("lost", {d.band}, lost,
              described("flux leaving through the bottom of the scene / incident", "1", band_coordinates));
  nc.variable(
      "unconverged", {d.band}, unconverged,
      described("flux not followed further (the last order's emission, cut paths) / incident", "1", band_coordinates));
  nc.variable("closure", {d.band}, closure,
              described("(incident - absorbed - reflected - lost - unconverged) / incident", "1", band_coordinates));
  if (!e.has_stderr()) return;
  nc.variable("albedo_stderr", {d.band}, e.albedo_stderr, described("standard error of albedo", "1", band_coordinates));
  nc.variable("absorbed_stderr", {d.component, d.band}, absorbed_stderr,
              described("standard error of absorbed", "1", "component band wavelength"));
}

void write_global_attributes(NetcdfDataset& nc, const Experiment& x, const SolverRun& run) {
  const Illumination& light = x.world.light();
  const std::string kind = light.diffuse_fraction > 0 ? "HDRF" : "BRF";
  nc.attribute("Conventions", "CF-1.10");
  const std::string title = fmt::format("canopy {} and energy budget, {}", kind, run.solution.solver);
  nc.attribute("title", x.name.empty() ? title : x.name + ": " + title);
  nc.attribute("source", fmt::format("sylva {} (git {})", SYLVA_VERSION_STRING, SYLVA_GIT_REVISION));
  nc.attribute("history", fmt::format("{:%Y-%m-%dT%H:%M:%SZ} written by sylva {}", fmt::gmtime(std::time(nullptr)),
                                      SYLVA_VERSION_STRING));
  nc.attribute("experiment", x.path.string());
  nc.attribute("experiment_text", x.source);
  nc.attribute("solver", run.solution.solver);
  nc.attribute("seed", std::to_string(x.seed));  // text: the classic model has no 64-bit integers
  nc.attribute("sun_zenith_deg", light.sun_zenith_deg);
  nc.attribute("sun_azimuth_deg", light.sun_azimuth_deg);
  nc.attribute("diffuse_fraction", light.diffuse_fraction);
}

}  // namespace

void write_brf_netcdf(const Experiment& x, const SolverRun& run, const std::filesystem::path& path) {
  NetcdfDataset nc(path);
  Dimensions d;
  d.band = nc.dimension("band", x.bands.size());
  d.view = nc.dimension("view", run.brf.size());
  d.component = nc.dimension("component", run.solution.energy.components.size());
  write_global_attributes(nc, x, run);
  write_coordinates(nc, x, run, d);
  write_brf(nc, x, run, d);
  write_energy(nc, x, run.solution.energy, d);
  write_fractions(nc, run, d);
  write_light(nc, x);
  nc.save();
}

}  // namespace sylva
