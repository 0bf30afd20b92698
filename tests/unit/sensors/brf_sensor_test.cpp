// The BRF sensor over a solution written by hand: its parts, its fractions, its batches and its options.

#include <gtest/gtest.h>

#include <sylva/core/error.hpp>
#include <sylva/sensors/brf.hpp>

#include "sensor_fixture.hpp"

using namespace sylva;
using namespace sylva::test;

TEST(BrfSensor, AFlatSoilShowsItsSingleAndMultiplePartsAtEveryView) {
  const RadiativeScene world = flat_soil();
  const RadiativeSolution sol = uniform_solution(world, 0.4, 0.15);
  BrfSensorOptions o;
  o.rays_per_view = 512;
  o.batches = 8;
  o.gather_rays = 0;  // the multiple scattering is the seen side's mean, B - B1, as the solution has it
  const std::vector<ViewDirection> views = {{-60, 0}, {0, 180}, {30, 180}, {75, 45}};
  const std::vector<BrfView> brf = compute_brf(world, sol, views, o);
  ASSERT_EQ(brf.size(), views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    const BrfBand& b = brf[v].bands.at(0);
    EXPECT_EQ(brf[v].view.vza_deg, views[v].vza_deg);
    EXPECT_NEAR(b.single_ground, soil_rho, 1e-12) << v;
    EXPECT_EQ(b.single_canopy, 0.0) << v;
    EXPECT_NEAR(b.multiple_and_sky, 0.25, 1e-12) << v;
    EXPECT_NEAR(b.brf, b.single_ground + b.single_canopy + b.multiple_and_sky, 1e-12) << v;
    // Every ray sees the same radiance: the batches agree to round-off.
    EXPECT_LT(b.standard_error, 1e-12) << v;
    EXPECT_DOUBLE_EQ(brf[v].fractions.sunlit_soil, 1.0) << v;
    EXPECT_EQ(brf[v].fractions.other, 0.0) << v;
  }
  // With a final gather the multiple scattering is gathered at the seen point instead: over a flat soil
  // under a black sky nothing arrives there but the sun, whatever the solution says.
  o.gather_rays = 4;
  for (const BrfView& v : compute_brf(world, sol, views, o)) {
    EXPECT_NEAR(v.bands[0].single_ground, soil_rho, 1e-12);
    EXPECT_EQ(v.bands[0].multiple_and_sky, 0.0);
  }
}

TEST(BrfSensor, ThePerspectiveSensorSeesTheSameFlatSoil) {
  const RadiativeScene world = flat_soil();
  BrfSensorOptions o;
  o.projection = Projection::perspective;
  o.rays_per_view = 256;
  o.fov_deg = 20;
  o.distance_m = 50;
  o.gather_rays = 0;
  for (const BrfView& v : compute_brf(world, uniform_solution(world, 0.4, 0.15), std::vector<ViewDirection>{{45, 90}}, o))
    EXPECT_NEAR(v.bands[0].brf, soil_rho + 0.25, 1e-12);
}

TEST(BrfSensor, BadOptionsNameTheirValue) {
  const auto bad = [](auto edit) {
    BrfSensorOptions o;
    edit(o);
    return error_of([&] { o.validate(); });
  };
  EXPECT_EQ(bad([](BrfSensorOptions& o) { o.rays_per_view = 0; }), "sensor.rays = 0 is outside [1, 67108864]");
  EXPECT_EQ(bad([](BrfSensorOptions& o) { o.batches = 1; }), "sensor.batches = 1 is outside [2, 1024]");
  EXPECT_EQ(bad([](BrfSensorOptions& o) {
              o.rays_per_view = 8;
              o.batches = 16;
            }),
            "sensor.batches = 16 is more than sensor.rays = 8");
  EXPECT_EQ(bad([](BrfSensorOptions& o) {
              o.projection = Projection::perspective;
              o.fov_deg = 95;
            }),
            "sensor.fov = 95 is outside [0.001, 89]");
  EXPECT_EQ(bad([](BrfSensorOptions& o) {
              o.projection = Projection::perspective;
              o.distance_m = -1;
            }),
            "sensor.distance = -1 is outside [0.001, 10000000]");
  EXPECT_EQ(bad([](BrfSensorOptions&) {}), "no error");
  // compute_brf checks them before it casts anything.
  const RadiativeScene world = flat_soil();
  BrfSensorOptions o;
  o.rays_per_view = -5;
  EXPECT_EQ(error_of([&] { compute_brf(world, uniform_solution(world, 0.3, 0.3), std::vector<ViewDirection>{{0, 0}}, o); }),
            "sensor.rays = -5 is outside [1, 67108864]");
}
