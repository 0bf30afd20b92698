#pragma once
// Structure of generated vegetation: measuring it (LAI, leaf inclination histogram, G-function) and
// imposing it exactly (a target LAI by scaling leaves, a target LAD by re-orienting them).
// Leaves are the patches of the given components. Inclination is that of the leaf plane: the angle
// between the normal and the vertical, folded into [0, 90] degrees (a leaf has two faces).

#include <cstdint>
#include <span>
#include <vector>

#include <sylva/scene/lad.hpp>
#include <sylva/scene/scene.hpp>

namespace sylva {

// Leaf inclination of a patch, radians in [0, pi/2].
double leaf_inclination(const Patch& p);

// The patches of the listed components.
std::vector<PatchId> patches_of(const Scene& scene, std::span<const ComponentId> components);

// Area-weighted inclination histogram over [0, 90] degrees in `bins` equal bins, summing to 1.
std::vector<double> inclination_histogram(const Scene& scene, std::span<const PatchId> leaves, int bins = 18);

// G(theta_v) of the leaves: sum a |n . v| / sum a, averaged over `azimuths` view azimuths.
double scene_g_function(const Scene& scene, std::span<const PatchId> leaves, double view_zenith_rad, int azimuths = 72);

// Kolmogorov-Smirnov distance between the leaves' area-weighted inclination distribution and a target.
double ks_distance(const Scene& scene, std::span<const PatchId> leaves, const LeafAngleDistribution& lad);

// Scales every leaf about its pivot by a common factor so that their one-sided area per tile area becomes
// `target_lai`; pivots[i] is the point of leaf i that stays (its petiole end), or its centroid if empty.
// Returns the linear scale factor applied.
double impose_lai(Scene& scene, std::span<const PatchId> leaves, double target_lai, std::span<const Vec3> pivots = {});

// Re-orients every leaf about its pivot so that the leaves' inclinations follow `lad` (stratified:
// leaf i gets the quantile of a shuffled stratum, so the realised distribution is within about 1/n of
// the target) and their azimuths are uniform, keeping each leaf's position and its own in-plane shape.
void impose_lad(Scene& scene, std::span<const PatchId> leaves, const LeafAngleDistribution& lad, std::uint64_t seed,
                std::span<const Vec3> pivots = {});

}  // namespace sylva
