#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include <sylva/core/angles.hpp>
#include <sylva/core/sampling.hpp>

using namespace sylva;

namespace {
// Chi-square statistic of counts against expected counts.
double chi_square(const std::vector<double>& observed, const std::vector<double>& expected) {
  double c = 0;
  for (std::size_t i = 0; i < observed.size(); ++i) c += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
  return c;
}
// Upper 0.1% point of chi-square with k degrees of freedom (Wilson-Hilferty).
double chi2_critical(int k) {
  const double z = 3.090;  // p = 0.001
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1 - a + z * std::sqrt(a), 3);
}
}  // namespace

TEST(Sampling, CosineHemisphereChiSquare) {
  // Bins in (cos^2 theta, phi): under cos-weighting, cos^2 theta is uniform in [0,1] and phi uniform.
  const int nt = 10, np = 12, n = 600000;
  std::vector<double> obs(nt * np, 0.0), exp(nt * np, double(n) / (nt * np));
  Rng rng(1, 0);
  for (int i = 0; i < n; ++i) {
    const Vec3 d = sample_cosine_hemisphere(rng.uniform(), rng.uniform());
    ASSERT_NEAR(length(d), 1.0, 1e-12);
    ASSERT_GE(d.z, 0.0);
    const double c2 = d.z * d.z;
    double phi = std::atan2(d.y, d.x);
    if (phi < 0) phi += 2 * pi;
    const int it = std::min(nt - 1, int(c2 * nt)), ip = std::min(np - 1, int(phi / (2 * pi) * np));
    obs[it * np + ip] += 1;
  }
  EXPECT_LT(chi_square(obs, exp), chi2_critical(nt * np - 1));
}

TEST(Sampling, CosineHemisphereRejectsUniform) {
  // The test above can fail: uniform-hemisphere directions give a huge statistic in the same bins.
  const int nt = 10, np = 12, n = 600000;
  std::vector<double> obs(nt * np, 0.0), exp(nt * np, double(n) / (nt * np));
  Rng rng(1, 0);
  for (int i = 0; i < n; ++i) {
    const Vec3 d = sample_uniform_hemisphere(rng.uniform(), rng.uniform());
    double phi = std::atan2(d.y, d.x);
    if (phi < 0) phi += 2 * pi;
    obs[std::min(nt - 1, int(d.z * d.z * nt)) * np + std::min(np - 1, int(phi / (2 * pi) * np))] += 1;
  }
  EXPECT_GT(chi_square(obs, exp), 100 * chi2_critical(nt * np - 1));
}

TEST(Sampling, DiskChiSquare) {
  // Bins in (r^2, phi), uniform for a uniform disk.
  const int nr = 10, np = 16, n = 640000;
  std::vector<double> obs(nr * np, 0.0), exp(nr * np, double(n) / (nr * np));
  Rng rng(2, 0);
  for (int i = 0; i < n; ++i) {
    const Point2 p = sample_disk_concentric(rng.uniform(), rng.uniform());
    const double r2 = p.x * p.x + p.y * p.y;
    ASSERT_LE(r2, 1.0 + 1e-12);
    double phi = std::atan2(p.y, p.x);
    if (phi < 0) phi += 2 * pi;
    obs[std::min(nr - 1, int(r2 * nr)) * np + std::min(np - 1, int(phi / (2 * pi) * np))] += 1;
  }
  EXPECT_LT(chi_square(obs, exp), chi2_critical(nr * np - 1));
}

TEST(Sampling, SphereIsUniform) {
  const int nz = 10, np = 10, n = 500000;
  std::vector<double> obs(nz * np, 0.0), exp(nz * np, double(n) / (nz * np));
  Rng rng(3, 0);
  for (int i = 0; i < n; ++i) {
    const Vec3 d = sample_uniform_sphere(rng.uniform(), rng.uniform());
    double phi = std::atan2(d.y, d.x);
    if (phi < 0) phi += 2 * pi;
    obs[std::min(nz - 1, int((d.z + 1) / 2 * nz)) * np + std::min(np - 1, int(phi / (2 * pi) * np))] += 1;
  }
  EXPECT_LT(chi_square(obs, exp), chi2_critical(nz * np - 1));
}

TEST(Sampling, TriangleIsUniform) {
  // Mean of barycentric coordinates is 1/3 each.
  Rng rng(4, 0);
  double s0 = 0, s1 = 0;
  const int n = 300000;
  for (int i = 0; i < n; ++i) {
    auto [b0, b1] = sample_triangle(rng.uniform(), rng.uniform());
    ASSERT_GE(b0, 0);
    ASSERT_GE(b1, 0);
    ASSERT_LE(b0 + b1, 1 + 1e-12);
    s0 += b0;
    s1 += b1;
  }
  EXPECT_NEAR(s0 / n, 1.0 / 3, 4 * std::sqrt(1.0 / 18 / n));
  EXPECT_NEAR(s1 / n, 1.0 / 3, 4 * std::sqrt(1.0 / 18 / n));
}

TEST(Sampling, StratifiedGridIsExactWhenNHasANearlySquareFactorPair) {
  // A request is met exactly when n = nx * ny with nx <= ny <= 2 nx: two replicates of 32 rays cast 32 each.
  for (auto [n, nx, ny] : {std::tuple{32, 4, 8}, {64, 8, 8}, {2048, 32, 64}, {18, 3, 6}, {2, 1, 2}, {1, 1, 1}}) {
    EXPECT_EQ(stratified_grid(n), std::pair(nx, ny)) << n;
    EXPECT_EQ(stratified_count(n), n) << n;
  }
  // Otherwise the smallest nearly square grid that holds n: a prime, or 10 = 2 x 5.
  for (auto [n, nx, ny] : {std::tuple{10, 4, 3}, {7, 3, 3}, {3, 2, 2}, {37, 7, 6}}) {
    EXPECT_EQ(stratified_grid(n), std::pair(nx, ny)) << n;
    EXPECT_GE(stratified_count(n), n) << n;
  }
}

TEST(Sampling, StratifiedHasOnePointPerCell) {
  Rng rng(5, 0);
  auto [nx, ny] = stratified_grid(10);
  EXPECT_GE(nx * ny, 10);
  std::vector<Point2> pts(nx * ny);
  stratified_2d(rng, nx, ny, pts);
  std::vector<int> cell(nx * ny, 0);
  for (const Point2& p : pts) ++cell[int(p.y * ny) * nx + int(p.x * nx)];
  for (int c : cell) EXPECT_EQ(c, 1);
}

TEST(Sampling, StratifiedReducesVariance) {
  // Estimating the mean of f(x,y) = x*y: stratified variance is far below the plain Monte Carlo one.
  auto estimate = [](bool strat, std::uint64_t seed) {
    Rng rng(seed, 0);
    std::vector<Point2> pts(64);
    if (strat) stratified_2d(rng, 8, 8, pts);
    else for (auto& p : pts) p = {rng.uniform(), rng.uniform()};
    double s = 0;
    for (auto& p : pts) s += p.x * p.y;
    return s / 64;
  };
  double vs = 0, vm = 0;
  for (int k = 0; k < 400; ++k) {
    vs += std::pow(estimate(true, k) - 0.25, 2);
    vm += std::pow(estimate(false, k) - 0.25, 2);
  }
  EXPECT_LT(vs, vm / 10);
}
