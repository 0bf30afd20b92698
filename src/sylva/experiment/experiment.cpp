#include <sylva/experiment/experiment.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include <sylva/core/resources.hpp>
#include <sylva/experiment/crowns_file.hpp>
#include <sylva/experiment/scene_file.hpp>
#include <sylva/experiment/spectra_input.hpp>
#include <sylva/input/options_input.hpp>
#include <sylva/radiative/replicates.hpp>

namespace sylva {
namespace {

// The views of a sensor section: a plane sweep, or a hemispherical grid with its spacing (degrees).
struct ViewSet {
  std::vector<ViewDirection> views;
  ViewLayout layout = ViewLayout::plane;
  double zenith_step = 5, azimuth_step = 15;  // hemisphere only
};

void set_views(Experiment& x, ViewSet v) {
  x.views = std::move(v.views);
  x.view_layout = v.layout;
  x.grid_zenith_step = v.zenith_step;
  x.grid_azimuth_step = v.azimuth_step;
}

// A material: its kind, then each side from its spectrum file or per-band lists (experiment/spectra_input.hpp).
ComponentOptics read_material(YamlMap m, const std::string& name, const BandSet& bands, bool is_ground) {
  MaterialSide front = read_material_side(m, false, bands);
  std::string kind = m.get_or<std::string>("kind", is_ground ? "ground" : (front.transmittance ? "leaf" : "opaque"));
  if (!front.reflectance) front.reflectance = read_band_values(m, "reflectance", bands);  // missing: named so
  const MaterialSide back = read_material_side(m, true, bands);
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

// One entry of sensor.plane: principal, cross, or an azimuth in degrees; `what` names it in errors.
double read_plane(YamlMap& s, const std::string& p, const std::string& what, const Illumination& light) {
  if (p == "principal") return light.sun_azimuth_deg;
  if (p == "cross") return std::fmod(light.sun_azimuth_deg + 90, 360);
  double plane = 0;
  try {
    std::size_t used = 0;
    plane = std::stod(p, &used);
    if (used != p.size()) throw std::invalid_argument(p);
  } catch (const std::exception&) {
    s.fail("plane", fmt::format("{}'{}' is not principal, cross, or an azimuth in degrees", what, p));
  }
  if (plane < 0 || plane >= 360) s.fail("plane", fmt::format("{}azimuth {} is outside [0, 360)", what, plane));
  return plane;
}

// sensor.plane: one plane or a list of them (default: the principal plane).
std::vector<double> read_planes(YamlMap& s, const Illumination& light) {
  if (!s.has("plane")) return {light.sun_azimuth_deg};
  const YAML::Node n = s.node()["plane"];
  if (!n.IsSequence()) return {read_plane(s, s.get<std::string>("plane"), "", light)};
  s.mark_read("plane");
  if (n.size() == 0) s.fail("plane", "an empty list of planes");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string what = fmt::format("[{}]: ", i);
    if (!n[i].IsScalar()) s.fail("plane", what + "expected principal, cross or an azimuth");
    const double p = read_plane(s, n[i].as<std::string>(), what, light);
    for (double q : out)
      if (std::abs(q - p) < 1e-9) s.fail("plane", fmt::format("{}the plane of azimuth {:g} is listed twice", what, p));
    out.push_back(p);
  }
  return out;
}

// sensor.zenith: a range {from, to, step}, a list of signed view zeniths, or one (degrees).
std::vector<double> read_zeniths(YamlMap& s) {
  double from = -65, to = 65, step = 5;
  if (s.has("zenith")) {
    const YAML::Node n = s.node()["zenith"];
    if (n.IsSequence()) {
      const std::vector<double> z = s.get_numbers("zenith", 0);
      if (z.empty()) s.fail("zenith", "an empty list of view zeniths");
      for (double v : z)
        if (!(std::abs(v) < 90)) s.fail("zenith", fmt::format("view zenith {} degrees reaches the horizon (|vza| must be below 90)", v));
      return z;
    }
    if (n.IsScalar()) return {s.get_number("zenith", -89.9, 89.9)};
    YamlMap z = s.map("zenith");
    from = z.get_number_or("from", from, -89.9, 89.9);
    to = z.get_number_or("to", to, -89.9, 89.9);
    step = z.get_number_or("step", step, 1e-3, 180);
  }
  std::vector<double> out;
  try {
    for (const ViewDirection& v : plane_sweep(0, from, to, step)) out.push_back(v.vza_deg);
  } catch (const InputError& e) {
    throw InputError(s.where("zenith"), std::string("sensor.zenith: ") + e.what());
  }
  return out;
}

// sensor.views: an explicit list of {zenith, azimuth} (degrees: zenith in [0, 90), the sensor's azimuth).
std::vector<ViewDirection> read_view_list(YamlMap& s) {
  std::vector<ViewDirection> out;
  for (YamlMap& v : s.maps("views")) out.push_back({v.get_number("zenith", 0, 89.9), v.get_number("azimuth", 0, 360)});
  if (out.empty()) s.fail("views", "an empty list of views");
  for (ViewDirection& v : out) v.vaa_deg = std::fmod(v.vaa_deg, 360.0);
  return out;
}

ViewSet read_views(YamlMap& s, const Illumination& light) {
  ViewSet out;
  if (s.has("hemisphere")) {
    YamlMap h = s.map("hemisphere");
    const double zmax = h.get_number_or("max_zenith", 75, 0, 89);
    out.zenith_step = h.get_number_or("zenith_step", 5, 0.1, 90);
    out.azimuth_step = h.get_number_or("azimuth_step", 15, 0.1, 360);
    out.layout = ViewLayout::hemisphere;
    out.views = hemisphere_grid(zmax, out.zenith_step, out.azimuth_step);
    return out;
  }
  if (s.has("views")) {
    for (const char* k : {"plane", "zenith"})
      if (s.has(k)) s.fail(k, "sensor.views lists its views itself: leave out sensor.plane and sensor.zenith");
    out.layout = ViewLayout::list;
    out.views = read_view_list(s);
    return out;
  }
  const std::vector<double> planes = read_planes(s, light);
  const std::vector<double> zeniths = read_zeniths(s);
  out.layout = ViewLayout::plane;
  for (double p : planes) {
    const std::vector<ViewDirection> v = plane_views(p, zeniths);
    out.views.insert(out.views.end(), v.begin(), v.end());
  }
  return out;
}

Illumination read_light(YamlMap& top, const BandSet& bands) {
  Illumination light;
  if (top.has("sun")) {
    YamlMap s = top.map("sun");
    read_options(s, light, sun_options());
    if (s.has("irradiance")) {
      // One number a band, or one number for every band.
      const bool one = s.node()["irradiance"].IsScalar();
      const auto v = one ? std::vector<double>(bands.size(), s.get_number("irradiance", -1e300, 1e300))
                         : s.get_numbers("irradiance", bands.size());
      for (double e : v)
        if (!(e > 0)) s.fail("irradiance", fmt::format("{} W/m^2 is not positive", e));
      light.horizontal_irradiance = BandValues(v);
    }
  }
  if (top.has("sky")) {
    YamlMap sky = top.map("sky");
    read_options(sky, light, sky_options());
  }
  light.validate(bands);
  return light;
}

void read_solvers(YamlMap& top, Experiment& x) {
  x.radiosity.form_factors.seed = x.seed;
  x.radiosity.keep_form_factors = false;  // a run solves once (a sweep that solves again keeps them)
  if (top.has("radiosity")) {
    YamlMap r = top.map("radiosity");
    read_options(r, x.radiosity, radiosity_options());
    read_options(r, x.setup, radiosity_setup_options());
  }
  const std::string solver = top.get_or<std::string>("solver", "radiosity");
  if (solver == "radiosity") x.solver = SolverKind::radiosity;
  else if (solver == "photon") x.solver = SolverKind::photon;
  else if (solver == "both") x.solver = SolverKind::both;
  else top.fail("solver", fmt::format("'{}' is not radiosity, photon or both", solver));
  x.photon.seed = x.seed;
  if (top.has("photon")) {
    YamlMap p = top.map("photon");
    read_options(p, x.photon, photon_options());
  }
}

void read_sensor(YamlMap& top, const Illumination& light, Experiment& x) {
  x.sensor.seed = x.seed;
  if (!top.has("sensor")) {
    YamlMap empty = YamlMap::load_string("{}", top.file());
    set_views(x, read_views(empty, light));
    return;
  }
  YamlMap s = top.map("sensor");
  read_options(s, x.sensor, sensor_options());
  try {
    x.sensor.validate();
  } catch (const InputError& e) {
    throw InputError(s.where("batches"), e.what());
  }
  set_views(x, read_views(s, light));
}

void read_images(YamlMap& top, Experiment& x) {
  if (!top.has("images")) return;
  const bool rgb = x.bands.find("red") && x.bands.find("green") && x.bands.find("blue");
  for (YamlMap im : top.maps("images")) {
    ImageSpec spec;
    const double z = im.get_number_or("zenith", 0, 0, 89);
    spec.view = {z, im.get_number_or("azimuth", 0, 0, 359.999999)};
    spec.width = int(im.get_number_or("width", 512, 8, 8192));
    spec.height = int(im.get_number_or("height", spec.width, 8, 8192));
    spec.band = im.get_or<std::string>("band", rgb ? "rgb" : x.bands[0].name);
    if (spec.band != "rgb" && !x.bands.find(spec.band)) im.fail("band", fmt::format("'{}' is not a band of this experiment", spec.band));
    if (spec.band == "rgb" && !rgb) im.fail("band", "rgb needs bands named red, green and blue");
    x.images.push_back(spec);
  }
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

// `outputs: [brf.csv, plots]` or `outputs: all`.
void read_outputs(YamlMap& top, Experiment& x) {
  if (!top.has("outputs")) return;
  top.mark_read("outputs");
  const YAML::Node& n = top.node()["outputs"];
  std::vector<std::string> names;
  if (n.IsScalar()) names.push_back(n.Scalar());
  else if (n.IsSequence())
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) top.fail("outputs", fmt::format("[{}] is not a name (a file such as brf.csv, or plots)", i));
      names.push_back(n[i].Scalar());
    }
  else top.fail("outputs", "expected a name or a list of names (brf.csv, plots, ...)");
  x.outputs = parse_output_selection(std::move(names), top.where("outputs"));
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
    optics.add(read_material(materials.map(key), key, bands, key == report.ground_component));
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

void BuildCache::keep(std::unique_ptr<Entry> entry) {
  m_last = std::move(entry);
  ++m_scenes_built;
}

namespace {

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

}  // namespace

ExperimentSpec ExperimentSpec::parse(const std::string& text, const std::string& file) {
  ExperimentSpec spec;
  spec.root = YamlMap::load_string(text, file).node();
  spec.text = text;
  spec.file = file;
  return spec;
}

ExperimentSpec ExperimentSpec::load(const std::filesystem::path& file) {
  // A folder or a device is refused by name; the YAML tree takes many times the text.
  ExperimentSpec spec = parse(read_text_file(file, 16.0), file.string());
  spec.path = file;
  return spec;
}

bool ExperimentSpec::is_sweep() const { return root.IsMap() && root["sweep"]; }

std::string ExperimentSpec::name() const {
  return path.empty() ? std::string() : path.stem().string();
}

Experiment build(const ExperimentSpec& spec, BuildCache* cache) {
  Experiment x;
  x.source = spec.text;
  x.path = spec.path;
  x.name = spec.name();
  // Relative paths inside the file (meshes) resolve against its folder: YamlMap does it from the name.
  YamlMap top = YamlMap::from_node(spec.root, spec.file);
  if (top.has("sweep")) {  // read by the sweep runner (experiment/sweep.hpp)
    top.mark_read("sweep");
    x.sweep_section = top.where("sweep");
  }
  const long long seed = top.get_or<long long>("seed", 1);
  if (seed < 0) top.fail("seed", fmt::format("{} is negative", seed));
  x.seed = std::uint64_t(seed);
  x.bands = read_bands(top);
  const Illumination light = read_light(top, x.bands);
  read_solvers(top, x);
  read_sensor(top, light, x);
  read_images(top, x);
  read_outputs(top, x);
  if (x.solver != SolverKind::radiosity && x.sensor.projection == Projection::perspective)
    top.fail("solver", "photon tracing estimates the orthographic BRF only; use sensor.type: orthographic");
  if (x.solver == SolverKind::photon && !x.images.empty())
    top.fail("solver", "images are rendered from the radiosity solution; use solver: radiosity or both");
  // Every key of the sections read so far is checked before the scene, the long part, is built; the
  // scene and the materials are read next (their own keys are checked at the end).
  for (const char* later : {"scene", "materials"})
    if (top.has(later)) top.mark_read(later);
  top.finish();
  x.world = read_world(top, x, light, cache);
  top.finish();
  return x;
}

Experiment parse_experiment(const std::string& text, const std::string& name) {
  return build(ExperimentSpec::parse(text, name));
}

Experiment load_experiment(const std::filesystem::path& file) { return build(ExperimentSpec::load(file)); }

std::span<const Option<RadiositySetup>> radiosity_setup_options() {
  using O = RadiositySetup;
  static constexpr OptionKeyword sizes[] = {{"auto", -1}, {"off", 0}};
  static const Option<O> rows[] = {
      {{"replicates", OptionKind::integer, 1, 64, "solutions",
        "independent radiosity solutions that share the run's `rays_per_side` and `sun_samples` (each K/R and S/R, "
        "rounded up to a full stratification grid, from its own random streams; solved one at a time, so the cost and "
        "memory are about one solution's): outputs are their mean, and the BRF `stderr` adds the solution's noise, "
        "from the replicates' differences along the same sensor rays, to the sensor's (docs/physics.md, \"Elements, "
        "and the error bars of the solution\"); with 1 the stderr is the sensor's alone and leaves out the solution's "
        "noise (0.15% in the NIR on a 2 m tile of 5 cm leaves, against the sensor's 0.18%)"},
       SYLVA_OPTION_FIELD(O, replicates)},
      {{"element_size", OptionKind::real, 1e-4, 1e4, "m",
        "patches larger than this (squared: the element area) are split into triangular elements, each with its own "
        "sunlit fraction, form-factor rays and exitance, for every solver; `auto` is twice the leaf size (the square "
        "root of the area-weighted median area of the patches of transmitting components), `off` splits nothing. Crown "
        "facets and trunks stay whole. patches.csv sums the elements of each input patch; scene.ply shows the elements. "
        "The summary line `elements: ...` says what was split",
        {}, sizes},
       SYLVA_OPTION_FIELD(O, element_size)},
  };
  return rows;
}

namespace {

int share(int total, int replicates) { return (total + replicates - 1) / replicates; }

}  // namespace

RadiosityOptions Experiment::radiosity_replicate(int r) const {
  RadiosityOptions o = radiosity;
  o.form_factors.rays_per_side = share(radiosity.form_factors.rays_per_side, setup.replicates);
  o.sun_samples = share(radiosity.sun_samples, setup.replicates);
  o.form_factors.seed = replicate_seed(radiosity.form_factors.seed, r);
  return o;
}


const char* view_layout_name(ViewLayout l) {
  return l == ViewLayout::plane ? "plane" : l == ViewLayout::hemisphere ? "hemisphere" : "list";
}

}  // namespace sylva
