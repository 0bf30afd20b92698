#pragma once
// Per-patch results of a solution, whichever solver made it: irradiance on each side, sunlit fraction and
// absorbed flux per band, as CSV (one row per patch) and as a PLY mesh with per-face properties.

#include <filesystem>
#include <vector>

#include <sylva/radiative/solution.hpp>

namespace sylva {

struct PatchValues;

// A solution's values per input patch, its elements gathered (scene/elements.hpp): areas summed,
// irradiances, exitance and sunlit fraction area-weighted, absorbed flux summed. Patch p's side s, band b at at(p, s, b).
struct PatchTotals {
  PatchTotals(const RadiativeScene& scene, const RadiativeSolution& solution);
  std::size_t at(PatchId p, Side s, std::size_t band) const {
    return (2 * std::size_t(p) + (s == Side::back ? 1 : 0)) * bands + band;
  }
  PatchValues values(const BandSet& band_set) const;  // for the writers; refers to this object

  std::size_t bands;
  std::vector<double> area;        // m^2
  std::vector<float> sunlit;       // [0, 1]
  std::vector<double> irradiance, direct_irradiance, exitance;  // W/m^2
  std::vector<double> absorbed;    // W, [patch * bands + band]
};

// One row per input patch (elements gathered). Columns: patch,component,plant,organ,area_m2,sunlit_fraction,
// then per band h_front_<band>,h_back_<band> (W/m^2) and absorbed_<band> (W). Written atomically.
void write_patch_csv(const RadiativeScene& scene, const RadiativeSolution& solution, const std::filesystem::path& path);

// The scene with the same values as face properties (sunlit_fraction, h_front_<band>, ...), per element:
// where a patch was split, its elements' own values (patch_id is the element's id, see ElementMap).
void write_patch_ply(const RadiativeScene& scene, const RadiativeSolution& solution, const std::filesystem::path& path);

}  // namespace sylva
