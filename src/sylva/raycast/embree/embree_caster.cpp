#include <sylva/raycast/embree/embree_caster.hpp>

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include <sylva/core/error.hpp>

namespace sylva::embree {
namespace {

constexpr unsigned geom_triangles = 0, geom_ghost_triangles = 1, geom_discs = 2, geom_ghost_discs = 3;
constexpr unsigned geom_first_instance = 4;  // then one Embree instance per leaf-cloud instance or copy, and image

// An image of a primitive in a neighbouring tile: which primitive, and by how many tiles it is shifted.
struct Ghost {
  std::uint32_t source;
  std::int16_t dx, dy;
};

// An instance of a leaf cloud, or a copy of a repeated group of patches (Scene::copies), or its image in
// a neighbouring tile: the cloud instance's first disc or the copy's index, and the shift in tiles.
struct Instance {
  std::uint32_t first;
  std::int16_t dx, dy;
  bool copy;
  std::uint32_t first_triangle = 0;  // a copy's: its group's first prototype triangle
  // A leaf cloud's whose discs' patches are consecutive (as Scene::add_disc_cloud makes them): the patch of
  // its primitive i is first_patch + i, with no read of the per-disc table. Else no_patch.
  PatchId first_patch = no_patch;
};

// The excluded image of a patch in the terms the filter meets a hit in: a disc, or a range of triangles
// (of a copy's prototype, for a copy), and the tile offset. Made once a segment from the patch, so that
// telling a candidate hit costs no read of the per-primitive tables (in a scene of millions of leaves,
// a cache miss a candidate).
struct Excluded {
  std::uint32_t disc = no_index;                 // a disc patch's disc
  std::uint32_t triangles_lo = 0, triangles_hi = 0;  // [lo, hi): a planar patch's triangles, a mesh patch's one
  std::uint32_t copy = no_index;                 // the copy, for a patch of a repeated group
  int dx = 0, dy = 0;
};

// Intersection context carrying the exclusion; Embree passes it to the filter below.
struct Context {
  RTCIntersectContext base;
  const struct Caster* caster;
  Excluded ex;
};

void device_error(void*, RTCError code, const char* str) {
  // Reported again by check() as an exception; Embree calls this from its own threads.
  (void)code;
  (void)str;
}

struct Caster final : SegmentCaster {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  const Scene* source = nullptr;
  std::vector<Ghost> ghost_triangles, ghost_discs;
  std::vector<std::uint32_t> flat_discs;      // disc of each primitive of geom_discs (empty: primitive i is disc i)
  // Triangle of each primitive of geom_triangles, when the repeated groups' triangles are left out of it
  // (empty: primitive i is triangle i).
  std::vector<std::uint32_t> flat_triangles;
  std::vector<Instance> instances;            // by Embree geometry id - geom_first_instance
  std::vector<RTCScene> cloud_scenes;         // the leaf clouds' and the repeated groups' own scenes
  std::atomic<std::int64_t> embree_bytes{0};
  // Compact copies of what a hit needs, so that resolving one costs one small random read.
  std::vector<PatchId> triangle_patch, disc_patch;
  std::size_t primitives = 0;

  ~Caster() override {
    if (scene) rtcReleaseScene(scene);
    for (RTCScene c : cloud_scenes) rtcReleaseScene(c);
    if (device) rtcReleaseDevice(device);
  }

  void check(const char* what) const {
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE) throw InternalError(fmt::format("Embree failed while {} (error {})", what, int(e)));
  }

  // The primitive of an Embree hit: a disc or a triangle (a copy's: its prototype's, with the copy's index),
  // and the tile offset of the image hit. Read from the small per-instance tables only (and, for scenes
  // that leave triangles or discs out of the flat meshes, their index maps).
  struct Primitive {
    std::uint32_t disc = no_index, triangle = no_index, copy = no_index;
    int dx = 0, dy = 0;
    PatchId patch = no_patch;  // when an instance knows it without a table (Instance::first_patch)
  };
  Primitive locate(unsigned inst, unsigned geom, unsigned prim) const {
    Primitive p;
    if (inst != RTC_INVALID_GEOMETRY_ID) {
      const Instance& in = instances[inst - geom_first_instance];
      p.dx = in.dx;
      p.dy = in.dy;
      if (in.copy) {
        p.copy = in.first;
        p.triangle = in.first_triangle + prim;
      } else {
        p.disc = in.first + prim;
        if (in.first_patch != no_patch) p.patch = in.first_patch + prim;
      }
      return p;
    }
    switch (geom) {
      case geom_triangles:
        p.triangle = flat_triangles.empty() ? prim : flat_triangles[prim];
        break;
      case geom_ghost_triangles:
        p.triangle = ghost_triangles[prim].source;
        p.dx = ghost_triangles[prim].dx;
        p.dy = ghost_triangles[prim].dy;
        break;
      case geom_discs:
        p.disc = flat_discs.empty() ? prim : flat_discs[prim];
        break;
      default:
        p.disc = ghost_discs[prim].source;
        p.dx = ghost_discs[prim].dx;
        p.dy = ghost_discs[prim].dy;
        break;
    }
    return p;
  }

  // Patch, triangle and disc of an Embree hit, and the tile offset of the instance hit.
  void resolve(unsigned inst, unsigned geom, unsigned prim, SegmentHit& h, int& dx, int& dy) const {
    const Primitive p = locate(inst, geom, prim);
    dx = p.dx;
    dy = p.dy;
    h.disc = p.disc;
    h.triangle = p.triangle;
    if (p.patch != no_patch) {
      h.patch = p.patch;
    } else if (p.copy != no_index) {
      const Scene::Copy& c = source->copies()[p.copy];
      h.patch = c.first + (triangle_patch[p.triangle] - source->copy_groups()[c.group].first);
    } else {
      h.patch = p.triangle != no_index ? triangle_patch[p.triangle] : disc_patch[p.disc];
    }
  }

  // Whether a candidate hit is the excluded image: what resolve() finds, without reading its patch.
  bool excluded(unsigned inst, unsigned geom, unsigned prim, const Excluded& ex) const {
    const Primitive p = locate(inst, geom, prim);
    if (p.dx != ex.dx || p.dy != ex.dy) return false;
    if (p.disc != no_index) return p.disc == ex.disc;
    return p.copy == ex.copy && p.triangle >= ex.triangles_lo && p.triangle < ex.triangles_hi;
  }

  static void filter(const RTCFilterFunctionNArguments* args) {
    const auto* ctx = reinterpret_cast<const Context*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
      if (args->valid[i] == 0) continue;
      const unsigned geom = RTCHitN_geomID(args->hit, args->N, i);
      const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
      const unsigned inst = RTCHitN_instID(args->hit, args->N, i, 0);
      if (ctx->caster->excluded(inst, geom, prim, ctx->ex)) args->valid[i] = 0;
    }
  }

  void init_context(Context& ctx, const Exclusion& ex) const {
    rtcInitIntersectContext(&ctx.base);
    ctx.caster = this;
    if (ex.patch == no_patch) return;
    ctx.base.filter = &Caster::filter;
    const Patch& p = source->patch(ex.patch);
    Excluded& e = ctx.ex;
    e.dx = ex.dx;
    e.dy = ex.dy;
    if (p.shape == PatchShape::disc) {
      e.disc = p.first;
    } else if (p.planar()) {
      e.triangles_lo = p.first;
      e.triangles_hi = p.first + p.count;
    } else if (ex.triangle != no_index) {
      e.triangles_lo = ex.triangle;
      e.triangles_hi = ex.triangle + 1;
    }
    if (p.copy) e.copy = p.copy - 1;
  }

  static RTCRayHit make_ray(const Vec3& o, const Vec3& d, double tfar) {
    RTCRayHit rh;
    rh.ray.org_x = float(o.x);
    rh.ray.org_y = float(o.y);
    rh.ray.org_z = float(o.z);
    rh.ray.dir_x = float(d.x);
    rh.ray.dir_y = float(d.y);
    rh.ray.dir_z = float(d.z);
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = tfar >= double(std::numeric_limits<float>::max()) ? std::numeric_limits<float>::infinity() : float(tfar);
    rh.ray.time = 0.0f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
  }

  // The hit Embree found (primitive ids, distance, geometric normal as Embree gives it: cross(v1 - v0, v2 - v0)
  // or the disc's normal, in the frame of an instance's prototype).
  SegmentHit to_hit(unsigned inst, unsigned geom, unsigned prim, float t, const Vec3f& ng) const {
    SegmentHit hit;
    hit.t = t;
    hit.ng = ng;
    resolve(inst, geom, prim, hit, hit.dx, hit.dy);
    if (inst != RTC_INVALID_GEOMETRY_ID) {
      const Instance& in = instances[inst - geom_first_instance];
      if (in.copy) hit.ng = Vec3f(source->copies()[in.first].placement.rotation * Vec3(hit.ng));
    }
    return hit;
  }

  bool intersect(const Vec3& o, const Vec3& d, double tfar, const Exclusion& ex, SegmentHit& hit) const override {
    Context ctx;
    init_context(ctx, ex);
    RTCRayHit rh = make_ray(o, d, tfar);
    rtcIntersect1(scene, &ctx.base, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    hit = to_hit(rh.hit.instID[0], rh.hit.geomID, rh.hit.primID, rh.ray.tfar, {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z});
    return true;
  }

  bool occluded(const Vec3& o, const Vec3& d, double tfar, const Exclusion& ex) const override {
    Context ctx;
    init_context(ctx, ex);
    RTCRayHit rh = make_ray(o, d, tfar);
    rtcOccluded1(scene, &ctx.base, &rh.ray);
    return rh.ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
  }

  // The segments in the lanes of a packet, and the lanes in use (-1) or not (0: given the first segment).
  static void fill_packet(std::span<const Segment> segments, RTCRay16& rays, int* valid) {
    SYLVA_CHECK(!segments.empty() && segments.size() <= kPacket, "{} segments in a packet of {}", segments.size(), kPacket);
    for (std::size_t i = 0; i < kPacket; ++i) {
      const bool used = i < segments.size();
      valid[i] = used ? -1 : 0;
      const Segment& s = segments[used ? i : 0];
      const RTCRay one = make_ray(s.origin, s.dir, s.tfar).ray;
      rays.org_x[i] = one.org_x;
      rays.org_y[i] = one.org_y;
      rays.org_z[i] = one.org_z;
      rays.dir_x[i] = one.dir_x;
      rays.dir_y[i] = one.dir_y;
      rays.dir_z[i] = one.dir_z;
      rays.tnear[i] = one.tnear;
      rays.tfar[i] = one.tfar;
      rays.time[i] = one.time;
      rays.mask[i] = one.mask;
      rays.id[i] = one.id;
      rays.flags[i] = one.flags;
    }
  }

  void occluded(std::span<const Segment> segments, const Exclusion& ex, std::span<std::uint8_t> blocked) const override {
    SYLVA_CHECK(blocked.size() == segments.size(), "{} segments, {} results", segments.size(), blocked.size());
    Context ctx;
    init_context(ctx, ex);
    ctx.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RTCRay16 rays;
    alignas(64) int valid[kPacket];
    fill_packet(segments, rays, valid);
    rtcOccluded16(valid, scene, &ctx.base, &rays);
    for (std::size_t i = 0; i < segments.size(); ++i) blocked[i] = rays.tfar[i] < 0.0f ? 1 : 0;
  }

  void intersect(std::span<const Segment> segments, const Exclusion& ex, std::span<SegmentHit> hits,
                 std::span<std::uint8_t> found) const override {
    SYLVA_CHECK(hits.size() == segments.size() && found.size() == segments.size(), "{} segments, {} hits, {} results",
                segments.size(), hits.size(), found.size());
    Context ctx;
    init_context(ctx, ex);
    // Rays of one patch in one wedge of directions, traced as incoherent (the coherent flag measured 10%
    // slower on the HET04 crowns).
    ctx.base.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[kPacket];
    fill_packet(segments, rh.ray, valid);
    for (std::size_t i = 0; i < kPacket; ++i) {
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, scene, &ctx.base, &rh);
    for (std::size_t i = 0; i < segments.size(); ++i) {
      found[i] = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID ? 1 : 0;
      if (found[i])
        hits[i] = to_hit(rh.hit.instID[0][i], rh.hit.geomID[i], rh.hit.primID[i], rh.ray.tfar[i],
                         {rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]});
    }
  }

  std::size_t primitive_count() const override { return primitives; }
  std::size_t memory_bytes() const override { return std::size_t(std::max<std::int64_t>(0, embree_bytes.load())); }
};

bool count_bytes(void* user, ssize_t bytes, bool) {
  static_cast<Caster*>(user)->embree_bytes += std::int64_t(bytes);
  return true;
}

// Offsets (i, j), in whole tiles, that bring a box [lo, hi] to overlap the tile.
template <typename Fn>
void for_each_image(const Tile& t, const Vec3& lo, const Vec3& hi, Fn&& fn) {
  const double sx = t.size_x(), sy = t.size_y();
  // In doubles first: far-away geometry would overflow the integer offsets.
  const double range[4] = {std::ceil((t.x0 - hi.x) / sx), std::floor((t.x1 - lo.x) / sx), std::ceil((t.y0 - hi.y) / sy),
                           std::floor((t.y1 - lo.y) / sy)};
  for (double v : range)
    if (!(std::abs(v) <= 1000))
      throw InputError(fmt::format("geometry at x [{}, {}] y [{}, {}] m lies more than 1000 tiles outside the tile",
                                   lo.x, hi.x, lo.y, hi.y));
  const long i0 = long(range[0]), i1 = long(range[1]), j0 = long(range[2]), j1 = long(range[3]);
  // One primitive (or instanced cloud) many tiles wide would take an image per tile it overlaps.
  if ((i1 - i0 + 1) * (j1 - j0 + 1) > 10000)
    throw InputError(fmt::format("geometry at x [{}, {}] y [{}, {}] m spans {} x {} tiles (at most 10^4 periodic images of one "
                                 "primitive or leaf cloud)",
                                 lo.x, hi.x, lo.y, hi.y, i1 - i0 + 1, j1 - j0 + 1));
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) {
      if (i == 0 && j == 0) continue;  // the primitive itself
      fn(int(i), int(j));
    }
}

// The steps of make_segment_caster, each adding one kind of geometry to the caster's scene.

void attach(Caster& c, RTCGeometry g, unsigned id) {
  rtcCommitGeometry(g);
  rtcAttachGeometryByID(c.scene, g, id);
  rtcReleaseGeometry(g);
  c.check("building geometry");
}

// Per triangle, 1 if it belongs to a repeated group's prototype (ray cast as instances, not one by one).
std::vector<std::uint8_t> grouped_triangles(const Scene& s) {
  std::vector<std::uint8_t> in_group(s.copy_groups().empty() ? 0 : s.triangles().size(), 0);
  for (const Scene::CopyGroup& g : s.copy_groups())
    std::fill_n(in_group.begin() + g.first_triangle, g.triangles, std::uint8_t(1));
  return in_group;
}

// The scene's triangles outside repeated groups, as one mesh sharing the scene's vertices.
void add_triangles(Caster& c, const Scene& s, const std::vector<std::uint8_t>& in_group) {
  const auto verts = s.vertices();
  const auto tris = s.triangles();
  if (!in_group.empty())
    for (std::uint32_t t = 0; t < tris.size(); ++t)
      if (!in_group[t]) c.flat_triangles.push_back(t);
  const std::size_t n = in_group.empty() ? tris.size() : c.flat_triangles.size();
  if (n == 0) return;
  RTCGeometry g = rtcNewGeometry(c.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), verts.size()));
  for (std::size_t i = 0; i < verts.size(); ++i) {
    vb[3 * i] = verts[i].x;
    vb[3 * i + 1] = verts[i].y;
    vb[3 * i + 2] = verts[i].z;
  }
  auto* ib = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) ib[3 * i + k] = tris[in_group.empty() ? i : c.flat_triangles[i]].v[k];
  attach(c, g, geom_triangles);
  c.primitives += n;
}

// The images, in the neighbouring tiles, of the triangles that cross the tile walls: a mesh of their own
// vertices, shifted by whole tiles.
void add_triangle_images(Caster& c, const Scene& s, const std::vector<std::uint8_t>& in_group) {
  const Tile& tile = s.tile();
  const auto verts = s.vertices();
  const auto tris = s.triangles();
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    if (!in_group.empty() && in_group[t]) continue;
    Vec3 lo(verts[tris[t].v[0]]), hi = lo;
    for (int k = 1; k < 3; ++k) {
      lo = min(lo, Vec3(verts[tris[t].v[k]]));
      hi = max(hi, Vec3(verts[tris[t].v[k]]));
    }
    for_each_image(tile, lo, hi, [&](int i, int j) { c.ghost_triangles.push_back({t, std::int16_t(i), std::int16_t(j)}); });
  }
  if (c.ghost_triangles.empty()) return;
  const std::size_t n = c.ghost_triangles.size();
  RTCGeometry g = rtcNewGeometry(c.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
  auto* ib = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
  for (std::size_t k = 0; k < n; ++k) {
    const Ghost& gh = c.ghost_triangles[k];
    const float ox = float(gh.dx * tile.size_x()), oy = float(gh.dy * tile.size_y());
    for (int m = 0; m < 3; ++m) {
      const Vec3f& v = verts[tris[gh.source].v[m]];
      vb[9 * k + 3 * m] = v.x + ox;
      vb[9 * k + 3 * m + 1] = v.y + oy;
      vb[9 * k + 3 * m + 2] = v.z;
      ib[3 * k + m] = unsigned(3 * k + m);
    }
  }
  attach(c, g, geom_ghost_triangles);
  c.primitives += n;
}

// A disc placed in the scene: the disc and its shift in metres.
struct Placed {
  const Disc& d;
  double ox, oy;
};

// Disc geometry of n discs, disc_at(k) giving the k-th as Placed; `local` is subtracted from every centre
// (a cloud's own frame).
template <typename DiscAt>
RTCGeometry disc_geometry(Caster& c, std::size_t n, DiscAt&& disc_at, const Vec3& local) {
  RTCGeometry g = rtcNewGeometry(c.device, RTC_GEOMETRY_TYPE_ORIENTED_DISC_POINT);
  auto* vb = static_cast<float*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), n));
  auto* nb = static_cast<float*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_NORMAL, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), n));
  for (std::size_t k = 0; k < n; ++k) {
    const Placed p = disc_at(k);
    vb[4 * k] = float(double(p.d.centre.x) + p.ox - local.x);
    vb[4 * k + 1] = float(double(p.d.centre.y) + p.oy - local.y);
    vb[4 * k + 2] = float(double(p.d.centre.z) - local.z);
    vb[4 * k + 3] = p.d.radius;
    nb[3 * k] = p.d.normal.x;
    nb[3 * k + 1] = p.d.normal.y;
    nb[3 * k + 2] = p.d.normal.z;
  }
  return g;
}

// The discs outside instanced clouds, one by one, and in a periodic scene their images across the walls.
void add_discs(Caster& c, const Scene& s, const std::vector<std::uint8_t>& cloud_ok, bool periodic) {
  const auto discs = s.discs();
  std::vector<std::uint8_t> in_cloud(discs.size(), 0);
  for (std::size_t k = 0; k < cloud_ok.size(); ++k)
    if (cloud_ok[k]) {
      const Scene::DiscCloud& cl = s.disc_clouds()[k];
      std::fill_n(in_cloud.begin() + cl.first_disc, std::size_t(cl.leaves) * cl.origins.size(), std::uint8_t(1));
    }
  std::vector<std::uint32_t> flat;
  for (std::uint32_t k = 0; k < discs.size(); ++k)
    if (!in_cloud[k]) flat.push_back(k);
  if (flat.size() < discs.size()) c.flat_discs = flat;

  if (!flat.empty()) {
    attach(c, disc_geometry(c, flat.size(), [&](std::size_t k) { return Placed{discs[flat[k]], 0.0, 0.0}; }, Vec3{}), geom_discs);
    c.primitives += flat.size();
  }
  if (!periodic) return;
  const Tile& tile = s.tile();
  for (std::uint32_t k : flat) {
    const Disc& d = discs[k];
    const Vec3 n(d.normal);
    const double r = d.radius;
    const Vec3 e{r * std::sqrt(std::max(0.0, 1 - n.x * n.x)), r * std::sqrt(std::max(0.0, 1 - n.y * n.y)), 0.0};
    for_each_image(tile, Vec3(d.centre) - e, Vec3(d.centre) + e,
                   [&](int i, int j) { c.ghost_discs.push_back({k, std::int16_t(i), std::int16_t(j)}); });
  }
  if (c.ghost_discs.empty()) return;
  attach(c, disc_geometry(c, c.ghost_discs.size(), [&](std::size_t k) {
    const Ghost& gh = c.ghost_discs[k];
    return Placed{discs[gh.source], gh.dx * tile.size_x(), gh.dy * tile.size_y()};
  }, Vec3{}), geom_ghost_discs);
  c.primitives += c.ghost_discs.size();
}

// An instance of `scene` at x -> rotation x + shift (m, local frame) and, in a periodic scene, at the images
// of it whose box (`placed`, around the instance) crosses the tile's walls: each recorded as `in` with its
// shift in tiles, under the next geometry id, holding `primitives` primitives.
void place_instances(Caster& c, const Tile& tile, RTCScene scene, const Mat3& rotation, const Vec3& shift, const Bounds& placed,
                     bool periodic, Instance in, std::size_t primitives) {
  const auto place = [&](int i, int j) {
    RTCGeometry inst = rtcNewGeometry(c.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, scene);
    const Mat3& r = rotation;
    // Column-major 3x4 affine map: the rotation's columns, then the shift (and the image's).
    const float xfm[12] = {float(r.m[0][0]), float(r.m[1][0]), float(r.m[2][0]), float(r.m[0][1]), float(r.m[1][1]),
                           float(r.m[2][1]), float(r.m[0][2]), float(r.m[1][2]), float(r.m[2][2]),
                           float(shift.x + i * tile.size_x()), float(shift.y + j * tile.size_y()), float(shift.z)};
    rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    attach(c, inst, geom_first_instance + unsigned(c.instances.size()));
    in.dx = std::int16_t(i);
    in.dy = std::int16_t(j);
    c.instances.push_back(in);
    c.primitives += primitives;
  };
  place(0, 0);
  if (periodic) for_each_image(tile, placed.lo, placed.hi, place);
}

// The patch of disc `first` when discs [first, first + n) have consecutive patches, else no_patch.
PatchId consecutive_patches(const Caster& c, std::uint32_t first, std::uint32_t n) {
  const PatchId p0 = c.disc_patch[first];
  for (std::uint32_t j = 1; j < n; ++j)
    if (c.disc_patch[first + j] != p0 + j) return no_patch;
  return p0;
}

// Each instanceable cloud: one Embree scene of its leaves in its own frame, instanced at every position
// and, in a periodic scene, at the images of the positions whose leaves cross the tile walls.
void add_clouds(Caster& c, const Scene& s, const std::vector<std::uint8_t>& cloud_ok, bool periodic) {
  const Tile& tile = s.tile();
  const auto discs = s.discs();
  for (std::size_t k = 0; k < cloud_ok.size(); ++k) {
    if (!cloud_ok[k]) continue;
    const Scene::DiscCloud& cl = s.disc_clouds()[k];
    RTCScene cs = rtcNewScene(c.device);
    rtcSetSceneFlags(cs, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    rtcSetSceneBuildQuality(cs, RTC_BUILD_QUALITY_HIGH);
    c.cloud_scenes.push_back(cs);
    const Vec3 o0 = cl.origins[0];
    RTCGeometry g = disc_geometry(c, cl.leaves, [&](std::size_t j) { return Placed{discs[cl.first_disc + j], 0.0, 0.0}; }, o0);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(cs, g, 0);
    rtcReleaseGeometry(g);
    rtcCommitScene(cs);
    c.check("building a leaf cloud");
    const double big = std::numeric_limits<double>::infinity();
    Vec3 lo{big, big, big}, hi{-big, -big, -big};
    for (std::uint32_t j = 0; j < cl.leaves; ++j) {
      const Disc& d = discs[cl.first_disc + j];
      const Vec3 r{d.radius, d.radius, d.radius};
      lo = min(lo, Vec3(d.centre) - r - o0);
      hi = max(hi, Vec3(d.centre) + r - o0);
    }
    for (std::size_t m = 0; m < cl.origins.size(); ++m) {
      const Vec3 at = cl.origins[m];
      Bounds placed;
      placed.extend(lo + at);
      placed.extend(hi + at);
      const std::uint32_t first = cl.first_disc + std::uint32_t(m) * cl.leaves;
      place_instances(c, tile, cs, Mat3{}, at, placed, periodic, {first, 0, 0, false, 0, consecutive_patches(c, first, cl.leaves)},
                      cl.leaves);
    }
  }
}

// One Embree scene of a repeated group's prototype triangles, in the frame they are stored in, and the
// prototype's box there.
RTCScene group_scene(Caster& c, const Scene& s, const Scene::CopyGroup& g, Bounds& box) {
  const auto verts = s.vertices();
  RTCScene gs = rtcNewScene(c.device);
  rtcSetSceneFlags(gs, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(gs, RTC_BUILD_QUALITY_HIGH);
  c.cloud_scenes.push_back(gs);
  RTCGeometry geom = rtcNewGeometry(c.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                         g.vertices.size()));
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    const Vec3f& v = verts[g.vertices[i]];
    vb[3 * i] = v.x;
    vb[3 * i + 1] = v.y;
    vb[3 * i + 2] = v.z;
    box.extend(Vec3(v));
  }
  auto* ib = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), g.triangles));
  for (std::uint32_t t = 0; t < g.triangles; ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = s.triangles()[g.first_triangle + t].v[k];
      ib[3 * t + k] = unsigned(std::lower_bound(g.vertices.begin(), g.vertices.end(), v) - g.vertices.begin());
    }
  rtcCommitGeometry(geom);
  rtcAttachGeometryByID(gs, geom, 0);
  rtcReleaseGeometry(geom);
  rtcCommitScene(gs);
  c.check("building a repeated group");
  return gs;
}

// Each repeated group: its prototype's triangles once, instanced at every copy (the prototype's own place
// included) and, in a periodic scene, at the images of the copies that cross the tile walls.
void add_copy_instances(Caster& c, const Scene& s, bool periodic) {
  const Tile& tile = s.tile();
  for (const Scene::CopyGroup& g : s.copy_groups()) {
    Bounds box;
    RTCScene gs = group_scene(c, s, g, box);
    for (std::uint32_t m = g.first_copy; m < g.first_copy + g.copies; ++m) {
      const Scene::Placement& pl = s.copies()[m].placement;
      Bounds placed;  // the prototype's box, placed: a box around the copy
      for (int corner = 0; corner < 8; ++corner)
        placed.extend(pl.apply({corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y, corner & 4 ? box.hi.z : box.lo.z}));
      place_instances(c, tile, gs, pl.rotation, pl.shift, placed, periodic, {m, 0, 0, true, g.first_triangle}, g.triangles);
    }
  }
}

}  // namespace

std::unique_ptr<SegmentCaster> make_segment_caster(const Scene& s, bool periodic) {
  auto c = std::make_unique<Caster>();
  c->source = &s;
  c->device = rtcNewDevice(nullptr);
  if (!c->device) throw InternalError(fmt::format("Embree could not start (error {})", int(rtcGetDeviceError(nullptr))));
  rtcSetDeviceErrorFunction(c->device, device_error, nullptr);
  rtcSetDeviceMemoryMonitorFunction(c->device, count_bytes, c.get());
  c->scene = rtcNewScene(c->device);
  rtcSetSceneFlags(c->scene, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(c->scene, RTC_BUILD_QUALITY_MEDIUM);

  for (const Triangle& t : s.triangles()) c->triangle_patch.push_back(t.patch);
  for (const Disc& d : s.discs()) c->disc_patch.push_back(d.patch);

  const std::vector<std::uint8_t> in_group = grouped_triangles(s);
  add_triangles(*c, s, in_group);
  if (periodic) add_triangle_images(*c, s, in_group);
  add_copy_instances(*c, s, periodic);
  // Discs of clouds that are still exact copies go in once, as instances; all others one by one.
  const std::vector<std::uint8_t> cloud_ok = s.instanced_clouds();
  add_discs(*c, s, cloud_ok, periodic);
  add_clouds(*c, s, cloud_ok, periodic);

  rtcCommitScene(c->scene);
  c->check("building the acceleration structure");
  return c;
}

}  // namespace sylva::embree
