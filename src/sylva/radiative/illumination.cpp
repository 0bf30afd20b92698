#include <sylva/radiative/illumination.hpp>

#include <cmath>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>

namespace sylva {

std::span<const Option<Illumination>> sun_options() {
  using O = Illumination;
  static const Option<O> rows[] = {
      {{"zenith", OptionKind::real, 0, 89, "degrees", "the sun's zenith angle (above the horizon)"},
       SYLVA_OPTION_FIELD(O, sun_zenith_deg)},
      {{"azimuth", OptionKind::real, 0, 360, "degrees", "the sun's azimuth, clockwise from north", {}, {}, true},
       SYLVA_OPTION_FIELD(O, sun_azimuth_deg)},
  };
  return rows;
}

std::span<const Option<Illumination>> sky_options() {
  using O = Illumination;
  static const Option<O> rows[] = {
      {{"diffuse_fraction", OptionKind::real, 0, 1, "", "E_sky / E_h; with a sky the BRF columns are HDRF"},
       SYLVA_OPTION_FIELD(O, diffuse_fraction)},
  };
  return rows;
}

void Illumination::validate(const BandSet& bands) const {
  check_options(*this, sun_options(), "sun");
  check_options(*this, sky_options(), "sky");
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
