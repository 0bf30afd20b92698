#pragma once
// The `scene:` section of sylva's input files (docs/experiment.md lists every key).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <optional>

#include <sylva/input/yaml_input.hpp>
#include <sylva/plants/plant_model.hpp>
#include <sylva/scene/scene.hpp>

namespace sylva {

class CrownSet;

struct SceneReport {
  std::vector<std::string> lines;  // what was built, for the user ("imported x.obj: 120 faces, 2 skipped")
  std::string ground_component;    // the component of the ground facets, if any
  std::vector<std::string> leaf_components;  // components that count as leaves (for LAI and LAD)
  struct Kind {
    std::string model, leaf_component;
    std::vector<PlantReport> plants;
    std::optional<double> target_lai;
    std::string lad;  // imposed LAD, or empty
  };
  std::vector<Kind> kinds;  // plants: and understory: entries, in file order
  std::shared_ptr<const CrownSet> crowns;  // simplified trees of `crowns:` entries (experiment/assembly/crowns_file.hpp)
  // Where the faces of imported components start ("tree.obj:12"), for messages about them.
  std::vector<std::pair<std::string, std::string>> component_origins;
};

// Builds the scene a `scene:` mapping describes. Entries whose building takes long (plants, meshes, leaf
// clouds, converted crowns) have their keys checked first; the caller checks the rest (YamlMap::finish).
Scene build_scene(YamlMap scene, SceneReport* report = nullptr);

// Reads a file whose top level holds `scene:` (and nothing else).
Scene load_scene_file(const std::filesystem::path& file, SceneReport* report = nullptr);

}  // namespace sylva
