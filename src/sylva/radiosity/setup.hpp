#pragma once
// Internal to radiosity/: what the hit-list solver (solver.cpp) and the dense-matrix solver (dense.cpp)
// both do around their iterations, so that the two solve the same equations from the same code.
// Arrays are [side][band] with side = 2 * patch + (0 front, 1 back), or [patch][band]. W/m^2.

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include <sylva/core/parallel.hpp>
#include <sylva/radiative/patch_optics.hpp>
#include <sylva/radiative/solution.hpp>
#include <sylva/radiosity/partition.hpp>
#include <sylva/radiosity/solver.hpp>
#include <sylva/radiosity/sunlit.hpp>

namespace sylva::radiosity_detail {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What depends on the geometry only, kept from one solve to the next: the scene last solved (whose
// geometry the solver's form factors describe) and the sunlit fractions for the last sun.
class GeometryCache {
 public:
  // Whether the form factors must be built for this scene (another geometry, or other emitting sides);
  // the scene and its emitting sides are remembered either way.
  bool needs_form_factors(const RadiativeScene& scene, const std::vector<std::uint8_t>& emits);
  // The sunlit fractions of the scene's sun, computed when the geometry or the sun changed.
  const DirectSun& direct_sun(const RadiativeScene& scene, const RadiosityOptions& options);
  // The scene's patches split over the active ranks (radiosity/partition.hpp), made again when the geometry
  // or the number of ranks changed.
  const PatchPartition& partition(const RadiativeScene& scene);
  double seconds_sun() const { return m_seconds_sun; }

 private:
  std::optional<RadiativeScene> m_scene;
  std::vector<std::uint8_t> m_emits;
  std::optional<RadiativeScene> m_sun_scene;
  DirectSun m_direct;
  double m_seconds_sun = 0;
  std::optional<RadiativeScene> m_partition_scene;
  std::optional<PatchPartition> m_partition;
};

// The sides that cast form-factor rays: all but the black backs of one-sided components (soil).
std::vector<std::uint8_t> emitting_sides(const RadiativeScene& scene);

// Throws InputError for an empty scene or no bands.
void check_solvable(const RadiativeScene& scene);

std::vector<double> patch_areas(const Scene& scene);

// A solution begun: bands, sunlit fractions, and the energy's nominal and incident fluxes; h0 = E_dir + E_sky V
// per side, V = sky_view(side) the side's sky view. The direct irradiance and B1 are made by end_solution, so
// that the iteration does not hold them.
template <typename SkyView>
RadiativeSolution begin_solution(const RadiativeScene& scene, const DirectSun& sun, SkyView&& sky_view,
                                 std::vector<double>& h0);

// Ends it: the direct sun's terms (the direct irradiance E_dir and its first-order exitance B1) and the absorbed
// flux per component from the final irradiance.
void end_solution(const RadiativeScene& scene, const PatchOptics& optics, const DirectSun& sun, RadiativeSolution& solution);

// The direct sun's terms alone: `solution.direct_irradiance` and `solution.first_exitance` made from the
// sunlit fractions, the same doubles end_solution makes.
void add_direct_terms(const RadiativeScene& scene, const PatchOptics& optics, const DirectSun& sun, RadiativeSolution& solution);

// B = S h over all patches, in parallel (PatchOptics::scatter).
void scatter_all(const PatchOptics& optics, const std::vector<double>& h, std::vector<double>& b);

// The sources of every side, h0 = E_dir + E_sky V (E_dir from the sun on its sunlit part, V the sky view).
std::vector<double> source_irradiance(const RadiativeScene& scene, const DirectSun& sun, const std::vector<double>& sky_view);

template <typename SkyView>
RadiativeSolution begin_solution(const RadiativeScene& scene, const DirectSun& sun, SkyView&& sky_view,
                                 std::vector<double>& h0) {
  const std::size_t sides = 2 * scene.geometry().patch_count();
  std::vector<double> view(sides);
  for (std::size_t s = 0; s < sides; ++s) view[s] = sky_view(s);
  RadiativeSolution sol;
  sol.bands = scene.bands();
  sol.patch_count = scene.geometry().patch_count();
  sol.sunlit = sun.sunlit;
  h0 = source_irradiance(scene, sun, view);
  std::vector<double>().swap(view);
  const Scene& g = scene.geometry();
  const std::size_t n = g.patch_count(), nb = scene.bands().size();
  EnergyBudget& e = sol.energy;
  e.components.assign(g.components().begin(), g.components().end());
  e.nominal_incident.resize(nb);
  for (std::size_t k = 0; k < nb; ++k) e.nominal_incident[k] = scene.light().horizontal(k) * g.tile().area();
  e.incident = parallel_sum_chunks(n, nb, 4096, [&](std::size_t b, std::size_t en, double* out) {
    for (std::size_t i = b; i < en; ++i) {
      const double a = g.patch(PatchId(i)).area;
      for (std::size_t k = 0; k < nb; ++k) out[k] += a * (h0[(2 * i) * nb + k] + h0[(2 * i + 1) * nb + k]);
    }
  });
  e.reflected.assign(nb, 0.0);
  e.lost.assign(nb, 0.0);
  e.unconverged.assign(nb, 0.0);
  return sol;
}

}  // namespace sylva::radiosity_detail
