#pragma once
// Where the plants (or simplified trees) of a scene entry stand, read from its keys: `positions`
// ([[x, y], ...] in metres in the user's frame, wrapped into the tile), or `count` / `density` (per m^2 of tile) with
// `placement`: `random` (uniform, with `min_spacing` in metres across the periodic walls) or `grid`.

#include <cstdint>
#include <vector>

#include <sylva/input/yaml_input.hpp>
#include <sylva/scene/scene.hpp>

namespace sylva {

// Positions at height z (m) in the scene's local frame (scene/tile.hpp): given ones converted in double,
// drawn ones drawn in the local tile, so that the same entry stands at the same local places whatever the
// tile's real-world coordinates. Errors name the entry's key and value; count is limited to max_count.
std::vector<Vec3> read_placement(YamlMap& e, const Scene& scene, double z, std::uint64_t seed, long long max_count);

}  // namespace sylva
