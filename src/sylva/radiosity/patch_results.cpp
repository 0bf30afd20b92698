#include <sylva/radiosity/patch_results.hpp>

#include <sylva/scene/patch_values.hpp>

namespace sylva {
namespace {

PatchValues values_of(const Scene& scene, const std::vector<const ComponentOptics*>& optics, const RadiositySolution& sol) {
  PatchValues v;
  v.bands = &sol.bands;
  v.sunlit = sol.direct.sunlit;
  v.irradiance = [&sol](PatchId p, Side s, std::size_t b) { return sol.H(p, s, b); };
  v.absorbed = [&sol, &scene, &optics](PatchId p, std::size_t b) { return sol.absorbed(scene, optics, p, b); };
  return v;
}

}  // namespace

void write_patch_csv(const Scene& scene, const OpticalTable& table, const RadiositySolution& sol,
                     const std::filesystem::path& path) {
  const auto optics = table.resolve(scene);
  write_patch_values_csv(scene, values_of(scene, optics, sol), path);
}

void write_patch_ply(const Scene& scene, const OpticalTable& table, const RadiositySolution& sol,
                     const std::filesystem::path& path) {
  const auto optics = table.resolve(scene);
  write_patch_values_ply(scene, values_of(scene, optics, sol), path);
}

}  // namespace sylva
