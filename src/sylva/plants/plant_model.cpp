#include <sylva/plants/plant_model.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/lsystem/lsystem.hpp>
#include <sylva/plants/builtin_grammars.hpp>

namespace sylva {
namespace {

const std::vector<ModelParameter>& aspen_parameters() {
  static const std::vector<ModelParameter> p = {
      {"height", "H", 9.2, 1, 60, "total height, m"},
      {"dbh", "dbh", 0.10, 0.005, 2, "stem diameter at breast height (1.3 m), m"},
      {"crown_base", "cbh", 4.7, 0, 50, "crown base height, m"},
      {"crown_diameter", "cw", 2.8, 0.2, 30, "crown horizontal diameter, m"},
      {"branches", "nb", 36, 3, 500, "main branches"},
      {"branch_angle", "down0", 62, 5, 100, "branch angle from the trunk at the crown base, degrees"},
      {"branch_angle_change", "downv", -32, -80, 80, "change of that angle from crown base to top, degrees"},
      {"divergence", "rot", 140, 0, 360, "divergence between successive branches, degrees"},
      {"shoots_per_branch", "ns", 9, 1, 100, "leafy shoots per main branch"},
      {"leaves_per_shoot", "nleaf", 6, 1, 50, "leaves per shoot"},
      {"leaf_length", "ll", 0.07, 0.01, 0.3, "lamina length, m"},
      {"leaf_width", "lw", 0.065, 0.01, 0.3, "lamina width, m"},
      {"petiole", "pl", 0.05, 0, 0.2, "petiole length, m"},
      {"crown_widest", "wide", 0.35, 0.05, 0.95, "relative height in the crown where it is widest"},
  };
  return p;
}

const std::vector<ModelParameter>& grass_parameters() {
  static const std::vector<ModelParameter> p = {
      {"tillers", "tillers", 4, 1, 100, "tillers per plant"},
      {"blades_per_tiller", "blades", 3, 1, 20, "blades per tiller"},
      {"blade_length", "bl", 0.25, 0.01, 2, "blade length along the midrib, m"},
      {"blade_width", "bw", 0.006, 0.0005, 0.1, "blade width at the base, m"},
      {"blade_angle", "incl", 20, 0, 89, "blade angle from the vertical at its base, degrees"},
      {"blade_bend", "bend", 50, 0, 180, "bend of the midrib from base to tip, degrees"},
      {"tiller_height", "th", 0.06, 0, 1, "tiller length between blades, m"},
  };
  return p;
}

class GrammarPlant final : public PlantModel {
 public:
  GrammarPlant(std::string name, lsystem::Grammar grammar, std::string grammar_leaf, std::string grammar_wood,
               const PlantSpec& spec, bool tree)
      : m_name(std::move(name)), m_grammar(std::move(grammar)), m_grammar_leaf(std::move(grammar_leaf)),
        m_grammar_wood(std::move(grammar_wood)), m_spec(spec), m_tree(tree) {
    if (tree) {
      const auto get = [&](const char* k, double d) {
        const auto it = spec.parameters.find(k);
        return it == spec.parameters.end() ? d : it->second;
      };
      m_height = get("height", 9.2);
      m_crown_base = get("crown_base", 4.7);
      m_crown_diameter = get("crown_diameter", 2.8);
      if (!(m_crown_base < m_height))
        throw InputError(fmt::format("{}: crown_base {} m must be below height {} m", m_name, m_crown_base, m_height));
    }
  }

  const std::string& name() const override { return m_name; }

  PlantReport grow(Scene& scene, const Vec3& base, std::uint32_t plant, std::uint64_t seed) const override {
    PlantReport r;
    r.plant = plant;
    r.base = base;
    r.first_patch = PatchId(scene.patch_count());
    lsystem::GrowOptions o;
    o.seed = seed;
    o.origin = base;
    o.plant = plant;
    r.dropped = lsystem::grow(m_grammar, o, scene).turtle.dropped;
    r.end_patch = PatchId(scene.patch_count());
    // Components of the grammar -> the experiment's.
    const ComponentId leaf = scene.add_component(m_spec.leaf_component), wood = scene.add_component(m_spec.wood_component);
    const auto gl = scene.find_component(m_grammar_leaf), gw = scene.find_component(m_grammar_wood);
    for (PatchId p = r.first_patch; p < r.end_patch; ++p) {
      const ComponentId c = scene.patch(p).component;
      if (gl && c == *gl) scene.set_component(p, leaf);
      else if (gw && c == *gw) scene.set_component(p, wood);
    }
    measure_plant(scene, r, m_spec.leaf_component);
    if (m_tree) fit(scene, r);
    return r;
  }

  void fit(Scene& scene, PlantReport& r) const override {
    if (!m_tree) return;
    measure_plant(scene, r, m_spec.leaf_component);
    if (!(r.height > 0) || !(r.crown_base > 0) || !(r.crown_diameter > 0) || !(r.crown_base < r.height))
      throw InputError(fmt::format("{}: the grown plant has no crown to fit (height {} m, crown base {} m)", m_name, r.height, r.crown_base));
    const double cb = r.crown_base, h = r.height, cbt = m_crown_base, ht = m_height;
    const double sxy = m_crown_diameter / r.crown_diameter;
    const Vec3 b = r.base;
    // Piecewise-linear in height (bole and crown apart), uniform across the crown about the trunk axis.
    const auto f = [&](const Vec3& x) {
      const double z = x.z - b.z;
      const double zn = z <= cb ? z * cbt / cb : cbt + (z - cb) * (ht - cbt) / (h - cb);
      return Vec3{b.x + (x.x - b.x) * sxy, b.y + (x.y - b.y) * sxy, b.z + zn};
    };
    for (PatchId p = r.first_patch; p < r.end_patch; ++p) scene.map_patch(p, f);
    measure_plant(scene, r, m_spec.leaf_component);
  }

 private:
  std::string m_name;
  lsystem::Grammar m_grammar;
  std::string m_grammar_leaf, m_grammar_wood;
  PlantSpec m_spec;
  bool m_tree;
  double m_height = 0, m_crown_base = 0, m_crown_diameter = 0;
};

lsystem::ParseOptions defines_of(const std::string& model, const std::vector<ModelParameter>& table, const PlantSpec& spec) {
  lsystem::ParseOptions o;
  for (const ModelParameter& p : table) o.defines[p.define] = p.fallback;
  for (const auto& kv : spec.parameters) {
    // Named copies, not a structured binding: the lambda uses k (clang 14 cannot capture bindings).
    const std::string& k = kv.first;
    const double v = kv.second;
    const auto it = std::find_if(table.begin(), table.end(), [&](const ModelParameter& p) { return k == p.name; });
    if (it == table.end()) {
      std::string names;
      for (const ModelParameter& p : table) names += (names.empty() ? "" : ", ") + std::string(p.name);
      throw InputError(fmt::format("{}: '{}' is not a parameter of this model (parameters: {})", model, k, names));
    }
    if (!(v >= it->lo && v <= it->hi))
      throw InputError(fmt::format("{}: {} = {} is outside [{}, {}] ({})", model, k, v, it->lo, it->hi, it->meaning));
    o.defines[it->define] = v;
  }
  return o;
}

}  // namespace

std::vector<ModelParameter> model_parameters(const std::string& model) {
  if (model == "aspen") return aspen_parameters();
  if (model == "grass") return grass_parameters();
  return {};
}

Vec3 PlantModel::leaf_pivot(const Scene& scene, PatchId id) {
  const Patch& p = scene.patch(id);
  switch (p.shape) {
    case PatchShape::polygon: return Vec3(scene.vertices()[scene.outlines()[p.outline_first]]);
    case PatchShape::mesh: return Vec3(scene.vertices()[scene.triangles()[p.first].v[0]]);
    case PatchShape::disc: return p.centroid;
  }
  return p.centroid;
}

void measure_plant(const Scene& scene, PlantReport& r, const std::string& leaf_component) {
  const auto leaf = scene.find_component(leaf_component);
  double top = -1e300, low_leaf = 1e300;
  Bounds crown;
  r.leaves = 0;
  r.leaf_area = 0;
  r.patches = r.end_patch - r.first_patch;
  const auto visit = [&](PatchId p, auto&& fn) {
    const Patch& patch = scene.patch(p);
    if (patch.shape == PatchShape::disc) {
      fn(patch.centroid);
      return;
    }
    for (std::uint32_t k = 0; k < patch.count; ++k)
      for (const Vec3& v : scene.triangle_corners(p, k)) fn(v);
  };
  for (PatchId p = r.first_patch; p < r.end_patch; ++p) {
    const bool is_leaf = leaf && scene.patch(p).component == *leaf;
    if (is_leaf) {
      ++r.leaves;
      r.leaf_area += scene.patch(p).area;
    }
    visit(p, [&](const Vec3& x) {
      top = std::max(top, x.z);
      if (is_leaf) {
        low_leaf = std::min(low_leaf, x.z);
        crown.extend(x);
      }
    });
  }
  r.height = top > -1e300 ? top - r.base.z : 0;
  r.crown_base = low_leaf < 1e300 ? low_leaf - r.base.z : 0;
  r.crown_diameter = crown.empty() ? 0 : 0.5 * ((crown.hi.x - crown.lo.x) + (crown.hi.y - crown.lo.y));
}

std::unique_ptr<PlantModel> make_plant_model(const PlantSpec& spec) {
  if (spec.model == "aspen") {
    auto g = lsystem::parse_grammar(builtin_grammars::aspen, "aspen.lsys", defines_of("aspen", aspen_parameters(), spec));
    return std::make_unique<GrammarPlant>("aspen", std::move(g), "leaf", "bark", spec, true);
  }
  if (spec.model == "grass") {
    auto g = lsystem::parse_grammar(builtin_grammars::grass, "grass.lsys", defines_of("grass", grass_parameters(), spec));
    return std::make_unique<GrammarPlant>("grass", std::move(g), "grass", "grass", spec, false);
  }
  if (spec.model == "grammar") {
    if (spec.grammar.empty()) throw InputError("model grammar needs a grammar file");
    lsystem::ParseOptions o;
    for (const auto& [k, v] : spec.parameters) o.defines[k] = v;
    auto g = lsystem::load_grammar(spec.grammar, o);
    return std::make_unique<GrammarPlant>(spec.grammar.stem().string(), std::move(g), "leaf", "bark", spec, false);
  }
  throw InputError(fmt::format("'{}' is not a plant model (aspen, grass, grammar)", spec.model));
}

}  // namespace sylva
