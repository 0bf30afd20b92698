#pragma once
// The radiosity solution of a scene's radiation regime (docs/physics.md, "Radiosity").
//
// Every patch has two sides. With H the irradiance on a side and B its exitance (W/m^2), per band:
//   B_front = rho_front H_front + tau_back H_back,   B_back = rho_back H_back + tau_front H_front
// (reflection returns light to the side it arrived on, transmission passes it to the other side; the
// paper's eq. 2 chooses rho or tau by the relative orientation of the sides). The irradiance is
//   H_j = E_dir,j + E_sky V_j + sum_i F(j <- i) B_i,
// E_dir from the sun on the patch's sunlit part, V_j the side's sky view, F from Monte Carlo hit lists
// (radiosity/form_factors.hpp). The series is summed order by order (Jacobi on the increments) for all
// bands together until the relative change of the total exitance is below the tolerance in every band.
// A ray that a caster returns to the side it left (a porous crown facet's emission, crowns/porous_caster.hpp)
// is no interaction: that side emits the light again, a share f of every emission, so its exitance is
// what it scatters divided by 1 - f (the returns' geometric series), and only rays that leave carry it.
// Every ray carries an equal share of its side's flux, so the discrete model conserves energy exactly:
// absorbed + reflected + lost + unconverged = incident, to round-off.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <sylva/core/spectral.hpp>
#include <sylva/radiosity/form_factors.hpp>
#include <sylva/radiosity/illumination.hpp>
#include <sylva/radiosity/sunlit.hpp>
#include <sylva/raycast/ray_caster.hpp>
#include <sylva/scene/optics.hpp>
#include <sylva/scene/scene.hpp>

namespace sylva {

struct RadiosityOptions {
  FormFactorOptions form_factors;  // rays per side and seed
  int sun_samples = 16;            // shadow rays per patch, stratified
  double tolerance = 1e-6;         // relative change of total exitance that ends the iteration
  int max_iterations = 10000;
};

// Fluxes over the tile in W (irradiance x area), per band.
struct EnergyBudget {
  std::vector<double> nominal_incident;  // E_h x tile area: what the sources send
  std::vector<double> incident;          // what the patches receive from the sources (sun and sky)
  std::vector<double> reflected;         // scattered out through the top, to the sky
  std::vector<double> lost;              // left through the bottom of the scene (no ground below)
  std::vector<double> unconverged;       // emitted in the last order, not followed further
  std::vector<std::vector<double>> absorbed;  // [component][band]
  std::vector<std::string> components;

  double albedo(std::size_t band) const { return incident[band] > 0 ? reflected[band] / incident[band] : 0.0; }
  double absorbed_fraction(std::size_t component, std::size_t band) const {
    return incident[band] > 0 ? absorbed[component][band] / incident[band] : 0.0;
  }
  // incident - (absorbed + reflected + lost + unconverged): zero to round-off.
  double closure(std::size_t band) const;
};

struct RadiositySolution {
  BandSet bands;
  std::size_t patch_count = 0;
  // Per side and band, index (2 * patch + side) * bands + band; side 0 = front, 1 = back. W/m^2.
  std::vector<double> irradiance;         // H, total
  std::vector<double> exitance;           // B, total
  std::vector<double> direct_irradiance;  // E_dir: from the sun, unscattered
  std::vector<double> exitance_direct1;   // first-order exitance from the direct sun (single scattering)
  DirectSun direct;                       // sunlit fractions
  // Per side: 1 / (1 - f), f the share of its rays returned to it (porous facets, emitted again); empty
  // if no side has returns. exitance includes the re-emission, exitance_direct1 does not.
  std::vector<double> re_emission;
  EnergyBudget energy;
  int iterations = 0;                     // orders of scattering summed
  std::vector<double> residual;           // last relative change of total exitance, per band
  bool converged = false;
  // Work done.
  std::uint64_t form_factor_rays = 0, sun_rays = 0;
  double seconds_form_factors = 0, seconds_sun = 0, seconds_iteration = 0;
  std::size_t form_factor_bytes = 0;

  std::size_t at(PatchId p, Side s, std::size_t band) const {
    return (2 * std::size_t(p) + (s == Side::back ? 1 : 0)) * bands.size() + band;
  }
  double H(PatchId p, Side s, std::size_t b) const { return irradiance[at(p, s, b)]; }
  double B(PatchId p, Side s, std::size_t b) const { return exitance[at(p, s, b)]; }
  // Absorbed flux of a patch, W, both sides.
  double absorbed(const Scene& scene, const std::vector<const ComponentOptics*>& optics, PatchId p, std::size_t b) const;
};

// Holds what depends on geometry only (hit lists, sunlit fractions for a sun), so that several bands,
// optical properties or sun positions reuse it.
class RadiositySolver {
 public:
  RadiositySolver(const Scene& scene, const RayCaster& caster, RadiosityOptions options);
  ~RadiositySolver();

  // Throws InputError if a component of the scene has no optics or the illumination is invalid.
  RadiositySolution solve(const OpticalTable& optics, const Illumination& light);

  const FormFactors* form_factors() const { return m_ff.get(); }
  const RadiosityOptions& options() const { return m_options; }

 private:
  const Scene& m_scene;
  const RayCaster& m_caster;
  RadiosityOptions m_options;
  std::unique_ptr<FormFactors> m_ff;
  std::vector<std::uint8_t> m_emits;
  std::optional<Vec3> m_sun;
  DirectSun m_direct;
  double m_seconds_ff = 0, m_seconds_sun = 0;
};

}  // namespace sylva
