#pragma once
// The aspen study's optics for simplified crowns (its section 4 and Table 2): the facets are labelled
// once, for the sun's direction. Facets of the crown's sunlit half (front facing the sun) are "leaf";
// facets of its shaded half are "transmitted leaf" (rho 0, tau 1: they let out the light that entered
// the crown) with the crown's gap probability along the sun's path to them, P = exp(-G FAVD s), s the
// sun's chord through the facet's centre, and "absorbed leaf" (rho 0, tau 0) otherwise; ground facets
// whose centre lies in a crown's shadow are "shaded soil" (rho 0). Crown facets stay opaque to rays:
// in this scheme the gaps act only through the labels.

#include <cstdint>
#include <optional>

#include <sylva/crowns/crown.hpp>

namespace sylva {

struct PaperSchemeReport {
  std::size_t sunlit = 0, transmitted = 0, absorbed = 0;  // crown facets
  std::size_t shaded_soil = 0, sunlit_soil = 0;           // ground facets
};

// Relabels the crowns' facets and the ground's facets (`ground`, if given) of `scene` for the unit
// vector `sun` toward the sun. The labels' components must already be in the scene (CrownSet::add adds
// them when the set's scheme is paper). `seed` draws the transmitted facets.
PaperSchemeReport apply_paper_scheme(Scene& scene, const CrownSet& crowns, const Vec3& sun,
                                     std::optional<ComponentId> ground, std::uint64_t seed);

}  // namespace sylva
