#include <sylva/experiment/output/plots.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include <sylva/experiment/output/plot.hpp>

namespace sylva {
namespace {

std::string band_label(const Band& b) { return fmt::format("{} {:g} nm", b.name, b.centre_nm); }

// The two solvers' BRFs as a relative difference per band, with +-1 combined standard error.
// The azimuths of the planes the views lie in, in the order they first appear.
std::vector<double> planes_of(const std::vector<ViewDirection>& views) {
  std::vector<double> out;
  for (const ViewDirection& v : views) {
    const double p = plane_of(v);
    if (std::find_if(out.begin(), out.end(), [&](double q) { return std::abs(q - p) < 1e-9; }) == out.end()) out.push_back(p);
  }
  return out;
}

// A series' label: the band's, and with several planes the band's name and the plane's azimuth.
std::string series_label(const Experiment& x, std::size_t band, const std::vector<double>& planes, double plane) {
  return planes.size() < 2 ? band_label(x.bands[band]) : fmt::format("{}, az {:g}", x.bands[band].name, plane);
}

bool in_plane(const ViewDirection& v, double plane) { return std::abs(plane_of(v) - plane) < 1e-9; }

// The series' points in order of view zenith (a list of zeniths may be given in any order).
void sort_by_x(PlotSeries& s) {
  std::vector<std::size_t> order(s.x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
  PlotSeries sorted{s.label, {}, {}, {}};
  for (std::size_t i : order) {
    sorted.x.push_back(s.x[i]);
    sorted.y.push_back(s.y[i]);
    if (!s.error.empty()) sorted.error.push_back(s.error[i]);
  }
  s = std::move(sorted);
}

// One series per plane and band, its points in order of view zenith: point(row, band) gives a row's
// (value, error) in the band, or nothing when the row is not the band's.
template <typename Row, typename Point>
std::vector<PlotSeries> series_per_plane(const Experiment& x, const std::vector<Row>& rows, Point&& point) {
  std::vector<PlotSeries> out;
  const std::vector<double> planes = planes_of(x.views);
  for (double plane : planes)
    for (std::size_t b = 0; b < x.bands.size(); ++b) {
      PlotSeries s;
      s.label = series_label(x, b, planes, plane);
      for (const Row& r : rows) {
        const std::optional<std::pair<double, double>> y = point(r, b);
        if (!y || !in_plane(r.view, plane)) continue;
        s.x.push_back(r.view.vza_deg);
        s.y.push_back(y->first);
        s.error.push_back(y->second);
      }
      sort_by_x(s);
      out.push_back(std::move(s));
    }
  return out;
}

std::string zenith_axis(const Experiment& x) {
  return planes_of(x.views).size() > 1 ? "view zenith (degrees; > 0 toward the plane's azimuth)"
                                       : "view zenith (degrees; > 0 on the sun's side)";
}

std::string brf_kind(const Experiment& x) { return x.world.light().diffuse_fraction > 0 ? "HDRF" : "BRF"; }


}  // namespace

void write_compare_plot(const Experiment& x, const std::vector<SolverComparison>& rows, const std::filesystem::path& png) {
  PlotSpec p;
  p.title = fmt::format("{}: radiosity against photon tracing, sun zenith {:g}", x.name, x.world.light().sun_zenith_deg);
  p.x_label = zenith_axis(x);
  p.y_label = "(radiosity - photon) / photon, %";
  p.series = series_per_plane(x, rows, [](const SolverComparison& c, std::size_t b) -> std::optional<std::pair<double, double>> {
    if (c.band != b || !(c.brf_photon > 0)) return std::nullopt;
    return std::pair{100 * c.difference / c.brf_photon, 100 * c.combined_stderr / c.brf_photon};
  });
  p.marker_x = x.world.light().sun_zenith_deg;
  p.marker_label = "sun";
  write_plot(p, png);
}


void write_brf_plot(const Experiment& x, const std::vector<BrfView>& brf, const std::filesystem::path& png,
                    const std::filesystem::path& svg) {
  const Illumination& light = x.world.light();
  PlotSpec p;
  p.title = fmt::format("{}: BRF, sun zenith {:g}, azimuth {:g}", x.name, light.sun_zenith_deg, light.sun_azimuth_deg);
  p.x_label = zenith_axis(x);
  p.y_label = brf_kind(x);
  p.series = series_per_plane(x, brf, [](const BrfView& v, std::size_t b) -> std::optional<std::pair<double, double>> {
    return std::pair{v.bands[b].brf, v.bands[b].standard_error};
  });
  p.marker_x = light.sun_zenith_deg;
  p.marker_label = "sun";
  write_plot(p, png, svg);
}

// A hemispherical grid: one polar map per band.
void write_polar_plot(const Experiment& x, const std::vector<BrfView>& brf, std::size_t b, const std::filesystem::path& path) {
  const Illumination& light = x.world.light();
  PolarSpec p;
  p.title = fmt::format("{}: {}, sun zenith {:g}, azimuth {:g}", x.name, band_label(x.bands[b]), light.sun_zenith_deg,
                        light.sun_azimuth_deg);
  p.value_label = brf_kind(x);
  for (const BrfView& v : brf) {
    p.zenith.push_back(v.view.zenith_deg());
    p.azimuth.push_back(v.view.vaa_deg);
    p.value.push_back(v.bands[b].brf);
  }
  p.zenith_step = x.grid_zenith_step;
  p.azimuth_step = x.grid_azimuth_step;
  p.marker = std::pair{light.sun_zenith_deg, light.sun_azimuth_deg};
  write_polar_plot(p, path);
}
}  // namespace sylva
