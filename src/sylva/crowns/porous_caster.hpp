#pragma once
// Porous crown facets in ray casting: a RayCaster that wraps another and lets rays through the envelopes
// of simplified crowns with the crowns' gap probability, so that the radiosity form factors, the sunlit
// fractions, the BRF sensor and the photon tracer all see porous crowns through the interface they
// already use.
//
// The rule (docs/paper-simplified.md, "The porous scheme"). A crown is a convex envelope of facets whose
// fronts face out; each facet stands for the foliage of the crown behind it.
//   - A ray meeting a facet from outside (its front) would cross the chord s from that point to where its
//     line leaves the envelope; it passes with P = exp(-G FAVD s), and then also passes the facet where it
//     leaves; otherwise it stops on the facet it met (and scatters there with the leaf optics).
//   - A ray meeting a facet from inside (its back) without having passed in started inside the crown.
//     If it left a facet of that crown (light transmitted into it), it stops there: light inside a crown
//     is scattered again by it, never let out through its gaps, so a view from outside, which sees only
//     the outer sides and what lies beyond the gaps, accounts for all the light that leaves. If it left
//     something else inside the crown (a facet of an overlapping crown), it passes with P along the
//     crown's whole chord behind the point, as light going the other way would have.
//   - A ray leaving a facet's outer side (the facet's emission) escapes with a(d) = 1 - exp(-G FAVD s), s
//     the chord behind the facet along -d, and otherwise returns to the facet it left (intersect() reports
//     that facet's front): by reciprocity a facet that intercepts light arriving along -d with probability
//     a(d) sends light along d with the weight a(d), so that the crown's emission and the sensor, which
//     sees the facet with a(d) and its radiance B / pi, agree.
// occluded() is the direct-light question "does the light along -d reach this surface point and
// interact with it here": for a ray leaving a porous facet toward the outside, the light arriving
// from outside along -d would be intercepted at that point only with 1 - exp(-G FAVD s), s the chord it
// would go on to cross; with the rest it passes, so the point counts as in shadow with that probability.
// A ray leaving a facet's inner side is always in shadow: direct light reaching the inner side of a
// facet has crossed the crown without interception and passes the facet too. With this the direct sun
// on a crown facet is E_sun |cos| (1 - P), and the light passed is what reaches the patches behind.
//
// The trials use counter-based random numbers, hashed from the seed, the ray's origin and direction
// and the crossing's index: queries stay const, thread-safe and reproducible whatever the threads.

#include <cstdint>
#include <memory>

#include <sylva/crowns/crown.hpp>
#include <sylva/raycast/ray_caster.hpp>

namespace sylva {

// Wraps `base` (which must be built on the same scene). `crowns` must outlive the caster.
std::unique_ptr<RayCaster> make_porous_caster(std::unique_ptr<RayCaster> base, const Scene& scene,
                                              std::shared_ptr<const CrownSet> crowns, std::uint64_t seed);

}  // namespace sylva
