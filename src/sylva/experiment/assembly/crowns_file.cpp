#include <sylva/experiment/assembly/crowns_file.hpp>

#include <fmt/format.h>

#include <sylva/crowns/paper_scheme.hpp>
#include <sylva/experiment/assembly/placement_input.hpp>
#include <sylva/plants/placement.hpp>
#include <sylva/plants/to_crowns.hpp>

namespace sylva {
namespace {

// A positive size in metres; the message names the key and the value.
double read_length(YamlMap& e, const std::string& key, double fallback, double lo_exclusive) {
  if (!e.has(key)) return fallback;
  const double v = e.get<double>(key);
  if (!(v > lo_exclusive) || v > 1e4)
    e.fail(key, fmt::format("{} m is {}", v, v <= lo_exclusive ? (lo_exclusive == 0 ? "not positive" : "too small") : "above 10^4 m"));
  return v;
}

// The entry's scheme and component names, which every entry of the scene shares.
void read_scheme(YamlMap& e, CrownSet& set, bool first) {
  CrownScheme scheme = CrownScheme::porous;
  if (e.has("scheme")) {
    try {
      scheme = crown_scheme_from_name(e.get<std::string>("scheme"));
    } catch (const InputError& err) {
      if (err.where()) throw;
      e.fail("scheme", err.what());
    }
  }
  if (!first && scheme != set.scheme)
    e.fail("scheme", fmt::format("'{}' differs from the first entry's '{}': one scheme per scene", crown_scheme_name(scheme),
                                 crown_scheme_name(set.scheme)));
  set.scheme = scheme;
  if (e.has("components")) {
    YamlMap c = e.map("components");
    CrownComponents& n = set.components;
    n.leaf = c.get_or<std::string>("leaf", n.leaf);
    n.bark = c.get_or<std::string>("bark", n.bark);
    n.transmitted = c.get_or<std::string>("transmitted", n.transmitted);
    n.absorbed = c.get_or<std::string>("absorbed", n.absorbed);
    n.shaded_soil = c.get_or<std::string>("shaded_soil", n.shaded_soil);
    n.foliage = c.get_or<std::string>("foliage", n.foliage);
  }
}

// The resolution, shells, trunk and LAD of the entry's trees.
CrownSpec read_prototype(YamlMap& e, CrownScheme scheme) {
  CrownSpec proto;
  if (e.has("facets")) {
    const auto f = e.get_numbers("facets", 2);
    if (f[0] < 2 || f[0] > 1000 || f[0] != std::floor(f[0]))
      e.fail("facets", fmt::format("rings {} is not a whole number in [2, 1000]", f[0]));
    if (f[1] < 3 || f[1] > 1000 || f[1] != std::floor(f[1]))
      e.fail("facets", fmt::format("segments {} is not a whole number in [3, 1000]", f[1]));
    proto.rings = int(f[0]);
    proto.segments = int(f[1]);
  }
  proto.shells = scheme == CrownScheme::porous ? 2 : 1;
  if (e.has("shells")) {
    const double m = e.get_number("shells", 1, 16);
    if (m != std::floor(m)) e.fail("shells", fmt::format("{} is not a whole number", m));
    if (m > 1 && scheme == CrownScheme::paper)
      e.fail("shells", "nested shells need scheme porous (the paper scheme labels one envelope)");
    proto.shells = int(m);
  }
  if (e.has("trunk_radius")) {
    const double r = e.get<double>("trunk_radius");
    if (!(r >= 0) || r > 100) e.fail("trunk_radius", fmt::format("{} m is {}", r, r < 0 ? "negative" : "above 100 m"));
    proto.trunk_radius = r;
  }
  proto.trunk_sides = int(e.get_number_or("trunk_sides", proto.trunk_sides, 3, 1000));
  if (scheme == CrownScheme::paper) proto.element_size = 0;
  if (e.has("element_size")) {
    const double h = e.get<double>("element_size");
    if (h != 0 && !(h >= 0.005 && h <= 1))
      e.fail("element_size", fmt::format("{} m is outside [0.005, 1] m (0: no frozen gap field)", h));
    if (h != 0 && scheme == CrownScheme::paper)
      e.fail("element_size", "the gap field is the porous scheme's (the paper scheme's crowns are opaque)");
    proto.element_size = h;
  }
  if (e.has("lad")) {
    try {
      proto.lad = LeafAngleDistribution::named(e.get<std::string>("lad"));
    } catch (const InputError& err) {
      if (err.where()) throw;
      e.fail("lad", err.what());
    }
  }
  return proto;
}

// `from: plants`: the realistic trees grown so far become simplified ones; the scene is rebuilt with them.
void convert_plants(YamlMap& e, CrownSet& set, const CrownSpec& proto, Scene& scene, SceneReport& report) {
  const std::string from = e.get<std::string>("from");
  if (from != "plants") e.fail("from", fmt::format("'{}' is not plants", from));
  for (const char* k : {"count", "density", "positions", "height", "crown_base", "vertical_radius",
                        "horizontal_radius", "lai", "leaf_area", "favd"})
    if (e.has(k)) e.fail(k, "the trees' sizes and leaf area come from the plants with `from: plants`");
  const bool keep_wood = e.get_or<bool>("wood", set.scheme == CrownScheme::porous);
  if (keep_wood && set.scheme == CrownScheme::paper)
    e.fail("wood", "the paper scheme's facets are leaves only: wood needs scheme porous");
  const bool measure_gaps = e.get_or<bool>("measure_gaps", set.scheme == CrownScheme::porous);
  e.finish();  // before the trees are converted
  std::vector<PlantReport> trees;
  std::string leaf_component = "leaf";
  for (const SceneReport::Kind& k : report.kinds) {
    trees.insert(trees.end(), k.plants.begin(), k.plants.end());
    leaf_component = k.leaf_component;
  }
  if (trees.empty()) e.fail("from", "there are no plants to simplify: put `plants:` entries in the scene");
  std::size_t tree_patches = 0;
  for (const PlantReport& t : trees) tree_patches += t.end_patch - t.first_patch;
  if (tree_patches != scene.patch_count())
    e.fail("from", "`from: plants` needs a scene of plants only (no random_leaves, mesh or understory)");
  ConversionReport conv;
  ConversionOptions copt;
  copt.keep_wood = keep_wood;
  copt.leaf_size = !e.has("element_size");  // given: it stands
  std::unique_ptr<RayCaster> gaps;
  if (measure_gaps) {
    gaps = make_ray_caster(scene, {.periodic = false});
    copt.measure_gaps = gaps.get();
  }
  const auto specs = simplify_trees(scene, trees, leaf_component, proto, copt, &conv);
  gaps.reset();
  set.components.leaf = leaf_component;
  scene = Scene(scene.world_tile());
  for (const CrownSpec& s : specs) set.add(scene, s);
  report.kinds.clear();
  report.lines.push_back(fmt::format(
      "simplified {} trees: {} patches -> {} ({:.1f} times fewer), leaf area {:.4f} -> {:.4f} m^2, wood in the "
      "crowns {:.4f} m^2, clumping {:.3f} ({:.3f}-{:.3f}, {} rays), element size {:.4f}-{:.4f} m",
      trees.size(), conv.realistic_patches, conv.simplified_patches, conv.reduction(), conv.realistic_leaf_area,
      conv.simplified_leaf_area, conv.wood_area, conv.clumping_mean, conv.clumping_min, conv.clumping_max,
      conv.gap_rays, conv.element_size_min, conv.element_size_max));
}

// Trees given by their sizes and leaf area, placed on the tile.
void place_crowns(YamlMap& e, CrownSet& set, CrownSpec proto, Scene& scene, SceneReport& report) {
  const std::vector<Vec3> at = read_placement(e, scene, 0.0, std::uint64_t(e.get_or<long long>("seed", 1)), 1'000'000);
  proto.height = read_length(e, "height", proto.height, 0);
  if (e.has("crown_base") && e.has("vertical_radius")) e.fail("vertical_radius", "give crown_base or vertical_radius, not both");
  if (e.has("crown_base")) {
    const double b = e.get<double>("crown_base");
    if (!(b >= 0) || !(b < proto.height))
      e.fail("crown_base", fmt::format("{} m is outside [0, height = {} m)", b, proto.height));
    proto.crown_base = b;
  } else if (e.has("vertical_radius")) {
    const double v = read_length(e, "vertical_radius", 1, 0);
    if (!(2 * v <= proto.height))
      e.fail("vertical_radius", fmt::format("{} m: the crown (2 x {} m) is taller than the tree ({} m)", v, v, proto.height));
    proto.crown_base = proto.height - 2 * v;
  } else if (!(proto.crown_base < proto.height)) {
    e.fail("height", fmt::format("{} m is not above the default crown base {} m; give crown_base", proto.height, proto.crown_base));
  }
  proto.horizontal_radius = read_length(e, "horizontal_radius", proto.horizontal_radius, 0);
  const int given = int(e.has("lai")) + int(e.has("leaf_area")) + int(e.has("favd"));
  if (given != 1) e.fail(given ? "favd" : "lai", "give one of lai, leaf_area (m^2 per tree) or favd (m^2/m^3)");
  const auto non_negative = [&](const char* key, double hi) {
    const double v = e.get<double>(key);
    if (!(v >= 0) || v > hi) e.fail(key, fmt::format("{} is {}", v, v < 0 ? "negative" : fmt::format("above {}", hi)));
    return v;
  };
  if (e.has("lai")) {
    const double lai = non_negative("lai", 100);
    proto.leaf_area = at.empty() ? 0.0 : lai * scene.tile().area() / double(at.size());
  } else if (e.has("leaf_area")) {
    proto.leaf_area = non_negative("leaf_area", 1e6);
  } else {
    const double favd = non_negative("favd", 1e3);
    proto.leaf_area = favd * Ellipsoid(envelope_of(proto)).volume();
  }
  for (const Vec3& p : at) {
    CrownSpec s = proto;
    s.base = p;
    set.add(scene, s);
  }
  const Crown* c = set.size() ? &set.crowns().back() : nullptr;
  report.lines.push_back(fmt::format(
      "crowns ({}): {} trees, height {:g} m, crown base {:g} m, semi-axes {:g} m (horizontal) x {:g} m (vertical), "
      "{} facets each, leaf area {:.3f} m^2 each, FAVD {:.4f} m^2/m^3, element size {:g} m",
      crown_scheme_name(set.scheme), at.size(), proto.height, proto.crown_base, proto.horizontal_radius,
      0.5 * (proto.height - proto.crown_base), proto.rings * proto.segments * proto.shells, proto.leaf_area, c ? c->favd : 0.0,
      proto.element_size));
}

}  // namespace

void build_crowns(std::vector<YamlMap> entries, Scene& scene, SceneReport& report) {
  auto set = std::make_shared<CrownSet>();
  bool first = true;
  for (YamlMap& e : entries) {
    read_scheme(e, *set, first);
    first = false;
    const CrownSpec proto = read_prototype(e, set->scheme);
    if (e.has("from")) convert_plants(e, *set, proto, scene, report);
    else place_crowns(e, *set, proto, scene, report);
  }
  if (std::find(report.leaf_components.begin(), report.leaf_components.end(), set->components.leaf) ==
      report.leaf_components.end())
    report.leaf_components.push_back(set->components.leaf);
  report.crowns = set;
}

void add_crown_optics(SceneReport& report, OpticalTable& optics) {
  const auto& crowns = report.crowns;
  if (!crowns || !(crowns->wood_area() > 0)) return;
  const CrownComponents& n = crowns->components;
  if (optics.find(n.foliage)) return;  // given as a material of its own
  const ComponentOptics* leaf = optics.find(n.leaf);
  const ComponentOptics* bark = optics.find(n.bark);
  for (const auto& [name, found] : {std::pair{n.leaf, leaf}, std::pair{n.bark, bark}})
    if (!found)
      throw InputError(fmt::format("materials: '{}' is missing: the crowns' {} is mixed from the materials '{}' and '{}'",
                                   name, n.foliage, n.leaf, n.bark));
  optics.add(crown_foliage_optics(*crowns, *leaf, *bark));
  report.lines.push_back(fmt::format("crown foliage: {} mixed from {} and {}, wood share {:.4f} of the interception",
                                     n.foliage, n.leaf, n.bark, crowns->wood_share()));
}

void finish_crowns(Scene& scene, SceneReport& report, const Illumination& light, std::uint64_t seed) {
  const auto& crowns = report.crowns;
  if (!crowns || crowns->scheme != CrownScheme::paper) return;
  std::optional<ComponentId> ground;
  if (!report.ground_component.empty()) ground = scene.find_component(report.ground_component);
  const PaperSchemeReport r = apply_paper_scheme(scene, *crowns, light.sun_direction(), ground, seed);
  report.lines.push_back(fmt::format(
      "paper scheme for the sun: {} sunlit leaf facets, {} transmitted, {} absorbed; {} shaded soil facets, {} sunlit",
      r.sunlit, r.transmitted, r.absorbed, r.shaded_soil, r.sunlit_soil));
}

}  // namespace sylva
