#pragma once
// Line plots of results (BRF against view zenith, normal differences), drawn with cairo to PNG and SVG.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sylva {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::vector<double> error;  // optional: +- error bars, same length as y
};

struct PlotSpec {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::optional<double> marker_x;   // a dashed vertical line (the sun's zenith)
  std::string marker_label;
  int width = 900, height = 600;    // pixels (PNG); points (SVG)
};

// A hemispherical plot: one value per view direction (zenith, azimuth in degrees), drawn as a polar map
// with north up and east to the right (azimuth clockwise from north), zenith growing outward, and a
// colour bar. `zenith_step` and `azimuth_step` are the grid's spacing (each view fills its cell).
struct PolarSpec {
  std::string title, value_label;
  std::vector<double> zenith, azimuth, value;
  double zenith_step = 5, azimuth_step = 15;
  std::optional<std::pair<double, double>> marker;  // (zenith, azimuth) of the sun
  int size = 700;
};
void write_polar_plot(const PolarSpec& spec, const std::filesystem::path& png);

// Writes the plot to `png` and `svg`, each if not empty and atomically. Throws IoError on failure.
void write_plot(const PlotSpec& spec, const std::filesystem::path& png, const std::filesystem::path& svg = {});

}  // namespace sylva
