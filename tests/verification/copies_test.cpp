// Repeated groups of patches through the whole chain: a plant and four copies of it (turned, tilted, two
// across the tile's walls) solve by radiosity and give the BRF of the same patches stored one by one.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <sylva/radiosity/solver.hpp>
#include <sylva/sensors/brf.hpp>

#include "support/copies.hpp"
#include "support/paper.hpp"

using namespace sylva;

TEST(Copies, RadiosityAndBrfEqualThePatchesStoredOneByOne) {
  test::Pair p = test::make_copied_pair(1500);
  OpticalTable t(BandSet({{"red", 671, {}}, {"nir", 867, {}}}));
  t.add(ComponentOptics::ground("soil", {0.188, 0.5624}));
  t.add(ComponentOptics::two_sided("leaf", {0.0702, 0.5143}, {0.033, 0.4324}));
  t.add(ComponentOptics::opaque("bark", {0.2215, 0.5434}));
  const Illumination sun = test::light(35, 0.2);
  const RadiativeScene copied(std::move(p.copied), t, sun), flat(std::move(p.flat), t, sun);
  RadiositySolver solver(RadiosityOptions{});
  const RadiativeSolution a = solver.solve(copied), b = solver.solve(flat);
  const Scene& s = copied.geometry();
  // Patch by patch: the copies' radiosity is that of the patches stored on their own. The rays are the
  // same draws; only single-precision rounding of the placed geometry differs.
  double diff = 0, total = 0;
  for (PatchId id = 0; id < s.patch_count(); ++id)
    for (Side side : {Side::front, Side::back}) {
      diff += std::abs(a.B(id, side, 1) - b.B(id, side, 1)) * s.patch(id).area;
      total += a.B(id, side, 1) * s.patch(id).area;
    }
  std::printf("NIR exitance: copies against one by one differ by %.2e of the total\n", diff / total);
  EXPECT_LT(diff, 1e-3 * total);
  for (std::size_t band = 0; band < 2; ++band) {
    EXPECT_NEAR(a.energy.albedo(band), b.energy.albedo(band), 1e-4) << band;
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_NEAR(a.energy.absorbed_fraction(c, band), b.energy.absorbed_fraction(c, band), 1e-4) << c << " " << band;
    EXPECT_NEAR(a.energy.closure(band), 0.0, 1e-10 * a.energy.incident[band]);
  }
  BrfSensorOptions o;
  o.rays_per_view = 4096;
  const auto views = plane_sweep(180, -60, 60, 20);
  const auto ba = compute_brf(copied, a, views, o), bb = compute_brf(flat, b, views, o);
  ASSERT_EQ(ba.size(), bb.size());
  for (std::size_t v = 0; v < ba.size(); ++v)
    for (std::size_t band = 0; band < 2; ++band) {
      const double se = std::hypot(ba[v].bands[band].standard_error, bb[v].bands[band].standard_error);
      EXPECT_NEAR(ba[v].bands[band].brf, bb[v].bands[band].brf, std::max(1e-4, se)) << ba[v].view.vza_deg << " " << band;
    }
}
