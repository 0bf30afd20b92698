#pragma once
// Forward Monte Carlo photon tracing of a scene: the independent check of the radiosity solver
// (docs/photon.md). It shares only the scene, its optics and the ray caster with radiosity/.
//
// Photons enter through the top of the periodic tile, uniformly over its whole area: from the sun along
// -sun, and, with a diffuse sky, from an isotropic sky (cosine-weighted downward directions). At a patch
// they are scattered by the bi-Lambertian optics of the side they arrive on: reflected into that side's
// hemisphere or transmitted into the other's, cosine-weighted about the normal. They leave through the
// top (reflected) or the bottom (lost).
//
// All bands in one pass: a photon follows one path and carries one weight per band. Each collision
// absorbs w_b (1 - rho_b - tau_b) by weight (the expected-value estimator); the scattering event is chosen
// with band-independent probabilities and the band weights are divided by them, so every band stays
// unbiased: the photon survives with probability q = min(1, max_b w_b (rho_b + tau_b)) (Russian
// roulette), then is reflected with probability p_r = sum w rho / sum w (rho + tau), else transmitted;
// the weights become w_b rho_b / (q p_r) or w_b tau_b / (q (1 - p_r)). The NIR then scatters nearly as in
// nature while the visible weights decay along the same path, so both keep a small variance.
//
// BRF by the local (next-event) estimate: every collision at x, arriving on side s with weights w_b,
// sends toward each view v, if a visibility ray from x toward v reaches the sky, the contribution
//   dBRF_b = W w_b chi_b |n . v| / mu_v,
// W the photon's share of the incident flux E_h A, chi_b = rho_b^s when v is on side s, else tau_b^s,
// mu_v = cos(view zenith) (derivation in docs/photon.md). Single scattering is the first collision of a sun
// photon, split into leaf and soil (one-sided components) as the radiosity BRF is.
//
// A photon the caster returns to the side it left (ray.hpp, is_return: a porous crown facet) has not
// interacted: it is emitted again from the same point and side, with the local estimates of that
// emission (chi = 1, counted as multiple scattering), and no absorption.
//
// Standard errors: photons are traced in batches of `photons_per_batch`, each a complete, independent
// estimate with its own random stream Rng::for_task(seed, batch); the error is the spread of the batch
// means. Batches are the parallel tasks, so results do not depend on the number of threads.

#include <cstdint>
#include <sylva/core/progress.hpp>
#include <sylva/radiosity/illumination.hpp>
#include <sylva/radiosity/solver.hpp>
#include <sylva/raycast/ray_caster.hpp>
#include <sylva/scene/optics.hpp>
#include <sylva/scene/scene.hpp>
#include <sylva/sensors/brf.hpp>
#include <sylva/sensors/view.hpp>
#include <vector>

namespace sylva {

struct PhotonOptions {
  std::uint64_t photons = 1u << 20;  // photons in all, rounded up to whole batches; one pass for every band
  int photons_per_batch = 4096;      // >= 16; at least 2 batches are needed for standard errors
  std::uint64_t seed = 1;            // the experiment's seed
  std::uint64_t stream = 0;          // another stream gives an independent replicate of the same run
  int max_scatterings = 100000;      // a path is cut after this many collisions (its weight: unconverged)

  std::uint64_t batches() const;  // photons / photons_per_batch, rounded up, at least 2
  std::uint64_t traced() const { return batches() * std::uint64_t(photons_per_batch); }  // photons traced
};

struct PhotonSolution {
  BandSet bands;
  std::size_t patch_count = 0;
  // Orthographic BRF over the whole tile per view (with a diffuse sky, the HDRF). fractions is not
  // estimated (zero): it describes what a view ray sees, which photons do not trace.
  std::vector<BrfView> brf;
  // The same budget as the radiosity solver's, in W over the tile: incident = what reaches a patch from the
  // sources (photons whose first flight ends on a patch), reflected = to the sky, lost = through the bottom
  // after a collision, unconverged = weight of paths cut at max_scatterings. Each term is a Monte Carlo
  // estimate, so closure() is zero only within its noise (the roulette conserves energy on average).
  EnergyBudget energy;
  std::vector<double> albedo_stderr;                 // per band, of energy.albedo(b)
  std::vector<std::vector<double>> absorbed_stderr;  // [component][band], of energy.absorbed_fraction(c, b)
  // Per side and band, index (2 * patch + side) * bands + band, W/m^2: irradiance on the side (all orders).
  std::vector<double> irradiance;
  std::vector<float> sunlit;  // per patch: direct sun flux / (E_sun |n . sun| area), an estimate of its sunlit fraction

  std::uint64_t photons = 0, batches = 0;
  std::uint64_t collisions = 0;       // scattering events (patch hits) of all paths
  std::uint64_t path_rays = 0;        // closest-hit rays: the photons' flights
  std::uint64_t visibility_rays = 0;  // occlusion rays of the local estimates
  double seconds = 0;

  std::size_t at(PatchId p, Side s, std::size_t band) const {
    return (2 * std::size_t(p) + (s == Side::back ? 1 : 0)) * bands.size() + band;
  }
  double H(PatchId p, Side s, std::size_t b) const { return irradiance[at(p, s, b)]; }
  // Absorbed flux of a patch, W, both sides.
  double absorbed(const Scene& scene, const std::vector<const ComponentOptics*>& optics, PatchId p,
                  std::size_t b) const;
};

// Traces the photons and evaluates the local estimates toward `views` (may be empty: energy only).
// Throws InputError on invalid options, illumination or optics.
PhotonSolution trace_photons(const Scene& scene, const RayCaster& caster, const OpticalTable& optics,
                             const Illumination& light, const std::vector<ViewDirection>& views,
                             const PhotonOptions& options, Progress* progress = nullptr);

}  // namespace sylva
