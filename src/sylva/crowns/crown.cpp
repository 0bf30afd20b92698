#include <sylva/crowns/crown.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>

namespace sylva {

CrownScheme crown_scheme_from_name(const std::string& name) {
  if (name == "porous") return CrownScheme::porous;
  if (name == "paper") return CrownScheme::paper;
  throw InputError(fmt::format("'{}' is not a crown scheme (porous, paper)", name));
}

const char* crown_scheme_name(CrownScheme s) { return s == CrownScheme::porous ? "porous" : "paper"; }

double Crown::g(const Vec3& d) const {
  const double theta = degrees(std::acos(std::min(1.0, std::abs(d.z))));
  const double x = std::clamp(theta, 0.0, 90.0);
  const auto i = std::min<std::size_t>(std::size_t(x), g_table.size() - 2);
  const double f = x - double(i);
  return g_table[i] * (1 - f) + g_table[i + 1] * f;
}

double Crown::gap(const Vec3& d, double s) const { return std::exp(-g(d) * favd * s); }

std::optional<std::uint32_t> CrownSet::crown_of_facet(PatchId p) const {
  if (p < m_first || p - m_first >= m_facet_owner.size()) return std::nullopt;
  const std::uint32_t c = m_facet_owner[p - m_first];
  if (c == no_index) return std::nullopt;
  return c;
}

std::size_t CrownSet::facet_count() const {
  std::size_t n = 0;
  for (const Crown& c : m_crowns) n += c.end_facet - c.first_facet;
  return n;
}

std::size_t CrownSet::patch_count() const {
  std::size_t n = facet_count();
  for (const Crown& c : m_crowns) n += c.end_trunk - c.first_trunk;
  return n;
}

double CrownSet::leaf_area() const {
  double a = 0;
  for (const Crown& c : m_crowns) a += c.leaf_area;
  return a;
}

const Crown& CrownSet::add(Scene& scene, const CrownSpec& s) {
  if (!(s.height > 0)) throw InputError(fmt::format("crown height {} m is not positive", s.height));
  if (!(s.crown_base >= 0)) throw InputError(fmt::format("crown base {} m is negative", s.crown_base));
  if (!(s.crown_base < s.height))
    throw InputError(fmt::format("crown base {} m is not below the height {} m", s.crown_base, s.height));
  if (!(s.horizontal_radius > 0))
    throw InputError(fmt::format("crown horizontal radius {} m is not positive", s.horizontal_radius));
  if (!(s.leaf_area >= 0) || !std::isfinite(s.leaf_area))
    throw InputError(fmt::format("crown leaf area {} m^2 is negative", s.leaf_area));
  if (!(s.trunk_radius >= 0)) throw InputError(fmt::format("trunk radius {} m is negative", s.trunk_radius));
  if (s.trunk_radius > 0 && (s.trunk_sides < 3 || s.trunk_sides > 1000))
    throw InputError(fmt::format("trunk sides {} is outside [3, 1000]", s.trunk_sides));

  const double c = 0.5 * (s.height - s.crown_base);
  EllipsoidShape shape;
  shape.centre = s.base + Vec3{s.offset_x, s.offset_y, s.crown_base + c};
  shape.horizontal = s.horizontal_radius;
  shape.vertical = c;
  shape.rings = s.rings;
  shape.segments = s.segments;
  Crown crown{Ellipsoid(shape)};
  crown.leaf_area = s.leaf_area;
  crown.favd = s.leaf_area / crown.envelope.volume();
  // G at exactly 90 degrees loses its precision in Ross's psi (tan of a rounded pi/2): 89.99 stands in.
  for (int deg = 0; deg <= 90; ++deg) crown.g_table.push_back(s.lad.g_function(radians(std::min(double(deg), 89.99))));
  crown.plant = std::uint32_t(m_crowns.size());

  const ComponentId leaf = scene.add_component(components.leaf);
  const ComponentId bark = scene.add_component(components.bark);
  if (scheme == CrownScheme::paper)
    for (const std::string* n : {&components.transmitted, &components.absorbed, &components.shaded_soil})
      scene.add_component(*n);
  if (m_crowns.empty()) m_first = PatchId(scene.patch_count());
  SYLVA_CHECK(scene.patch_count() >= m_first, "crown patches before the first crown");
  crown.first_facet = PatchId(scene.patch_count());
  std::uint32_t organ = 0;
  for (const EllipsoidFacet& f : crown.envelope.facets())
    scene.add_polygon(std::span<const Vec3>(f.v.data(), std::size_t(f.count)), leaf, OrganId{crown.plant, organ++, 1});
  crown.end_facet = PatchId(scene.patch_count());
  crown.first_trunk = crown.end_facet;
  if (s.trunk_radius > 0 && s.crown_base > 0) {
    // A prism from the ground to the crown base, faces pointing out.
    const double r = s.trunk_radius, top = s.crown_base;
    for (int k = 0; k < s.trunk_sides; ++k) {
      const double p0 = 2 * pi * k / s.trunk_sides, p1 = 2 * pi * (k + 1) / s.trunk_sides;
      const Vec3 a = s.base + Vec3{r * std::cos(p0), r * std::sin(p0), 0};
      const Vec3 b = s.base + Vec3{r * std::cos(p1), r * std::sin(p1), 0};
      scene.add_quad(a, b, b + Vec3{0, 0, top}, a + Vec3{0, 0, top}, bark, OrganId{crown.plant, organ++, 0});
    }
  }
  crown.end_trunk = PatchId(scene.patch_count());
  m_facet_owner.resize(crown.end_trunk - m_first, no_index);
  for (PatchId p = crown.first_facet; p < crown.end_facet; ++p) m_facet_owner[p - m_first] = crown.plant;
  m_crowns.push_back(std::move(crown));
  return m_crowns.back();
}

std::vector<CrownSpec> simplify_trees(const Scene& scene, const std::vector<PlantReport>& trees,
                                      const std::string& leaf_component, const CrownSpec& prototype,
                                      ConversionReport* report) {
  const auto leaf = scene.find_component(leaf_component);
  std::vector<CrownSpec> out;
  ConversionReport rep;
  for (const PlantReport& t : trees) {
    CrownSpec s = prototype;
    s.base = t.base;
    s.height = t.height;
    s.crown_base = t.crown_base;
    s.horizontal_radius = 0.5 * t.crown_diameter;
    // The crown's axis through the middle of its leaves' horizontal extent.
    Bounds b;
    double area = 0;
    for (PatchId p = t.first_patch; p < t.end_patch; ++p) {
      const Patch& patch = scene.patch(p);
      if (!leaf || patch.component != *leaf) continue;
      area += patch.area;
      b.extend(patch.centroid);
    }
    if (!b.empty()) {
      s.offset_x = 0.5 * (b.lo.x + b.hi.x) - t.base.x;
      s.offset_y = 0.5 * (b.lo.y + b.hi.y) - t.base.y;
    }
    s.leaf_area = area;
    rep.realistic_patches += t.end_patch - t.first_patch;
    rep.realistic_leaf_area += area;
    rep.simplified_leaf_area += area;
    const std::size_t trunk = s.trunk_radius > 0 && s.crown_base > 0 ? std::size_t(s.trunk_sides) : 0;
    rep.simplified_patches += std::size_t(s.rings) * s.segments + trunk;
    out.push_back(s);
  }
  if (report) *report = rep;
  return out;
}

}  // namespace sylva
