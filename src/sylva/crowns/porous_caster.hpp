#pragma once
// Porous crown facets in ray casting: a RayCaster that wraps another and lets rays through the envelopes
// of simplified crowns with the crowns' gap probability, so that the radiosity form factors, the sunlit
// fractions, the BRF sensor and the photon tracer all see porous crowns through the interface they
// already use.
//
// The rule (docs/paper-simplified.md, "The porous scheme"). A crown is a convex envelope of facets whose
// fronts face out. Along a ray, every crossing of a crown is one Bernoulli trial:
//   - meeting a facet from outside (its front), the ray would cross the chord s from that point to where
//     its line leaves the envelope; it passes with P = exp(-G FAVD s), and then also passes the facet
//     where it leaves; otherwise it stops on the facet it met (and scatters there with the leaf optics);
//   - meeting a facet from inside (its back) without having passed in, the ray started inside the crown
//     (it left the inner side of a facet of it: light transmitted into the crown); it has crossed
//     s = the part of its path inside the envelope, and passes with exp(-G FAVD s) or stops on that facet.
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
