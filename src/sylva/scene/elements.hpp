#pragma once
// Elements: what radiosity works on. An input patch larger than an element limit (a two-triangle soil, a
// large face of an imported mesh) is split into triangles no larger than it, each with its own sunlit
// fraction, form-factor rays and exitance; results are reported per input patch again. Areas in m^2.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <sylva/scene/scene.hpp>

namespace sylva {

// The input patches and the elements of a scene after make_elements: the first `patches` elements are the
// input patches themselves (a split patch keeps its id for its first element); an element e >= patches
// belongs to the patch parent[e - patches].
struct ElementMap {
  std::size_t patches = 0;
  std::vector<PatchId> parent;
  std::size_t elements() const { return patches + parent.size(); }
  PatchId patch_of(PatchId element) const { return element < patches ? element : parent[element - patches]; }
  bool split() const { return !parent.empty(); }
  std::size_t split_patches() const;  // how many input patches were split
  static ElementMap identity(std::size_t patches) { return {patches, {}}; }
};

// The automatic element size, m: twice the leaf size, the square root of the area-weighted median area of
// the patches of the components `is_leaf` accepts (all patches when none is accepted); 0 for an empty scene.
double auto_element_size(const Scene& scene, const std::function<bool(ComponentId)>& is_leaf = {});

// Splits every polygon patch whose area exceeds size_m^2 (Scene::split_patch) and for which `may_split`
// (if given) is true. size_m <= 0 splits nothing. Throws LimitError, before splitting anything, when more
// than max_elements elements would result.
ElementMap make_elements(Scene& scene, double size_m, const std::function<bool(PatchId)>& may_split = {},
                         std::size_t max_elements = 50'000'000);

// How many patches were split and into how many elements in all, or "" when nothing was split.
std::string describe_elements(const ElementMap& map, double size_m);

}  // namespace sylva
