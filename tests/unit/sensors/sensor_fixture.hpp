#pragma once
// A flat one-band soil under the sun and a solution written by hand, so that the sensors are tested
// against what they read from a solution, not against a solver.

#include <sylva/radiative/radiative_scene.hpp>
#include <sylva/radiative/solution.hpp>
#include <sylva/scene/ground.hpp>

#include "support/paper.hpp"

namespace sylva::test {

constexpr double soil_rho = 0.3;

// A 2 m x 2 m tile of 0.5 m soil facets, reflectance 0.3 in one band, the sun at zenith 30 and a share
// `diffuse` of sky light.
inline RadiativeScene flat_soil(double diffuse = 0) {
  Scene s(Tile::centred(2, 2));
  add_ground(s, s.add_component("soil"), 0.5);
  OpticalTable t(BandSet({{"nir", 867, {}}}));
  t.add(ComponentOptics::ground("soil", {soil_rho}));
  return RadiativeScene(std::move(s), std::move(t), light(30, diffuse));
}

// A solution of `world` in which every side leaves `b` and first leaves `b1` (W/m^2 per W/m^2 of E_h), sunlit.
inline RadiativeSolution uniform_solution(const RadiativeScene& world, double b, double b1) {
  RadiativeSolution s;
  s.bands = world.bands();
  s.patch_count = world.geometry().patch_count();
  const std::size_t n = 2 * s.patch_count * s.bands.size();
  s.irradiance.assign(n, 1.0);
  s.direct_irradiance.assign(n, 1.0);
  s.exitance.assign(n, b);
  s.first_exitance.assign(n, b1);
  s.sunlit.assign(s.patch_count, 1.0f);
  s.solver = "by hand";
  return s;
}

}  // namespace sylva::test
