// What the photon tracer writes into a RadiativeSolution: every per-side field, the budget and its
// standard errors, the BRF estimates; on a flat soil, where most of them are exact, and on a small canopy
// for the random streams.

#include <gtest/gtest.h>

#include <cmath>

#include <sylva/core/error.hpp>
#include <sylva/photon/tracer.hpp>
#include <sylva/scene/ground.hpp>

#include "support/paper.hpp"

using namespace sylva;
using namespace sylva::test;

namespace {
constexpr double rho = 0.3;

RadiativeScene flat_soil() {
  Scene s(Tile::centred(2, 2));
  add_ground(s, s.add_component("soil"), 0.5);
  OpticalTable t(BandSet({{"nir", 867, {}}}));
  t.add(ComponentOptics::ground("soil", {rho}));
  return RadiativeScene(std::move(s), std::move(t), light(30, 0));
}

PhotonOptions photons(std::uint64_t n, int per_batch, std::uint64_t stream = 0) {
  PhotonOptions o;
  o.photons = n;
  o.photons_per_batch = per_batch;
  o.stream = stream;
  return o;
}

// Photon weights are summed in fixed point, 2^-28 of a photon: relative round-off far below this.
constexpr double fixed_point = 1e-6;
}  // namespace

TEST(PhotonSolution, AFlatSoilFillsEveryFieldOfTheSolution) {
  const RadiativeScene world = flat_soil();
  const Scene& s = world.geometry();
  const PhotonOptions o = photons(1 << 14, 1024);
  const std::vector<ViewDirection> views = {{0, 180}, {-50, 0}};
  const RadiativeSolution r = PhotonTracer(o).solve(world, views);
  EXPECT_EQ(r.solver, "photon");
  ASSERT_TRUE(r.photon);
  EXPECT_FALSE(r.radiosity);
  EXPECT_EQ(r.photon->photons, o.traced());
  EXPECT_EQ(r.photon->batches, 16u);
  const std::size_t n = 2 * s.patch_count();
  ASSERT_EQ(r.patch_count, s.patch_count());
  ASSERT_EQ(r.irradiance.size(), n);
  ASSERT_EQ(r.direct_irradiance.size(), n);
  ASSERT_EQ(r.exitance.size(), n);
  ASSERT_EQ(r.first_exitance.size(), n);
  ASSERT_EQ(r.sunlit.size(), s.patch_count());

  // Every photon enters from the sun and lands on the soil's front: the direct flux on the soil is the
  // flux through the top, E_h A_tile, whichever facet each photon lands on; nothing reaches a back.
  double direct_flux = 0;
  for (std::size_t p = 0; p < s.patch_count(); ++p) {
    const PatchId id(p);
    direct_flux += r.direct_irradiance[r.at(id, Side::front, 0)] * s.patch(id).area;
    EXPECT_EQ(r.H(id, Side::back, 0), 0.0);
    // Nothing is scattered back down: all the irradiance is the sun's, and the exitance is rho H, all of
    // it single scattering.
    EXPECT_EQ(r.H(id, Side::front, 0), r.direct_irradiance[r.at(id, Side::front, 0)]);
    EXPECT_NEAR(r.B(id, Side::front, 0), rho * r.H(id, Side::front, 0), 1e-12);
    EXPECT_EQ(r.exitance[r.at(id, Side::front, 0)], r.first_exitance[r.at(id, Side::front, 0)]);
    EXPECT_NEAR(r.sunlit[p], 1.0, 0.2) << p;  // per facet: its share of 16384 photons, ~6% noise
  }
  EXPECT_NEAR(direct_flux, s.tile().area(), fixed_point * s.tile().area());

  // Absorption is counted by expected value: exactly 1 - rho. The albedo comes from the roulette: rho
  // within its standard error, which is not zero.
  const EnergyBudget& e = r.energy;
  ASSERT_TRUE(e.has_stderr());
  EXPECT_NEAR(e.absorbed_fraction(0, 0), 1 - rho, fixed_point);
  EXPECT_GT(e.albedo_stderr[0], 0.0);
  EXPECT_NEAR(e.albedo(0), rho, 4 * e.albedo_stderr[0]);

  // The local estimate of each first collision is its weight times rho: the BRF is rho at every view,
  // all of it single scattering by the ground.
  ASSERT_EQ(r.brf_estimates.size(), views.size());
  for (const BrfView& v : r.brf_estimates) {
    EXPECT_NEAR(v.bands[0].brf, rho, fixed_point) << v.view.vza_deg;
    EXPECT_NEAR(v.bands[0].single_ground, rho, fixed_point) << v.view.vza_deg;
    EXPECT_EQ(v.bands[0].single_canopy, 0.0);
    EXPECT_NEAR(v.bands[0].multiple_and_sky, 0.0, fixed_point);
  }
}

TEST(PhotonSolution, TheSameStreamRepeatsItselfAndAnotherIsAnIndependentReplicate) {
  const RadiativeScene world(canopy(1.0, 1.0), paper_optics(), light(40, 0.2));
  const std::vector<ViewDirection> views = {{0, 180}};
  const RadiativeSolution a = trace_photons(world, views, photons(1 << 13, 512));
  const RadiativeSolution b = trace_photons(world, views, photons(1 << 13, 512));
  const RadiativeSolution c = trace_photons(world, views, photons(1 << 13, 512, 1));
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(a.energy.albedo(k), b.energy.albedo(k)) << k;
    EXPECT_EQ(a.brf_estimates[0].bands[k].brf, b.brf_estimates[0].bands[k].brf) << k;
    EXPECT_NE(a.energy.albedo(k), c.energy.albedo(k)) << k;
    const double se = std::hypot(a.energy.albedo_stderr[k], c.energy.albedo_stderr[k]);
    EXPECT_NEAR(a.energy.albedo(k), c.energy.albedo(k), 4 * se) << k;
  }
  EXPECT_EQ(a.irradiance, b.irradiance);
}

TEST(PhotonSolution, AnEmptySceneIsRefused) {
  const RadiativeScene empty(Scene(Tile::centred(1, 1)), paper_optics(), light(30));
  EXPECT_EQ(error_of([&] { trace_photons(empty, {}, photons(1000, 100)); }), "the scene has no patches");
}
