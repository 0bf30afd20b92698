#pragma once
// A check of a solution's direct sun against an independent count: the direct flux its patches receive
// (E_dir x area, summed per component) against what stratified sun rays through the top of the tile hit.
// A solver that samples the sun too coarsely on large patches (16 shadow rays for a 2 m^2 soil triangle)
// misses the nominal flux by percents; this says so, naming the components. Fluxes in W.

#include <string>
#include <vector>

#include <sylva/radiative/solution.hpp>

namespace sylva {

struct SunFluxCheck {
  double top = 0;                   // E_sun cos(theta_s) x tile area in the first band: the flux through the top
  std::vector<std::string> components;
  std::vector<double> solution;     // per component: the solution's direct flux, first band
  std::vector<double> reference;    // per component: top x the share of the sun rays that hit it first
  double reference_stderr = 0;      // of a component's reference, at most (binomial, without stratification)
  std::string warning;              // empty when every component is within the tolerance of the top flux
};

// `rays` sun rays stratified over the tile, from above the scene along -sun. A component differs when
// |solution - reference| > tolerance x top and more than 4 reference standard errors.
SunFluxCheck check_sun_flux(const RadiativeScene& scene, const RadiativeSolution& solution, double tolerance = 0.005,
                            int rays = 1 << 16, std::uint64_t seed = 1);

}  // namespace sylva
