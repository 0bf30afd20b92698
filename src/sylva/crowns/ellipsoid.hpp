#pragma once
// The envelope of a simplified crown: an ellipsoid of revolution about the vertical, tessellated into
// planar facets whose vertices lie on the ellipsoid (an inscribed convex polyhedron). The facets are what
// the scene holds; the polyhedron is also what chord lengths and the crown volume are measured on, so the
// foliage that the gap probability exp(-G FAVD s) implies matches the crown's leaf area exactly
// (integrated over any projection, G FAVD s gives G times the leaf area), whatever the resolution.
// Metres; frame x east, y north, z up.

#include <array>
#include <vector>

#include <sylva/core/vec.hpp>

namespace sylva {

struct EllipsoidShape {
  Vec3 centre;                // m
  double horizontal = 1.0;    // semi-axis in x and y, m (> 0)
  double vertical = 1.0;      // semi-axis in z, m (> 0)
  int rings = 8;              // latitude bands from the top to the bottom, >= 2
  int segments = 16;          // facets around each band, >= 3
};

// One facet of the tessellation: 3 (polar caps) or 4 (bands) vertices, counter-clockwise seen from
// outside, so that the facet's normal points out of the crown.
struct EllipsoidFacet {
  std::array<Vec3, 4> v;
  int count = 4;
};

class Ellipsoid {
 public:
  // Throws InputError for non-positive semi-axes or a resolution below (2 rings, 3 segments).
  explicit Ellipsoid(const EllipsoidShape& shape);

  const EllipsoidShape& shape() const { return m_shape; }
  const std::vector<EllipsoidFacet>& facets() const { return m_facets; }
  std::size_t facet_count() const { return m_facets.size(); }

  // Of the polyhedron: surface area (m^2) and volume (m^3).
  double area() const { return m_area; }
  double volume() const { return m_volume; }
  // Of the smooth ellipsoid, for comparison: 4/3 pi a^2 c, and the spheroid's closed-form area.
  double analytic_volume() const;
  double analytic_area() const;

  // Whether point p (m) lies inside the polyhedron, within `tolerance` metres of its surface.
  bool contains(const Vec3& p, double tolerance = 1e-9) const;
  // Distance (m) from a point p inside or on the polyhedron along the unit direction d to where the
  // line leaves it: the chord length through the crown from p. 0 when d points out at p.
  double exit_distance(const Vec3& p, const Vec3& d) const;
  // The chord of the whole line through p along d, entry to exit (m); 0 if the line misses the crown.
  // Works for any p, inside or outside.
  double chord(const Vec3& p, const Vec3& d) const;
  // Where the line p + t d enters and leaves the polyhedron (t_in < t_out, m); false if it misses.
  bool crossing(const Vec3& p, const Vec3& d, double& t_in, double& t_out) const;

 private:
  EllipsoidShape m_shape;
  std::vector<EllipsoidFacet> m_facets;
  std::vector<Vec3> m_plane_n;     // outward unit normals of the facet planes
  std::vector<double> m_plane_d;   // n . x = d on the plane
  double m_area = 0, m_volume = 0;
};

}  // namespace sylva
