#pragma once
// Per-patch results of any solver, written the same way: irradiance on each side, sunlit fraction and
// absorbed flux per band, as CSV (one row per patch) and as a PLY mesh with per-face properties.

#include <filesystem>
#include <functional>
#include <span>

#include <sylva/core/spectral.hpp>
#include <sylva/scene/scene.hpp>

namespace sylva {

struct PatchValues {
  const BandSet* bands = nullptr;
  std::size_t patches = 0;                                         // rows of the CSV: 0 for every patch of the scene
  std::function<double(PatchId)> area;                             // m^2; empty: the scene's patch area
  std::span<const float> sunlit;                                   // per patch, in [0, 1]
  std::function<double(PatchId, Side, std::size_t band)> irradiance;  // W/m^2 on that side
  std::function<double(PatchId, std::size_t band)> absorbed;          // W
};

// Columns: patch,component,plant,organ,area_m2,sunlit_fraction, then per band
// h_front_<band>,h_back_<band> (W/m^2) and absorbed_<band> (W). Written atomically.
void write_patch_values_csv(const Scene& scene, const PatchValues& values, const std::filesystem::path& path);

// The scene with the same values as face properties (sunlit_fraction, h_front_<band>, ...).
void write_patch_values_ply(const Scene& scene, const PatchValues& values, const std::filesystem::path& path);

}  // namespace sylva
