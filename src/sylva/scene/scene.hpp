#pragma once
// The scene: patches, their geometry, their components, and the periodic tile they repeat in.
// Units: metres and m^2. Frame: x east, y north, z up, local: its origin is the tile's centre
// (scene/tile.hpp). Every coordinate a Scene takes or gives is local, but the tile's (world_tile) and
// the origin's; input readers and output writers convert with to_local and to_world.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <sylva/core/sampling.hpp>
#include <sylva/core/vec.hpp>
#include <sylva/scene/patch.hpp>
#include <sylva/scene/tile.hpp>

namespace sylva {

struct Bounds {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  bool empty() const { return lo.x > hi.x; }
  void extend(const Vec3& p) { lo = min(lo, p); hi = max(hi, p); }
  void extend(const Bounds& b) { if (!b.empty()) { extend(b.lo); extend(b.hi); } }
};

class Scene {
 public:
  // `tile` in the user's frame (metres; real-world coordinates are welcome).
  explicit Scene(Tile tile = Tile::centred(1, 1));

  // The tile in the local frame, centred on x = y = 0: what ray casters, sensors and solvers wrap in.
  const Tile& tile() const { return m_tile; }
  // The tile in the user's frame, as given.
  const Tile& world_tile() const { return m_world_tile; }
  // Where the local origin is in the user's frame (m): the tile's centre, at z = 0.
  const Vec3& origin() const { return m_origin; }
  Vec3 to_local(const Vec3& world) const { return world - m_origin; }
  Vec3 to_world(const Vec3& local) const { return local + m_origin; }
  // Sets the tile (user's frame) and with it the local origin. Geometry already in the scene keeps its
  // place in the user's frame (its local coordinates move, in single precision, if the centre moves).
  void set_tile(const Tile& tile);

  // Components are named surface classes ("leaf", "bark", "soil", or any user name). The optical
  // properties that go with them live in OpticalTable (scene/optics.hpp).
  ComponentId add_component(const std::string& name);  // returns the existing id if known
  std::optional<ComponentId> find_component(const std::string& name) const;
  const std::string& component_name(ComponentId id) const { return m_components.at(id); }
  std::span<const std::string> components() const { return m_components; }

  // Adding geometry. Every function throws InputError on non-finite coordinates or a zero area
  // (use polygon_area() first to skip degenerate input with a count).
  // A planar polygon, vertices in order (counter-clockwise seen from the front). Concave outlines are
  // allowed; a polygon whose vertices leave its plane by more than 1e-4 of its size becomes a mesh patch.
  PatchId add_polygon(std::span<const Vec3> loop, ComponentId component, OrganId organ = {});
  PatchId add_triangle(const Vec3& a, const Vec3& b, const Vec3& c, ComponentId component, OrganId organ = {});
  PatchId add_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, ComponentId component,
                   OrganId organ = {});
  // A disc of radius r (m) around centre, front side toward normal (normalised here).
  PatchId add_disc(const Vec3& centre, const Vec3& normal, double radius, ComponentId component,
                   OrganId organ = {});
  // One patch made of several triangles (indices into `vertices`), each counter-clockwise from the front.
  PatchId add_mesh(std::span<const Vec3> vertices, std::span<const std::array<std::uint32_t, 3>> triangles,
                   ComponentId component, OrganId organ = {});
  // Turns a patch over: its front becomes its back (triangles and outline rewound, a disc's normal
  // negated). Throws InputError for a disc of a leaf cloud, whose instances share one.
  void flip_patch(PatchId id);
  // Gives a patch another component (the component must exist).
  void set_component(PatchId id, ComponentId component);
  // Marks a patch's back as the inside of a closed solid (Patch::back_interior): its normal must point
  // out of the solid.
  void set_back_interior(PatchId id) { m_patches.at(id).back_interior = true; }
  // Maps every vertex of one patch by `f` (an affine or nearly affine map: planar patches must stay
  // planar) and recomputes its normal, area and centroid. Discs: the centre is mapped, the normal turned
  // by the map's local Jacobian, the radius kept.
  template <typename Fn>
  void map_patch(PatchId id, Fn&& f);
  // Moves one patch rigidly: x -> pivot + rotation (x - pivot), then scales it about the pivot by `scale`
  // (its area by scale^2). The patch keeps its id, component and organ. Used to impose a leaf angle
  // distribution or a leaf area on generated plants.
  void transform_patch(PatchId id, const Mat3& rotation, const Vec3& pivot, double scale = 1.0);
  // Appends every patch of another scene (components matched by name), at its place in the user's frame:
  // exactly when both scenes share the tile's centre, else moved in single precision between the local
  // frames. The tile stays this scene's.
  void append(const Scene& other);
  // Splits a polygon patch into triangular elements of at most `max_area` m^2: each of its triangles into
  // n x n similar triangles, n = ceil(sqrt(area / max_area)). The patch keeps the first element under its
  // id; the others are appended as new polygon patches of its component, organ and normal, in order.
  // Returns how many were appended (0 when the patch is small enough or not a polygon).
  std::size_t split_patch(PatchId id, double max_area);

  std::size_t patch_count() const { return m_patches.size(); }
  const Patch& patch(PatchId id) const { return m_patches[id]; }
  std::span<const Patch> patches() const { return m_patches; }
  std::span<const Vec3f> vertices() const { return m_vertices; }
  std::span<const Triangle> triangles() const { return m_triangles; }
  std::span<const Vec3f> triangle_normals() const { return m_triangle_normals; }
  std::span<const Disc> discs() const { return m_discs; }

  // Disc leaves repeated at several places, as a RAMI leaf cloud instanced at its crowns: leaf j of
  // instance k is the disc first_disc + k * leaves + j, a patch of its own (its own radiosity), centred at
  // origins[k] + local centre j. Ray casting keeps one copy of the cloud's geometry and instances it.
  struct DiscCloud {
    std::uint32_t first_disc = 0, leaves = 0;
    std::vector<Vec3> origins;  // m
  };
  // `leaves` in the cloud's own frame (centres relative to the origin, m); returns the cloud's index.
  // Throws InputError for a degenerate leaf (zero radius or normal, non-finite values), naming it.
  std::size_t add_disc_cloud(std::span<const Disc> leaves, std::span<const Vec3> origins, ComponentId component);
  std::span<const DiscCloud> disc_clouds() const { return m_clouds; }
  // Per cloud, 1 if its instances are still exact copies of its first one (nothing moved or scaled their
  // leaves since), so that one copy of its geometry can stand for all of them in a ray caster.
  std::vector<std::uint8_t> instanced_clouds() const;
  std::span<const std::uint32_t> outlines() const { return m_outlines; }

  // A rigid placement in the local frame: x -> rotation * x + shift (m; rotation orthonormal, det +1).
  // `plant`, when set, is the organ plant index the placed patches take.
  struct Placement {
    Mat3 rotation;
    Vec3 shift;
    std::uint32_t plant = no_index;
    Vec3 apply(const Vec3& x) const { return rotation * x + shift; }
  };
  // A group of patches repeated at several places, as a grown tree planted many times. Its prototype is
  // the patches [first, first + count), whose triangles [first_triangle, first_triangle + triangles) and
  // vertices the scene stores; each copy is `count` patches of their own (own area, normal, centroid and
  // radiosity) whose geometry is the prototype's moved rigidly. Ray casting holds the prototype once and
  // instances it. The prototype is the group's copy 0 (identity placement).
  struct CopyGroup {
    PatchId first = 0;
    std::uint32_t count = 0;
    std::uint32_t first_triangle = 0, triangles = 0;
    std::uint32_t first_copy = 0, copies = 0;  // in copies(), the prototype's included
    std::vector<std::uint32_t> vertices;       // the prototype's vertex indices, sorted
  };
  struct Copy {
    Placement placement;
    PatchId first = 0;          // the copy's first patch (count consecutive patches)
    std::uint32_t group = 0;
    bool identity = false;      // the prototype itself
  };
  // Repeats the patches [first, first + count) at each placement (taken relative to where they stand),
  // appending count patches per placement, in the order of the prototype's; returns the group's index.
  // The prototype's patches must be polygons or meshes with triangles of their own, in no other group.
  // From then on no patch of the group may be moved, turned over or split (InputError). Throws InputError
  // for a rotation that is not one or a non-finite shift, naming the placement; LimitError past 32-bit ids.
  std::size_t add_copies(PatchId first, std::uint32_t count, std::span<const Placement> placements);
  std::span<const CopyGroup> copy_groups() const { return m_groups; }
  std::span<const Copy> copies() const { return m_copies; }
  // The copy a patch belongs to, or nullptr for a patch whose geometry is its own.
  const Copy* copy_of(PatchId id) const {
    const std::uint32_t c = m_patches[id].copy;
    return c ? &m_copies[c - 1] : nullptr;
  }
  // Triangle k (0 <= k < patch(id).count) of a polygon or mesh patch, placed: its corners in the local
  // frame (m), counter-clockwise from the front. The way to read a patch's geometry that holds for copies.
  std::array<Vec3, 3> triangle_corners(PatchId id, std::uint32_t k) const;
  // The outline of a polygon patch, placed (m, local frame).
  std::vector<Vec3> outline(PatchId id) const;

  // Total one-sided area of a component, m^2.
  double area(ComponentId component) const;
  // One-sided area of a component per unit tile area (the LAI of a leaf component).
  double area_index(ComponentId component) const { return area(component) / m_tile.area(); }
  Bounds bounds() const;

  // A point on the patch for (u1, u2) uniform in [0,1)^2: uniform in area, so stratified (u1, u2)
  // give stratified points.
  SurfacePoint sample_point(PatchId id, double u1, double u2) const;
  // The same mapping for many (u1, u2) on one patch, out[i] for uv[i]; the patch's triangle areas are
  // summed once, so this is the cheap way to put many samples on one multi-triangle patch.
  void sample_points(PatchId id, std::span<const Point2> uv, std::span<SurfacePoint> out) const;

  // Area of a polygon loop (m^2), 0 for a degenerate one; Newell's method.
  static double polygon_area(std::span<const Vec3> loop);

 private:
  std::uint32_t add_vertex(const Vec3& p);
  std::vector<std::uint32_t> patch_vertices(const Patch& p) const;
  void refresh_patch(Patch& p);
  void add_triangle_primitive(std::uint32_t a, std::uint32_t b, std::uint32_t c, PatchId patch);
  PatchId finish_triangle_patch(Patch p);
  void set_element(Patch& e, const std::array<Vec3, 3>& corners, std::uint32_t slot, PatchId owner);

  // Moves the geometry from index `first` of each array by d (m): a change of local frame.
  void move_geometry(const Vec3& d, std::size_t first_vertex, std::size_t first_disc, std::size_t first_patch);
  // Throws InputError if the patch belongs to a repeated group: `what` is the change refused.
  void check_own_geometry(PatchId id, const char* what) const;
  // A copy's patch record from its prototype's.
  void place_copy_patch(PatchId id);

  Tile m_tile, m_world_tile;
  Vec3 m_origin;
  std::vector<std::string> m_components;
  std::vector<Patch> m_patches;
  std::vector<Vec3f> m_vertices;
  std::vector<Triangle> m_triangles;
  std::vector<Vec3f> m_triangle_normals;
  std::vector<float> m_triangle_areas;
  std::vector<Disc> m_discs;
  std::vector<DiscCloud> m_clouds;
  std::vector<std::uint32_t> m_outlines;
  std::vector<CopyGroup> m_groups;
  std::vector<Copy> m_copies;
};

template <typename Fn>
void Scene::map_patch(PatchId id, Fn&& f) {
  check_own_geometry(id, "moved");
  Patch& p = m_patches.at(id);
  if (p.shape == PatchShape::disc) {
    Disc& d = m_discs[p.first];
    const Vec3 c(d.centre), n(d.normal);
    const Frame fr = Frame::from_normal(n);
    const Vec3 fc = f(c);
    // The mapped disc plane: spanned by the images of two tangents.
    const Vec3 t1 = f(c + fr.s * double(d.radius)) - fc, t2 = f(c + fr.t * double(d.radius)) - fc;
    Vec3 m = cross(t1, t2);
    m = length(m) > 0 ? normalize(m) : n;
    d.centre = Vec3f(fc);
    d.normal = Vec3f(m);
    p.normal = m;
    p.centroid = Vec3(d.centre);
    return;
  }
  for (auto v : patch_vertices(p)) m_vertices[v] = Vec3f(f(Vec3(m_vertices[v])));
  refresh_patch(p);
}

// Splits a simple polygon (possibly concave) into triangles by ear clipping in its best-fit plane.
// Returns index triples into the loop, counter-clockwise about `normal`.
std::vector<std::array<std::uint32_t, 3>> triangulate_polygon(std::span<const Vec3> loop, const Vec3& normal);

}  // namespace sylva
