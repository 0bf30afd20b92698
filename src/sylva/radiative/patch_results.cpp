#include <sylva/radiative/patch_results.hpp>

#include <sylva/scene/patch_values.hpp>

namespace sylva {
namespace {

PatchValues values_of(const RadiativeScene& scene, const RadiativeSolution& sol) {
  PatchValues v;
  v.bands = &sol.bands;
  v.sunlit = sol.sunlit;
  v.irradiance = [&sol](PatchId p, Side s, std::size_t b) { return sol.H(p, s, b); };
  v.absorbed = [&sol, &scene](PatchId p, std::size_t b) { return sol.absorbed(scene, p, b); };
  return v;
}

}  // namespace

void write_patch_csv(const RadiativeScene& scene, const RadiativeSolution& sol, const std::filesystem::path& path) {
  write_patch_values_csv(scene.geometry(), values_of(scene, sol), path);
}

void write_patch_ply(const RadiativeScene& scene, const RadiativeSolution& sol, const std::filesystem::path& path) {
  write_patch_values_ply(scene.geometry(), values_of(scene, sol), path);
}

}  // namespace sylva
