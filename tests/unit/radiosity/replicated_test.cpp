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
  EXPECT_EQ(solver.replicates()[1].exitance, b.exitance);
  // B1 is made again at the end from each replicate's sunlit fractions: the same doubles as its solve's.
  EXPECT_EQ(solver.replicates()[0].first_exitance, a.first_exitance);
  EXPECT_EQ(solver.replicates()[1].first_exitance, b.first_exitance);
  EXPECT_TRUE(solver.replicates()[0].irradiance.empty());  // held by the mean only
  EXPECT_NE(a.exitance, b.exitance);                        // independent ones
  // Every per-side field of the mean is the replicates' mean, as the same doubles.
  const auto mean_of = [](const std::vector<double>& u, const std::vector<double>& v) {
    std::vector<double> m(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) m[i] = (u[i] + 1.0 * v[i]) * 0.5;
    return m;
  };
  EXPECT_EQ(mean.exitance, mean_of(a.exitance, b.exitance));
  EXPECT_EQ(mean.irradiance, mean_of(a.irradiance, b.irradiance));
  EXPECT_EQ(mean.direct_irradiance, mean_of(a.direct_irradiance, b.direct_irradiance));
  EXPECT_EQ(mean.first_exitance, mean_of(a.first_exitance, b.first_exitance));
  EXPECT_EQ(mean.radiosity->form_factor_rays, a.radiosity->form_factor_rays + b.radiosity->form_factor_rays);
  // Other bands or sun over the same geometry: the replicates' form factors are kept, the result is each
  // replicate's for the new sources.
  const RadiativeScene low_sun = world.with_sources(paper_optics(), light(70));
  const RadiativeSolution again = solver.solve(low_sun);
  const RadiativeSolution a70 = RadiositySolver(two_replicates()[0]).solve(low_sun);
  EXPECT_EQ(solver.replicates()[0].exitance, a70.exitance);
  EXPECT_NE(again.exitance, mean.exitance);
}

TEST(ReplicatedRadiosity, FormFactorsReleasedAfterEachSolveChangeNothingButWhatIsHeld) {
  // A run solves once, so each replicate drops its hit lists when its iteration is done (the next replicate
  // does not hold them beside its own); solving again builds them again, from the same streams.
  const RadiativeScene world(canopy(1.0, 1.0), paper_optics(), light(40));
  std::vector<RadiosityOptions> released = two_replicates();
  for (RadiosityOptions& o : released) o.keep_form_factors = false;
  const RadiativeSolution kept = ReplicatedRadiositySolver(two_replicates()).solve(world);
  ReplicatedRadiositySolver solver(released);
  const RadiativeSolution once = solver.solve(world);
  EXPECT_EQ(once.exitance, kept.exitance);
  EXPECT_EQ(once.irradiance, kept.irradiance);
  EXPECT_EQ(once.first_exitance, kept.first_exitance);
  EXPECT_EQ(once.energy.absorbed, kept.energy.absorbed);
  RadiositySolver single(released[0]);
  const RadiativeSolution first = single.solve(world);
  EXPECT_EQ(single.form_factors(), nullptr);
  const RadiativeSolution second = single.solve(world);
  EXPECT_EQ(second.exitance, first.exitance);
  EXPECT_EQ(second.radiosity->form_factor_rays, first.radiosity->form_factor_rays);
}

TEST(ReplicatedRadiosity, FewerThanTwoReplicatesAreRefused) {
  EXPECT_EQ(error_of([] { ReplicatedRadiositySolver({RadiosityOptions{}}); }), "radiosity replicates 1 is fewer than 2");
}
