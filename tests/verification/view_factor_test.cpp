// View factors from the hit lists against the analytic values of the radiative-transfer catalogues
// (J. R. Howell, "A Catalog of Radiation Heat Transfer Configuration Factors": parallel coaxial
// rectangles, case C-11; perpendicular rectangles with a common edge, case C-14).
// Tolerances: 3 standard errors of a binomial estimate from K rays (stratification only lowers it).

#include <gtest/gtest.h>

#include <cmath>

#include <sylva/core/angles.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/radiosity/form_factors.hpp>

using namespace sylva;

namespace {

// Parallel, directly opposed rectangles a x b at distance c.
double parallel_rectangles(double a, double b, double c) {
  const double x = a / c, y = b / c;
  const double x1 = std::sqrt(1 + x * x), y1 = std::sqrt(1 + y * y);
  return 2 / (pi * x * y) *
         (std::log(std::sqrt((1 + x * x) * (1 + y * y) / (1 + x * x + y * y))) + x * y1 * std::atan(x / y1) +
          y * x1 * std::atan(y / x1) - x * std::atan(x) - y * std::atan(y));
}

// From rectangle 1 (w along the shared edge's normal, l the edge) to rectangle 2 (h x l) at 90 degrees.
double perpendicular_rectangles(double w, double h, double l) {
  const double W = w / l, H = h / l, W2 = W * W, H2 = H * H, S = W2 + H2;
  const double log_term = std::log((1 + W2) * (1 + H2) / (1 + S)) +
                          W2 * std::log(W2 * (1 + S) / ((1 + W2) * S)) + H2 * std::log(H2 * (1 + S) / ((1 + H2) * S));
  return (W * std::atan(1 / W) + H * std::atan(1 / H) - std::sqrt(S) * std::atan(1 / std::sqrt(S)) + 0.25 * log_term) /
         (pi * W);
}

struct Pair {
  Scene scene{Tile::centred(100, 100)};
  PatchId a = 0, b = 0;
};

// The form factors are cast through the radiative scene's caster, which is periodic: the 100 m tile
// keeps the neighbouring tiles' images of the 1 m rectangles out of reach of all but the most grazing
// rays (a share of the rays far below the tolerances). The optics and the sun do not enter the factors.
FormFactors factors(const Scene& s, int k, std::uint64_t seed = 3) {
  OpticalTable optics(BandSet({{"grey", 550, {}}}));
  optics.add(ComponentOptics::two_sided("x", {0.5}, {0.0}));
  const RadiativeScene world(s, std::move(optics), Illumination{});
  std::vector<std::uint8_t> emits(2 * s.patch_count(), 1);
  return FormFactors::build(world, {.rays_per_side = k, .seed = seed}, emits);
}

double sigma(double f, int k) { return std::sqrt(f * (1 - f) / k); }

}  // namespace

TEST(ViewFactor, CoaxialParallelUnitSquaresAtDistanceOne) {
  Pair p;
  const auto c = p.scene.add_component("x");
  p.a = p.scene.add_quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, c);  // front up
  p.b = p.scene.add_quad({0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}, c);  // front down
  const double exact = parallel_rectangles(1, 1, 1);
  EXPECT_NEAR(exact, 0.19982, 1e-5);
  const int k = 65025;  // 255^2, the most rays a side may cast
  const FormFactors ff = factors(p.scene, k);
  const double f = ff.factor(side_index(p.a, Side::front), side_index(p.b, Side::front));
  EXPECT_NEAR(f, exact, 3 * sigma(exact, k));
  // The backs face away from each other: in open space their rays all leave the scene.
  EXPECT_EQ(ff.factor(side_index(p.a, Side::back), side_index(p.b, Side::back)), 0.0);
  EXPECT_EQ(ff.lost_hits(side_index(p.a, Side::back)), ff.rays(side_index(p.a, Side::back)));  // downward
  EXPECT_DOUBLE_EQ(ff.sky_fraction(side_index(p.b, Side::back)), 1.0);                          // upward
}

TEST(ViewFactor, PerpendicularRectanglesSharingAnEdgeAndReciprocity) {
  // Rectangle 1: 2 x 1 on the ground (x in [0,2], y in [0,1]); rectangle 2: 1 x 1 standing on the edge
  // x = 0 (the y axis), facing +x. Common edge length l = 1.
  Pair p;
  const auto c = p.scene.add_component("x");
  p.a = p.scene.add_quad({0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, c);
  p.b = p.scene.add_quad({0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, c);
  ASSERT_GT(p.scene.patch(p.b).normal.x, 0.99);
  const double f12 = perpendicular_rectangles(2, 1, 1), f21 = perpendicular_rectangles(1, 2, 1);
  EXPECT_NEAR(perpendicular_rectangles(1, 1, 1), 0.20004, 1e-5);
  EXPECT_NEAR(2 * f12, 1 * f21, 1e-12);  // the analytic values obey reciprocity
  const int k = 65025;
  const FormFactors ff = factors(p.scene, k);
  const double e12 = ff.factor(side_index(p.a, Side::front), side_index(p.b, Side::front));
  const double e21 = ff.factor(side_index(p.b, Side::front), side_index(p.a, Side::front));
  EXPECT_NEAR(e12, f12, 3 * sigma(f12, k));
  EXPECT_NEAR(e21, f21, 3 * sigma(f21, k));
  // A1 F12 = A2 F21 within the combined error of the two estimates.
  EXPECT_NEAR(2 * e12, 1 * e21, 3 * std::hypot(2 * sigma(f12, k), sigma(f21, k)));
}

TEST(ViewFactor, ResultsDoNotDependOnThreadCount) {
  Pair p;
  const auto c = p.scene.add_component("x");
  p.a = p.scene.add_quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, c);
  p.b = p.scene.add_quad({0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}, c);
  set_thread_count(1);
  const FormFactors one = factors(p.scene, 4096);
  set_thread_count(0);
  const FormFactors all = factors(p.scene, 4096);
  EXPECT_EQ(one.factor(0, 2), all.factor(0, 2));
  EXPECT_EQ(one.sky_hits(0), all.sky_hits(0));
}

TEST(ViewFactor, SourcesFarAwayInTheCodedListsAreFoundExactly) {
  // 90,000 ground facets facing up and, last in the spatial order (it is the highest), a 20 m square facing
  // down over the middle: every ray a facet sends to the square is in the square's list, and every ray the
  // square sends down is in a facet's, tens of thousands of slots away (the lists' escaped steps).
  Scene s(Tile::centred(300, 300));
  const auto c = s.add_component("x");
  for (int j = 0; j < 300; ++j)
    for (int i = 0; i < 300; ++i) {
      const double x = -150 + i, y = -150 + j;
      s.add_quad({x, y, 0}, {x + 1, y, 0}, {x + 1, y + 1, 0}, {x, y + 1, 0}, c);
    }
  const PatchId square = s.add_quad({-10, -10, 0.5}, {-10, 10, 0.5}, {10, 10, 0.5}, {10, -10, 0.5}, c);
  ASSERT_LT(s.patch(square).normal.z, -0.99);
  const FormFactors ff = factors(s, 16);
  const std::uint32_t down = side_index(square, Side::front);
  ASSERT_EQ(ff.slot_of(down), 2 * (s.patch_count() - 1));
  std::uint64_t reached_square = 0, from_square = 0;
  for (PatchId g = 0; g < square; ++g) {
    const std::uint32_t up = side_index(g, Side::front);
    // What a facet's rays reach is the square, or the sky.
    const std::uint32_t hits = ff.rays(up) - ff.sky_hits(up) - ff.lost_hits(up);
    ASSERT_EQ(std::lround(ff.factor(up, down) * ff.rays(up)), long(hits)) << g;
    reached_square += hits;
    for (std::uint32_t from : ff.incoming(up)) ASSERT_EQ(from, down) << g;
    from_square += ff.incoming(up).size();
  }
  EXPECT_EQ(ff.incoming(down).size(), reached_square);
  EXPECT_EQ(from_square, ff.rays(down) - ff.sky_hits(down) - ff.lost_hits(down));
  EXPECT_GT(reached_square, 6'000u);  // the 400 facets under the square send it nearly all their rays
  EXPECT_GT(from_square, 15u);
}
