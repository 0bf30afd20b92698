// The dense-matrix solver against the hit-list solver on the same hit lists: the same discrete system, so the
// same solution to float round-off; its energy budget; its memory guard.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <sylva/core/error.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/radiosity/dense.hpp>
#include <sylva/radiosity/solver.hpp>

#include "support/fixtures.hpp"

using namespace sylva;

namespace {


// 300 disc leaves (LAI 2.4) over 16 soil facets, Table 1 optics of the aspen study, sun and sky: 316 patches.
const char* const scene_text =
    R"(bands: [{name: blue, nm: 446}, {name: green, nm: 557}, {name: red, nm: 671}, {name: nir, nm: 867}]
materials:
  soil: {reflectance: [0.0506, 0.1455, 0.1880, 0.5624]}
  leaf: {reflectance: [0.0537, 0.1220, 0.0702, 0.5143], transmittance: [0.095, 0.081, 0.033, 0.4324]}
scene:
  tile: [1.4, 1.4]
  random_leaves: {count: 300, shape: disc, size: 0.07, layer: [0.3, 1.5], seed: 5}
  ground: {facet: 0.35}
sun: {zenith: 35, azimuth: 150}
sky: {diffuse_fraction: 0.2}
)";

// Float entries carry a relative rounding of 2^-24 = 6e-8, and the scattering series sums them over about
// 1 / (1 - albedo) < 3 orders' worth: a relative difference near 2e-7 at most; 1e-6 leaves a margin.
constexpr double float_tolerance = 1e-6;

void expect_same(const RadiativeSolution& a, const RadiativeSolution& b, double rel) {
  ASSERT_EQ(a.irradiance.size(), b.irradiance.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.irradiance.size(); ++i) {
    worst = std::max(worst, std::abs(a.irradiance[i] - b.irradiance[i]) / std::max(a.irradiance[i], 1e-9));
    ASSERT_NEAR(a.irradiance[i], b.irradiance[i], rel * a.irradiance[i] + 1e-15) << "H at side-band " << i;
    ASSERT_NEAR(a.exitance[i], b.exitance[i], rel * a.exitance[i] + 1e-15) << "B at side-band " << i;
  }
  ::testing::Test::RecordProperty("worst_relative_difference_H", std::to_string(worst));
  std::printf("worst relative difference of H: %.3g\n", worst);
  for (std::size_t k = 0; k < a.bands.size(); ++k) {
    EXPECT_NEAR(a.energy.albedo(k), b.energy.albedo(k), rel * a.energy.albedo(k)) << k;
    for (std::size_t c = 0; c < a.energy.absorbed.size(); ++c)
      EXPECT_NEAR(a.energy.absorbed[c][k], b.energy.absorbed[c][k], rel * a.energy.absorbed[c][k]) << c << " " << k;
  }
}

void expect_closes(const RadiativeSolution& r, double rel) {
  ASSERT_TRUE(r.radiosity && r.radiosity->converged);
  for (std::size_t k = 0; k < r.bands.size(); ++k) {
    EXPECT_NEAR(r.energy.closure(k), 0.0, rel * r.energy.incident[k]) << k;
    EXPECT_LT(r.energy.unconverged[k], 1e-5 * r.energy.incident[k]) << k;
  }
}

struct Fixture {
  Experiment x = parse_experiment(std::string(scene_text), "dense.yaml");
  const Scene& scene = x.world.geometry();
};

}  // namespace

TEST(DenseRadiosity, JacobiGivesTheHitListSolutionPerSideAndBand) {
  Fixture f;
  ASSERT_GT(f.scene.patch_count(), 300u);
  RadiosityOptions o = f.x.radiosity;
  o.accelerate = false;  // the plain series, order by order, as the dense Jacobi sums it
  RadiositySolver lists(o);
  DenseRadiositySolver dense(o, DenseIteration::jacobi);
  const RadiativeSolution a = lists.solve(f.x.world);
  const RadiativeSolution b = dense.solve(f.x.world);
  // The same orders of scattering, stopped by the same rule.
  EXPECT_EQ(a.radiosity->iterations, b.radiosity->iterations);
  expect_same(a, b, float_tolerance);
  for (std::size_t i = 0; i < a.direct_irradiance.size(); ++i) {
    ASSERT_EQ(a.direct_irradiance[i], b.direct_irradiance[i]);
    ASSERT_NEAR(a.first_exitance[i], b.first_exitance[i], 1e-15);
  }
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(a.energy.incident[k], b.energy.incident[k], 1e-12 * a.energy.incident[k]);
  expect_closes(a, 1e-12);
  // The float entries break the hit lists' exact conservation by their rounding only.
  expect_closes(b, float_tolerance);
  EXPECT_EQ(b.radiosity->form_factor_bytes, 4 * f.scene.patch_count() * f.scene.patch_count() * sizeof(float));
}

TEST(DenseRadiosity, GaussSeidelConvergesToTheSameSolutionInFewerSweeps) {
  Fixture f;
  RadiosityOptions o = f.x.radiosity;
  o.tolerance = 1e-11;  // both close to the fixed point, so that the iterations' different truncations vanish
  o.accelerate = false;  // fewer sweeps than the plain series (the Chebyshev steps take fewer still)
  RadiositySolver lists(o);
  DenseRadiositySolver dense(o, DenseIteration::gauss_seidel);
  const RadiativeSolution a = lists.solve(f.x.world);
  const RadiativeSolution b = dense.solve(f.x.world);
  EXPECT_LT(b.radiosity->iterations, a.radiosity->iterations);
  expect_same(a, b, float_tolerance);
  expect_closes(b, float_tolerance);
}

TEST(DenseRadiosity, MatrixHoldsTheHitListViewFactorsAndConservesRays) {
  Fixture f;
  RadiosityOptions kept = f.x.radiosity;
  kept.keep_form_factors = true;  // an experiment's run releases them after its one solve
  RadiositySolver lists(kept);
  DenseRadiositySolver dense(f.x.radiosity);
  lists.solve(f.x.world);
  dense.solve(f.x.world);
  const FormFactors& ff = *lists.form_factors();
  const std::size_t sides = dense.side_count();
  ASSERT_EQ(sides, ff.side_count());
  auto area = [&](std::size_t s) { return f.scene.patch(PatchId(s / 2)).area; };
  std::size_t nonzero = 0;
  for (std::size_t i = 0; i < sides; ++i) {
    // Column i, weighted back to fluxes, is where side i's rays went: every ray that did not reach the sky or
    // leave through the bottom reached a side.
    double column = 0;
    for (std::size_t j = 0; j < sides; ++j) {
      const double g = dense.entry(std::uint32_t(j), std::uint32_t(i));
      if (g == 0) continue;
      ++nonzero;
      const double f_ij = ff.factor(std::uint32_t(i), std::uint32_t(j));
      ASSERT_NEAR(g * area(j) / area(i), f_ij, 1e-7 * f_ij) << i << " -> " << j;
      column += g * area(j) / area(i);
    }
    const std::uint32_t k = ff.rays(std::uint32_t(i));
    const double to_sides = k ? 1.0 - double(ff.sky_hits(std::uint32_t(i)) + ff.lost_hits(std::uint32_t(i))) / k : 0.0;
    ASSERT_NEAR(column, to_sides, 1e-6) << i;
  }
  EXPECT_GT(nonzero, sides);
}

TEST(DenseRadiosity, TooLargeAMatrixIsALimitErrorWithItsEstimate) {
  const std::uint64_t saved = memory_cap();
  struct Restore {
    std::uint64_t cap;
    ~Restore() { set_memory_cap(cap); }
  } restore{saved};
  EXPECT_EQ(dense_matrix_bytes(1000), 16'000'000u);

  // Ten million patches: a 2e7 x 2e7 matrix, 1.6e15 bytes, more than any machine this runs on has.
  try {
    check_dense_memory(10'000'000, 64);
    FAIL() << "no LimitError";
  } catch (const LimitError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("dense view-factor matrix of 10000000 patches (20000000 x 20000000 sides, float) needs about"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("PB"), std::string::npos) << m;
  }

  // With a cap of 1 MB the 316-patch scene (1.5 MB of matrix, 1.8 MB with its hit lists) is refused by
  // solve(), before any ray is cast.
  Fixture f;
  set_memory_cap(1 << 20);
  try {
    DenseRadiositySolver dense(f.x.radiosity);
    dense.solve(f.x.world);
    FAIL() << "no LimitError";
  } catch (const LimitError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(fmt::format("dense view-factor matrix of {} patches", f.scene.patch_count())), std::string::npos)
        << m;
    EXPECT_NE(m.find("more than the cap of 1.0 MB (--max-memory)"), std::string::npos) << m;
  }
  set_memory_cap(64 << 20);
  EXPECT_NO_THROW(DenseRadiositySolver(f.x.radiosity).solve(f.x.world));
}
