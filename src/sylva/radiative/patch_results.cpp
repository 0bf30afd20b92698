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

PatchTotals::PatchTotals(const RadiativeScene& scene, const RadiativeSolution& sol)
    : bands(sol.bands.size()), area(scene.elements().patches, 0.0), sunlit(area.size(), 0.0f),
      irradiance(2 * area.size() * bands, 0.0), direct_irradiance(irradiance.size(), 0.0),
      exitance(irradiance.size(), 0.0), absorbed(area.size() * bands, 0.0) {
  const ElementMap& map = scene.elements();
  const Scene& g = scene.geometry();
  std::vector<double> lit(area.size(), 0.0);
  for (std::size_t e = 0; e < map.elements(); ++e) {
    const PatchId el = PatchId(e), p = map.patch_of(el);
    const double a = g.patch(el).area;
    area[p] += a;
    lit[p] += a * sol.sunlit[e];
    for (std::size_t b = 0; b < bands; ++b) {
      for (Side s : {Side::front, Side::back}) {
        irradiance[at(p, s, b)] += a * sol.H(el, s, b);
        if (!sol.direct_irradiance.empty()) direct_irradiance[at(p, s, b)] += a * sol.direct_irradiance[sol.at(el, s, b)];
        if (!sol.exitance.empty()) exitance[at(p, s, b)] += a * sol.B(el, s, b);
      }
      absorbed[p * bands + b] += sol.absorbed(scene, el, b);
    }
  }
  for (std::size_t p = 0; p < area.size(); ++p) {
    sunlit[p] = float(lit[p] / area[p]);
    for (std::size_t b = 0; b < bands; ++b)
      for (Side s : {Side::front, Side::back})
        for (std::vector<double>* v : {&irradiance, &direct_irradiance, &exitance}) (*v)[at(PatchId(p), s, b)] /= area[p];
  }
}

PatchValues PatchTotals::values(const BandSet& band_set) const {
  PatchValues v;
  v.bands = &band_set;
  v.patches = area.size();
  v.area = [this](PatchId p) { return area[p]; };
  v.sunlit = sunlit;
  v.irradiance = [this](PatchId p, Side s, std::size_t b) { return irradiance[at(p, s, b)]; };
  v.absorbed = [this](PatchId p, std::size_t b) { return absorbed[p * bands + b]; };
  return v;
}

void write_patch_csv(const RadiativeScene& scene, const RadiativeSolution& sol, const std::filesystem::path& path) {
  if (!scene.elements().split()) return write_patch_values_csv(scene.geometry(), values_of(scene, sol), path);
  const PatchTotals totals(scene, sol);
  write_patch_values_csv(scene.geometry(), totals.values(sol.bands), path);
}

void write_patch_ply(const RadiativeScene& scene, const RadiativeSolution& sol, const std::filesystem::path& path) {
  write_patch_values_ply(scene.geometry(), values_of(scene, sol), path);
}

}  // namespace sylva
