#pragma once
// structure.json: what a generated scene is made of (LAI per component and in total, leaf angle histogram,
// G-function, patch counts, plant sizes, bounds), for checking it against what was asked. Positions (tile,
// plant bases, bounds) are in the user's frame (scene/tile.hpp).

#include <filesystem>

#include <sylva/experiment/assembly/scene_file.hpp>

namespace sylva {

void write_structure_json(const Scene& scene, const SceneReport& report, const std::filesystem::path& path);

}  // namespace sylva
