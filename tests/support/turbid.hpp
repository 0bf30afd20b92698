#pragma once
// Single scattering of a turbid layer of bi-Lambertian leaves with a spherical leaf angle distribution
// (G = 1/2), the analytic reference of the BRF tests (Ross 1981; derivation in docs/physics.md).

#include <cmath>

#include <sylva/core/angles.hpp>
#include <sylva/core/vec.hpp>

namespace sylva::test {

// Q = integral over leaf normals n (uniform on the sphere) of |n.s||n.v| chi(n) dn / (4 pi), chi = rho when
// s and v are on the same side of the leaf, tau otherwise; by midpoint quadrature in (cos theta, phi) on an
// nt x np grid.
inline double q_spherical(const Vec3& s, const Vec3& v, double rho, double tau, int nt = 800, int np = 1600) {
  double q = 0;
  for (int i = 0; i < nt; ++i) {
    const double z = -1 + (i + 0.5) * 2.0 / nt, r = std::sqrt(1 - z * z);
    for (int j = 0; j < np; ++j) {
      const double phi = (j + 0.5) * 2 * pi / np;
      const Vec3 n{r * std::cos(phi), r * std::sin(phi), z};
      const double a = dot(n, s), b = dot(n, v);
      q += std::abs(a * b) * (a * b > 0 ? rho : tau);
    }
  }
  return q / (double(nt) * np);
}

// BRF1 = Q / (G mu_v + G mu_s) * (1 - exp(-L G (1/mu_s + 1/mu_v))) of a layer of leaf area index `lai`
// over a black ground, for the sun and view directions s and v (unit vectors pointing up).
inline double turbid_single_scattering(double lai, const Vec3& s, const Vec3& v, double rho, double tau) {
  const double g = 0.5, q = q_spherical(s, v, rho, tau);
  return q / (g * v.z + g * s.z) * (1 - std::exp(-lai * g * (1 / s.z + 1 / v.z)));
}

}  // namespace sylva::test
