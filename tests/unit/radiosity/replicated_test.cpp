// Radiosity in replicates: the mean of independent solvers, each keeping its geometry-only work.

#include <gtest/gtest.h>

#include <sylva/radiative/replicates.hpp>
#include <sylva/radiosity/replicates.hpp>

#include "support/fixtures.hpp"
#include "support/paper.hpp"

using namespace sylva;
using namespace sylva::test;

namespace {

std::vector<RadiosityOptions> two_replicates() {
  std::vector<RadiosityOptions> o(2);
  for (std::size_t r = 0; r < o.size(); ++r) {
    o[r].form_factors.rays_per_side = 16;
    o[r].sun_samples = 16;
    o[r].form_factors.seed = replicate_seed(5, int(r));
  }
  return o;
}

}  // namespace

TEST(ReplicatedRadiosity, IsTheMeanOfItsReplicatesAndKeepsThem) {
  const RadiativeScene world(canopy(1.0, 1.0), paper_optics(), light(40));
  ReplicatedRadiositySolver solver(two_replicates());
  EXPECT_TRUE(solver.replicates().empty());
  const RadiativeSolution mean = solver.solve(world);
  ASSERT_EQ(solver.replicates().size(), 2u);
  const RadiativeSolution a = RadiositySolver(two_replicates()[0]).solve(world);
  const RadiativeSolution b = RadiositySolver(two_replicates()[1]).solve(world);
  EXPECT_EQ(solver.replicates()[0].exitance, a.exitance);  // the same streams, bit for bit
  EXPECT_NE(a.exitance, b.exitance);                        // independent ones
  for (std::size_t i = 0; i < mean.exitance.size(); ++i) EXPECT_NEAR(mean.exitance[i], 0.5 * (a.exitance[i] + b.exitance[i]), 1e-15);
  EXPECT_EQ(mean.radiosity->form_factor_rays, a.radiosity->form_factor_rays + b.radiosity->form_factor_rays);
  // Other bands or sun over the same geometry: the replicates' form factors are kept, the result is each
  // replicate's for the new sources.
  const RadiativeScene low_sun = world.with_sources(paper_optics(), light(70));
  const RadiativeSolution again = solver.solve(low_sun);
  const RadiativeSolution a70 = RadiositySolver(two_replicates()[0]).solve(low_sun);
  EXPECT_EQ(solver.replicates()[0].exitance, a70.exitance);
  EXPECT_NE(again.exitance, mean.exitance);
}

TEST(ReplicatedRadiosity, FewerThanTwoReplicatesAreRefused) {
  EXPECT_EQ(error_of([] { ReplicatedRadiositySolver({RadiosityOptions{}}); }), "radiosity replicates 1 is fewer than 2");
}
