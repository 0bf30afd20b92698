#pragma once
// Simplified crowns (the aspen study's section 4): each tree is an ellipsoidal crown envelope of facets
// (crowns/ellipsoid.hpp) over a trunk cylinder. The crown carries its leaf area, its foliage area volume
// density FAVD = leaf area / crown volume (m^2/m^3) and a leaf angle distribution, whose G-function gives
// the gap probability through the crown along a direction Omega over a chord of length s,
//   P(Omega, s) = exp(-G(Omega) FAVD s)        (Beer's law for a turbid crown; Nilson 1971).
// Two schemes turn that into optics of the facets (docs/paper-simplified.md):
//   porous (default): a ray meeting the crown passes it with P along its own chord, or scatters on the
//     facet it met with the leaf optics (crowns/porous_caster.hpp);
//   paper: the paper's Table 2, facets labelled once for the sun: the sunlit half "leaf", the shaded half
//     "transmitted leaf" (rho 0, tau 1) or "absorbed leaf" (rho 0, tau 0), ground in a crown's shadow
//     "shaded soil" (crowns/paper_scheme.hpp).
// Metres; frame x east, y north, z up; facet normals point out of the crown.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <sylva/crowns/ellipsoid.hpp>
#include <sylva/plants/lad.hpp>
#include <sylva/plants/plant_model.hpp>
#include <sylva/scene/scene.hpp>

namespace sylva {

enum class CrownScheme { porous, paper };
// "porous" or "paper"; InputError naming the value otherwise.
CrownScheme crown_scheme_from_name(const std::string& name);
const char* crown_scheme_name(CrownScheme scheme);

// Component names of a simplified tree's surfaces (each needs a material).
struct CrownComponents {
  std::string leaf = "leaf";                     // crown facets (porous scheme; sunlit half in the paper scheme)
  std::string bark = "bark";                     // the trunk
  std::string transmitted = "transmitted_leaf";  // paper scheme: rho 0, tau 1
  std::string absorbed = "absorbed_leaf";        // paper scheme: rho 0, tau 0
  std::string shaded_soil = "shaded_soil";       // paper scheme: ground in a crown's shadow, rho 0
};

// One simplified tree.
struct CrownSpec {
  Vec3 base;                    // m, trunk foot (on the ground)
  double height = 9.2;          // m, top of the crown above the base
  double crown_base = 4.7;      // m, bottom of the crown above the base; the vertical semi-axis is
                                // (height - crown_base) / 2
  double horizontal_radius = 1.4;  // m, horizontal semi-axis of the crown
  double offset_x = 0, offset_y = 0;  // m, crown axis relative to the trunk (east, north)
  double leaf_area = 0;         // m^2, one-sided (FAVD = leaf area / polyhedron volume)
  double trunk_radius = 0.05;   // m; 0 for no trunk
  int trunk_sides = 6;          // facets of the trunk cylinder
  int rings = 8, segments = 16; // crown facet resolution (crowns/ellipsoid.hpp)
  LeafAngleDistribution lad = LeafAngleDistribution::named("spherical");
};

// A crown as built into a scene.
struct Crown {
  Ellipsoid envelope;
  double leaf_area = 0;  // m^2
  double favd = 0;       // m^2/m^3
  std::vector<double> g_table;  // G(theta) at theta = 0, 1, ..., 90 degrees (|cos| symmetric)
  PatchId first_facet = 0, end_facet = 0;  // its facets in the scene, [first, end)
  PatchId first_trunk = 0, end_trunk = 0;  // its trunk patches
  std::uint32_t plant = 0;

  explicit Crown(const Ellipsoid& e) : envelope(e) {}
  // Ross's G for a direction (unit vector, either way along the line).
  double g(const Vec3& d) const;
  // Gap probability along unit direction d over a chord of s metres: exp(-G(d) FAVD s).
  double gap(const Vec3& d, double s) const;
};

// The simplified trees of a scene and which patch belongs to which crown.
class CrownSet {
 public:
  CrownScheme scheme = CrownScheme::porous;
  CrownComponents components;

  const std::vector<Crown>& crowns() const { return m_crowns; }
  std::size_t size() const { return m_crowns.size(); }
  // The crown whose envelope facet patch p is, or nullopt (trunks and all other patches).
  std::optional<std::uint32_t> crown_of_facet(PatchId p) const;
  std::size_t facet_count() const;
  std::size_t patch_count() const;  // facets and trunks
  double leaf_area() const;

  // Appends a tree to the scene (components added by name); throws InputError naming the value for
  // negative or zero sizes, a crown base at or above the height, a negative leaf area.
  const Crown& add(Scene& scene, const CrownSpec& spec);

 private:
  std::vector<Crown> m_crowns;
  std::vector<std::uint32_t> m_facet_owner;  // per patch id from m_first, crown index or no_index
  PatchId m_first = 0;
};

// Conversion of realistic trees (their PlantReports in `scene`) into simplified ones with the same crown
// envelope (height and crown base from the tree, horizontal semi-axis half its crown diameter, the axis
// through the middle of its leaves' horizontal extent) and the same leaf area (of `leaf_component`); the
// rest (resolution, trunk, LAD) from `prototype`. Reports the patch counts before and after.
struct ConversionReport {
  std::size_t realistic_patches = 0, simplified_patches = 0;  // trees only (no ground)
  double realistic_leaf_area = 0, simplified_leaf_area = 0;  // m^2
  double reduction() const { return simplified_patches ? double(realistic_patches) / simplified_patches : 0.0; }
};
std::vector<CrownSpec> simplify_trees(const Scene& scene, const std::vector<PlantReport>& trees,
                                      const std::string& leaf_component, const CrownSpec& prototype,
                                      ConversionReport* report = nullptr);

}  // namespace sylva
