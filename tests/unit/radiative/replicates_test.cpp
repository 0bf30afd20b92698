// Replicates of a solution: their mean, and the solution's noise in the BRF's error bars, against values
// written by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <sylva/core/error.hpp>
#include <sylva/radiative/replicates.hpp>

#include "support/fixtures.hpp"

using namespace sylva;
using sylva::test::error_of;

namespace {

RadiativeSolution solution(double b, double sunlit, double reflected, std::uint64_t rays) {
  RadiativeSolution s;
  s.patch_count = 1;
  for (std::vector<double>* v : {&s.irradiance, &s.direct_irradiance, &s.exitance, &s.first_exitance}) v->assign(2, b);
  s.sunlit = {float(sunlit)};
  s.energy.incident = {1.0};
  s.energy.reflected = {reflected};
  s.energy.absorbed = {{1.0 - reflected}};
  RadiosityReport r;
  r.rays_per_side = 36;
  r.form_factor_rays = rays;
  r.iterations = int(rays);
  r.converged = true;
  r.residual = {1e-7};
  s.radiosity = r;
  return s;
}

BrfView view(double brf, double se, double multiple, std::vector<double> replicates) {
  BrfView v;
  BrfBand b;
  b.brf = brf;
  b.standard_error = se;
  b.multiple_and_sky = multiple;
  b.replicate_multiple = std::move(replicates);
  v.bands = {b};
  return v;
}

}  // namespace

TEST(Replicates, TheMeanSolutionAveragesEveryFieldAndSumsTheWork) {
  SolutionAverage mean;
  mean.add(solution(0.2, 0.5, 0.3, 100));
  mean.add(solution(0.4, 1.0, 0.5, 120));
  EXPECT_EQ(mean.count(), 2u);
  const RadiativeSolution m = mean.take_mean();
  EXPECT_EQ(mean.count(), 0u);  // taken out, not copied
  for (const std::vector<double>* v : {&m.irradiance, &m.direct_irradiance, &m.exitance, &m.first_exitance})
    for (double x : *v) EXPECT_NEAR(x, 0.3, 1e-15);
  EXPECT_NEAR(m.sunlit[0], 0.75, 1e-7);
  EXPECT_NEAR(m.energy.reflected[0], 0.4, 1e-15);
  EXPECT_NEAR(m.energy.absorbed[0][0], 0.6, 1e-15);
  EXPECT_NEAR(m.energy.incident[0], 1.0, 1e-15);  // the budget of the mean closes as each does
  ASSERT_TRUE(m.radiosity.has_value());
  EXPECT_EQ(m.radiosity->form_factor_rays, 220u);  // the rays of both
  EXPECT_EQ(m.radiosity->rays_per_side, 72);
  EXPECT_EQ(m.radiosity->iterations, 120);  // the longer of the two
  EXPECT_NE(error_of([] { SolutionAverage().take_mean(); }).find("no replicates to average"), std::string::npos);
}

TEST(Replicates, DirectTermsAddedLaterMakeTheSameMean) {
  // Solutions added without their direct sun's terms, which come after, one per solution in order.
  SolutionAverage mean;
  for (double b : {0.2, 0.4}) {
    RadiativeSolution s = solution(b, 0.5, 0.3, 100);
    s.direct_irradiance.clear();
    s.first_exitance.clear();
    mean.add(std::move(s));
  }
  for (double b : {0.1, 0.5}) mean.add_direct_terms(solution(b, 0.5, 0.3, 100));
  EXPECT_NE(error_of([&] { mean.add_direct_terms(solution(0.1, 0.5, 0.3, 100)); }).find("direct terms of 3 solutions for 2 added"),
            std::string::npos);
  const RadiativeSolution m = mean.take_mean();
  for (double x : m.exitance) EXPECT_NEAR(x, 0.3, 1e-15);
  for (const std::vector<double>* v : {&m.direct_irradiance, &m.first_exitance})
    for (double x : *v) EXPECT_NEAR(x, 0.3, 1e-15);
  // Terms for only some of the solutions are an error, not a mean of fewer.
  SolutionAverage partial;
  partial.add(solution(0.2, 0.5, 0.3, 100));
  partial.add(solution(0.4, 0.5, 0.3, 100));
  partial.add_direct_terms(solution(0.1, 0.5, 0.3, 100));
  EXPECT_NE(error_of([&] { partial.take_mean(); }).find("direct terms of 1 solutions of 2"), std::string::npos);
}

TEST(Replicates, TheSolutionsNoiseIsPooledOverViewsAndAddedToTheSensors) {
  // Two views, two replicates each. Their multiple scattering differs by 0.02 and 0.04 along the same rays:
  // variances of the mean 0.01^2 and 0.02^2; pooled over sum M^2 = 0.1^2 + 0.2^2, phi = 0.01.
  std::vector<BrfView> brf = {view(0.5, 0.003, 0.1, {0.09, 0.11}), view(0.6, 0.004, 0.2, {0.18, 0.22})};
  add_solution_noise(brf);
  const double phi = (0.01 * 0.01 + 0.02 * 0.02) / (0.1 * 0.1 + 0.2 * 0.2);
  EXPECT_NEAR(brf[0].bands[0].standard_error, std::sqrt(0.003 * 0.003 + phi * 0.1 * 0.1), 1e-12);
  EXPECT_NEAR(brf[1].bands[0].standard_error, std::sqrt(0.004 * 0.004 + phi * 0.2 * 0.2), 1e-12);
  EXPECT_EQ(brf[0].bands[0].brf, 0.5);  // the BRF is the mean solution's, untouched
  // Replicates that agree add nothing; views without replicates are left as they are.
  std::vector<BrfView> same = {view(0.5, 0.003, 0.1, {0.1, 0.1})};
  add_solution_noise(same);
  EXPECT_EQ(same[0].bands[0].standard_error, 0.003);
  std::vector<BrfView> none = {view(0.5, 0.003, 0.1, {})};
  add_solution_noise(none);
  EXPECT_EQ(none[0].bands[0].standard_error, 0.003);
}
