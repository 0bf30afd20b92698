#include <sylva/experiment/assembly/structure_report.hpp>

#include <nlohmann/json.hpp>

#include <sylva/core/angles.hpp>
#include <sylva/core/atomic_file.hpp>
#include <sylva/plants/structure.hpp>

namespace sylva {

void write_structure_json(const Scene& scene, const SceneReport& report, const std::filesystem::path& path) {
  nlohmann::ordered_json j;
  // Positions in the user's frame (scene/tile.hpp), in double.
  const Tile& t = scene.world_tile();
  j["tile_m"] = {t.x0, t.x1, t.y0, t.y1};
  nlohmann::ordered_json comps;
  for (std::size_t c = 0; c < scene.components().size(); ++c) {
    std::size_t n = 0;
    for (const Patch& p : scene.patches()) n += p.component == c;
    comps[scene.components()[c]] = {{"patches", n}, {"area_m2", scene.area(ComponentId(c))}, {"area_index", scene.area_index(ComponentId(c))}};
  }
  j["components"] = comps;
  std::vector<ComponentId> leaf_ids;
  for (const auto& name : report.leaf_components)
    if (auto id = scene.find_component(name)) leaf_ids.push_back(*id);
  const auto leaves = patches_of(scene, leaf_ids);
  double lai = 0;
  for (ComponentId c : leaf_ids) lai += scene.area_index(c);
  j["leaf_components"] = report.leaf_components;
  j["lai_total"] = lai;
  j["lad_histogram"] = {{"bin_deg", 5}, {"fractions", inclination_histogram(scene, leaves, 18)}};
  nlohmann::ordered_json g = nlohmann::json::array();
  for (int z = 0; z <= 90; z += 5) g.push_back({{"zenith_deg", z}, {"g", scene_g_function(scene, leaves, radians(std::min(z, 89)))}});
  j["g_function"] = g;
  nlohmann::ordered_json kinds = nlohmann::json::array();
  for (const auto& k : report.kinds) {
    nlohmann::ordered_json plants = nlohmann::json::array();
    for (const PlantReport& r : k.plants) {
      const Vec3 base = scene.to_world(r.base);
      plants.push_back({{"base_m", {base.x, base.y, base.z}}, {"height_m", r.height}, {"crown_base_m", r.crown_base},
                        {"crown_diameter_m", r.crown_diameter}, {"leaves", r.leaves}, {"leaf_area_m2", r.leaf_area}});
    }
    kinds.push_back({{"model", k.model}, {"leaf_component", k.leaf_component}, {"target_lai", k.target_lai ? nlohmann::json(*k.target_lai) : nlohmann::json()},
                     {"lad", k.lad}, {"plants", plants}});
  }
  j["plants"] = kinds;
  Bounds b = scene.bounds();
  if (!b.empty()) b = {scene.to_world(b.lo), scene.to_world(b.hi)};
  j["bounds_m"] = {{"min", {b.lo.x, b.lo.y, b.lo.z}}, {"max", {b.hi.x, b.hi.y, b.hi.z}}};
  j["notes"] = report.lines;
  AtomicFile f(path);
  f.stream() << j.dump(2) << "\n";
  f.commit();
}

}  // namespace sylva
