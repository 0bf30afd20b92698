#pragma once
// What several verification tests share: the study's bands and Table 1 optics, a random test canopy and
// a sun (and sky). Quiet progress for the whole test program.

#include <cmath>
#include <cstdint>

#include <sylva/core/angles.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/radiosity/illumination.hpp>
#include <sylva/scene/optics.hpp>
#include <sylva/scene/random_canopy.hpp>

namespace sylva::testing {

inline const bool quiet = (Progress::set_default_mode(ProgressMode::Quiet), true);

inline BandSet paper_bands() { return BandSet({{"blue", 446, {}}, {"green", 557, {}}, {"red", 671, {}}, {"nir", 867, {}}}); }

// Table 1 of the aspen study.
inline OpticalTable paper_optics() {
  OpticalTable t(paper_bands());
  t.add(ComponentOptics::ground("soil", {0.0506, 0.1455, 0.1880, 0.5624}));
  t.add(ComponentOptics::two_sided("leaf", {0.0537, 0.1220, 0.0702, 0.5143}, {0.095, 0.081, 0.033, 0.4324}));
  return t;
}

// Disc leaves of radius 5 cm at the given LAI in 0.3-1.5 m over 0.2 m soil facets.
inline Scene canopy(double lai, double tile = 2.0, std::uint64_t seed = 1) {
  RandomCanopyParams p;
  p.tile = Tile::centred(tile, tile);
  p.leaf_size = 0.05;
  p.leaves = std::size_t(std::llround(lai * tile * tile / (pi * 0.0025)));
  p.z_bottom = 0.3;
  p.z_top = 1.5;
  p.ground_facet = 0.2;
  p.seed = seed;
  return make_random_canopy(p);
}

inline Illumination light(double zenith, double diffuse) {
  Illumination l;
  l.sun_zenith_deg = zenith;
  l.sun_azimuth_deg = 180;
  l.diffuse_fraction = diffuse;
  return l;
}

}  // namespace sylva::testing
