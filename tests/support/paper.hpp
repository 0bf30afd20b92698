#pragma once
// The aspen study's optics (Table 1), a random disc canopy and a sun (and sky) over it: what the physics
// tests solve.

#include <cstdint>

#include <sylva/radiative/illumination.hpp>
#include <sylva/scene/optics.hpp>

#include "support/fixtures.hpp"

namespace sylva::test {

// Table 1 of the aspen study: soil and leaf in the four bands of paper_bands().
inline OpticalTable paper_optics() {
  OpticalTable t(paper_bands());
  t.add(ComponentOptics::ground("soil", {0.0506, 0.1455, 0.1880, 0.5624}));
  t.add(ComponentOptics::two_sided("leaf", {0.0537, 0.1220, 0.0702, 0.5143}, {0.095, 0.081, 0.033, 0.4324}));
  return t;
}

// Disc leaves of radius 5 cm at the given LAI in 0.3-1.5 m over 0.2 m soil facets, on a square tile.
inline Scene canopy(double lai, double tile = 2.0, std::uint64_t seed = 1) {
  return random_discs(tile, 0.05, lai, 0.3, 1.5, 0.2, seed);
}

// The sun at `zenith` degrees in the south, a share `diffuse` of the horizontal irradiance from the sky.
inline Illumination light(double zenith, double diffuse = 0) {
  Illumination l;
  l.sun_zenith_deg = zenith;
  l.sun_azimuth_deg = 180;
  l.diffuse_fraction = diffuse;
  return l;
}

}  // namespace sylva::test
