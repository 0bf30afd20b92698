#pragma once
// Pictures of the scene: radiance images from a solution's radiance field, seen from a direction over the
// periodic tile (rays through a grid of ground points, parallel to the view: an orthorectified image
// whose mean is the BRF), written as false-colour or true-colour PNG files.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <sylva/sensors/radiance.hpp>
#include <sylva/radiative/view.hpp>

namespace sylva {

struct RadianceImage {
  int width = 0, height = 0;
  std::size_t bands = 0;
  std::vector<float> value;  // pi L / E_h, [(row * width + column) * bands + band]; row 0 is north
  float at(int row, int col, std::size_t band) const { return value[(std::size_t(row) * width + col) * bands + band]; }
};

// One ray per pixel through the pixel centre on the ground plane z = 0, parallel to -view, over the tile.
RadianceImage render_radiance(const RadianceField& field, const ViewDirection& view, int width, int height);

// Writes one band as false colour (a perceptual blue-to-yellow ramp, 0 to the 99th percentile), or
// three bands as true colour (same gain for all three, sRGB gamma). The file is written atomically.
void write_false_colour_png(const RadianceImage& image, std::size_t band, const std::filesystem::path& path);
// Writes 8-bit RGB pixels, row by row from the top, as a PNG (atomically).
void write_rgb_png(int width, int height, const std::vector<std::array<std::uint8_t, 3>>& rgb,
                   const std::filesystem::path& path);

void write_true_colour_png(const RadianceImage& image, std::size_t red, std::size_t green, std::size_t blue,
                           const std::filesystem::path& path);

}  // namespace sylva
