#pragma once
// The direct sun on each patch: which fraction of the patch is sunlit, found by shadow rays toward the
// sun through the periodic tile from stratified points of the patch. None leaves the inside of a closed
// solid (Patch::back_interior): its direct sun is 0.

#include <cstdint>
#include <vector>

#include <sylva/core/progress.hpp>
#include <sylva/radiative/radiative_scene.hpp>

namespace sylva {

struct DirectSun {
  std::vector<float> sunlit;     // per patch, fraction of its area in the sun, [0, 1]
  // Per patch and side: mean over the patch of sunlit(x) * max(0, +-n(x) . sun), so that the direct
  // irradiance on the side is E_sun times this (a planar patch: sunlit fraction times |n . sun| on
  // the side facing the sun, 0 on the other).
  std::vector<double> cos_front, cos_back;
  std::uint64_t rays = 0;        // shadow rays cast
};

class PatchPartition;

// For the scene's sun, through its caster. samples: shadow rays per patch (stratified), >= 1. With a
// partition over several ranks, a collective call: each rank casts its own patches' rays and every rank
// returns all patches' values (the same as on one rank).
DirectSun compute_direct_sun(const RadiativeScene& scene, int samples, std::uint64_t seed, Progress* progress = nullptr,
                             const PatchPartition* partition = nullptr);

}  // namespace sylva
