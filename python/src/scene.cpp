// Scenes: the tile, components and patches, their geometry as numpy arrays, scene files and dicts, mesh
// import and export (OBJ, PLY), and structure pictures.

#include <fmt/format.h>

#include <memory>
#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/assembly/scene_file.hpp>
#include <sylva/raycast/ray_caster.hpp>
#include <sylva/scene/mesh_io.hpp>
#include <sylva/scene/scene.hpp>
#include <sylva/sensors/scene_picture.hpp>

#include "bindings.hpp"

namespace sylva::python {
namespace {

// A component given by id, or by name (added to the scene if new).
ComponentId component_arg(Scene& scene, py::handle c) {
  if (py::isinstance<py::str>(c)) return scene.add_component(c.cast<std::string>());
  const auto id = c.cast<long long>();
  if (id < 0 || std::size_t(id) >= scene.components().size())
    throw py::index_error("component " + std::to_string(id) + " is not one of the scene's " +
                          std::to_string(scene.components().size()) + " components");
  return ComponentId(id);
}

ComponentId existing_component(const Scene& scene, py::handle c) {
  if (py::isinstance<py::str>(c)) {
    const auto id = scene.find_component(c.cast<std::string>());
    if (!id) throw py::key_error("the scene has no component '" + c.cast<std::string>() + "'");
    return *id;
  }
  const auto id = c.cast<long long>();
  if (id < 0 || std::size_t(id) >= scene.components().size())
    throw py::index_error("component " + std::to_string(id) + " is not one of the scene's components");
  return ComponentId(id);
}

std::vector<Vec3> to_points(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 3) throw py::value_error(std::string(what) + " must have shape (n, 3)");
  std::vector<Vec3> out(std::size_t(a.shape(0)));
  const double* d = a.data();
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
  return out;
}

// The scene of a file's text whose top level is `scene:` alone, or of a whole experiment (whose scene is
// kept), as load_scene_file reads a file.
Scene scene_from_text(const std::string& text, const std::string& name, SceneReport* report) {
  YamlMap top = YamlMap::load_string(text, name);
  if (top.keys() != std::vector<std::string>{"scene"}) {
    Experiment x = parse_experiment(text, name);
    if (report) *report = x.scene_report;
    return x.world.geometry();  // a copy: the experiment's geometry is shared by its radiative scene
  }
  Scene s = build_scene(top.map("scene"), report);
  top.finish();
  return s;
}

py::dict report_dict(const SceneReport& r) {
  py::dict d;
  d["lines"] = r.lines;
  d["ground_component"] = r.ground_component;
  d["leaf_components"] = r.leaf_components;
  return d;
}

MeshExportOptions export_options(int disc_segments, bool binary) {
  MeshExportOptions o;
  o.disc_segments = disc_segments;
  o.binary = binary;
  return o;
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<Tile>(m, "Tile",
                   "The periodic tile: x in [x0, x1), y in [y0, y1), metres; x east, y north. A ray leaving\n"
                   "through a side wall re-enters through the opposite wall.")
      .def(py::init([](double x0, double x1, double y0, double y1) {
             return Tile{x0, x1, y0, y1};
           }),
           py::arg("x0"), py::arg("x1"), py::arg("y0"), py::arg("y1"))
      .def_static("centred", &Tile::centred, py::arg("size_x"), py::arg("size_y"),
                  "A tile of size_x by size_y metres centred on the origin.")
      .def_readwrite("x0", &Tile::x0, "m")
      .def_readwrite("x1", &Tile::x1, "m")
      .def_readwrite("y0", &Tile::y0, "m")
      .def_readwrite("y1", &Tile::y1, "m")
      .def_property_readonly("size_x", &Tile::size_x, "m")
      .def_property_readonly("size_y", &Tile::size_y, "m")
      .def_property_readonly("area", &Tile::area, "m^2")
      .def("__repr__",
           [](const Tile& t) { return fmt::format("Tile(x0={}, x1={}, y0={}, y1={})", t.x0, t.x1, t.y0, t.y1); });

  py::class_<Scene, std::shared_ptr<Scene>>(
      m, "Scene",
      "A scene: patches (planar polygons, discs, multi-triangle organs) with components, in one periodic\n"
      "tile. Metres and m^2; frame x east, y north, z up; a patch's front is the side its normal points to.")
      .def(py::init(
               [](std::optional<Tile> tile) { return std::make_shared<Scene>(tile ? *tile : Tile::centred(1, 1)); }),
           py::arg("tile") = py::none(), "An empty scene; the tile defaults to 1 m x 1 m centred on the origin.")
      .def_property("tile", &Scene::tile, &Scene::set_tile,
                    "The periodic tile (Tile), metres, in the scene's local frame: centred on x = y = 0. Setting it\n"
                    "gives the tile in the user's frame (real-world coordinates are welcome) and moves the local\n"
                    "origin to its centre; every coordinate the scene takes or gives is local (to_local, to_world).")
      .def_property_readonly("world_tile", &Scene::world_tile, "The tile in the user's frame (Tile), metres, as given.")
      .def_property_readonly(
          "origin", [](const Scene& s) { return py::make_tuple(s.origin().x, s.origin().y, s.origin().z); },
          "(x, y, z): where the local origin is in the user's frame, m (the tile's centre, z = 0).")
      .def(
          "to_local",
          [](const Scene& s, py::object p) {
            const Vec3 v = s.to_local(to_vec3(p, "point"));
            return py::make_tuple(v.x, v.y, v.z);
          },
          py::arg("point"), "A point (x, y, z) of the user's frame in the scene's local frame, m (in double).")
      .def(
          "to_world",
          [](const Scene& s, py::object p) {
            const Vec3 v = s.to_world(to_vec3(p, "point"));
            return py::make_tuple(v.x, v.y, v.z);
          },
          py::arg("point"), "A point (x, y, z) of the scene's local frame in the user's frame, m (in double).")
      .def("add_component", &Scene::add_component, py::arg("name"), "Id of a component, added if new.")
      .def("find_component", &Scene::find_component, py::arg("name"), "Id of a component, or None.")
      .def("component_name", &Scene::component_name, py::arg("id"))
      .def_property_readonly(
          "components",
          [](const Scene& s) { return std::vector<std::string>(s.components().begin(), s.components().end()); },
          "Component names, in id order.")
      .def(
          "add_triangle",
          [](Scene& s, py::handle a, py::handle b, py::handle c, py::handle component) {
            return s.add_triangle(to_vec3(a, "a"), to_vec3(b, "b"), to_vec3(c, "c"), component_arg(s, component));
          },
          py::arg("a"), py::arg("b"), py::arg("c"), py::arg("component"),
          "Adds a triangle (vertices in m, counter-clockwise seen from the front) of a component (id or\n"
          "name); returns the patch id. InputError on a zero area or non-finite coordinates.")
      .def(
          "add_quad",
          [](Scene& s, py::handle a, py::handle b, py::handle c, py::handle d, py::handle component) {
            return s.add_quad(to_vec3(a, "a"), to_vec3(b, "b"), to_vec3(c, "c"), to_vec3(d, "d"),
                              component_arg(s, component));
          },
          py::arg("a"), py::arg("b"), py::arg("c"), py::arg("d"), py::arg("component"),
          "Adds a planar quad (m, counter-clockwise from the front); returns the patch id.")
      .def(
          "add_polygon",
          [](Scene& s, const py::array_t<double, py::array::c_style | py::array::forcecast>& loop,
             py::handle component) {
            const auto pts = to_points(loop, "loop");
            return s.add_polygon(pts, component_arg(s, component));
          },
          py::arg("loop"), py::arg("component"),
          "Adds a planar polygon from an (n, 3) array of vertices (m, counter-clockwise from the front;\n"
          "concave allowed); returns the patch id.")
      .def(
          "add_disc",
          [](Scene& s, py::handle centre, py::handle normal, double radius, py::handle component) {
            return s.add_disc(to_vec3(centre, "centre"), to_vec3(normal, "normal"), radius,
                              component_arg(s, component));
          },
          py::arg("centre"), py::arg("normal"), py::arg("radius"), py::arg("component"),
          "Adds a disc of radius m around centre (m), front toward normal; returns the patch id.")
      .def(
          "add_mesh",
          [](Scene& s, const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
             const py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>& triangles,
             py::handle component) {
            const auto pts = to_points(vertices, "vertices");
            if (triangles.ndim() != 2 || triangles.shape(1) != 3)
              throw py::value_error("triangles must have shape (n, 3)");
            std::vector<std::array<std::uint32_t, 3>> tri(std::size_t(triangles.shape(0)));
            for (std::size_t i = 0; i < tri.size(); ++i)
              for (int k = 0; k < 3; ++k) tri[i][k] = triangles.data()[3 * i + k];
            return s.add_mesh(pts, tri, component_arg(s, component));
          },
          py::arg("vertices"), py::arg("triangles"), py::arg("component"),
          "Adds one patch made of several triangles: vertices (n, 3) in m, triangles (m, 3) indices,\n"
          "each counter-clockwise from the front; returns the patch id.")
      .def(
          "add_copies",
          [](Scene& s, PatchId first, std::uint32_t count,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& rotations,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& shifts) {
            if (rotations.ndim() != 3 || rotations.shape(1) != 3 || rotations.shape(2) != 3)
              throw py::value_error("rotations must have shape (n, 3, 3)");
            const auto at = to_points(shifts, "shifts");
            if (std::size_t(rotations.shape(0)) != at.size())
              throw py::value_error(fmt::format("{} rotations for {} shifts", rotations.shape(0), at.size()));
            std::vector<Scene::Placement> placements(at.size());
            for (std::size_t c = 0; c < at.size(); ++c) {
              for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) placements[c].rotation.m[i][j] = rotations.data()[9 * c + 3 * i + j];
              placements[c].shift = at[c];
            }
            return s.add_copies(first, count, placements);
          },
          py::arg("first"), py::arg("count"), py::arg("rotations"), py::arg("shifts"),
          "Repeats the patches [first, first + count) (a plant) at n placements x -> R x + t, rotations (n, 3, 3)\n"
          "and shifts (n, 3) in m: each copy's patches are patches of their own, their geometry stored once and\n"
          "ray cast as instances. Returns the group's index; those patches can no longer be moved.")
      .def_property_readonly(
          "copy_count", [](const Scene& s) { return s.copies().size() - s.copy_groups().size(); },
          "How many copies of repeated groups the scene holds (their prototypes not counted).")
      .def("append", &Scene::append, py::arg("other"),
           "Appends every patch of another scene (components matched by name); the tile stays this one's.")
      .def_property_readonly("patch_count", &Scene::patch_count)
      .def("__len__", &Scene::patch_count)
      .def(
          "area", [](const Scene& s, py::handle c) { return s.area(existing_component(s, c)); }, py::arg("component"),
          "Total one-sided area of a component (id or name), m^2.")
      .def(
          "area_index", [](const Scene& s, py::handle c) { return s.area_index(existing_component(s, c)); },
          py::arg("component"), "One-sided area of a component per unit tile area (the LAI of a leaf component).")
      .def(
          "bounds",
          [](const Scene& s) {
            const Bounds b = s.bounds();
            return py::make_tuple(to_xyz_array<double>(std::vector<Vec3>{b.lo}).attr("reshape")(3),
                                  to_xyz_array<double>(std::vector<Vec3>{b.hi}).attr("reshape")(3));
          },
          "(lo, hi): the corners of the scene's bounding box, m, each an array of shape (3,).")
      .def(
          "patches",
          [](const Scene& s) {
            const auto ps = s.patches();
            const auto n = py::ssize_t(ps.size());
            auto shape = new_array<std::uint8_t>({n});
            auto component = new_array<std::uint16_t>({n});
            auto plant = new_array<std::int64_t>({n});
            auto organ = new_array<std::int64_t>({n});
            auto order = new_array<std::uint16_t>({n});
            auto area = new_array<double>({n});
            std::vector<Vec3> normal(ps.size()), centroid(ps.size());
            for (std::size_t i = 0; i < ps.size(); ++i) {
              const Patch& p = ps[i];
              shape.mutable_data()[i] = std::uint8_t(p.shape);
              component.mutable_data()[i] = p.component;
              plant.mutable_data()[i] = p.organ.plant == no_index ? -1 : std::int64_t(p.organ.plant);
              organ.mutable_data()[i] = p.organ.index == no_index ? -1 : std::int64_t(p.organ.index);
              order.mutable_data()[i] = p.organ.branch_order;
              area.mutable_data()[i] = p.area;
              normal[i] = p.normal;
              centroid[i] = p.centroid;
            }
            py::dict d;
            d["shape"] = shape;
            d["component"] = component;
            d["plant"] = plant;
            d["organ"] = organ;
            d["branch_order"] = order;
            d["area_m2"] = area;
            d["normal"] = to_xyz_array<double>(normal);
            d["centroid"] = to_xyz_array<double>(centroid);
            return d;
          },
          "Per-patch geometry as a dict of arrays indexed by patch id: shape (0 polygon, 1 disc, 2 mesh),\n"
          "component (id), plant and organ (-1 when none), branch_order, area_m2 (m^2, one side), normal\n"
          "(n, 3; unit, toward the front side) and centroid (n, 3; m).")
      .def(
          "vertices", [](const Scene& s) { return to_xyz_array<float>(s.vertices()); },
          "Vertices of the triangles, an (n, 3) float32 array, m.")
      .def(
          "triangles",
          [](const Scene& s) {
            const auto t = s.triangles();
            auto a = new_array<std::uint32_t>({py::ssize_t(t.size()), 3});
            for (std::size_t i = 0; i < t.size(); ++i)
              for (int k = 0; k < 3; ++k) a.mutable_data()[3 * i + k] = t[i].v[k];
            return a;
          },
          "Triangles as an (m, 3) uint32 array of vertex indices, counter-clockwise seen from the front.")
      .def(
          "triangle_patches",
          [](const Scene& s) {
            std::vector<std::uint32_t> v;
            for (const Triangle& t : s.triangles()) v.push_back(t.patch);
            return to_array<std::uint32_t>(v);
          },
          "The patch id of each triangle, an (m,) uint32 array.")
      .def(
          "discs",
          [](const Scene& s) {
            const auto ds = s.discs();
            std::vector<Vec3f> c, n;
            std::vector<float> r;
            std::vector<std::uint32_t> p;
            for (const Disc& d : ds) {
              c.push_back(d.centre);
              n.push_back(d.normal);
              r.push_back(d.radius);
              p.push_back(d.patch);
            }
            py::dict d;
            d["centre"] = to_xyz_array<float>(c);
            d["normal"] = to_xyz_array<float>(n);
            d["radius"] = to_array<float>(r);
            d["patch"] = to_array<std::uint32_t>(p);
            return d;
          },
          "Disc patches as a dict of float32 arrays: centre (k, 3) m, normal (k, 3) unit, radius (k,) m,\n"
          "and patch (k,) their patch ids.")
      .def("__repr__", [](const Scene& s) {
        return fmt::format("<sylva.Scene: {} patches, {} components, tile {:g} m x {:g} m>", s.patch_count(),
                           s.components().size(), s.tile().size_x(), s.tile().size_y());
      });

  m.def(
      "load_scene_file",
      [](const std::filesystem::path& file) {
        SceneReport report;
        auto scene = std::make_shared<Scene>();
        {
          py::gil_scoped_release release;
          *scene = load_scene_file(file, &report);
        }
        return py::make_tuple(scene, report_dict(report));
      },
      py::arg("file"),
      "Builds the scene of a scene file (top level `scene:` alone) or of an experiment file, as\n"
      "`sylva scene FILE` does. Returns (Scene, report), report a dict with 'lines' (what was built),\n"
      "'ground_component' and 'leaf_components'. Raises InputError naming file:line:column.");
  m.def(
      "build_scene",
      [](py::handle source, const std::string& name) {
        const std::string text = py::isinstance<py::str>(source) ? source.cast<std::string>() : to_yaml(source);
        SceneReport report;
        auto scene = std::make_shared<Scene>();
        {
          py::gil_scoped_release release;
          *scene = scene_from_text(text, name, &report);
        }
        return py::make_tuple(scene, report_dict(report));
      },
      py::arg("source"), py::arg("name") = "<dict>",
      "Builds a scene from a dict (or YAML text) with the keys of a scene file, {'scene': {...}}, or of\n"
      "a whole experiment. `name` stands for the file in messages, and relative paths (meshes) resolve\n"
      "against its folder. Returns (Scene, report) as load_scene_file does.");

  py::enum_<ObjComponentSource>(m, "ObjComponentSource", "Where an imported OBJ face's component comes from.")
      .value("automatic", ObjComponentSource::automatic, "materials if the file has any usemtl, else groups")
      .value("material", ObjComponentSource::material)
      .value("group", ObjComponentSource::group);

  m.def(
      "read_obj",
      [](const std::filesystem::path& path, std::shared_ptr<Scene> scene, ObjComponentSource source,
         const std::string& default_component) {
        if (!scene) {
          // The file's tile first: its vertices are read into the local frame of that tile.
          const std::optional<Tile> t = read_obj_tile(path);
          scene = std::make_shared<Scene>(t ? *t : Tile::centred(1, 1));
        }
        ObjImportOptions o;
        o.component_source = source;
        o.default_component = default_component;
        ObjImportReport r;
        {
          py::gil_scoped_release release;
          r = read_obj(path, *scene, o);
        }
        if (r.tile) scene->set_tile(*r.tile);
        py::dict d;
        d["vertices"] = r.vertices;
        d["faces"] = r.faces;
        d["patches"] = r.patches;
        d["degenerate_skipped"] = r.degenerate_skipped;
        d["thin_skipped"] = r.thin_skipped;
        d["ignored_elements"] = r.ignored_elements;
        d["tile"] = r.tile ? py::cast(*r.tile) : py::none();
        return py::make_tuple(scene, d);
      },
      py::arg("path"), py::arg("scene") = nullptr, py::arg("component_source") = ObjComponentSource::automatic,
      py::arg("default_component") = "default",
      "Reads a Wavefront OBJ into `scene` (appending; a new scene if None): each face one patch, its\n"
      "component from usemtl or g. A `# sylva-tile` line sets the scene's tile. Returns (scene, report).\n"
      "Raises InputError with file:line on malformed input, IoError when unreadable.");
  m.def(
      "write_obj",
      [](const Scene& scene, const std::filesystem::path& path, int disc_segments) {
        py::gil_scoped_release release;
        write_obj(scene, path, export_options(disc_segments, true));
      },
      py::arg("scene"), py::arg("path"), py::arg("disc_segments") = 32,
      "Writes the scene as OBJ (m; one face per planar patch, discs as polygons of the same area, g and\n"
      "usemtl naming components); read_obj reads it back patch for patch.");
  m.def(
      "write_ply",
      [](const Scene& scene, const std::filesystem::path& path, bool binary, int disc_segments, py::dict attributes) {
        std::vector<PatchAttribute> attrs;
        for (auto [k, v] : attributes) {
          PatchAttribute a{k.cast<std::string>(), py::cast<std::vector<float>>(v)};
          if (a.values.size() != scene.patch_count())
            throw py::value_error("attribute '" + a.name + "' has " + std::to_string(a.values.size()) + " values for " +
                                  std::to_string(scene.patch_count()) + " patches");
          attrs.push_back(std::move(a));
        }
        py::gil_scoped_release release;
        write_ply(scene, path, export_options(disc_segments, binary), attrs);
      },
      py::arg("scene"), py::arg("path"), py::arg("binary") = true, py::arg("disc_segments") = 32,
      py::arg("attributes") = py::dict(),
      "Writes the scene as PLY (m), with face properties patch_id and component, and one float property\n"
      "per entry of `attributes` ({name: values per patch}, e.g. absorbed flux in W).");
  m.def(
      "write_scene_picture",
      [](const Scene& scene, const std::filesystem::path& path, const std::string& view) {
        if (view != "oblique" && view != "top") throw py::value_error("view must be 'oblique' or 'top'");
        py::gil_scoped_release release;
        const auto caster = make_ray_caster(scene, {.periodic = false});
        write_scene_picture(scene, *caster, view == "top" ? CameraView::top(scene) : CameraView::oblique(scene), path);
      },
      py::arg("scene"), py::arg("path"), py::arg("view") = "oblique",
      "A PNG of the scene's structure (components in flat colours), seen obliquely from the south-west\n"
      "or straight down ('top'), as `sylva scene` draws scene.png and scene_top.png.");
}

}  // namespace sylva::python
