#pragma once
// The solution of a scene's radiation regime: what every solver produces (hit-list and dense radiosity,
// radiosity/; photon tracing, photon/) and what every consumer reads (the BRF sensor through its radiance
// field, sensors/; the energy and per-patch tables).
//
// Per side and band, arrays are indexed (2 * patch + side) * bands + band; side 0 is the front (the side
// the patch normal points to), 1 the back. Irradiances and exitances in W/m^2, averaged over the side.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <sylva/core/spectral.hpp>
#include <sylva/radiative/brf_view.hpp>
#include <sylva/radiative/energy.hpp>
#include <sylva/radiative/radiative_scene.hpp>

namespace sylva {

// Work a radiosity solver did.
struct RadiosityReport {
  int rays_per_side = 0;            // K, as rounded up to the stratification grid
  int iterations = 0;               // orders of scattering summed (dense: sweeps)
  double chebyshev_rho = 0;          // the largest spectral radius a band's Chebyshev steps used; 0: none did
  std::vector<double> residual;     // last relative change of total exitance, per band
  bool converged = false;
  std::uint64_t form_factor_rays = 0, sun_rays = 0;
  // Form-factor rays drawn again because they met the inside of a closed solid (radiosity/form_factors.hpp).
  std::uint64_t buried_rays = 0;
  std::size_t form_factor_bytes = 0;  // hit lists, or the dense matrix
  double seconds_form_factors = 0, seconds_sun = 0, seconds_iteration = 0;
  double seconds_inversion = 0;  // of seconds_form_factors: the rays' targets made per-receiver lists
  // Over several ranks (docs/distributed.md): how many, and the bytes this rank received from the others
  // while building the hit lists and over all orders (with the final solution). form_factor_bytes is this
  // rank's.
  int ranks = 1;
  std::uint64_t exchanged_bytes_form_factors = 0, exchanged_bytes_iteration = 0;
};

// Work the photon tracer did.
struct PhotonReport {
  std::uint64_t photons = 0, batches = 0;
  std::uint64_t collisions = 0;       // scattering events (patch hits) of all paths
  std::uint64_t path_rays = 0;        // closest-hit rays: the photons' flights
  std::uint64_t visibility_rays = 0;  // occlusion rays of the local estimates
  double seconds = 0;
};

struct RadiativeSolution {
  BandSet bands;
  std::size_t patch_count = 0;
  std::vector<double> irradiance;         // H: all light arriving on the side (sun, sky, scattered)
  std::vector<double> direct_irradiance;  // E_dir: the unscattered sun
  std::vector<double> exitance;           // B: all light leaving the side, what returns to it and is emitted again included
  std::vector<double> first_exitance;     // B1: the direct sun scattered once, as first emitted (single scattering)
  // Per side: 1 / (1 - f), f the share of the side's emission that its caster returns to it (a porous
  // crown facet's, raycast/ray.hpp HitKind::returned), emitted again; empty when no side has returns.
  std::vector<double> re_emission;
  std::vector<float> sunlit;              // per patch: the fraction of its area in the sun, [0, 1]
  EnergyBudget energy;
  // The BRF toward the views the solver was given, when it estimates it itself as it goes (photon
  // tracing's local estimates); empty otherwise (the BRF sensor then computes it from this field).
  std::vector<BrfView> brf_estimates;
  std::string solver;                     // "radiosity", "dense radiosity", "photon"
  std::optional<RadiosityReport> radiosity;
  std::optional<PhotonReport> photon;

  std::size_t side(PatchId p, Side s) const { return 2 * std::size_t(p) + (s == Side::back ? 1 : 0); }
  std::size_t at(PatchId p, Side s, std::size_t band) const { return side(p, s) * bands.size() + band; }
  double H(PatchId p, Side s, std::size_t b) const { return irradiance[at(p, s, b)]; }
  double B(PatchId p, Side s, std::size_t b) const { return exitance[at(p, s, b)]; }
  // Absorbed flux of a patch over both sides, W.
  double absorbed(const RadiativeScene& scene, PatchId p, std::size_t band) const;
  // Whether a side's emission is partly returned to it (re_emission above 1).
  bool re_emits(std::size_t side) const { return !re_emission.empty() && re_emission[side] > 1; }
};

// B from H for every patch with the scene's optics: B_front = rho_f H_front + tau_b H_back and
// B_back = rho_b H_back + tau_f H_front (reflection returns light to the side it arrived on,
// transmission passes it to the other). `h` and the result are per side and band as above.
std::vector<double> scatter_once(const RadiativeScene& scene, const std::vector<double>& h);

// Absorbed flux per component and band, W: sum over patches of A (1 - rho - tau) H on each side.
std::vector<std::vector<double>> absorbed_by_component(const RadiativeScene& scene, const std::vector<double>& irradiance);

}  // namespace sylva
