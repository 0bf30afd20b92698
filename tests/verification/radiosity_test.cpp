// Physics checks of the radiosity solver: cases with exact answers, energy conservation, convergence.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <sylva/core/angles.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/radiosity/solver.hpp>
#include <sylva/scene/ground.hpp>
#include <sylva/scene/random_canopy.hpp>

#include "support/paper.hpp"

using namespace sylva;
using namespace sylva::test;

namespace {

RadiativeSolution solve(const RadiativeScene& world, int rays = 64, std::uint64_t seed = 1) {
  RadiosityOptions o;
  o.form_factors.rays_per_side = rays;
  o.form_factors.seed = seed;
  RadiositySolver solver(o);
  RadiativeSolution r = solver.solve(world);
  // The tests read the solver's report: its absence is a failure, not undefined behaviour.
  if (!r.radiosity) throw std::logic_error("radiosity solution without its report");
  return r;
}

}  // namespace

TEST(Radiosity, FlatLambertianSoilReflectsRhoExactly) {
  Scene ground(Tile::centred(2, 2));
  add_ground(ground, ground.add_component("soil"), 0.25);
  OpticalTable t = paper_optics();
  const RadiativeScene world(std::move(ground), t, light(45, 0.3));
  const Scene& s = world.geometry();
  const RadiativeSolution r = solve(world);
  for (std::size_t b = 0; b < 4; ++b) {
    const double rho = t.find("soil")->front.reflectance[b];
    for (PatchId p = 0; p < s.patch_count(); ++p) {
      ASSERT_NEAR(r.H(p, Side::front, b), 1.0, 1e-12);
      ASSERT_NEAR(r.B(p, Side::front, b), rho, 1e-12);
      ASSERT_EQ(r.B(p, Side::back, b), 0.0);
    }
    EXPECT_NEAR(r.energy.incident[b], r.energy.nominal_incident[b], 1e-12 * r.energy.incident[b]);
    EXPECT_NEAR(r.energy.albedo(b), rho, 1e-12);
    EXPECT_NEAR(r.energy.absorbed_fraction(0, b), 1 - rho, 1e-12);
  }
}

TEST(Radiosity, WhiteFurnaceReflectsEverything) {
  OpticalTable t(BandSet({{"white", 550, {}}}));
  t.add(ComponentOptics::ground("soil", {1.0}));
  t.add(ComponentOptics::two_sided("leaf", {0.6}, {0.4}));
  const RadiativeSolution r = solve(RadiativeScene(canopy(2.0), t, light(30, 0.25)));
  ASSERT_TRUE(r.radiosity->converged);
  EXPECT_NEAR(r.energy.albedo(0), 1.0, 1e-4);
  for (std::size_t c = 0; c < 2; ++c) EXPECT_NEAR(r.energy.absorbed_fraction(c, 0), 0.0, 1e-12);
  EXPECT_EQ(r.energy.lost[0], 0.0);
  EXPECT_NEAR(r.energy.closure(0), 0.0, 1e-10 * r.energy.incident[0]);
}

TEST(Radiosity, BlackCanopyGivesFirstOrderTermsOnly) {
  OpticalTable t(BandSet({{"red", 671, {}}}));
  t.add(ComponentOptics::ground("soil", {0.2}));
  t.add(ComponentOptics::two_sided("leaf", {0.0}, {0.0}));
  const RadiativeSolution r = solve(RadiativeScene(canopy(1.5), t, light(40, 0.0)));
  EXPECT_LE(r.radiosity->iterations, 2);
  ASSERT_EQ(r.first_exitance.size(), r.exitance.size());
  for (std::size_t i = 0; i < r.exitance.size(); ++i) ASSERT_NEAR(r.exitance[i], r.first_exitance[i], 1e-15);
}

TEST(Radiosity, SingleHorizontalLeafOverBlackSoil) {
  Scene one_leaf(Tile::centred(4, 4));
  add_ground(one_leaf, one_leaf.add_component("soil"), 0.5);
  const PatchId leaf = one_leaf.add_disc({0.3, -0.2, 1.0}, {0, 0, 1}, 0.2, one_leaf.add_component("leaf"));
  OpticalTable t(BandSet({{"green", 557, {}}, {"nir", 867, {}}}));
  t.add(ComponentOptics::ground("soil", {0.0, 0.0}));
  t.add(ComponentOptics::two_sided("leaf", {0.1, 0.45}, {0.05, 0.40}));
  const RadiativeScene world(std::move(one_leaf), t, light(30, 0.2));
  const Scene& s = world.geometry();
  const RadiativeSolution r = solve(world);
  const double area = s.patch(leaf).area;
  for (std::size_t b = 0; b < 2; ++b) {
    // The top sees the whole sky and the sun: E_h. The bottom sees only the black soil: 0.
    EXPECT_NEAR(r.H(leaf, Side::front, b), 1.0, 1e-12);
    EXPECT_EQ(r.H(leaf, Side::back, b), 0.0);
    const double rho = t.find("leaf")->front.reflectance[b], tau = t.find("leaf")->front.transmittance[b];
    EXPECT_NEAR(r.B(leaf, Side::front, b), rho, 1e-12);
    EXPECT_NEAR(r.B(leaf, Side::back, b), tau, 1e-12);
    // Everything the leaf reflects up reaches the sky; nothing else does.
    EXPECT_NEAR(r.energy.reflected[b], rho * area, 1e-12);
    EXPECT_NEAR(r.energy.absorbed[1][b], (1 - rho - tau) * area, 1e-12);
  }
  EXPECT_EQ(r.sunlit[leaf], 1.0f);
}

TEST(Radiosity, EnergyClosesForTable1OpticsInEveryBand) {
  const RadiativeScene world(canopy(2.5), paper_optics(), light(45, 0.2));
  const Scene& s = world.geometry();
  const RadiativeSolution r = solve(world);
  ASSERT_TRUE(r.radiosity->converged);
  for (std::size_t b = 0; b < 4; ++b) {
    EXPECT_NEAR(r.energy.closure(b), 0.0, 1e-12 * r.energy.incident[b]) << b;
    EXPECT_LT(r.energy.unconverged[b], 1e-5 * r.energy.incident[b]);
    // What the patches receive equals what the sources send, within the Monte Carlo error of the
    // sunlit fractions and sky views (tile fully covered by ground).
    EXPECT_NEAR(r.energy.incident[b], r.energy.nominal_incident[b], 0.01 * r.energy.nominal_incident[b]);
    EXPECT_GT(r.energy.albedo(b), 0.0);
    EXPECT_LT(r.energy.albedo(b), 1.0);
  }
  // NIR is scattered the most: its albedo is the highest, its leaf absorption the lowest.
  EXPECT_GT(r.energy.albedo(3), r.energy.albedo(1));
  const std::size_t leaf = *s.find_component("leaf");
  EXPECT_LT(r.energy.absorbed_fraction(leaf, 3), r.energy.absorbed_fraction(leaf, 2));
}

TEST(Radiosity, NearConservativeNirLeavesConverge) {
  OpticalTable t(BandSet({{"nir", 867, {}}}));
  t.add(ComponentOptics::ground("soil", {0.5624}));
  t.add(ComponentOptics::two_sided("leaf", {0.50}, {0.45}));
  const RadiativeSolution r = solve(RadiativeScene(canopy(4.0), t, light(45, 0.0)));
  ASSERT_TRUE(r.radiosity->converged);
  EXPECT_LT(r.radiosity->residual[0], 1e-6);
  EXPECT_LT(r.radiosity->iterations, 300);
  EXPECT_NEAR(r.energy.closure(0), 0.0, 1e-12 * r.energy.incident[0]);
}

TEST(Radiosity, ChebyshevStepsReachTheSameFixedPointInFewerOrders) {
  // Near-conservative NIR leaves over a bright soil (the slowest series): the fixed point from the plain
  // series run to 1e-13 is the reference. At the default tolerance the accelerated series needs far fewer
  // orders and is as close to it as the plain one (both stop by the same rule on what is left: within a
  // factor 2); at 1e-13 both are the same solution to round-off. The budget closes either way.
  OpticalTable t(BandSet({{"nir", 867, {}}}));
  t.add(ComponentOptics::ground("soil", {0.5624}));
  t.add(ComponentOptics::two_sided("leaf", {0.50}, {0.45}));
  const RadiativeScene world(canopy(4.0, 1.5), t, light(30, 0.2));
  const auto run = [&](bool accelerate, double tolerance) {
    RadiosityOptions o;
    o.form_factors.rays_per_side = 16;
    o.tolerance = tolerance;
    o.accelerate = accelerate;
    RadiativeSolution r = RadiositySolver(o).solve(world);
    EXPECT_TRUE(r.radiosity->converged);
    EXPECT_NEAR(r.energy.closure(0), 0.0, 1e-12 * r.energy.incident[0]);
    return r;
  };
  const RadiativeSolution ref = run(false, 1e-13), plain = run(false, 1e-6), fast = run(true, 1e-6),
                          fast_ref = run(true, 1e-13);
  // The largest difference of the sides' exitance from the reference's, relative to the mean exitance.
  const auto error = [&](const RadiativeSolution& r) {
    double worst = 0, mean = 0;
    for (std::size_t i = 0; i < ref.exitance.size(); ++i) {
      worst = std::max(worst, std::abs(r.exitance[i] - ref.exitance[i]));
      mean += ref.exitance[i] / double(ref.exitance.size());
    }
    return worst / mean;
  };
  std::printf("orders: plain %d, accelerated %d (rho %.4f); to 1e-13: %d, %d; error %.3g, %.3g, %.3g\n",
              plain.radiosity->iterations, fast.radiosity->iterations, fast.radiosity->chebyshev_rho,
              ref.radiosity->iterations, fast_ref.radiosity->iterations, error(plain), error(fast), error(fast_ref));
  EXPECT_EQ(plain.radiosity->chebyshev_rho, 0.0);
  EXPECT_GT(fast.radiosity->chebyshev_rho, 0.8);
  EXPECT_LT(fast.radiosity->chebyshev_rho, 1.0);
  EXPECT_LT(fast.radiosity->iterations, plain.radiosity->iterations / 2);
  EXPECT_LT(fast_ref.radiosity->iterations, ref.radiosity->iterations / 2);
  EXPECT_LT(error(fast), 2 * std::max(error(plain), 1e-7));
  EXPECT_LT(error(fast_ref), 1e-10);
  EXPECT_NEAR(fast.energy.albedo(0), ref.energy.albedo(0), 1e-5 * ref.energy.albedo(0));
  // The irradiance agrees too (each order's transport added to it, the exitance its scattering).
  for (std::size_t i = 0; i < ref.irradiance.size(); ++i)
    ASSERT_NEAR(fast_ref.irradiance[i], ref.irradiance[i], 1e-9 * (ref.irradiance[i] + 1e-3)) << i;
}

TEST(Radiosity, EachBandStopsOnItsOwnAndIsWhatItsSolveAloneGives) {
  // Red converges in a few orders, the NIR in many; the orders after red's stop carry the NIR only. Each band
  // of the two-band solve is, to the bit, the solve of that band alone: the same orders, exitance,
  // irradiance, budget and residual (the rays do not depend on the bands).
  const auto table = [](std::vector<std::size_t> bands) {
    const double red_nir[4][2] = {{0.1880, 0.5624}, {0.0702, 0.5143}, {0.033, 0.4324}, {671, 867}};
    std::vector<Band> b;
    std::vector<double> soil, rho, tau;
    for (std::size_t k : bands) {
      b.push_back({k ? "nir" : "red", red_nir[3][k], {}});
      soil.push_back(red_nir[0][k]);
      rho.push_back(red_nir[1][k]);
      tau.push_back(red_nir[2][k]);
    }
    OpticalTable t{BandSet(b)};
    t.add(ComponentOptics::ground("soil", BandValues(soil)));
    t.add(ComponentOptics::two_sided("leaf", BandValues(rho), BandValues(tau)));
    return t;
  };
  const auto run = [&](std::vector<std::size_t> bands) {
    return solve(RadiativeScene(canopy(3.0, 1.5), table(bands), light(30, 0.2)), 16);
  };
  const RadiativeSolution both = run({0, 1});
  const RadiativeSolution alone[2] = {run({0}), run({1})};
  ASSERT_TRUE(both.radiosity->converged);
  std::printf("orders: red %d, NIR %d, both %d\n", alone[0].radiosity->iterations, alone[1].radiosity->iterations,
              both.radiosity->iterations);
  EXPECT_LT(alone[0].radiosity->iterations, alone[1].radiosity->iterations / 2);
  EXPECT_EQ(both.radiosity->iterations, alone[1].radiosity->iterations);
  const auto band = [](const std::vector<double>& v, std::size_t nb, std::size_t k) {
    std::vector<double> out;
    for (std::size_t i = k; i < v.size(); i += nb) out.push_back(v[i]);
    return out;
  };
  for (std::size_t k = 0; k < 2; ++k) {
    const RadiativeSolution& a = alone[k];
    EXPECT_EQ(band(both.exitance, 2, k), a.exitance) << k;
    EXPECT_EQ(band(both.irradiance, 2, k), a.irradiance) << k;
    EXPECT_EQ(both.radiosity->residual[k], a.radiosity->residual[0]) << k;
    EXPECT_LT(a.radiosity->residual[0], 1e-6) << k;
    for (auto field : {&EnergyBudget::reflected, &EnergyBudget::lost, &EnergyBudget::unconverged, &EnergyBudget::incident})
      EXPECT_EQ((both.energy.*field)[k], (a.energy.*field)[0]) << k;
    EXPECT_NEAR(both.energy.closure(k), 0.0, 1e-12 * both.energy.incident[k]) << k;
    // What the last order would send out: small, of either sign once the steps are accelerated.
    EXPECT_NE(both.energy.unconverged[k], 0.0) << k;
    EXPECT_LT(std::abs(both.energy.unconverged[k]), 1e-5 * both.energy.incident[k]) << k;
  }
}

TEST(Radiosity, DoublingRaysChangesResultsOnlyWithinTheirNoise) {
  // Albedo and leaf absorption with K and 4K rays per side, each over 4 seeds: the means agree within
  // 3 standard errors of their difference (estimated from the seed-to-seed spread).
  const RadiativeScene world(canopy(2.0, 1.5), paper_optics(), light(45, 0.0));
  const Scene& s = world.geometry();
  auto stats = [&](int k) {
    std::vector<double> albedo, absorbed;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const RadiativeSolution r = solve(world, k, seed);
      albedo.push_back(r.energy.albedo(3));
      absorbed.push_back(r.energy.absorbed_fraction(*s.find_component("leaf"), 2));
    }
    auto mean_se = [](const std::vector<double>& v) {
      double m = 0, q = 0;
      for (double x : v) m += x;
      m /= v.size();
      for (double x : v) q += (x - m) * (x - m);
      return std::pair{m, std::sqrt(q / (v.size() - 1) / v.size())};
    };
    return std::pair{mean_se(albedo), mean_se(absorbed)};
  };
  const auto [a16, b16] = stats(16);
  const auto [a64, b64] = stats(64);
  // A floor on the error estimate: four seeds can underestimate the spread.
  EXPECT_NEAR(a16.first, a64.first, 3 * std::hypot(a16.second, a64.second) + 1e-4);
  EXPECT_NEAR(b16.first, b64.first, 3 * std::hypot(b16.second, b64.second) + 1e-4);
}

TEST(Radiosity, ResultsDoNotDependOnThreadCount) {
  const RadiativeScene world(canopy(1.5, 1.5), paper_optics(), light(45, 0.2));
  set_thread_count(1);
  const RadiativeSolution one = solve(world);
  set_thread_count(0);
  const RadiativeSolution all = solve(world);
  EXPECT_EQ(one.exitance, all.exitance);
  EXPECT_EQ(one.energy.reflected, all.energy.reflected);
  EXPECT_EQ(one.radiosity->iterations, all.radiosity->iterations);
}

TEST(Radiosity, EnergyClosesOnThePapersAspenScenes) {
  // Both scenes of the study (aspen over soil; over soil and grass), every band of Table 1, at reduced
  // ray counts (closure does not depend on them).
  for (const char* file : {"paper-aspen-soil.yaml", "paper-aspen-grass.yaml"}) {
    Experiment x = load_experiment(std::filesystem::path(SYLVA_SOURCE_DIR) / "examples" / file);
    x.radiosity.form_factors.rays_per_side = 9;
    x.radiosity.sun_samples = 4;
    RadiositySolver solver(x.radiosity);
    const RadiativeSolution r = solver.solve(x.world);
    ASSERT_TRUE(r.radiosity.has_value()) << file;
    ASSERT_TRUE(r.radiosity->converged) << file;
    for (std::size_t b = 0; b < 4; ++b) {
      EXPECT_NEAR(r.energy.closure(b), 0.0, 1e-12 * r.energy.incident[b]) << file << " band " << b;
      EXPECT_NEAR(r.energy.incident[b], r.energy.nominal_incident[b], 0.01 * r.energy.nominal_incident[b]) << file;
    }
  }
}
