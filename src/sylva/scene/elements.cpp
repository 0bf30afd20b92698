#include <sylva/scene/elements.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <sylva/core/error.hpp>

namespace sylva {

double auto_element_size(const Scene& scene, const std::function<bool(ComponentId)>& is_leaf) {
  // The leaf size of a unit of leaf area: the area-weighted median, so that many small patches (grass
  // blades, twigs) do not make the elements of a canopy of larger leaves smaller than its leaves.
  std::vector<double> area;
  for (const Patch& p : scene.patches())
    if (!is_leaf || is_leaf(p.component)) area.push_back(p.area);
  if (area.empty() && is_leaf) return auto_element_size(scene);
  if (area.empty()) return 0;
  std::sort(area.begin(), area.end());
  double total = 0;
  for (double a : area) total += a;
  double below = 0;
  for (double a : area)
    if ((below += a) >= 0.5 * total) return 2 * std::sqrt(a);
  return 2 * std::sqrt(area.back());
}

namespace {

// The elements Scene::split_patch would make of patch p: n^2 per triangle.
std::uint64_t elements_of(const Scene& scene, const Patch& p, double max_area) {
  if (p.shape != PatchShape::polygon || p.area <= max_area) return 1;
  std::uint64_t count = 0;
  for (std::uint32_t t = p.first; t < p.first + p.count; ++t) {
    const auto& tri = scene.triangles()[t];
    const Vec3 a(scene.vertices()[tri.v[0]]), b(scene.vertices()[tri.v[1]]), c(scene.vertices()[tri.v[2]]);
    const auto k = std::uint64_t(std::max(1.0, std::ceil(std::sqrt(0.5 * length(cross(b - a, c - a)) / max_area))));
    count += k * k;
  }
  return count;
}

}  // namespace

ElementMap make_elements(Scene& scene, double size_m, const std::function<bool(PatchId)>& may_split,
                         std::size_t max_elements) {
  ElementMap map = ElementMap::identity(scene.patch_count());
  if (!(size_m > 0)) return map;
  const double max_area = size_m * size_m;
  // A patch of a repeated group (a planted copy of a tree) keeps its size: its geometry is shared.
  const auto splits = [&](std::size_t i) { return !scene.copy_of(PatchId(i)) && (!may_split || may_split(PatchId(i))); };
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < map.patches; ++i) total += splits(i) ? elements_of(scene, scene.patch(PatchId(i)), max_area) : 1;
  if (total > max_elements)
    throw LimitError(fmt::format("elements of {:g} m would make {} elements of the scene's {} patches (at most {}); "
                                 "set radiosity.element_size larger, or off",
                                 size_m, total, map.patches, max_elements));
  for (std::size_t i = 0; i < map.patches; ++i) {
    if (!splits(i)) continue;
    const std::size_t added = scene.split_patch(PatchId(i), max_area);
    map.parent.insert(map.parent.end(), added, PatchId(i));
  }
  return map;
}

std::size_t ElementMap::split_patches() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < parent.size(); ++i) n += (i == 0 || parent[i] != parent[i - 1]) ? 1 : 0;
  return n;
}

std::string describe_elements(const ElementMap& map, double size_m) {
  if (!map.split()) return "";
  return fmt::format("elements: {} patches larger than {:.3g} m x {:.3g} m split, {} elements in all",
                     map.split_patches(), size_m, size_m, map.elements());
}

}  // namespace sylva
