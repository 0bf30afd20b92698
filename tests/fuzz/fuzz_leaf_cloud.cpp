// Fuzz target: the leaf-cloud and crown-position readers, from memory, and instancing what they read.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include <sylva/core/error.hpp>
#include <sylva/raycast/ray_caster.hpp>
#include <sylva/scene/leaf_cloud.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    std::istringstream a(text), b(text);
    const auto leaves = sylva::read_leaf_cloud(a, "leaves.txt");
    std::vector<sylva::Vec3> at = {{0, 0, 1}};
    try {
      at = sylva::read_positions(b, "crowns.txt");
    } catch (const sylva::InputError&) {
    }
    if (leaves.size() * at.size() > 20000) return 0;
    sylva::Scene scene(sylva::Tile::centred(2, 2));
    scene.add_disc_cloud(leaves, at, scene.add_component("leaf"));
    const auto rc = sylva::make_ray_caster(scene);
    sylva::Ray r;
    r.origin = {0.1, 0.2, 50};
    r.direction = {0.1, -0.05, -1};
    (void)rc->intersect(r);
  } catch (const sylva::InternalError&) {
    throw;
  } catch (const sylva::Error&) {
  }
  return 0;
}
