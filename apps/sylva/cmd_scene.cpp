// sylva scene FILE -o DIR: builds the scene a file describes and exports it (OBJ and PLY) with its statistics.

#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/experiment/assembly/scene_file.hpp>
#include <sylva/experiment/assembly/structure_report.hpp>
#include <sylva/scene/mesh_io.hpp>
#include <sylva/sensors/scene_picture.hpp>

#include "commands.hpp"
#include "outputs.hpp"

namespace sylva::cli {
namespace {

struct SceneArgs {
  std::string file;
  std::string out = "out";
  bool force = false;
};

void print_stats(const Scene& scene) {
  const Tile& t = scene.world_tile();  // the user's frame, as are the bounds
  fmt::print("tile: x [{}, {}) y [{}, {}) m, {} m^2\n", t.x0, t.x1, t.y0, t.y1, t.area());
  fmt::print("patches: {} ({} triangles, {} discs)\n", scene.patch_count(), scene.triangles().size(), scene.discs().size());
  for (std::size_t c = 0; c < scene.components().size(); ++c) {
    std::size_t n = 0;
    for (const Patch& p : scene.patches()) n += p.component == c;
    fmt::print("  {:<10} {:>9} patches  area {:10.4f} m^2  area index {:.4f}\n", scene.components()[c], n,
               scene.area(ComponentId(c)), scene.area_index(ComponentId(c)));
  }
  Bounds b = scene.bounds();
  if (!b.empty()) b = {scene.to_world(b.lo), scene.to_world(b.hi)};
  fmt::print("bounds: x [{:.3f}, {:.3f}] y [{:.3f}, {:.3f}] z [{:.3f}, {:.3f}] m\n", b.lo.x, b.hi.x, b.lo.y, b.hi.y, b.lo.z, b.hi.z);
}

void build_and_write(const SceneArgs& args) {
  SceneReport report;
  const Scene scene = load_scene_file(args.file, &report);
  for (const auto& l : report.lines) fmt::print("{}\n", l);
  print_stats(scene);
  const std::filesystem::path dir(args.out);
  std::filesystem::create_directories(dir);
  for (const char* name : {"scene.obj", "scene.ply"})
    if (!args.force && std::filesystem::exists(dir / name))
      throw InputError(fmt::format("'{}' exists; use --force to overwrite it", (dir / name).string()));
  write_obj(scene, dir / "scene.obj");
  write_ply(scene, dir / "scene.ply");
  write_structure_json(scene, report, dir / "structure.json");
  const auto open = make_ray_caster(scene, {.periodic = false});
  write_scene_picture(scene, *open, CameraView::oblique(scene), dir / "scene.png");
  write_scene_picture(scene, *open, CameraView::top(scene), dir / "scene_top.png");
  fmt::print("wrote scene.obj, scene.ply, structure.json, scene.png and scene_top.png in {}\n", dir.string());
}

}  // namespace

Command add_scene_command(CLI::App& app, const GlobalOptions&) {
  auto args = std::make_shared<SceneArgs>();
  CLI::App* sub = app.add_subcommand("scene", "Build the scene of a file and export it as OBJ and PLY");
  sub->add_option("file", args->file, "Scene or experiment file (YAML)")->required();
  sub->add_option("-o,--output", args->out, "Output folder (default: out)");
  sub->add_flag("--force", args->force, "Overwrite scene.obj and scene.ply if they exist");
  return {sub, [args] {
            watch_outputs(
                args->out,
                [] { return std::vector<std::string>{"scene.obj", "scene.ply", "structure.json", "scene.png", "scene_top.png"}; },
                [&] { build_and_write(*args); });
          }};
}

}  // namespace sylva::cli
