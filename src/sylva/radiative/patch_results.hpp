#pragma once
// Per-patch results of a solution, whichever solver made it: irradiance on each side, sunlit fraction and
// absorbed flux per band, as CSV (one row per patch) and as a PLY mesh with per-face properties.

#include <filesystem>

#include <sylva/radiative/solution.hpp>

namespace sylva {

// Columns: patch,component,plant,organ,area_m2,sunlit_fraction, then per band
// h_front_<band>,h_back_<band> (W/m^2) and absorbed_<band> (W). Written atomically.
void write_patch_csv(const RadiativeScene& scene, const RadiativeSolution& solution, const std::filesystem::path& path);

// The scene with the same per-patch values as face properties (sunlit_fraction, h_front_<band>, ...).
void write_patch_ply(const RadiativeScene& scene, const RadiativeSolution& solution, const std::filesystem::path& path);

}  // namespace sylva
