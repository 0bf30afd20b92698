#pragma once
// Sources of light: the direct sun and an isotropic diffuse sky.
// Angles in degrees (files) as in docs/physics.md: zenith from +z; azimuth clockwise from north (+y)
// toward east (+x). The sun direction points from the scene toward the sun.
// Irradiances in W/m^2, per band.

#include <span>

#include <sylva/core/options.hpp>
#include <sylva/core/spectral.hpp>
#include <sylva/core/vec.hpp>

namespace sylva {

struct Illumination {
  double sun_zenith_deg = 45;    // [0, 89]
  double sun_azimuth_deg = 180;  // [0, 360)
  // Total irradiance on a horizontal plane at the top of the canopy, E_h = E_sun cos(theta_s) + E_sky.
  // Empty means 1 W/m^2 in every band (BRF and fractions do not depend on it).
  BandValues horizontal_irradiance;
  double diffuse_fraction = 0;   // E_sky / E_h in [0, 1]; 0 = direct sun only

  // Throws InputError naming the value when out of range or the band count differs.
  void validate(const BandSet& bands) const;

  Vec3 sun_direction() const;  // unit, toward the sun
  double horizontal(std::size_t band) const;  // E_h
  // E_sun: irradiance on a plane normal to the sun's rays.
  double sun_normal_irradiance(std::size_t band) const;
  double sky_irradiance(std::size_t band) const;  // E_sky, on a horizontal plane
};

// The user-settable sun and sky of an experiment (`sun:`, `sky:`; core/options.hpp). The irradiance,
// one value per band, is read beside them.
std::span<const Option<Illumination>> sun_options();
std::span<const Option<Illumination>> sky_options();

}  // namespace sylva
