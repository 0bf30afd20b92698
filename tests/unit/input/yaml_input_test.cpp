#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sylva/core/error.hpp>
#include <sylva/experiment/assembly/scene_file.hpp>
#include <sylva/input/yaml_input.hpp>

using namespace sylva;

namespace {
std::string scene_error(const std::string& text) {
  try {
    YamlMap top = YamlMap::load_string(text, "exp.yaml");
    build_scene(top.map("scene"));
    top.finish();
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
            "exp.yaml:3:3: unknown key 'scene.tyle' in scene (did you mean 'tile'? known keys: tile, random_leaves, leaf_clouds, mesh, plants, understory, crowns, ground)");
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
  EXPECT_EQ(scene_error("scene:\n  tile: [4, 4]\n  mesh: {file: missing.obj}\n"), "exp.yaml:3:16: scene.mesh.file: cannot open 'missing.obj': No such file or directory");
  EXPECT_EQ(scene_error("scene:\n  tile: [4, 4]\n  ground: {}\nextra: 1\n"),
            "exp.yaml:4:1: unknown key 'extra' in the file (known keys: scene)");
}

TEST(YamlMap, ReportsEveryUnreadKeyAtOnceInFileOrder) {
  YamlMap top = YamlMap::load_string("a: 1\nb: {x: 1, y: 2, zz: 3}\nc: [1, 2]\nd: 4\n", "f.yaml");
  YamlMap b = top.map("b");
  EXPECT_EQ(b.get<double>("x"), 1.0);
  EXPECT_FALSE(b.has("w"));  // looked up, absent: known
  EXPECT_EQ(top.get<double>("a"), 1.0);
  top.mark_read("c");
  try {
    top.finish();
    FAIL() << "unread keys were not reported";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "f.yaml:2:11: unknown key 'b.y' in b (known keys: x, w)\n"
              "f.yaml:2:17: unknown key 'b.zz' in b (known keys: x, w)\n"
              "f.yaml:4:1: unknown key 'd' in the file (known keys: b, a, c)");
    ASSERT_TRUE(e.where());
    EXPECT_EQ(e.where()->line, 2);
  }
  top.finish();  // each key is reported once
}

TEST(YamlMap, KnownKeysAreTheKeysTheCodeLookedUp) {
  YamlMap top = YamlMap::load_string("m: {kind: opaque, rho: 1, tau: 2}\n", "f.yaml");
  YamlMap m = top.map("m");
  if (m.get<std::string>("kind") == "leaf") m.get<double>("tau");  // tau is read by leaves only
  m.get<double>("rho");
  try {
    top.finish();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.yaml:1:27: unknown key 'm.tau' in m (known keys: kind, rho)");
  }
}

TEST(YamlMap, AMappingOpenedTwiceKeepsOneRecordAndListsItsEntries) {
  YamlMap top = YamlMap::load_string("l: [{p: 1}, {p: 2, q: 3}]\nn: {v: 1}\n", "f.yaml");
  for (YamlMap e : top.maps("l")) e.get<double>("p");
  top.map("n").get<double>("v");
  top.map("n");  // again: the key read through the first copy stays read
  try {
    top.finish();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.yaml:1:20: unknown key 'l[1].q' in l[1] (known keys: p)");
  }
}

TEST(YamlMap, SuggestsTheNearestKnownKey) {
  YamlMap top = YamlMap::load_string("zenit: 1\nfar_away: 2\n", "f.yaml");
  top.has("zenith");
  try {
    top.finish();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "f.yaml:1:1: unknown key 'zenit' in the file (did you mean 'zenith'? known keys: zenith)\n"
              "f.yaml:2:1: unknown key 'far_away' in the file (known keys: zenith)");
  }
}
