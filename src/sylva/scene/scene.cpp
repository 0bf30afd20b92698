#include <sylva/scene/scene.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/sampling.hpp>

namespace sylva {
namespace {

Vec3 newell_normal(std::span<const Vec3> loop) {
  Vec3 n;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec3& a = loop[i];
    const Vec3& b = loop[(i + 1) % loop.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;  // |n| = 2 * area
}

void check_finite(std::span<const Vec3> pts, const char* what) {
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!is_finite(pts[i]))
      throw InputError(fmt::format("{}: vertex {} = ({}, {}, {}) is not finite", what, i, pts[i].x, pts[i].y, pts[i].z));
}

double cross2(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

}  // namespace

Scene::Scene(Tile tile) { set_tile(tile); }

void Scene::set_tile(const Tile& tile) {
  if (!(tile.x1 > tile.x0) || !(tile.y1 > tile.y0) || !std::isfinite(tile.x0) || !std::isfinite(tile.x1) ||
      !std::isfinite(tile.y0) || !std::isfinite(tile.y1))
    throw InputError(fmt::format("tile x [{}, {}) y [{}, {}) is empty or not finite", tile.x0, tile.x1, tile.y0, tile.y1));
  const Vec3 origin{tile.centre_x(), tile.centre_y(), 0.0};
  // The old local frame's geometry, in the new one.
  if (origin != m_origin) move_geometry(m_origin - origin, 0, 0, 0);
  m_world_tile = tile;
  m_origin = origin;
  m_tile = tile.shifted(-origin.x, -origin.y);
}

void Scene::move_geometry(const Vec3& d, std::size_t first_vertex, std::size_t first_disc, std::size_t first_patch) {
  for (std::size_t i = first_vertex; i < m_vertices.size(); ++i) m_vertices[i] = Vec3f(Vec3(m_vertices[i]) + d);
  for (std::size_t i = first_disc; i < m_discs.size(); ++i) m_discs[i].centre = Vec3f(Vec3(m_discs[i].centre) + d);
  // A copy keeps its place relative to its prototype: x -> R x + t becomes x + d -> R x + t + d.
  for (Copy& c : m_copies)
    if (!c.identity && m_groups[c.group].first >= first_patch) c.placement.shift += d - c.placement.rotation * d;
  for (std::size_t i = first_patch; i < m_patches.size(); ++i) {
    Patch& p = m_patches[i];
    if (p.shape == PatchShape::disc) p.centroid = Vec3(m_discs[p.first].centre);
    else if (p.copy && !m_copies[p.copy - 1].identity) place_copy_patch(PatchId(i));  // after its prototype
    else refresh_patch(p);
  }
  if (first_disc == 0)
    for (DiscCloud& c : m_clouds)
      for (Vec3& o : c.origins) o += d;
}

ComponentId Scene::add_component(const std::string& name) {
  if (name.empty()) throw InputError("a component name is empty");
  if (auto id = find_component(name)) return *id;
  if (m_components.size() >= std::numeric_limits<ComponentId>::max())
    throw LimitError(fmt::format("too many components (at most {})", std::numeric_limits<ComponentId>::max()));
  m_components.push_back(name);
  return ComponentId(m_components.size() - 1);
}

std::optional<ComponentId> Scene::find_component(const std::string& name) const {
  for (std::size_t i = 0; i < m_components.size(); ++i)
    if (m_components[i] == name) return ComponentId(i);
  return std::nullopt;
}

std::uint32_t Scene::add_vertex(const Vec3& p) {
  m_vertices.push_back(Vec3f(p));
  return std::uint32_t(m_vertices.size() - 1);
}

void Scene::add_triangle_primitive(std::uint32_t a, std::uint32_t b, std::uint32_t c, PatchId patch) {
  const Vec3 pa(m_vertices[a]), pb(m_vertices[b]), pc(m_vertices[c]);
  const Vec3 n = cross(pb - pa, pc - pa);
  const double len = length(n);
  m_triangles.push_back({{a, b, c}, patch});
  m_triangle_normals.push_back(len > 0 ? Vec3f(n / len) : Vec3f(0, 0, 1));
  m_triangle_areas.push_back(float(0.5 * len));
}

double Scene::polygon_area(std::span<const Vec3> loop) {
  if (loop.size() < 3) return 0.0;
  return 0.5 * length(newell_normal(loop));
}

PatchId Scene::finish_triangle_patch(Patch p) {
  // Area, normal and centroid from the triangles; planar patches keep their exact normal.
  double area = 0;
  Vec3 nsum, csum;
  for (std::uint32_t t = p.first; t < p.first + p.count; ++t) {
    const auto& tri = m_triangles[t];
    const Vec3 a(m_vertices[tri.v[0]]), b(m_vertices[tri.v[1]]), c(m_vertices[tri.v[2]]);
    const double at = m_triangle_areas[t];
    area += at;
    nsum += Vec3(m_triangle_normals[t]) * at;
    csum += (a + b + c) * (at / 3.0);
  }
  if (!(area > 0)) throw InputError("a patch has zero area");
  if (p.shape == PatchShape::mesh) {
    const double len = length(nsum);
    p.normal = len > 0 ? nsum / len : Vec3(m_triangle_normals[p.first]);
    p.area = area;
  } else {
    for (std::uint32_t t = p.first; t < p.first + p.count; ++t) m_triangle_normals[t] = Vec3f(p.normal);
  }
  if (p.area <= 0) p.area = area;
  p.centroid = csum / area;
  m_patches.push_back(p);
  return PatchId(m_patches.size() - 1);
}

PatchId Scene::add_polygon(std::span<const Vec3> input, ComponentId component, OrganId organ) {
  // Geometry is stored in single precision: derive area and normal from what is stored, so that they
  // agree with what the ray caster sees and with the file an export writes.
  std::vector<Vec3> stored(input.size());
  for (std::size_t i = 0; i < input.size(); ++i) stored[i] = round_to_float(input[i]);
  const std::span<const Vec3> loop = stored;
  if (loop.size() < 3) throw InputError(fmt::format("a polygon has {} vertices: at least 3 are needed", loop.size()));
  if (component >= m_components.size()) throw InputError(fmt::format("component id {} is not defined", component));
  check_finite(input, "polygon");
  const Vec3 nn = newell_normal(loop);
  const double area = 0.5 * length(nn);
  Bounds box;
  for (const Vec3& p : loop) box.extend(p);
  const double size = length(box.hi - box.lo);
  if (!(area > 1e-14 * size * size) || !(area > 0))
    throw InputError(fmt::format("a polygon of {} vertices has zero area (degenerate)", loop.size()));
  if (m_patches.size() >= no_patch - 1) throw LimitError("too many patches for 32-bit patch ids");

  Patch p;
  p.shape = PatchShape::polygon;
  p.component = component;
  p.organ = organ;
  p.normal = nn / (2.0 * area);
  p.area = area;
  Vec3 c;
  for (const Vec3& v : loop) c += v;
  c /= double(loop.size());
  double off = 0;
  for (const Vec3& v : loop) off = std::max(off, std::abs(dot(v - c, p.normal)));
  if (off > 1e-4 * size) {
    p.shape = PatchShape::mesh;
    p.area = 0;
  }

  const auto base = std::uint32_t(m_vertices.size());
  p.outline_first = std::uint32_t(m_outlines.size());
  p.outline_count = std::uint32_t(loop.size());
  for (std::size_t i = 0; i < loop.size(); ++i) {
    add_vertex(loop[i]);
    m_outlines.push_back(base + std::uint32_t(i));
  }
  const auto id = PatchId(m_patches.size());
  p.first = std::uint32_t(m_triangles.size());
  for (const auto& t : triangulate_polygon(loop, p.normal)) {
    const Vec3 a = loop[t[0]], b = loop[t[1]], cc = loop[t[2]];
    if (length(cross(b - a, cc - a)) <= 0) continue;  // a zero-area sliver of collinear vertices
    add_triangle_primitive(base + t[0], base + t[1], base + t[2], id);
  }
  p.count = std::uint32_t(m_triangles.size()) - p.first;
  if (p.count == 0) throw InputError(fmt::format("a polygon of {} vertices has zero area (degenerate)", loop.size()));
  return finish_triangle_patch(p);
}

PatchId Scene::add_triangle(const Vec3& a, const Vec3& b, const Vec3& c, ComponentId component, OrganId organ) {
  const Vec3 loop[3] = {a, b, c};
  return add_polygon(loop, component, organ);
}

PatchId Scene::add_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, ComponentId component,
                        OrganId organ) {
  const Vec3 loop[4] = {a, b, c, d};
  return add_polygon(loop, component, organ);
}

PatchId Scene::add_disc(const Vec3& centre, const Vec3& normal, double radius, ComponentId component, OrganId organ) {
  if (component >= m_components.size()) throw InputError(fmt::format("component id {} is not defined", component));
  if (!is_finite(centre) || !is_finite(normal))
    throw InputError(fmt::format("a disc at ({}, {}, {}) has a non-finite centre or normal", centre.x, centre.y, centre.z));
  if (!(radius > 0) || !std::isfinite(radius))
    throw InputError(fmt::format("a disc at ({}, {}, {}) has radius {}: it must be positive", centre.x, centre.y, centre.z, radius));
  const double nl = length(normal);
  if (!(nl > 0)) throw InputError(fmt::format("a disc at ({}, {}, {}) has a zero normal", centre.x, centre.y, centre.z));
  Patch p;
  p.shape = PatchShape::disc;
  p.component = component;
  p.organ = organ;
  p.normal = normal / nl;
  const auto r = float(radius);
  p.area = pi * double(r) * double(r);
  p.centroid = round_to_float(centre);
  p.first = std::uint32_t(m_discs.size());
  p.count = 1;
  const auto id = PatchId(m_patches.size());
  m_discs.push_back({Vec3f(centre), Vec3f(p.normal), r, id});
  m_patches.push_back(p);
  return id;
}

std::size_t Scene::add_disc_cloud(std::span<const Disc> leaves, std::span<const Vec3> origins, ComponentId component) {
  if (leaves.empty()) throw InputError("a leaf cloud has no leaves");
  if (origins.empty()) throw InputError("a leaf cloud has no positions to stand at");
  if (m_discs.size() + leaves.size() * origins.size() > std::size_t(no_index) - 1)
    throw LimitError(fmt::format("{} leaves at {} positions exceed the 32-bit disc index", leaves.size(), origins.size()));
  DiscCloud c;
  c.first_disc = std::uint32_t(m_discs.size());
  c.leaves = std::uint32_t(leaves.size());
  c.origins.assign(origins.begin(), origins.end());
  m_discs.reserve(m_discs.size() + leaves.size() * origins.size());
  m_patches.reserve(m_patches.size() + leaves.size() * origins.size());
  for (std::size_t k = 0; k < origins.size(); ++k)
    for (std::size_t j = 0; j < leaves.size(); ++j) {
      const Disc& d = leaves[j];
      try {
        add_disc(origins[k] + Vec3(d.centre), Vec3(d.normal), d.radius, component);
      } catch (const InputError& e) {
        throw InputError(fmt::format("leaf {} of the cloud at position {}: {}", j + 1, k + 1, e.what()));
      }
    }
  m_clouds.push_back(std::move(c));
  return m_clouds.size() - 1;
}

PatchId Scene::add_mesh(std::span<const Vec3> vertices, std::span<const std::array<std::uint32_t, 3>> triangles,
                        ComponentId component, OrganId organ) {
  if (component >= m_components.size()) throw InputError(fmt::format("component id {} is not defined", component));
  check_finite(vertices, "mesh");
  Patch p;
  p.shape = PatchShape::mesh;
  p.component = component;
  p.organ = organ;
  const auto base = std::uint32_t(m_vertices.size());
  for (const Vec3& v : vertices) add_vertex(v);
  const auto id = PatchId(m_patches.size());
  p.first = std::uint32_t(m_triangles.size());
  for (const auto& t : triangles) {
    for (auto i : t)
      if (i >= vertices.size())
        throw InputError(fmt::format("a mesh triangle uses vertex {} of {}", i, vertices.size()));
    if (length(cross(vertices[t[1]] - vertices[t[0]], vertices[t[2]] - vertices[t[0]])) <= 0) continue;
    add_triangle_primitive(base + t[0], base + t[1], base + t[2], id);
  }
  p.count = std::uint32_t(m_triangles.size()) - p.first;
  if (p.count == 0) {
    m_vertices.resize(base);
    throw InputError(fmt::format("a mesh of {} triangles has zero area (degenerate)", triangles.size()));
  }
  return finish_triangle_patch(p);
}

void Scene::transform_patch(PatchId id, const Mat3& rot, const Vec3& pivot, double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) throw InputError(fmt::format("patch scale {} is not positive", scale));
  check_own_geometry(id, "moved");
  Patch& p = m_patches.at(id);
  auto move = [&](const Vec3& x) { return pivot + (rot * (x - pivot)) * scale; };
  if (p.shape == PatchShape::disc) {
    Disc& d = m_discs[p.first];
    d.centre = Vec3f(move(Vec3(d.centre)));
    const Vec3 n = normalize(rot * Vec3(d.normal));
    d.normal = Vec3f(n);
    d.radius = float(d.radius * scale);
    p.normal = n;
    p.centroid = Vec3(d.centre);
    p.area = pi * double(d.radius) * double(d.radius);
    return;
  }
  for (auto v : patch_vertices(p)) m_vertices[v] = Vec3f(move(Vec3(m_vertices[v])));
  refresh_patch(p);
}

void Scene::flip_patch(PatchId id) {
  check_own_geometry(id, "turned over");
  Patch& p = m_patches.at(id);
  if (p.back_interior)
    throw InputError(fmt::format("patch {} is a side of a closed solid (an internode): its front must face out", id));
  if (p.shape == PatchShape::disc) {
    for (const DiscCloud& c : m_clouds)
      if (p.first >= c.first_disc && p.first < c.first_disc + c.leaves * c.origins.size())
        throw InputError(fmt::format("patch {} is a leaf of a leaf cloud: its instances cannot be turned one by one", id));
    Disc& d = m_discs[p.first];
    d.normal = -d.normal;
    p.normal = -p.normal;
    return;
  }
  for (std::uint32_t t = p.first; t < p.first + p.count; ++t) std::swap(m_triangles[t].v[1], m_triangles[t].v[2]);
  if (p.shape == PatchShape::polygon)
    std::reverse(m_outlines.begin() + p.outline_first, m_outlines.begin() + p.outline_first + p.outline_count);
  refresh_patch(p);
}

void Scene::set_component(PatchId id, ComponentId component) {
  if (component >= m_components.size()) throw InputError(fmt::format("component id {} is not defined", component));
  m_patches.at(id).component = component;
}

namespace {

// The n x n similar triangles of (a, b, c), counter-clockwise like it: the rows of a barycentric grid,
// "up" triangles and the "down" ones between them.
void subdivide(const Vec3& a, const Vec3& b, const Vec3& c, int n, std::vector<std::array<Vec3, 3>>& out) {
  const auto at = [&](int i, int j) { return a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + j < n; ++i) {
      out.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
      if (i + j + 1 < n) out.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
    }
}

}  // namespace

std::size_t Scene::split_patch(PatchId id, double max_area) {
  const Patch parent = m_patches.at(id);
  if (parent.shape != PatchShape::polygon || !(max_area > 0) || parent.area <= max_area) return 0;
  check_own_geometry(id, "split");
  std::vector<std::array<Vec3, 3>> parts;
  for (std::uint32_t t = parent.first; t < parent.first + parent.count; ++t) {
    const auto& tri = m_triangles[t];
    const int n = std::max(1, int(std::ceil(std::sqrt(double(m_triangle_areas[t]) / max_area))));
    subdivide(Vec3(m_vertices[tri.v[0]]), Vec3(m_vertices[tri.v[1]]), Vec3(m_vertices[tri.v[2]]), n, parts);
  }
  if (parts.size() <= 1) return 0;
  // The patch's own triangle slots hold its first elements (the first under its id), the rest go at the
  // end; every element owns its three vertices and its outline, as a triangle patch does.
  const std::size_t before = m_patches.size();
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const bool in_slot = k < parent.count;
    const std::uint32_t slot = in_slot ? parent.first + std::uint32_t(k) : std::uint32_t(m_triangles.size());
    if (!in_slot) {
      m_triangles.emplace_back();
      m_triangle_normals.emplace_back();
      m_triangle_areas.emplace_back();
    }
    Patch e = parent;
    const PatchId owner = k == 0 ? id : PatchId(m_patches.size());
    set_element(e, parts[k], slot, owner);
    if (k == 0)
      m_patches[id] = e;
    else
      m_patches.push_back(e);
  }
  return m_patches.size() - before;
}

void Scene::set_element(Patch& e, const std::array<Vec3, 3>& corners, std::uint32_t slot, PatchId owner) {
  const std::uint32_t a = add_vertex(corners[0]), b = add_vertex(corners[1]), c = add_vertex(corners[2]);
  const Vec3 pa(m_vertices[a]), pb(m_vertices[b]), pc(m_vertices[c]);
  const double area = 0.5 * length(cross(pb - pa, pc - pa));
  m_triangles[slot] = {{a, b, c}, owner};
  m_triangle_normals[slot] = Vec3f(e.normal);  // planar: the parent's exact normal
  m_triangle_areas[slot] = float(area);
  e.first = slot;
  e.count = 1;
  e.outline_first = std::uint32_t(m_outlines.size());
  e.outline_count = 3;
  m_outlines.insert(m_outlines.end(), {a, b, c});
  e.area = area;
  e.centroid = (pa + pb + pc) / 3.0;
}

std::vector<std::uint8_t> Scene::instanced_clouds() const {
  std::vector<std::uint8_t> ok(m_clouds.size(), 1);
  for (std::size_t c = 0; c < ok.size(); ++c) {
    const DiscCloud& cl = m_clouds[c];
    for (std::size_t k = 1; k < cl.origins.size() && ok[c]; ++k) {
      const Vec3 shift = cl.origins[k] - cl.origins[0];
      for (std::uint32_t j = 0; j < cl.leaves; ++j) {
        const Disc& a = m_discs[cl.first_disc + j];
        const Disc& b = m_discs[cl.first_disc + k * cl.leaves + j];
        const double tol = 1e-5 * (1 + length(Vec3(b.centre)));
        if (length(Vec3(b.centre) - Vec3(a.centre) - shift) > tol || length(Vec3(b.normal) - Vec3(a.normal)) > 1e-6 ||
            std::abs(b.radius - a.radius) > 1e-6 * a.radius) {
          ok[c] = 0;
          break;
        }
      }
    }
  }
  return ok;
}

std::vector<std::uint32_t> Scene::patch_vertices(const Patch& p) const {
  // The patch's own vertices (every patch owns its vertices): its triangles' and its outline's.
  std::vector<std::uint32_t> verts;
  for (std::uint32_t t = p.first; t < p.first + p.count; ++t)
    for (auto v : m_triangles[t].v) verts.push_back(v);
  for (std::uint32_t i = 0; i < p.outline_count; ++i) verts.push_back(m_outlines[p.outline_first + i]);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  return verts;
}

void Scene::refresh_patch(Patch& p) {
  double area = 0;
  Vec3 nsum, csum;
  for (std::uint32_t t = p.first; t < p.first + p.count; ++t) {
    const auto& tri = m_triangles[t];
    const Vec3 a(m_vertices[tri.v[0]]), b(m_vertices[tri.v[1]]), c(m_vertices[tri.v[2]]);
    const Vec3 n = cross(b - a, c - a);
    const double len = length(n);
    if (len > 0) m_triangle_normals[t] = Vec3f(n / len);
    m_triangle_areas[t] = float(0.5 * len);
    area += 0.5 * len;
    nsum += n * 0.5;
    csum += (a + b + c) * (0.5 * len / 3.0);
  }
  if (p.shape == PatchShape::polygon) {
    std::vector<Vec3> loop;
    for (std::uint32_t i = 0; i < p.outline_count; ++i) loop.push_back(Vec3(m_vertices[m_outlines[p.outline_first + i]]));
    const Vec3 nn = newell_normal(loop);
    p.area = 0.5 * length(nn);
    if (p.area > 0) p.normal = nn / (2 * p.area);
    for (std::uint32_t t = p.first; t < p.first + p.count; ++t) m_triangle_normals[t] = Vec3f(p.normal);
  } else {
    p.area = area;
    if (length(nsum) > 0) p.normal = normalize(nsum);
  }
  if (area > 0) p.centroid = csum / area;
}

void Scene::append(const Scene& other) {
  std::vector<ComponentId> cmap;
  for (const auto& name : other.m_components) cmap.push_back(add_component(name));
  const auto vbase = std::uint32_t(m_vertices.size());
  const auto tbase = std::uint32_t(m_triangles.size());
  const auto dbase = std::uint32_t(m_discs.size());
  const auto obase = std::uint32_t(m_outlines.size());
  const auto pbase = PatchId(m_patches.size());
  m_vertices.insert(m_vertices.end(), other.m_vertices.begin(), other.m_vertices.end());
  for (const auto& t : other.m_triangles)
    m_triangles.push_back({{t.v[0] + vbase, t.v[1] + vbase, t.v[2] + vbase}, t.patch + pbase});
  m_triangle_normals.insert(m_triangle_normals.end(), other.m_triangle_normals.begin(), other.m_triangle_normals.end());
  m_triangle_areas.insert(m_triangle_areas.end(), other.m_triangle_areas.begin(), other.m_triangle_areas.end());
  for (Disc d : other.m_discs) {
    d.patch += pbase;
    m_discs.push_back(d);
  }
  for (auto o : other.m_outlines) m_outlines.push_back(o + vbase);
  const auto cbase = std::uint32_t(m_copies.size()), gbase = std::uint32_t(m_groups.size());
  for (Patch p : other.m_patches) {
    p.component = cmap[p.component];
    p.first += p.shape == PatchShape::disc ? dbase : tbase;
    p.outline_first += obase;
    if (p.copy) p.copy += cbase;
    m_patches.push_back(p);
  }
  for (CopyGroup g : other.m_groups) {
    g.first += pbase;
    g.first_triangle += tbase;
    g.first_copy += cbase;
    for (std::uint32_t& v : g.vertices) v += vbase;
    m_groups.push_back(std::move(g));
  }
  for (Copy c : other.m_copies) {
    c.first += pbase;
    c.group += gbase;
    m_copies.push_back(c);
  }
  if (other.m_origin != m_origin) move_geometry(other.m_origin - m_origin, vbase, dbase, pbase);
}

double Scene::area(ComponentId component) const {
  double a = 0;
  for (const Patch& p : m_patches)
    if (p.component == component) a += p.area;
  return a;
}

Bounds Scene::bounds() const {
  Bounds b;
  for (const Vec3f& v : m_vertices) b.extend(Vec3(v));
  for (const Disc& d : m_discs) {
    const Vec3 c(d.centre), n(d.normal);
    const double r = d.radius;
    const Vec3 e{r * std::sqrt(std::max(0.0, 1 - n.x * n.x)), r * std::sqrt(std::max(0.0, 1 - n.y * n.y)),
                 r * std::sqrt(std::max(0.0, 1 - n.z * n.z))};
    b.extend(c - e);
    b.extend(c + e);
  }
  // The copies' vertices, placed (the prototypes' are among the scene's own above).
  std::vector<Bounds> of_copy(m_copies.size());
  parallel_for_chunks(m_copies.size(), 16, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t c = begin; c < end; ++c)
      if (!m_copies[c].identity)
        for (std::uint32_t v : m_groups[m_copies[c].group].vertices) of_copy[c].extend(m_copies[c].placement.apply(Vec3(m_vertices[v])));
  });
  for (const Bounds& cb : of_copy) b.extend(cb);
  return b;
}

SurfacePoint Scene::sample_point(PatchId id, double u1, double u2) const {
  SurfacePoint sp;
  const Point2 uv{u1, u2};
  sample_points(id, {&uv, 1}, {&sp, 1});
  return sp;
}

void Scene::sample_points(PatchId id, std::span<const Point2> uv, std::span<SurfacePoint> out) const {
  SYLVA_CHECK(uv.size() == out.size(), "{} sample coordinates for {} points", uv.size(), out.size());
  const Patch& p = m_patches[id];
  if (p.shape == PatchShape::disc) {
    const Disc& d = m_discs[p.first];
    const Frame f = Frame::from_normal(p.normal);
    for (std::size_t i = 0; i < uv.size(); ++i) {
      const Point2 q = sample_disk_concentric(uv[i].x, uv[i].y);
      out[i] = SurfacePoint{};
      out[i].patch = id;
      out[i].position = Vec3(d.centre) + f.to_world({q.x * d.radius, q.y * d.radius, 0.0});
      out[i].normal = p.normal;
    }
    return;
  }
  // Pick a triangle in proportion to its area, reusing u1 within it: a search in the running sums.
  constexpr std::uint32_t small = 64;
  double sums_small[small];
  std::vector<double> sums_large;
  double* sums = sums_small;
  if (p.count > small) {
    sums_large.resize(p.count);
    sums = sums_large.data();
  }
  double total = 0;
  for (std::uint32_t t = 0; t < p.count; ++t) sums[t] = total += m_triangle_areas[p.first + t];
  for (std::size_t i = 0; i < uv.size(); ++i) {
    const double target = uv[i].x * total;
    const std::uint32_t k = std::min<std::uint32_t>(p.count - 1, std::uint32_t(std::upper_bound(sums, sums + p.count, target) - sums));
    const std::uint32_t t = p.first + k;
    const double at = m_triangle_areas[t];
    const double below = k > 0 ? sums[k - 1] : 0.0;
    const double v1 = at > 0 ? std::clamp((target - below) / at, 0.0, std::nextafter(1.0, 0.0)) : 0.0;
    const auto [b0, b1] = sample_triangle(v1, uv[i].y);
    const auto& tri = m_triangles[t];
    const Vec3 a(m_vertices[tri.v[0]]), b(m_vertices[tri.v[1]]), c(m_vertices[tri.v[2]]);
    SurfacePoint& sp = out[i];
    sp = SurfacePoint{};
    sp.patch = id;
    sp.position = a * b0 + b * b1 + c * (1.0 - b0 - b1);
    sp.normal = Vec3(m_triangle_normals[t]);
    sp.triangle = t;
  }
  if (const Copy* c = copy_of(id); c && !c->identity)
    for (SurfacePoint& sp : out) {
      sp.position = c->placement.apply(sp.position);
      sp.normal = c->placement.rotation * sp.normal;
    }
}

void Scene::check_own_geometry(PatchId id, const char* what) const {
  const Copy* c = copy_of(id);
  if (!c) return;
  throw InputError(fmt::format("patch {} is {} of a repeated group (placed {} times, its geometry stored once): it cannot be {} "
                               "on its own; change the prototype before it is repeated",
                               id, c->identity ? "in the prototype" : "a copy", m_groups[c->group].copies, what));
}

void Scene::place_copy_patch(PatchId id) {
  Patch& p = m_patches[id];
  const Copy& c = m_copies[p.copy - 1];
  const Patch& proto = m_patches[m_groups[c.group].first + (id - c.first)];
  p.area = proto.area;
  p.normal = normalize(c.placement.rotation * proto.normal);
  p.centroid = c.placement.apply(proto.centroid);
}

namespace {

// InputError unless `pl` is a rigid placement: a proper rotation (orthonormal, det +1) and a finite shift.
void check_placement(const Scene::Placement& pl, std::size_t index) {
  const Mat3& r = pl.rotation;
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double dot_ij = 0;
      for (int k = 0; k < 3; ++k) dot_ij += r.m[k][i] * r.m[k][j];
      worst = std::max(worst, std::abs(dot_ij - (i == j ? 1.0 : 0.0)));
    }
  const double det = r.m[0][0] * (r.m[1][1] * r.m[2][2] - r.m[1][2] * r.m[2][1]) -
                     r.m[0][1] * (r.m[1][0] * r.m[2][2] - r.m[1][2] * r.m[2][0]) +
                     r.m[0][2] * (r.m[1][0] * r.m[2][1] - r.m[1][1] * r.m[2][0]);
  if (!(worst < 1e-9) || !(det > 0))
    throw InputError(fmt::format("placement {}: its matrix is no rotation (columns off orthonormal by {:.3g}, determinant {:.6g})",
                                 index + 1, worst, det));
  if (!is_finite(pl.shift))
    throw InputError(fmt::format("placement {}: shift ({}, {}, {}) m is not finite", index + 1, pl.shift.x, pl.shift.y, pl.shift.z));
}

}  // namespace

std::size_t Scene::add_copies(PatchId first, std::uint32_t count, std::span<const Placement> placements) {
  if (count == 0 || std::size_t(first) + count > m_patches.size())
    throw InputError(fmt::format("patches [{}, {}) to repeat: the scene has {} patches", first, std::size_t(first) + count,
                                 m_patches.size()));
  CopyGroup g;
  g.first = first;
  g.count = count;
  g.first_triangle = m_patches[first].first;
  for (PatchId id = first; id < first + count; ++id) {
    const Patch& p = m_patches[id];
    if (p.shape == PatchShape::disc)
      throw InputError(fmt::format("patch {} to repeat is a disc: repeat disc leaves as a leaf cloud (add_disc_cloud)", id));
    if (p.copy) throw InputError(fmt::format("patch {} to repeat is already in a repeated group", id));
    if (p.first != g.first_triangle + g.triangles)
      throw InputError(fmt::format("patch {} to repeat does not follow the previous one's triangles (a split patch?)", id));
    g.triangles += p.count;
  }
  for (std::size_t i = 0; i < placements.size(); ++i) check_placement(placements[i], i);
  if (m_patches.size() + std::size_t(count) * placements.size() >= std::size_t(no_patch) - 1)
    throw LimitError(fmt::format("{} copies of {} patches exceed the 32-bit patch ids", placements.size(), count));
  for (std::uint32_t t = g.first_triangle; t < g.first_triangle + g.triangles; ++t)
    for (std::uint32_t v : m_triangles[t].v) g.vertices.push_back(v);
  std::sort(g.vertices.begin(), g.vertices.end());
  g.vertices.erase(std::unique(g.vertices.begin(), g.vertices.end()), g.vertices.end());
  const auto group = std::uint32_t(m_groups.size());
  g.first_copy = std::uint32_t(m_copies.size());
  g.copies = std::uint32_t(placements.size() + 1);
  m_copies.push_back({Placement{}, first, group, true});
  for (PatchId id = first; id < first + count; ++id) m_patches[id].copy = g.first_copy + 1;
  m_groups.push_back(std::move(g));  // before the copies' records, which read it
  m_patches.reserve(m_patches.size() + std::size_t(count) * placements.size());
  for (const Placement& pl : placements) {
    const auto copy = std::uint32_t(m_copies.size());
    m_copies.push_back({pl, PatchId(m_patches.size()), group, false});
    for (PatchId id = first; id < first + count; ++id) {
      Patch p = m_patches[id];
      p.copy = copy + 1;
      if (pl.plant != no_index) p.organ.plant = pl.plant;
      m_patches.push_back(p);
      place_copy_patch(PatchId(m_patches.size() - 1));
    }
  }
  return group;
}

std::array<Vec3, 3> Scene::triangle_corners(PatchId id, std::uint32_t k) const {
  const Patch& p = m_patches[id];
  SYLVA_CHECK(p.shape != PatchShape::disc && k < p.count, "triangle {} of patch {} ({} triangles)", k, id, p.count);
  const Triangle& t = m_triangles[p.first + k];
  std::array<Vec3, 3> c{Vec3(m_vertices[t.v[0]]), Vec3(m_vertices[t.v[1]]), Vec3(m_vertices[t.v[2]])};
  if (const Copy* cp = copy_of(id); cp && !cp->identity)
    for (Vec3& x : c) x = cp->placement.apply(x);
  return c;
}

std::vector<Vec3> Scene::outline(PatchId id) const {
  const Patch& p = m_patches[id];
  std::vector<Vec3> loop(p.outline_count);
  const Copy* cp = copy_of(id);
  for (std::uint32_t i = 0; i < p.outline_count; ++i) {
    loop[i] = Vec3(m_vertices[m_outlines[p.outline_first + i]]);
    if (cp && !cp->identity) loop[i] = cp->placement.apply(loop[i]);
  }
  return loop;
}

std::vector<std::array<std::uint32_t, 3>> triangulate_polygon(std::span<const Vec3> loop, const Vec3& normal) {
  std::vector<std::array<std::uint32_t, 3>> out;
  const std::size_t n = loop.size();
  if (n < 3) return out;
  if (n == 3) return {{0, 1, 2}};
  const Frame f = Frame::from_normal(normalize(normal));
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 l = f.to_local(loop[i]);
    x[i] = l.x;
    y[i] = l.y;
  }
  std::vector<std::uint32_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = std::uint32_t(i);
  auto inside = [&](std::uint32_t p, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const double d1 = cross2(x[b] - x[a], y[b] - y[a], x[p] - x[a], y[p] - y[a]);
    const double d2 = cross2(x[c] - x[b], y[c] - y[b], x[p] - x[b], y[p] - y[b]);
    const double d3 = cross2(x[a] - x[c], y[a] - y[c], x[p] - x[c], y[p] - y[c]);
    return d1 >= 0 && d2 >= 0 && d3 >= 0;
  };
  // Ear clipping (O(n^2), fine for organ outlines of tens of vertices).
  std::size_t guard = 0;
  while (idx.size() > 3 && guard < 4 * n * n) {
    bool clipped = false;
    const std::size_t m = idx.size();
    for (std::size_t i = 0; i < m; ++i) {
      const std::uint32_t a = idx[(i + m - 1) % m], b = idx[i], c = idx[(i + 1) % m];
      const double turn = cross2(x[b] - x[a], y[b] - y[a], x[c] - x[b], y[c] - y[b]);
      if (turn <= 0) continue;  // reflex or collinear
      bool empty = true;
      for (std::uint32_t p : idx) {
        if (p == a || p == b || p == c) continue;
        if (inside(p, a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      idx.erase(idx.begin() + std::ptrdiff_t(i));
      clipped = true;
      break;
    }
    ++guard;
    if (!clipped) break;
  }
  // What is left (a triangle, or a degenerate remainder): fan it.
  for (std::size_t i = 1; i + 1 < idx.size(); ++i) out.push_back({idx[0], idx[i], idx[i + 1]});
  return out;
}

}  // namespace sylva
