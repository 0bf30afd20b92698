#include <sylva/plants/structure.hpp>

#include <array>
#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>

namespace sylva {

double leaf_inclination(const Patch& p) { return std::acos(std::clamp(std::abs(p.normal.z), 0.0, 1.0)); }

std::vector<PatchId> patches_of(const Scene& scene, std::span<const ComponentId> components) {
  std::vector<PatchId> out;
  for (std::size_t i = 0; i < scene.patch_count(); ++i)
    if (std::find(components.begin(), components.end(), scene.patch(PatchId(i)).component) != components.end())
      out.push_back(PatchId(i));
  return out;
}

std::vector<double> inclination_histogram(const Scene& scene, std::span<const PatchId> leaves, int bins) {
  std::vector<double> h(std::max(1, bins), 0.0);
  double total = 0;
  for (PatchId id : leaves) {
    const Patch& p = scene.patch(id);
    const int b = std::min(bins - 1, int(leaf_inclination(p) / (pi / 2) * bins));
    h[b] += p.area;
    total += p.area;
  }
  if (total > 0)
    for (double& x : h) x /= total;
  return h;
}

double scene_g_function(const Scene& scene, std::span<const PatchId> leaves, double tv, int azimuths) {
  double g = 0, area = 0;
  for (PatchId id : leaves) area += scene.patch(id).area;
  if (!(area > 0)) return 0;
  for (int k = 0; k < azimuths; ++k) {
    const Vec3 v = direction_from_angles(tv, 2 * pi * (k + 0.5) / azimuths);
    double s = 0;
    for (PatchId id : leaves) s += scene.patch(id).area * std::abs(dot(scene.patch(id).normal, v));
    g += s / area;
  }
  return g / azimuths;
}

double ks_distance(const Scene& scene, std::span<const PatchId> leaves, const LeafAngleDistribution& lad) {
  std::vector<std::pair<double, double>> a;  // (inclination, area)
  double total = 0;
  for (PatchId id : leaves) {
    a.emplace_back(leaf_inclination(scene.patch(id)), scene.patch(id).area);
    total += scene.patch(id).area;
  }
  if (a.empty() || !(total > 0)) return 1.0;
  std::sort(a.begin(), a.end());
  double cum = 0, d = 0;
  for (const auto& [t, w] : a) {
    const double f = lad.cdf(t);
    d = std::max(d, std::abs(f - cum / total));
    cum += w;
    d = std::max(d, std::abs(f - cum / total));
  }
  return d;
}

namespace {
Vec3 pivot_of(const Scene& scene, std::span<const Vec3> pivots, std::size_t i, PatchId id) {
  return pivots.empty() ? scene.patch(id).centroid : pivots[i];
}
}  // namespace

double impose_lai(Scene& scene, std::span<const PatchId> leaves, double target, std::span<const Vec3> pivots) {
  if (!(target > 0)) throw InputError(fmt::format("target LAI {} is not positive", target));
  if (!pivots.empty() && pivots.size() != leaves.size()) throw InternalError("one pivot per leaf");
  double area = 0;
  for (PatchId id : leaves) area += scene.patch(id).area;
  if (!(area > 0)) throw InputError(fmt::format("no leaf area to scale to LAI {}", target));
  const double s = std::sqrt(target * scene.tile().area() / area);
  // Every patch owns its vertices, so the leaves move independently, in parallel.
  parallel_for(leaves.size(), [&](std::size_t i) { scene.transform_patch(leaves[i], Mat3{}, pivot_of(scene, pivots, i, leaves[i]), s); });
  return s;
}

void impose_lad(Scene& scene, std::span<const PatchId> leaves, const LeafAngleDistribution& lad, std::uint64_t seed,
                std::span<const Vec3> pivots) {
  if (!pivots.empty() && pivots.size() != leaves.size()) throw InternalError("one pivot per leaf");
  const std::size_t n = leaves.size();
  Rng rng(seed, 0x6c6164);
  // Stratified quantiles, assigned to leaves in random order.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng.uniform_int(std::uint32_t(i))]);
  // The draws in leaf order, from one stream; then the leaves turn independently, in parallel.
  std::vector<std::array<double, 2>> draws(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = rng.uniform();
    draws[i] = {(order[i] + u) / double(n), 2 * pi * rng.uniform()};
  }
  parallel_for(n, [&](std::size_t i) {
    const PatchId id = leaves[i];
    Vec3 target = leaf_normal(lad.inverse_cdf(draws[i][0]), draws[i][1]);
    const Vec3 now = scene.patch(id).normal;
    // Keep the face that was up, up: a leaf's two sides may have different optics.
    if (now.z < 0) target = -target;
    scene.transform_patch(id, Mat3::rotation_between(now, target), pivot_of(scene, pivots, i, id));
  });
}

}  // namespace sylva
