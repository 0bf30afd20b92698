#include <sylva/radiative/illumination.hpp>

#include <cmath>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>

namespace sylva {

void Illumination::validate(const BandSet& bands) const {
  if (!(sun_zenith_deg >= 0 && sun_zenith_deg <= 89))
    throw InputError(fmt::format("sun zenith {} degrees is outside [0, 89] (the sun must be above the horizon)", sun_zenith_deg));
  if (!(sun_azimuth_deg >= 0 && sun_azimuth_deg < 360))
    throw InputError(fmt::format("sun azimuth {} degrees is outside [0, 360)", sun_azimuth_deg));
  if (!(diffuse_fraction >= 0 && diffuse_fraction <= 1))
    throw InputError(fmt::format("diffuse fraction {} is outside [0, 1]", diffuse_fraction));
  if (!horizontal_irradiance.values().empty()) {
    if (horizontal_irradiance.size() != bands.size())
      throw InputError(fmt::format("{} irradiance values for {} bands", horizontal_irradiance.size(), bands.size()));
    for (std::size_t b = 0; b < bands.size(); ++b)
      if (!(horizontal_irradiance[b] > 0) || !std::isfinite(horizontal_irradiance[b]))
        throw InputError(fmt::format("band {}: irradiance {} W/m^2 is not positive", bands.label(b), horizontal_irradiance[b]));
  }
}

Vec3 Illumination::sun_direction() const { return direction_from_angles(radians(sun_zenith_deg), radians(sun_azimuth_deg)); }

double Illumination::horizontal(std::size_t band) const {
  return horizontal_irradiance.values().empty() ? 1.0 : horizontal_irradiance[band];
}

double Illumination::sun_normal_irradiance(std::size_t band) const {
  return horizontal(band) * (1 - diffuse_fraction) / std::cos(radians(sun_zenith_deg));
}

double Illumination::sky_irradiance(std::size_t band) const { return horizontal(band) * diffuse_fraction; }

}  // namespace sylva
