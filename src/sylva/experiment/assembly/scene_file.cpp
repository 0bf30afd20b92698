#include <sylva/experiment/assembly/scene_file.hpp>

#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include <sylva/core/parallel.hpp>

#include <sylva/core/angles.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/experiment/assembly/crowns_file.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/assembly/placement_input.hpp>
#include <sylva/plants/placement.hpp>
#include <sylva/plants/structure.hpp>
#include <sylva/scene/leaf_cloud.hpp>
#include <sylva/scene/ground.hpp>
#include <sylva/scene/mesh_io.hpp>
#include <sylva/scene/random_canopy.hpp>

namespace sylva {
namespace {

Tile read_tile(YamlMap& m) {
  const auto v = m.get_numbers("tile", 0);
  if (v.size() == 2) {
    if (!(v[0] > 0 && v[1] > 0)) m.fail("tile", fmt::format("sizes [{}, {}] m must be positive", v[0], v[1]));
    return Tile::centred(v[0], v[1]);
  }
  if (v.size() == 4) {
    if (!(v[1] > v[0] && v[3] > v[2]))
      m.fail("tile", fmt::format("[x0, x1, y0, y1] = [{}, {}, {}, {}] m is empty", v[0], v[1], v[2], v[3]));
    return Tile{v[0], v[1], v[2], v[3]};
  }
  m.fail("tile", fmt::format("expected [size_x, size_y] or [x0, x1, y0, y1] in metres, found {} numbers", v.size()));
}

// scene.tile, or without it the `# sylva-tile` line of the scene's OBJ mesh.
Tile scene_tile(YamlMap& m) {
  if (m.has("tile") || !m.has("mesh") || !m.node()["mesh"].IsMap() || !m.node()["mesh"]["file"]) return read_tile(m);
  YamlMap o = m.map("mesh");
  std::optional<Tile> t;
  try {
    t = read_obj_tile(o.resolve_path(o.get<std::string>("file")));
  } catch (const IoError& e) {
    throw InputError(o.where("file"), std::string("scene.mesh.file: ") + e.what());
  }
  if (!t) m.fail("tile", "is missing, and the mesh has no '# sylva-tile x0 x1 y0 y1' line to take it from");
  return *t;
}

// A coordinate for a message: to the centimetre, without trailing zeros (500012.5, 3.17, -2).
std::string metres(double v) {
  std::string s = fmt::format("{:.2f}", v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

// A mesh whose horizontal extent (its triangles from index `first` on) differs from the tile by more than 1%
// of the tile's size is named: its LAI and BRF would be those of another tile.
std::string extent_warning(const Scene& s, std::size_t first, const std::string& file) {
  Bounds b;
  for (std::size_t i = first; i < s.triangles().size(); ++i)
    for (std::uint32_t v : s.triangles()[i].v) b.extend(Vec3(s.vertices()[v]));
  const Tile& t = s.tile();
  if (b.empty()) return "";
  const double dx = std::max(std::abs(b.lo.x - t.x0), std::abs(b.hi.x - t.x1)) / t.size_x();
  const double dy = std::max(std::abs(b.lo.y - t.y0), std::abs(b.hi.y - t.y1)) / t.size_y();
  if (std::max(dx, dy) <= 0.01) return "";
  // In the user's frame, to the centimetre (real-world coordinates have 7 digits before the point).
  const Tile& w = s.world_tile();
  const Vec3 lo = s.to_world(b.lo), hi = s.to_world(b.hi);
  return fmt::format("warning: mesh {} spans x [{}, {}], y [{}, {}] m, the tile x [{}, {}], y [{}, {}] m: "
                     "check scene.tile (a '# sylva-tile' line in the file gives it when scene.tile is left out)",
                     file, metres(lo.x), metres(hi.x), metres(lo.y), metres(hi.y), metres(w.x0), metres(w.x1),
                     metres(w.y0), metres(w.y1));
}


LeafShape read_shape(YamlMap& m) {
  const std::string s = m.get_or<std::string>("shape", "disc");
  if (s == "disc") return LeafShape::disc;
  if (s == "square") return LeafShape::square;
  if (s == "triangle") return LeafShape::triangle;
  m.fail("shape", fmt::format("'{}' is not a leaf shape (disc, square, triangle)", s));
}

LeafAngleDistribution read_lad(YamlMap& m, const std::string& key) {
  const YAML::Node n = m.node()[key];
  try {
    if (n.IsScalar()) {
      const std::string name = m.get<std::string>(key);
      return LeafAngleDistribution::named(name);
    }
    YamlMap l = m.map(key);
    const std::string type = l.get<std::string>("type");
    LeafAngleDistribution lad = LeafAngleDistribution::named("spherical");
    if (type == "ellipsoidal") {
      if (l.has("chi")) lad = LeafAngleDistribution::ellipsoidal_chi(l.get_number("chi", 1e-3, 1e3));
      else lad = LeafAngleDistribution::ellipsoidal_mean(l.get_number("mean_angle", 0.1, 89.9));
    } else if (type == "beta") {
      lad = LeafAngleDistribution::beta(l.get_number("mu", 1e-3, 1e3), l.get_number("nu", 1e-3, 1e3));
    } else if (type == "histogram") {
      lad = LeafAngleDistribution::histogram(l.get_numbers("weights", 0));
    } else {
      lad = LeafAngleDistribution::named(type);
    }
    return lad;
  } catch (const InputError& e) {
    if (e.where()) throw;
    throw InputError(m.where(key), fmt::format("{}: {}", m.key_path(key), e.what()));
  }
}

// Nothing may reach below the ground it stands on (a drooping blade tip): such a patch is lifted just above
// it. Then every plant is measured again. Plant by plant in parallel; returns the patches lifted.
std::size_t lift_above_ground(Scene& scene, std::vector<PlantReport>& plants, const std::string& leaf_component) {
  std::vector<std::size_t> lifted_of(plants.size(), 0);
  parallel_for(plants.size(), [&](std::size_t k) {
    const PlantReport& r = plants[k];
    for (PatchId p = r.first_patch; p < r.end_patch; ++p) {
      double low = 1e300;
      const Patch& patch = scene.patch(p);
      if (patch.shape == PatchShape::disc) low = patch.centroid.z;
      else
        for (std::uint32_t t = patch.first; t < patch.first + patch.count; ++t)
          for (auto v : scene.triangles()[t].v) low = std::min(low, double(scene.vertices()[v].z));
      if (low < r.base.z - 1e-3) {
        const double up = r.base.z - low + 1e-3;
        scene.map_patch(p, [&](const Vec3& x) { return Vec3{x.x, x.y, x.z + up}; });
        ++lifted_of[k];
      }
    }
    measure_plant(scene, plants[k], leaf_component);
  }, 1);
  return std::accumulate(lifted_of.begin(), lifted_of.end(), std::size_t(0));
}

// Grows a plant at each position (organ plant index first + i, seed stream seed + i), appending to the scene
// and to `plants`. Plants grow in parallel, each into a scene of its own, appended in order: the scene is the
// same as grown one after the other, whatever the threads (a plant's patches depend only on its seed).
void grow_plants(Scene& scene, const PlantModel& model, std::span<const Vec3> at, std::uint32_t first, std::uint64_t seed,
                 std::vector<PlantReport>& plants) {
  const std::size_t batch = 4 * std::size_t(std::max(1, thread_count()));
  for (std::size_t b0 = 0; b0 < at.size(); b0 += batch) {
    const std::size_t b1 = std::min(at.size(), b0 + batch);
    std::vector<Scene> parts(b1 - b0, Scene(scene.world_tile()));
    std::vector<PlantReport> grown(b1 - b0);
    parallel_for(
        b1 - b0,
        [&](std::size_t i) { grown[i] = model.grow(parts[i], at[b0 + i], first + std::uint32_t(b0 + i), mix64(seed + b0 + i)); },
        1);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const auto offset = PatchId(scene.patch_count());
      scene.append(parts[i]);
      grown[i].first_patch += offset;
      grown[i].end_patch += offset;
      plants.push_back(grown[i]);
    }
  }
}

// The LAI the grown plants' leaves must reach for `planted` plants, plant k a copy of grown plant
// k mod grown.size(), to stand at `target`: the target over the copies' share of the leaf area.
double grown_lai_target(const Scene& scene, std::span<const PlantReport> grown, std::optional<ComponentId> leaf,
                        std::size_t planted, double target) {
  if (planted == grown.size() || !leaf) return target;
  std::vector<double> area(grown.size(), 0.0);
  for (std::size_t i = 0; i < grown.size(); ++i)
    for (PatchId p = grown[i].first_patch; p < grown[i].end_patch; ++p)
      if (scene.patch(p).component == *leaf) area[i] += scene.patch(p).area;
  double in_grown = 0, in_planted = 0;
  for (std::size_t k = 0; k < planted; ++k) in_planted += area[k % grown.size()];
  for (double a : area) in_grown += a;
  return in_planted > 0 ? target * in_grown / in_planted : target;
}

// The plants at positions at[grown.size()...] as copies of the grown ones (plant k of grown plant
// k mod grown.size()), each turned about the vertical through its base by a random angle (a stream of
// `seed`); appends their reports, measured, to `plants` (organ plant index first + k).
void plant_copies(Scene& scene, std::vector<PlantReport>& plants, std::span<const Vec3> at, std::uint64_t seed,
                  std::uint32_t first, const std::string& leaf_component) {
  const std::size_t grown = plants.size();
  Rng rng(seed, 0x636f706965);
  std::vector<std::vector<Scene::Placement>> of(grown);
  std::vector<std::vector<std::size_t>> index_of(grown);
  for (std::size_t k = grown; k < at.size(); ++k) {
    const PlantReport& proto = plants[k % grown];
    Scene::Placement pl;
    pl.rotation = Mat3::rotation({0, 0, 1}, 2 * pi * rng.uniform());
    const Vec3 base{at[k].x, at[k].y, proto.base.z};
    pl.shift = base - pl.rotation * proto.base;
    pl.plant = first + std::uint32_t(k);
    of[k % grown].push_back(pl);
    index_of[k % grown].push_back(k);
  }
  std::vector<PlantReport> copies(at.size() - grown);
  for (std::size_t i = 0; i < grown; ++i) {
    if (of[i].empty()) continue;
    const PlantReport& proto = plants[i];
    // A plant that grew no patches has copies of none.
    const auto count = std::uint32_t(proto.end_patch - proto.first_patch);
    const std::size_t group = count ? scene.add_copies(proto.first_patch, count, of[i]) : 0;
    const std::size_t first_copy = count ? scene.copy_groups()[group].first_copy : 0;
    for (std::size_t c = 0; c < of[i].size(); ++c) {
      PlantReport& r = copies[index_of[i][c] - grown];
      r = proto;
      r.plant = of[i][c].plant;
      r.base = {at[index_of[i][c]].x, at[index_of[i][c]].y, proto.base.z};
      if (count == 0) continue;
      r.first_patch = scene.copies()[first_copy + 1 + c].first;
      r.end_patch = r.first_patch + count;
    }
  }
  parallel_for(copies.size(), [&](std::size_t k) { measure_plant(scene, copies[k], leaf_component); }, 1);
  plants.insert(plants.end(), copies.begin(), copies.end());
}

// One `plants:` entry: a kind of plant, where they stand and the structure they must have.
void build_plants(YamlMap e, Scene& scene, SceneReport& report, const std::string& default_model) {
  PlantSpec spec;
  spec.model = e.get_or<std::string>("model", default_model);
  if (e.has("grammar")) {
    if (spec.model != "grammar")
      e.fail("grammar", fmt::format("is read with model: grammar only; model {} grows its built-in grammar", spec.model));
    spec.grammar = e.resolve_path(e.get<std::string>("grammar"));
  }
  if (spec.model == "grass") spec.leaf_component = spec.wood_component = "grass";
  spec.leaf_component = e.get_or<std::string>("leaf_component", spec.leaf_component);
  spec.wood_component = e.get_or<std::string>("wood_component", spec.wood_component);
  if (e.has("parameters")) {
    YamlMap p = e.map("parameters");
    for (const std::string& k : p.keys()) spec.parameters[k] = p.get<double>(k);
  }
  std::unique_ptr<PlantModel> model;
  try {
    model = make_plant_model(spec);
  } catch (const InputError& err) {
    if (err.where()) throw;
    throw InputError(e.where(e.has("parameters") ? "parameters" : "model"), err.what());
  }
  const double z = 0;
  const std::uint64_t seed = std::uint64_t(e.get_or<long long>("seed", 1));
  const std::vector<Vec3> at = read_placement(e, scene, z, seed, 10'000'000);  // local
  std::optional<double> lai;
  if (e.has("lai")) lai = e.get_number("lai", 1e-4, 50);
  std::optional<LeafAngleDistribution> lad;
  if (e.has("lad")) lad = read_lad(e, "lad");
  std::size_t grown_count = at.size();
  if (e.has("distinct")) {
    const long long d = e.get<long long>("distinct");
    if (d < 1) e.fail("distinct", fmt::format("{} plants to grow: at least 1", d));
    grown_count = std::min(at.size(), std::size_t(d));
  }
  e.finish();  // before the plants grow

  SceneReport::Kind kind{model->name(), spec.leaf_component, {}, lai, lad ? lad->describe() : ""};
  const auto next_plant = [&] {
    std::uint32_t n = 0;
    for (const auto& k : report.kinds) n += std::uint32_t(k.plants.size());
    return n;
  };
  const std::uint32_t first = next_plant();
  grow_plants(scene, *model, std::span(at).first(grown_count), first, seed, kind.plants);
  // Structure control: the kind's leaves as one population (the grown plants', which the copies repeat).
  const auto leaf_id = scene.find_component(spec.leaf_component);
  const auto leaves_of = [&](std::span<const PlantReport> plants) {
    std::vector<PatchId> out;
    if (leaf_id)
      for (const PlantReport& r : plants)
        for (PatchId p = r.first_patch; p < r.end_patch; ++p)
          if (scene.patch(p).component == *leaf_id) out.push_back(p);
    return out;
  };
  std::vector<PatchId> leaves = leaves_of(kind.plants);
  const auto grown_lai = [&](double target) { return grown_lai_target(scene, kind.plants, leaf_id, at.size(), target); };
  // Structure control runs in parallel, leaf by leaf or plant by plant: every patch owns its vertices and
  // every plant its patches, so the scene does not depend on the threads.
  const auto pivots = [&] {
    std::vector<Vec3> v(leaves.size());
    parallel_for(leaves.size(), [&](std::size_t i) { v[i] = PlantModel::leaf_pivot(scene, leaves[i]); });
    return v;
  };
  const auto fit_all = [&] { parallel_for(kind.plants.size(), [&](std::size_t i) { model->fit(scene, kind.plants[i]); }, 1); };
  if (lad && !leaves.empty()) {
    impose_lad(scene, leaves, *lad, seed, pivots());
    fit_all();  // re-oriented leaves moved the crown's edge
  }
  if (lai && !leaves.empty()) {
    // The kind's own leaves reach the target, whatever other kinds share the component.
    impose_lai(scene, leaves, grown_lai(*lai), pivots());
    fit_all();
    // Fitting changed leaf areas a little; a second scaling restores the LAI (and moves crowns by far
    // less than a leaf's length).
    impose_lai(scene, leaves, grown_lai(*lai), pivots());
  }
  const std::size_t lifted = lift_above_ground(scene, kind.plants, spec.leaf_component);
  if (grown_count < at.size()) {
    plant_copies(scene, kind.plants, at, seed, first, spec.leaf_component);
    leaves = leaves_of(kind.plants);
  }
  if (std::find(report.leaf_components.begin(), report.leaf_components.end(), spec.leaf_component) == report.leaf_components.end())
    report.leaf_components.push_back(spec.leaf_component);
  double kind_area = 0;
  for (PatchId p : leaves) kind_area += scene.patch(p).area;
  std::string dims;
  if (!kind.plants.empty() && model->name() == "aspen")
    dims = fmt::format(", height {:.2f} m, crown base {:.2f} m, crown diameter {:.2f} m", kind.plants[0].height,
                       kind.plants[0].crown_base, kind.plants[0].crown_diameter);
  lsystem::TurtleDropped dropped;
  for (const PlantReport& r : kind.plants) dropped += r.dropped;
  const std::string copies =
      grown_count < at.size() ? fmt::format(" ({} grown, the others copies of them turned about the vertical)", grown_count) : "";
  report.lines.push_back(fmt::format("{}: {} plants{}, {} leaves, LAI {:.4f}{}{}{}{}", model->name(), kind.plants.size(), copies, leaves.size(),
                                     kind_area / scene.tile().area(), lad ? ", LAD " + lad->describe() : "", dims,
                                     lifted ? fmt::format(", {} patches lifted above the ground", lifted) : "",
                                     dropped.total() ? "; " + lsystem::describe(dropped) : ""));
  report.kinds.push_back(std::move(kind));
}

}  // namespace

Scene build_scene(YamlMap m, SceneReport* report) {
  auto note = [&](std::string s) {
    if (report) report->lines.push_back(std::move(s));
  };
  Scene scene(scene_tile(m));
  if (scene.origin() != Vec3{})
    note(fmt::format("tile: x [{}, {}) y [{}, {}) m; geometry stored relative to its centre ({}, {}) m", metres(scene.world_tile().x0),
                     metres(scene.world_tile().x1), metres(scene.world_tile().y0), metres(scene.world_tile().y1),
                     metres(scene.origin().x), metres(scene.origin().y)));
  if (m.has("random_leaves")) {
    YamlMap r = m.map("random_leaves");
    RandomCanopyParams p;
    p.tile = scene.world_tile();
    p.ground_facet = 0;
    p.shape = read_shape(r);
    p.leaf_size = r.get_number("size", 1e-6, 1e3);
    if (r.has("count") && r.has("lai")) r.fail("lai", "give either count or lai, not both");
    if (r.has("lai")) {
      const double lai = r.get_number("lai", 0, 100);
      p.leaves = std::size_t(std::llround(lai * p.tile.area() / leaf_area(p.shape, p.leaf_size)));
    } else {
      const long long n = r.get<long long>("count");
      if (n < 0 || n > 100'000'000) r.fail("count", fmt::format("{} is outside [0, 10^8]", n));
      p.leaves = std::size_t(n);
    }
    const auto layer = r.get_numbers("layer", 2);
    if (!(layer[1] >= layer[0])) r.fail("layer", fmt::format("[{}, {}] m is empty", layer[0], layer[1]));
    p.z_bottom = layer[0];
    p.z_top = layer[1];
    p.seed = std::uint64_t(r.get_or<long long>("seed", 1));
    p.leaf_component = r.get_or<std::string>("component", "leaf");
    scene.append(make_random_canopy(p));
    if (report) report->leaf_components.push_back(p.leaf_component);
    note(fmt::format("random leaves: {} {}s of size {} m in [{}, {}] m", p.leaves,
                     p.shape == LeafShape::disc ? "disc" : (p.shape == LeafShape::square ? "square" : "triangle"),
                     p.leaf_size, p.z_bottom, p.z_top));
  }
  if (m.has("leaf_clouds")) {
    for (YamlMap e : m.maps("leaf_clouds")) {
      const std::string leaves_name = e.get<std::string>("leaves"), crowns_name = e.get<std::string>("crowns");
      const std::string comp = e.get_or<std::string>("component", "leaf");
      e.finish();  // before the files are read
      std::vector<Disc> leaves;
      std::vector<Vec3> at;
      try {
        leaves = read_leaf_cloud(e.resolve_path(leaves_name));
      } catch (const IoError& err) {
        throw InputError(e.where("leaves"), err.what());
      }
      try {
        at = read_positions(e.resolve_path(crowns_name));
      } catch (const IoError& err) {
        throw InputError(e.where("crowns"), err.what());
      }
      for (Vec3& p : at) p = scene.to_local(p);
      scene.add_disc_cloud(leaves, at, scene.add_component(comp));
      if (report) report->leaf_components.push_back(comp);
      note(fmt::format("leaf cloud {}: {} disc leaves at each of {} crowns of {} ({} patches, ray cast as instances)",
                       leaves_name, leaves.size(), at.size(), crowns_name, leaves.size() * at.size()));
    }
  }
  if (m.has("mesh")) {
    YamlMap o = m.map("mesh");
    const std::string file = o.get<std::string>("file");
    ObjImportOptions opt;
    const std::string by = o.get_or<std::string>("components_from", "auto");
    if (by == "material") opt.component_source = ObjComponentSource::material;
    else if (by == "group") opt.component_source = ObjComponentSource::group;
    else if (by != "auto") o.fail("components_from", fmt::format("'{}' is not one of auto, material, group", by));
    o.finish();  // before the file is read
    const std::size_t first = scene.triangles().size();
    ObjImportReport rep;
    try {
      rep = read_obj(o.resolve_path(file), scene, opt);
    } catch (const IoError& e) {
      throw InputError(o.where("file"), std::string("scene.mesh.file: ") + e.what());
    }
    note(fmt::format("mesh {}: {} faces, {} patches, {} degenerate faces skipped{}", file, rep.faces, rep.patches,
                     rep.degenerate_skipped,
                     rep.thin_skipped ? fmt::format(", {} faces dropped (degenerate: no area in single precision)", rep.thin_skipped)
                                      : ""));
    if (report)
      for (const auto& [component, line] : rep.component_lines)
        report->component_origins.emplace_back(component, fmt::format("{}:{}", file, line));
    const std::string w = extent_warning(scene, first, file);
    if (!w.empty()) note(w);
  }
  SceneReport local;
  SceneReport& rep = report ? *report : local;
  for (const char* list : {"plants", "understory"})
    if (m.has(list))
      for (YamlMap e : m.maps(list)) build_plants(std::move(e), scene, rep, std::string(list) == "plants" ? "aspen" : "grass");
  if (m.has("crowns")) build_crowns(m.maps("crowns"), scene, rep);
  if (m.has("ground")) {
    YamlMap g = m.map("ground");
    const double facet = g.get_number_or("facet", 0.1, 1e-4, 1e4);
    const double z = g.get_number_or("z", 0.0, -1e4, 1e4);
    const std::string comp = g.get_or<std::string>("component", "soil");
    const std::size_t n = add_ground(scene, scene.add_component(comp), facet, z);
    if (report) report->ground_component = comp;
    note(fmt::format("ground: {} facets of {} m at z = {} m", n, facet, z));
  }
  if (scene.patch_count() == 0) {
    m.finish();  // a misspelt entry is the likely reason
    throw InputError(m.where(), "the scene is empty: give plants, crowns, random_leaves, mesh or ground");
  }
  return scene;
}

Scene load_scene_file(const std::filesystem::path& file, SceneReport* report) {
  YamlMap top = YamlMap::load_file(file);
  if (top.keys() != std::vector<std::string>{"scene"}) {
    // A whole experiment: read (and check) all of it, keep its scene.
    Experiment x = load_experiment(file);
    if (report) *report = x.scene_report;
    return x.world.geometry();
  }
  Scene s = build_scene(top.map("scene"), report);
  top.finish();
  return s;
}

}  // namespace sylva
