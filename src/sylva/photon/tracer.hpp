#pragma once
// Forward Monte Carlo photon tracing of a scene: the independent check of the radiosity solver
// (docs/photon.md). It shares only the radiative scene (geometry, optics, light, caster) with radiosity/.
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
// photon, split into canopy and ground (one-sided components) as the radiosity BRF is.
//
// A photon the caster returns to the side it left (HitKind::returned: a porous crown facet) has not
// interacted: it is emitted again from the same point and side (raycast/emission.hpp), with the local
// estimates of that emission (chi = 1, counted as multiple scattering), and no absorption.
//
// The solution's per-side fields are estimates too: the irradiance from the flux of every arrival, the
// direct irradiance from the sun photons' first arrivals, the exitances from both by the patch optics.
//
// Standard errors: photons are traced in batches of `photons_per_batch`, each a complete, independent
// estimate with its own random stream Rng::for_task(seed, batch); the error is the spread of the batch
// means. Batches are the parallel tasks, so results do not depend on the number of threads. Over several
// ranks (core/distributed.hpp) each rank traces a block of consecutive batches; the batches' tallies are
// then shared and the per-side fixed-point tallies summed exactly, so every rank holds the whole solution,
// the same bits for any number of ranks.

#include <cstdint>
#include <span>

#include <sylva/core/options.hpp>
#include <sylva/radiative/solver.hpp>

namespace sylva {

struct PhotonOptions {
  std::uint64_t photons = 1u << 20;  // photons in all, rounded up to whole batches; one pass for every band
  int photons_per_batch = 4096;      // >= 16; at least 2 batches are needed for standard errors
  std::uint64_t seed = 1;            // the experiment's seed
  std::uint64_t stream = 0;          // another stream gives an independent replicate of the same run
  int max_scatterings = 100000;      // a path is cut after this many collisions (its weight: unconverged)

  std::uint64_t batches() const;  // photons / photons_per_batch, rounded up, at least 2
  std::uint64_t traced() const { return batches() * std::uint64_t(photons_per_batch); }  // photons traced
  bool operator==(const PhotonOptions&) const = default;
  // Throws InputError naming the value when one is out of range (photon_options()).
  void validate() const;
};

// The user-settable options and their ranges: the `photon:` section of an experiment (core/options.hpp).
std::span<const Option<PhotonOptions>> photon_options();

// Traces the photons and evaluates the local estimates toward `views` (may be empty: energy only); the
// solution's brf_estimates hold them, with standard errors; its energy budget has standard errors too
// (budget terms as the radiosity solver's, each a Monte Carlo estimate, so closure() is zero within its
// noise only: the roulette conserves energy on average). Shows progress (of this rank's photons).
// Collective over the active ranks. Throws InputError on invalid options or a scene without patches or
// bands.
RadiativeSolution trace_photons(const RadiativeScene& scene, std::span<const ViewDirection> views,
                                const PhotonOptions& options);

// The bytes the tracer will hold beside the scene for `views` views (the run's memory estimate): per-batch
// tallies of every view and component, per band, for the standard errors; fixed-point accumulators per patch
// side and band; the solution's per-side arrays.
std::uint64_t estimate_photon_bytes(const RadiativeScene& scene, std::size_t views, const PhotonOptions& options);

class PhotonTracer final : public Solver {
 public:
  explicit PhotonTracer(PhotonOptions options);  // throws InputError for invalid options
  const char* name() const override { return "photon"; }
  RadiativeSolution solve(const RadiativeScene& scene, std::span<const ViewDirection> views = {}) override {
    return trace_photons(scene, views, m_options);
  }
  const PhotonOptions& options() const { return m_options; }

 private:
  PhotonOptions m_options;
};

}  // namespace sylva
