#pragma once
// The energy budget of a solution: fluxes over the tile in W (irradiance x area), per band.

#include <cstddef>
#include <string>
#include <vector>

namespace sylva {

struct EnergyBudget {
  std::vector<double> nominal_incident;  // E_h x tile area: what the sources send
  std::vector<double> incident;          // what the patches receive from the sources (sun and sky)
  std::vector<double> reflected;         // scattered out through the top, to the sky
  std::vector<double> lost;              // left through the bottom of the scene (no ground below)
  std::vector<double> unconverged;       // not followed further: the last residual's emission (either sign with Chebyshev steps), or cut paths
  std::vector<std::vector<double>> absorbed;  // [component][band]
  std::vector<std::string> components;
  // Monte Carlo solvers (photon tracing): standard errors of albedo(b) and absorbed_fraction(c, b).
  // Empty for a deterministic solution of its discrete system (radiosity).
  std::vector<double> albedo_stderr;                 // [band]
  std::vector<std::vector<double>> absorbed_stderr;  // [component][band]

  double albedo(std::size_t band) const { return incident[band] > 0 ? reflected[band] / incident[band] : 0.0; }
  double absorbed_fraction(std::size_t component, std::size_t band) const {
    return incident[band] > 0 ? absorbed[component][band] / incident[band] : 0.0;
  }
  // incident - (absorbed + reflected + lost + unconverged): zero to round-off for radiosity, within its
  // noise for photon tracing.
  double closure(std::size_t band) const;
  bool has_stderr() const { return !albedo_stderr.empty(); }
};

}  // namespace sylva
