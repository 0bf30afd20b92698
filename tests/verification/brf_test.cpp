// The BRF sensor against exact and analytic results.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <sylva/core/angles.hpp>
#include <sylva/radiosity/solver.hpp>
#include <sylva/sensors/brf.hpp>
#include <sylva/scene/ground.hpp>
#include <sylva/scene/random_canopy.hpp>

#include "support/paper.hpp"
#include "support/turbid.hpp"

using namespace sylva;

namespace {
Illumination sun(double zenith, double diffuse = 0) { return test::light(zenith, diffuse); }
}  // namespace

TEST(Brf, FlatLambertianSoilGivesItsReflectanceAtEveryView) {
  Scene s(Tile::centred(2, 2));
  add_ground(s, s.add_component("soil"), 0.25);
  OpticalTable t(BandSet({{"red", 671, {}}, {"nir", 867, {}}}));
  t.add(ComponentOptics::ground("soil", {0.188, 0.5624}));
  const RadiativeScene ground(std::move(s), t, sun(45));
  for (double diffuse : {0.0, 0.3}) {
    RadiositySolver solver(RadiosityOptions{});
    const RadiativeScene world = ground.with_sources(t, sun(45, diffuse));
    const RadiativeSolution r = solver.solve(world);
    BrfSensorOptions o;
    o.rays_per_view = 1024;
    const auto views = plane_sweep(180, -65, 65, 5);
    ASSERT_EQ(views.size(), 27u);
    for (const BrfView& v : compute_brf(world, r, views, o)) {
      EXPECT_NEAR(v.bands[0].brf, 0.188, 1e-9) << v.view.vza_deg;
      EXPECT_NEAR(v.bands[1].brf, 0.5624, 1e-9) << v.view.vza_deg;
      EXPECT_NEAR(v.bands[1].standard_error, 0.0, 1e-9);
      EXPECT_NEAR(v.bands[1].single_ground, 0.5624 * (1 - diffuse), 1e-9);
      EXPECT_DOUBLE_EQ(v.fractions.sunlit_soil, 1.0);
    }
  }
}

TEST(Brf, SingleScatteringMatchesTheTurbidMediumFormula) {
  // Small disc leaves, spherical LAD (G = 1/2), LAI 3 in a 2 m layer over black soil. Single scattering
  // of a layer of leaf area index L (Ross 1981, the area scattering phase function of bi-Lambertian
  // leaves; derivation in docs/physics.md):
  //   BRF1 = Q / (G mu_v + G mu_s) * (1 - exp(-L G (1/mu_s + 1/mu_v))).
  // Views away from the hotspot, where the turbid-medium formula holds for leaves this small.
  OpticalTable t(BandSet({{"nir", 867, {}}}));
  t.add(ComponentOptics::ground("soil", {0.0}));
  t.add(ComponentOptics::two_sided("leaf", {0.5143}, {0.4324}));
  const Illumination l = sun(40);
  const RadiativeScene world(test::random_discs(4, 0.025, 3.0, 0.5, 2.5, 0.5), t, l);
  const Scene& s = world.geometry();
  const double lai = s.area_index(*s.find_component("leaf"));
  RadiosityOptions ro;
  ro.form_factors.rays_per_side = 4;  // only single scattering is compared
  ro.sun_samples = 1;
  RadiositySolver solver(ro);
  const RadiativeSolution r = solver.solve(world);
  BrfSensorOptions o;
  o.rays_per_view = 1 << 17;
  const std::vector<ViewDirection> views = {{-65, 0}, {-30, 0}, {0, 180}, {15, 180}, {65, 90}, {40, 270}};
  const Vec3 sd = l.sun_direction();
  for (const BrfView& v : compute_brf(world, r, views, o)) {
    const Vec3 vd = v.view.direction();
    const double expected = test::turbid_single_scattering(lai, sd, vd, 0.5143, 0.4324);
    EXPECT_NEAR(v.bands[0].single_canopy, expected, 0.03 * expected)
        << "vza " << v.view.vza_deg << " vaa " << v.view.vaa_deg << ", stderr " << v.bands[0].standard_error;
    EXPECT_EQ(v.bands[0].single_ground, 0.0);
    std::printf("single scattering vza %+5.1f vaa %5.1f: sylva %.4f +- %.4f, turbid %.4f (%+.2f%%)\n", v.view.vza_deg,
                v.view.vaa_deg, v.bands[0].single_canopy, v.bands[0].standard_error, expected,
                100 * (v.bands[0].single_canopy / expected - 1));
  }
}

TEST(Brf, HotspotIsTheBrightestViewAndFractionsSumToOne) {
  OpticalTable t(BandSet({{"red", 671, {}}, {"nir", 867, {}}}));
  t.add(ComponentOptics::ground("soil", {0.188, 0.5624}));
  t.add(ComponentOptics::two_sided("leaf", {0.0702, 0.5143}, {0.033, 0.4324}));
  const RadiativeScene world(test::random_discs(3, 0.04, 1.5, 0.5, 2.0, 0.25), t, sun(45));
  RadiositySolver solver(RadiosityOptions{});
  const RadiativeSolution r = solver.solve(world);
  BrfSensorOptions o;
  o.rays_per_view = 1 << 15;
  const auto out = compute_brf(world, r, plane_sweep(180, -65, 65, 5), o);
  for (std::size_t b = 0; b < 2; ++b) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i].bands[b].brf > out[best].bands[b].brf) best = i;
    EXPECT_EQ(out[best].view.vza_deg, 45.0) << "band " << b;
  }
  for (const BrfView& v : out) {
    const ViewFractions& f = v.fractions;
    EXPECT_NEAR(f.sunlit_leaf + f.shaded_leaf + f.sunlit_soil + f.shaded_soil + f.other, 1.0, 1e-12);
    EXPECT_NEAR(v.bands[1].brf, v.bands[1].single_canopy + v.bands[1].single_ground + v.bands[1].multiple_and_sky,
                1e-12);
  }
  // At the hotspot no shadow is seen.
  EXPECT_LT(out[22].fractions.shaded_soil, 0.005);
}
