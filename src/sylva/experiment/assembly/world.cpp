#include <sylva/experiment/assembly/world.hpp>

#include <algorithm>

#include <fmt/format.h>

#include <sylva/experiment/assembly/crowns_file.hpp>
#include <sylva/experiment/assembly/scene_file.hpp>
#include <sylva/experiment/spec/spectra_input.hpp>

namespace sylva {
namespace {

// A material: its kind, then each side from its spectrum file or per-band lists (experiment/spec/spectra_input.hpp).
// A material of the scene's leaves (is_leaf) must say whether they transmit: a spectrum without a
// transmittance column would otherwise make them opaque without a word.
ComponentOptics read_material(YamlMap m, const std::string& name, const BandSet& bands, bool is_ground, bool is_leaf = false) {
  MaterialSide front = read_material_side(m, false, bands);
  std::string kind = m.get_or<std::string>("kind", is_ground ? "ground" : (front.transmittance ? "leaf" : "opaque"));
  if (!front.reflectance) front.reflectance = read_band_values(m, "reflectance", bands);  // missing: named so
  const MaterialSide back = read_material_side(m, true, bands);
  if (is_leaf && !front.transmittance && !m.has("kind")) {
    const bool spectrum = m.has("spectrum");
    m.fail(spectrum ? "spectrum" : "reflectance",
           fmt::format("the scene's leaves are '{}', and it gives no transmittance{}: give one (a `transmittance` list, or a "
                       "`transmittance` column in the spectrum file), or write `kind: opaque` for leaves that transmit nothing",
                       name, spectrum ? " (its spectrum file has no transmittance column)" : ""));
  }
  ComponentOptics c;
  if (kind == "leaf") {
    c = ComponentOptics::two_sided(name, *front.reflectance, front.transmittance.value_or(BandValues(bands.size(), 0.0)));
    if (back.reflectance) c.back.reflectance = *back.reflectance;
    if (back.transmittance) c.back.transmittance = *back.transmittance;
  } else if (kind == "opaque" || kind == "ground") {
    for (const MaterialSide* side : {&std::as_const(front), &back}) {
      if (!side->transmittance) continue;
      for (double t : *side->transmittance)
        if (t != 0) m.fail(side->transmittance_key, fmt::format("a {} material transmits nothing; use kind: leaf", kind));
    }
    c = kind == "ground" ? ComponentOptics::ground(name, *front.reflectance) : ComponentOptics::opaque(name, *front.reflectance);
    if (back.reflectance) {
      if (kind == "ground")
        m.fail(back.reflectance_key, "a ground material is one-sided (its back is black); use kind: opaque for two sides");
      c.back.reflectance = *back.reflectance;
    }
  } else {
    m.fail("kind", fmt::format("'{}' is not one of leaf, opaque, ground", kind));
  }
  try {
    validate(c, bands);
  } catch (const InputError& e) {
    throw InputError(m.where(), fmt::format("materials.{}: {}", name, e.what()));
  }
  return c;
}


// What the geometry's finishing steps read besides the built scene: the sides each component's optics
// make one-sided (a ground turned up) or transmitting (leaves, for the automatic element size), the sun
// for crowns labelled by the paper's scheme, the seed (porous trials, the scheme's draws) and the element
// size. Nothing else reaches them, so a world built from equal inputs over the same built scene is the same.
struct GeometryInputs {
  std::vector<std::uint8_t> one_sided, leaf;  // per component of the scene, ComponentId order
  std::optional<std::pair<double, double>> sun;  // zenith, azimuth (degrees): paper-scheme crowns only
  std::uint64_t seed = 1;
  double element_size = -1;

  bool operator==(const GeometryInputs&) const = default;
};

GeometryInputs geometry_inputs(const Scene& scene, const OpticalTable& optics, const SceneReport& report,
                               const Illumination& light, const Experiment& x) {
  GeometryInputs in;
  for (std::size_t c = 0; c < scene.components().size(); ++c) {
    const ComponentOptics* o = optics.find(scene.component_name(ComponentId(c)));
    bool transmits = false;
    if (o && !o->one_sided)
      for (double t : o->front.transmittance) transmits = transmits || t > 0;
    in.one_sided.push_back(o && o->one_sided);
    in.leaf.push_back(transmits);
  }
  if (report.crowns && report.crowns->scheme == CrownScheme::paper) in.sun = std::pair{light.sun_zenith_deg, light.sun_azimuth_deg};
  in.seed = x.seed;
  in.element_size = x.setup.element_size;
  return in;
}

// Large patches split into elements (crown facets and trunks stay whole: their crown knows them by id).
ElementMap split_into_elements(Scene& scene, const GeometryInputs& in, SceneReport& report, double& element_size_m) {
  const auto is_leaf = [&in](ComponentId c) { return in.leaf[c] != 0; };
  element_size_m = in.element_size < 0 ? auto_element_size(scene, is_leaf) : in.element_size;
  std::vector<std::uint8_t> in_crown;
  if (const CrownSet* crowns = report.crowns.get()) {
    in_crown.assign(scene.patch_count(), 0);
    for (const Crown& c : crowns->crowns()) {
      std::fill(in_crown.begin() + c.first_facet, in_crown.begin() + c.end_facet, std::uint8_t(1));
      std::fill(in_crown.begin() + c.first_trunk, in_crown.begin() + c.end_trunk, std::uint8_t(1));
    }
  }
  const auto outside_crowns = [&in_crown](PatchId p) { return in_crown.empty() || !in_crown[p]; };
  ElementMap map = make_elements(scene, element_size_m, outside_crowns);
  if (map.split()) report.lines.push_back(describe_elements(map, element_size_m));
  return map;
}


// Every component of the scene has a material; a missing one is named with where its faces come from.
void check_materials(const Scene& scene, const OpticalTable& optics, const SceneReport& report, const YamlMap& materials) {
  for (const std::string& c : scene.components()) {
    if (optics.find(c)) continue;
    std::string from;
    for (const auto& [name, where] : report.component_origins)
      if (name == c) from = fmt::format(" (its first face: {})", where);
    std::string defined;
    for (const std::string& k : materials.keys()) defined += (defined.empty() ? "" : ", ") + k;
    throw InputError(materials.where(), fmt::format("materials: no entry for the scene's component '{}'{}; defined: {}", c,
                                                    from, defined.empty() ? "none" : defined));
  }
}

// A ground material is one-sided: lit and seen from its front only, so a face whose front looks down
// would be black. Such faces are turned up, and the scene's notes count them.
void turn_ground_up(Scene& scene, const GeometryInputs& in, SceneReport& report) {
  std::vector<std::size_t> turned(scene.components().size(), 0);
  for (std::size_t i = 0; i < scene.patch_count(); ++i) {
    const Patch& p = scene.patch(PatchId(i));
    if (!in.one_sided[p.component] || !(p.normal.z < 0)) continue;
    scene.flip_patch(PatchId(i));
    ++turned[p.component];
  }
  for (std::size_t c = 0; c < turned.size(); ++c)
    if (turned[c])
      report.lines.push_back(fmt::format("{}: {} ground faces facing down turned up (a ground material is lit and seen "
                                         "from its front only)", scene.components()[c], turned[c]));
}

// The materials of a scene whose report is `report` (its ground decides their default kinds), with what
// its crowns add; every component of the scene has one.
OpticalTable read_optics(YamlMap& top, const Scene& scene, const BandSet& bands, SceneReport& report) {
  OpticalTable optics(bands);
  YamlMap materials = top.map("materials");
  for (const std::string& key : materials.keys())
    optics.add(read_material(materials.map(key), key, bands, key == report.ground_component,
                             std::find(report.leaf_components.begin(), report.leaf_components.end(), key) !=
                                 report.leaf_components.end()));
  add_crown_optics(report, optics);
  check_materials(scene, optics, report, materials);
  return optics;
}

// The geometry's last steps over a built scene: ground turned up, the paper scheme's labels, elements.
RadiativeScene finish_world(Scene scene, OpticalTable optics, const Illumination& light, const GeometryInputs& in,
                            SceneReport& report, double& element_size_m) {
  turn_ground_up(scene, in, report);
  finish_crowns(scene, report, light, in.seed);  // the paper scheme's labels depend on the sun
  ElementMap elements = split_into_elements(scene, in, report, element_size_m);
  return RadiativeScene(std::move(scene), std::move(optics), light, report.crowns, in.seed, std::move(elements));
}


}  // namespace

// The last world a BuildCache's builds made, and what it was made from.
struct BuildCache::Entry {
  ReadLog reads;               // what building the scene read of the file
  SceneReport built_report;    // the report of build_scene alone
  GeometryInputs inputs;
  std::vector<std::string> finish_lines;  // what the finishing steps added to the report
  double element_size_m = 0;
  RadiativeScene world;
};

BuildCache::BuildCache() = default;
BuildCache::~BuildCache() = default;

void BuildCache::check_ranges(const ExperimentSpec& spec) const {
  if (m_last) m_last->reads.check_ranges(spec.root, spec.file);
}

void BuildCache::keep(std::unique_ptr<Entry> entry) {
  m_last = std::move(entry);
  ++m_scenes_built;
}


void check_material_entries(YamlMap& top, const BandSet& bands) {
  if (!top.has("materials")) return;
  YamlMap materials = top.map("materials");
  for (const std::string& key : materials.keys()) read_material(materials.map(key), key, bands, false);
}

// The scene, then the materials (the ground the scene has decides their default kinds), then what the
// crowns add to both; the radiative scene of all of it. With a cache, the last world's geometry is reused
// when building the scene would read the same values (ReadLog) and its finishing steps the same inputs.
RadiativeScene read_world(YamlMap& top, Experiment& x, const Illumination& light, BuildCache* cache) {
  BuildCache::Entry* last = cache ? cache->last() : nullptr;
  if (last && last->reads.same_in(top.node())) {
    x.scene_report = last->built_report;
    const Scene& built = last->world.geometry();
    OpticalTable optics = read_optics(top, built, x.bands, x.scene_report);
    if (geometry_inputs(built, optics, x.scene_report, light, x) == last->inputs) {
      x.scene_report.lines.insert(x.scene_report.lines.end(), last->finish_lines.begin(), last->finish_lines.end());
      x.element_size_m = last->element_size_m;
      return last->world.with_sources(std::move(optics), light);
    }
  }
  auto entry = std::make_unique<BuildCache::Entry>();
  Scene scene;
  {
    ReadScope scope(top, entry->reads);
    scene = build_scene(top.map("scene"), &x.scene_report);
  }
  entry->built_report = x.scene_report;
  OpticalTable optics = read_optics(top, scene, x.bands, x.scene_report);
  entry->inputs = geometry_inputs(scene, optics, x.scene_report, light, x);
  const std::size_t lines = x.scene_report.lines.size();
  RadiativeScene world = finish_world(std::move(scene), std::move(optics), light, entry->inputs, x.scene_report, x.element_size_m);
  if (!cache) return world;
  entry->finish_lines.assign(x.scene_report.lines.begin() + std::ptrdiff_t(lines), x.scene_report.lines.end());
  entry->element_size_m = x.element_size_m;
  entry->world = world;
  cache->keep(std::move(entry));
  return world;
}


}  // namespace sylva
