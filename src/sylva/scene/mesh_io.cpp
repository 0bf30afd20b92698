#include <sylva/scene/mesh_io.hpp>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/atomic_file.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/resources.hpp>

namespace sylva {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Splits off the next whitespace-separated token.
std::string_view next_token(std::string_view& s) {
  s = trim(s);
  std::size_t i = 0;
  while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
  std::string_view tok = s.substr(0, i);
  s.remove_prefix(i);
  return tok;
}

struct ObjReader {
  const std::string& name;
  Scene& scene;
  const ObjImportOptions& options;
  ObjImportReport report;
  std::vector<Vec3> positions;
  int line_no = 0;
  bool use_materials = false;
  ComponentId component = 0;
  bool have_component = false;
  std::size_t merge_remaining = 0;  // faces still to merge into the current multi-face patch
  std::vector<Vec3> merge_vertices;
  std::vector<std::array<std::uint32_t, 3>> merge_triangles;
  struct PendingDisc {
    Vec3 centre, normal;
    double radius;
  };
  std::optional<PendingDisc> pending_disc;
  std::vector<bool> noted;  // components already in report.component_lines

  [[noreturn]] void fail(const std::string& what) const { throw InputError(SourceLocation{name, line_no, 0}, what); }

  double parse_double(std::string_view tok, const char* what) const {
    double v = 0;
    const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (r.ec != std::errc() || r.ptr != tok.data() + tok.size())
      fail(fmt::format("{} '{}' is not a number", what, tok));
    if (!std::isfinite(v)) fail(fmt::format("{} {} is not finite", what, tok));
    return v;
  }

  std::uint32_t parse_index(std::string_view tok) const {
    const std::string_view first = tok.substr(0, tok.find('/'));
    long long i = 0;
    const auto r = std::from_chars(first.data(), first.data() + first.size(), i);
    if (first.empty() || r.ec != std::errc() || r.ptr != first.data() + first.size())
      fail(fmt::format("face vertex '{}' is not an index", tok));
    const auto n = static_cast<long long>(positions.size());
    const long long k = i < 0 ? n + i : i - 1;
    if (i == 0 || k < 0 || k >= n)
      fail(fmt::format("face vertex index {} is out of range (the file has {} vertices so far)", i, n));
    return std::uint32_t(k);
  }

  void set_component(std::string_view label) {
    std::string n(trim(label));
    if (n.empty()) n = options.default_component;
    component = scene.add_component(n);
    have_component = true;
  }

  void note_component() {
    if (component < noted.size() && noted[component]) return;
    if (component >= noted.size()) noted.resize(component + 1, false);
    noted[component] = true;
    report.component_lines.emplace_back(scene.component_name(component), std::size_t(line_no));
  }

  void flush_merge() {
    if (merge_triangles.empty()) return;
    double area = 0;  // in the file's own precision
    for (const auto& t : merge_triangles)
      area += length(cross(merge_vertices[t[1]] - merge_vertices[t[0]], merge_vertices[t[2]] - merge_vertices[t[0]]));
    try {
      if (!(area > 0)) {
        ++report.degenerate_skipped;
      } else {
        scene.add_mesh(merge_vertices, merge_triangles, component, options.organ);
        ++report.patches;
      }
    } catch (const InputError&) {
      ++report.thin_skipped;  // every triangle a sliver in single precision
    }
    merge_vertices.clear();
    merge_triangles.clear();
  }

  void face(std::string_view rest) {
    std::vector<Vec3> loop;
    while (true) {
      const std::string_view tok = next_token(rest);
      if (tok.empty()) break;
      loop.push_back(positions[parse_index(tok)]);
    }
    if (loop.size() < 3) fail(fmt::format("a face has {} vertices: at least 3 are needed", loop.size()));
    ++report.faces;
    if (!have_component) set_component(options.default_component);
    note_component();
    if (pending_disc) {
      const PendingDisc d = *pending_disc;
      pending_disc.reset();
      try {
        scene.add_disc(d.centre, d.normal, d.radius, component, options.organ);
      } catch (const InputError& e) {
        fail(std::string("sylva-disc: ") + e.what());
      }
      ++report.patches;
      return;
    }
    if (merge_remaining > 0) {
      // Part of a multi-face patch: fan the face into the patch's triangles.
      const auto base = std::uint32_t(merge_vertices.size());
      merge_vertices.insert(merge_vertices.end(), loop.begin(), loop.end());
      for (std::uint32_t i = 1; i + 1 < loop.size(); ++i) merge_triangles.push_back({base, base + i, base + i + 1});
      if (--merge_remaining == 0) flush_merge();
      return;
    }
    if (!(Scene::polygon_area(loop) > 0)) {
      ++report.degenerate_skipped;
      return;
    }
    try {
      scene.add_polygon(loop, component, options.organ);
      ++report.patches;
    } catch (const InputError&) {
      ++report.thin_skipped;  // a sliver below the area tolerance once in single precision
    }
  }

  void line(std::string_view s) {
    s = trim(s);
    if (s.empty()) return;
    if (s.front() == '#') {
      std::string_view rest = s.substr(1);
      const std::string_view tag = next_token(rest);
      if (tag == "sylva-tile") {
        Tile t;
        t.x0 = parse_double(next_token(rest), "tile x0");
        t.x1 = parse_double(next_token(rest), "tile x1");
        t.y0 = parse_double(next_token(rest), "tile y0");
        t.y1 = parse_double(next_token(rest), "tile y1");
        if (!(t.x1 > t.x0 && t.y1 > t.y0)) fail("sylva-tile has an empty extent");
        report.tile = t;
      } else if (tag == "sylva-disc") {
        // The next face is the polygon written for a disc: keep the exact disc instead.
        Vec3 c, n;
        c.x = parse_double(next_token(rest), "disc centre x");
        c.y = parse_double(next_token(rest), "disc centre y");
        c.z = parse_double(next_token(rest), "disc centre z");
        n.x = parse_double(next_token(rest), "disc normal x");
        n.y = parse_double(next_token(rest), "disc normal y");
        n.z = parse_double(next_token(rest), "disc normal z");
        pending_disc = {scene.to_local(c), n, parse_double(next_token(rest), "disc radius")};
      } else if (tag == "sylva-patch") {
        flush_merge();
        const std::string_view tok = next_token(rest);
        const double n = parse_double(tok, "sylva-patch face count");
        if (n < 1 || n != std::floor(n) || n > 1e9)
          fail(fmt::format("sylva-patch face count {} is not a positive integer up to 10^9", tok));
        merge_remaining = std::size_t(n);
      }
      return;
    }
    std::string_view rest = s;
    const std::string_view key = next_token(rest);
    if (key == "v") {
      Vec3 p;
      p.x = parse_double(next_token(rest), "vertex x");
      p.y = parse_double(next_token(rest), "vertex y");
      p.z = parse_double(next_token(rest), "vertex z");
      positions.push_back(scene.to_local(p));  // in double: the user's frame may be UTM
      ++report.vertices;
    } else if (key == "f") {
      face(rest);
    } else if (key == "usemtl") {
      if (use_materials) set_component(rest);
    } else if (key == "g" || key == "o") {
      // Groups and objects both name parts; a `g` after an `o` names a part of that object.
      if (!use_materials) set_component(rest);
    } else if (key == "p" || key == "l") {
      ++report.ignored_elements;
    }
    // vn, vt, s, mtllib and others carry nothing sylva uses.
  }
};

void check_stream(std::istream& in, const std::string& name) {
  if (in.bad()) throw IoError(fmt::format("reading '{}' failed", name));
}

}  // namespace

ObjImportReport read_obj(std::istream& in, const std::string& name, Scene& scene, const ObjImportOptions& options) {
  ObjReader r{name, scene, options, {}, {}, 0, false, 0, false, 0, {}, {}, {}, {}};
  r.use_materials = options.component_source == ObjComponentSource::material;
  if (options.component_source == ObjComponentSource::automatic) {
    // One pass to learn whether materials are used: read the whole text once.
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    check_stream(in, name);
    r.use_materials = text.find("usemtl") != std::string::npos;
    std::size_t pos = 0;
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      ++r.line_no;
      r.line(std::string_view(text).substr(pos, end - pos));
      pos = end + 1;
    }
  } else {
    std::string l;
    while (std::getline(in, l)) {
      ++r.line_no;
      r.line(l);
    }
    check_stream(in, name);
  }
  if (r.merge_remaining > 0)
    throw InputError(SourceLocation{name, r.line_no, 0},
                     fmt::format("the file ends {} faces before the end of a sylva-patch", r.merge_remaining));
  return r.report;
}

ObjImportReport read_obj(const std::filesystem::path& path, Scene& scene, const ObjImportOptions& options) {
  // The text, its vertices and the patches made of them: a few times the file's size.
  check_input_file(path, 4.0);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("cannot open '{}': {}", path.string(), std::strerror(errno)));
  return read_obj(in, path.string(), scene, options);
}

std::optional<Tile> read_obj_tile(const std::filesystem::path& path) {
  check_input_file(path, 1.0);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("cannot open '{}': {}", path.string(), std::strerror(errno)));
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    std::string_view s = trim(line);
    if (s.empty() || s.front() != '#') continue;
    s = s.substr(1);
    if (next_token(s) != "sylva-tile") continue;
    std::istringstream values{std::string(s)};
    Tile t;
    if (!(values >> t.x0 >> t.x1 >> t.y0 >> t.y1) || !(t.x1 > t.x0 && t.y1 > t.y0))
      throw InputError(fmt::format("{}:{}: '# sylva-tile{}' is not an extent x0 x1 y0 y1", path.string(), n, std::string(s)));
    return t;
  }
  return std::nullopt;
}

std::vector<Vec3> disc_polygon(const Disc& d, int segments) {
  segments = std::max(3, segments);
  // A regular n-gon of circumradius R has area (n/2) R^2 sin(2 pi / n); match pi r^2.
  const double r = d.radius * std::sqrt(2.0 * pi / (segments * std::sin(2.0 * pi / segments)));
  const Frame f = Frame::from_normal(normalize(Vec3(d.normal)));
  std::vector<Vec3> loop;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * pi * i / segments;
    loop.push_back(Vec3(d.centre) + f.to_world({r * std::cos(a), r * std::sin(a), 0.0}));
  }
  return loop;
}

namespace {

// Faces of a patch as vertex loops (what both writers emit).
template <typename Emit>
void for_each_face(const Scene& scene, PatchId id, int disc_segments, Emit&& emit) {
  const Patch& p = scene.patch(id);
  if (p.shape == PatchShape::disc) {
    emit(disc_polygon(scene.discs()[p.first], disc_segments));
  } else if (p.shape == PatchShape::polygon) {
    emit(scene.outline(id));
  } else {
    for (std::uint32_t k = 0; k < p.count; ++k) {
      const auto c = scene.triangle_corners(id, k);
      emit(std::vector<Vec3>(c.begin(), c.end()));
    }
  }
}

std::size_t face_count(const Patch& p) { return p.shape == PatchShape::mesh ? p.count : 1; }

// A coordinate of the user's frame in a text file: 9 significant digits (every float exactly) when the local
// frame is the user's (and for z, never moved), else the shortest decimal that reads back to the double
// (500001.5985853374).
void put_coordinate(std::string& buf, double v, bool local_is_world) {
  if (local_is_world) fmt::format_to(std::back_inserter(buf), "{:.9g}", v);
  else fmt::format_to(std::back_inserter(buf), "{}", v);
}

}  // namespace

void write_obj(const Scene& scene, const std::filesystem::path& path, const MeshExportOptions& options) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  const Tile& t = scene.world_tile();
  const bool same = scene.origin() == Vec3{};
  out << "# sylva scene: " << scene.patch_count() << " patches\n";
  out << fmt::format("# sylva-tile {} {} {} {}\n", t.x0, t.x1, t.y0, t.y1);
  std::string buf;
  std::size_t next_vertex = 1;
  int current = -1;
  for (std::size_t id = 0; id < scene.patch_count(); ++id) {
    const Patch& p = scene.patch(PatchId(id));
    if (int(p.component) != current) {
      current = p.component;
      const auto& name = scene.component_name(p.component);
      out << "g " << name << "\nusemtl " << name << "\n";
    }
    if (face_count(p) > 1) out << "# sylva-patch " << face_count(p) << "\n";
    if (p.shape == PatchShape::disc) {
      const Disc& d = scene.discs()[p.first];
      const Vec3 c = scene.to_world(Vec3(d.centre));
      buf = "# sylva-disc";
      for (double x : {c.x, c.y}) put_coordinate(buf += ' ', x, same);
      put_coordinate(buf += ' ', c.z, true);  // z is not moved
      out << buf << fmt::format(" {:.9g} {:.9g} {:.9g} {:.9g}\n", d.normal.x, d.normal.y, d.normal.z, d.radius);
    }
    for_each_face(scene, PatchId(id), options.disc_segments, [&](const std::vector<Vec3>& loop) {
      buf.clear();
      for (const Vec3& v : loop) {
        const Vec3 w = scene.to_world(v);
        buf += 'v';
        for (double x : {w.x, w.y}) put_coordinate(buf += ' ', x, same);
        put_coordinate(buf += ' ', w.z, true);  // z is not moved: a float
        buf += '\n';
      }
      buf += "f";
      for (std::size_t i = 0; i < loop.size(); ++i) fmt::format_to(std::back_inserter(buf), " {}", next_vertex + i);
      buf += "\n";
      next_vertex += loop.size();
      out << buf;
    });
  }
  file.commit();
}

namespace {

std::size_t face_vertex_count(const Patch& p, int disc_segments) {
  if (p.shape == PatchShape::disc) return std::size_t(std::max(3, disc_segments));
  if (p.shape == PatchShape::polygon) return p.outline_count;
  return 3 * std::size_t(p.count);
}

// Bytes appended to a buffer that goes to the stream whenever it passes 1 MB.
class BufferedWriter {
 public:
  explicit BufferedWriter(std::ostream& out) : m_out(out) {}
  ~BufferedWriter() { flush(); }
  template <typename T> void binary(const T& value) {
    m_buf.append(reinterpret_cast<const char*>(&value), sizeof value);
    spill();
  }
  template <typename... Args> void text(fmt::format_string<Args...> f, Args&&... args) {
    fmt::format_to(std::back_inserter(m_buf), f, std::forward<Args>(args)...);
    spill();
  }
  void flush() {
    m_out << m_buf;
    m_buf.clear();
  }

 private:
  void spill() {
    if (m_buf.size() > (1u << 20)) flush();
  }
  std::ostream& m_out;
  std::string m_buf;
};

void check_ply_attributes(std::span<const PatchAttributeSource> attributes) {
  for (const PatchAttributeSource& a : attributes)
    if (a.name.empty() || a.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != std::string::npos)
      throw InputError(fmt::format("'{}' is not a valid PLY property name", a.name));
}

void write_ply_header(const Scene& scene, std::ostream& out, bool binary, std::size_t verts, std::size_t faces,
                      std::span<const PatchAttributeSource> attributes) {
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n";
  out << "comment sylva scene, " << scene.patch_count() << " patches\n";
  const Tile& t = scene.world_tile();
  out << fmt::format("comment sylva tile {} {} {} {}\n", t.x0, t.x1, t.y0, t.y1);
  for (std::size_t c = 0; c < scene.components().size(); ++c)
    out << "comment sylva component " << c << " " << scene.components()[c] << "\n";
  const char* type = scene.origin() == Vec3{} ? "float" : "double";
  out << "element vertex " << verts << fmt::format("\nproperty {0} x\nproperty {0} y\nproperty {0} z\n", type);
  out << "element face " << faces << "\nproperty list uchar int vertex_indices\n";
  out << "property int patch_id\nproperty ushort component\n";
  for (const PatchAttributeSource& a : attributes) out << "property float " << a.name << "\n";
  out << "end_header\n";
}

// Floats where the local frame is the user's, else doubles of the user's frame (write_ply_header).
void write_ply_vertices(const Scene& scene, int disc_segments, bool binary, BufferedWriter& w) {
  const bool same = scene.origin() == Vec3{};
  for (std::size_t id = 0; id < scene.patch_count(); ++id)
    for_each_face(scene, PatchId(id), disc_segments, [&](const std::vector<Vec3>& loop) {
      for (const Vec3& v : loop) {
        if (!same) {
          const Vec3 d = scene.to_world(v);
          const double xyz[3] = {d.x, d.y, d.z};
          if (binary) w.binary(xyz);
          else w.text("{} {} {}\n", xyz[0], xyz[1], xyz[2]);
          continue;
        }
        const Vec3f f(v);
        if (binary) {
          const float xyz[3] = {f.x, f.y, f.z};
          w.binary(xyz);
        } else {
          w.text("{:.9g} {:.9g} {:.9g}\n", f.x, f.y, f.z);
        }
      }
    });
}

// Faces number their vertices in the order write_ply_vertices wrote them.
void write_ply_faces(const Scene& scene, int disc_segments, bool binary, std::span<const PatchAttributeSource> attributes,
                     BufferedWriter& w) {
  static_assert(std::endian::native == std::endian::little, "PLY writer assumes a little-endian host");
  std::int32_t next = 0;
  std::vector<float> values(attributes.size());
  for (std::size_t id = 0; id < scene.patch_count(); ++id) {
    const Patch& p = scene.patch(PatchId(id));
    for (std::size_t a = 0; a < attributes.size(); ++a) values[a] = attributes[a].value(PatchId(id));
    for_each_face(scene, PatchId(id), disc_segments, [&](const std::vector<Vec3>& loop) {
      if (loop.size() > 255) throw InternalError("a PLY face has more than 255 vertices");
      if (binary) {
        w.binary(std::uint8_t(loop.size()));
        for (std::size_t i = 0; i < loop.size(); ++i) w.binary(std::int32_t(next + std::int32_t(i)));
        w.binary(std::int32_t(id));
        w.binary(std::uint16_t(p.component));
        for (float v : values) w.binary(v);
      } else {
        w.text("{}", loop.size());
        for (std::size_t i = 0; i < loop.size(); ++i) w.text(" {}", next + std::int32_t(i));
        w.text(" {} {}", id, p.component);
        for (float v : values) w.text(" {:.7g}", v);
        w.text("\n");
      }
      next += std::int32_t(loop.size());
    });
  }
}

}  // namespace

void write_ply(const Scene& scene, const std::filesystem::path& path, const MeshExportOptions& options,
               std::span<const PatchAttributeSource> attributes) {
  check_ply_attributes(attributes);
  // PLY's header needs the counts: one pass to count, one for the vertices, one for the faces.
  std::size_t verts = 0, faces = 0;
  for (const Patch& p : scene.patches()) {
    verts += face_vertex_count(p, options.disc_segments);
    faces += face_count(p);
  }
  if (verts > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw LimitError(fmt::format("{}: {} vertices do not fit PLY's int vertex indices", path.string(), verts));
  AtomicFile file(path, std::ios::binary);
  write_ply_header(scene, file.stream(), options.binary, verts, faces, attributes);
  {
    BufferedWriter w(file.stream());
    write_ply_vertices(scene, options.disc_segments, options.binary, w);
    write_ply_faces(scene, options.disc_segments, options.binary, attributes, w);
  }
  file.commit();
}

void write_ply(const Scene& scene, const std::filesystem::path& path, const MeshExportOptions& options,
               std::span<const PatchAttribute> attributes) {
  std::vector<PatchAttributeSource> sources;
  for (const PatchAttribute& a : attributes) {
    if (a.values.size() != scene.patch_count())
      throw InternalError(fmt::format("PLY attribute '{}' has {} values for {} patches", a.name, a.values.size(), scene.patch_count()));
    sources.push_back({a.name, [&a](PatchId p) { return a.values[p]; }});
  }
  write_ply(scene, path, options, sources);
}

}  // namespace sylva
