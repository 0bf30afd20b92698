#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sylva/core/error.hpp>
#include <sylva/experiment/scene_file.hpp>
#include <sylva/experiment/yaml_input.hpp>

using namespace sylva;

namespace {
std::string scene_error(const std::string& text) {
  try {
    YamlMap top = YamlMap::load_string(text, "exp.yaml");
    build_scene(top.map("scene"));
    top.finish({"scene"});
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(SceneFile, BuildsRandomLeavesAndGround) {
  YamlMap top = YamlMap::load_string(
      "scene:\n  tile: [4, 4]\n  random_leaves: {lai: 1.26, shape: disc, size: 0.03, layer: [1, 3], seed: 2}\n"
      "  ground: {facet: 0.1}\n",
      "exp.yaml");
  SceneReport rep;
  const Scene s = build_scene(top.map("scene"), &rep);
  EXPECT_NEAR(s.area_index(*s.find_component("leaf")), 1.26, 0.002);
  EXPECT_NEAR(s.area_index(*s.find_component("soil")), 1.0, 1e-6);
  EXPECT_EQ(rep.lines.size(), 2u);
}

TEST(SceneFile, ErrorsNameFileLineKeyAndValue) {
  EXPECT_EQ(scene_error("scene:\n  tile: [4, 4]\n  tyle: 3\n"),
            "exp.yaml:3:3: unknown key 'scene.tyle' in scene (known keys: tile, random_leaves, leaf_clouds, mesh, plants, understory, crowns, ground)");
  EXPECT_EQ(scene_error("scene:\n  tile: [4, -4]\n"), "exp.yaml:2:9: scene.tile: sizes [4, -4] m must be positive");
  EXPECT_EQ(scene_error("scene:\n  tile: [4, 4]\n  ground: {facet: -0.1}\n"),
            "exp.yaml:3:19: scene.ground.facet: -0.1 is outside [0.0001, 10000]");
  EXPECT_EQ(scene_error("scene:\n  tile: [4, 4]\n  ground: {facet: abc}\n"),
            "exp.yaml:3:19: scene.ground.facet: expected a number, found 'abc'");
  EXPECT_EQ(scene_error("scene:\n  tile: [4, 4]\n"),
            "exp.yaml:2:3: the scene is empty: give plants, crowns, random_leaves, mesh or ground");
  EXPECT_EQ(scene_error("scene:\n  tile: [4, 4\n"), "exp.yaml:3:1: YAML syntax: end of sequence flow not found");
  EXPECT_EQ(scene_error("scene:\n  tile: [4, 4]\n  random_leaves: {count: 5, size: 0.1, layer: [1, 2], shape: hexagon}\n"),
            "exp.yaml:3:62: scene.random_leaves.shape: 'hexagon' is not a leaf shape (disc, square, triangle)");
  EXPECT_EQ(scene_error("scene:\n  tile: [4, 4]\n  mesh: {file: missing.obj}\n"), "cannot open 'missing.obj': No such file or directory");
  EXPECT_EQ(scene_error("scene:\n  tile: [4, 4]\n  ground: {}\nextra: 1\n"),
            "exp.yaml:4:1: unknown key 'extra' in the file (known keys: scene)");
}
