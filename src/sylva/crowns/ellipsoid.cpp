#include <sylva/crowns/ellipsoid.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>

namespace sylva {

Ellipsoid::Ellipsoid(const EllipsoidShape& s) : m_shape(s) {
  if (!(s.horizontal > 0) || !std::isfinite(s.horizontal))
    throw InputError(fmt::format("crown horizontal semi-axis {} m is not positive", s.horizontal));
  if (!(s.vertical > 0) || !std::isfinite(s.vertical))
    throw InputError(fmt::format("crown vertical semi-axis {} m is not positive", s.vertical));
  if (s.rings < 2 || s.rings > 1000) throw InputError(fmt::format("crown facet rings {} is outside [2, 1000]", s.rings));
  if (s.segments < 3 || s.segments > 1000)
    throw InputError(fmt::format("crown facet segments {} is outside [3, 1000]", s.segments));
  if (!is_finite(s.centre)) throw InputError("crown centre is not finite");

  // Rings at equal steps of the polar angle of the parametrisation x = a sin t cos p, z = c cos t.
  const auto point = [&](int ring, int seg) {
    const double t = pi * ring / s.rings, p = 2 * pi * (seg % s.segments) / s.segments;
    return s.centre + Vec3{s.horizontal * std::sin(t) * std::cos(p), s.horizontal * std::sin(t) * std::sin(p),
                           s.vertical * std::cos(t)};
  };
  for (int r = 0; r < s.rings; ++r)
    for (int k = 0; k < s.segments; ++k) {
      EllipsoidFacet f;
      // Seen from outside, going round counter-clockwise: azimuth p increases counter-clockwise about +z.
      if (r == 0) {
        f.v = {point(0, 0), point(1, k), point(1, k + 1), Vec3{}};
        f.count = 3;
      } else if (r == s.rings - 1) {
        f.v = {point(r, k), point(r + 1, 0), point(r, k + 1), Vec3{}};
        f.count = 3;
      } else {
        f.v = {point(r, k), point(r + 1, k), point(r + 1, k + 1), point(r, k + 1)};
      }
      m_facets.push_back(f);
    }
  for (const EllipsoidFacet& f : m_facets) {
    Vec3 n{0, 0, 0};  // Newell's method: twice the area times the unit normal
    for (int i = 0; i < f.count; ++i) n += cross(f.v[i], f.v[(i + 1) % f.count]);
    const double a2 = length(n);
    m_area += 0.5 * a2;
    Vec3 c{0, 0, 0};
    for (int i = 0; i < f.count; ++i) c += f.v[i];
    c = c / double(f.count);
    const Vec3 u = n / a2;
    m_plane_n.push_back(u);
    m_plane_d.push_back(dot(u, c));
    // Volume of the cone from the centre over the facet.
    m_volume += 0.5 * a2 * (dot(u, c) - dot(u, s.centre)) / 3.0;
  }
}

double Ellipsoid::analytic_volume() const { return 4.0 / 3.0 * pi * m_shape.horizontal * m_shape.horizontal * m_shape.vertical; }

double Ellipsoid::analytic_area() const {
  const double a = m_shape.horizontal, c = m_shape.vertical;
  if (std::abs(a - c) < 1e-12 * a) return 4 * pi * a * a;
  if (c < a) {  // oblate
    const double e = std::sqrt(1 - c * c / (a * a));
    return 2 * pi * a * a * (1 + (1 - e * e) / e * std::atanh(e));
  }
  const double e = std::sqrt(1 - a * a / (c * c));  // prolate
  return 2 * pi * a * a * (1 + c / (a * e) * std::asin(e));
}

bool Ellipsoid::contains(const Vec3& p, double tolerance) const {
  for (std::size_t k = 0; k < m_plane_n.size(); ++k)
    if (dot(m_plane_n[k], p) > m_plane_d[k] + tolerance) return false;
  return true;
}

double Ellipsoid::exit_distance(const Vec3& p, const Vec3& d) const {
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < m_plane_n.size(); ++k) {
    const double nd = dot(m_plane_n[k], d);
    if (nd > 0) t = std::min(t, (m_plane_d[k] - dot(m_plane_n[k], p)) / nd);
  }
  return std::isfinite(t) ? std::max(0.0, t) : 0.0;
}

bool Ellipsoid::crossing(const Vec3& p, const Vec3& d, double& t_in, double& t_out) const {
  // Clip the line against every half-space (the slab method for a convex polyhedron).
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < m_plane_n.size(); ++k) {
    const double nd = dot(m_plane_n[k], d), gap = m_plane_d[k] - dot(m_plane_n[k], p);
    if (nd > 0) t1 = std::min(t1, gap / nd);
    else if (nd < 0) t0 = std::max(t0, gap / nd);
    else if (gap < 0) return false;
  }
  if (!(t1 > t0)) return false;
  t_in = t0;
  t_out = t1;
  return true;
}

double Ellipsoid::chord(const Vec3& p, const Vec3& d) const {
  double t0 = 0, t1 = 0;
  return crossing(p, d, t0, t1) ? t1 - t0 : 0.0;
}

}  // namespace sylva
