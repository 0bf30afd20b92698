#pragma once
// Sampling routines. Inputs u are uniform in [0,1); outputs are in a local frame with the
// hemisphere around +z (use Frame::to_world to place them around a normal).

#include <cmath>
#include <cstdint>
#include <span>
#include <utility>

#include <sylva/core/angles.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/vec.hpp>

namespace sylva {

struct Point2 {
  double x = 0, y = 0;
};

// Unit disk, area-preserving concentric map (Shirley & Chiu 1997). Density 1/pi.
inline Point2 sample_disk_concentric(double u1, double u2) {
  const double a = 2.0 * u1 - 1.0, b = 2.0 * u2 - 1.0;
  if (a == 0.0 && b == 0.0) return {0.0, 0.0};
  double r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = (pi / 4.0) * (b / a);
  } else {
    r = b;
    phi = (pi / 2.0) - (pi / 4.0) * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

// Cosine-weighted hemisphere around +z (Malley's method). Density cos(theta)/pi per steradian.
inline Vec3 sample_cosine_hemisphere(double u1, double u2) {
  const Point2 d = sample_disk_concentric(u1, u2);
  const double z = std::sqrt(std::max(0.0, 1.0 - d.x * d.x - d.y * d.y));
  return {d.x, d.y, z};
}
inline double cosine_hemisphere_pdf(double cos_theta) { return cos_theta > 0.0 ? cos_theta * inv_pi : 0.0; }

// Uniform hemisphere around +z. Density 1/(2 pi).
inline Vec3 sample_uniform_hemisphere(double u1, double u2) {
  const double z = u1;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = 2.0 * pi * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Uniform unit sphere. Density 1/(4 pi).
inline Vec3 sample_uniform_sphere(double u1, double u2) {
  const double z = 1.0 - 2.0 * u1;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = 2.0 * pi * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Barycentric coordinates (b0, b1) of a uniform point in a triangle; b2 = 1 - b0 - b1
// (the square-root parametrisation, Osada et al. 2002).
inline std::pair<double, double> sample_triangle(double u1, double u2) {
  const double su = std::sqrt(u1);
  return {1.0 - su, u2 * su};
}

// Jittered (stratified) samples on [0,1)^2: an nx x ny grid with one uniform point per cell,
// written row by row into out (size nx*ny).
inline void stratified_2d(Rng& rng, int nx, int ny, std::span<Point2> out) {
  const double dx = 1.0 / nx, dy = 1.0 / ny;
  std::size_t k = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) out[k++] = {(i + rng.uniform()) * dx, (j + rng.uniform()) * dy};
}

// The grid for n stratified samples: exactly n cells (nx <= ny <= 2 nx, nx the largest such divisor of n)
// when n has such a factor pair, as 32 = 4 x 8 does; otherwise the smallest nearly square grid with
// nx * ny >= n (10 gives 4 x 3). The cells have equal areas either way, and so do their images under the
// area-preserving maps above.
inline std::pair<int, int> stratified_grid(int n) {
  if (n <= 1) return {1, 1};
  const int root = int(std::floor(std::sqrt(double(n)) + 1e-9));
  for (int nx = root; nx >= 1 && 2 * nx * nx >= n; --nx)
    if (n % nx == 0) return {nx, n / nx};
  const int nx = int(std::ceil(std::sqrt(double(n)) - 1e-9));
  return {nx, (n + nx - 1) / nx};
}

// The number of samples a request for n gives: n, or n rounded up to the full grid of stratified_grid(n).
inline int stratified_count(int n) {
  const auto [nx, ny] = stratified_grid(n);
  return nx * ny;
}

}  // namespace sylva
