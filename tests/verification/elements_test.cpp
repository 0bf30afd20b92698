// Radiosity on large faces: an imported tile whose soil is two triangles of 2 m^2 under 5 cm leaves. The
// patches are split into elements, the direct sun is checked against independent sun rays, and the
// radiosity BRF at the default quality (two replicates, the error bars covering the solution's own noise)
// agrees with photons.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/run/run.hpp>
#include <sylva/photon/tracer.hpp>
#include <sylva/radiative/sun_check.hpp>
#include <sylva/radiosity/solver.hpp>

#include "support/experiments.hpp"

using namespace sylva;
using namespace sylva::test;

namespace {

const char* const soil_obj = R"(# the soil of a 2 m x 2 m tile: two triangles
usemtl soil
v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
f 1 2 3
f 1 3 4
)";

// 2,400 square leaves of 5 cm (LAI 1.5, spherical) over the soil, Table 1 red and NIR, sun at 45 degrees.
std::string experiment(const std::string& ground, const std::string& radiosity) {
  return R"(seed: 7
bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.0702, 0.5143], transmittance: [0.033, 0.4324]}
  soil: {kind: ground, reflectance: [0.188, 0.5624]}
scene:
  tile: [2, 2]
)" + ground + R"(
  random_leaves: {lai: 1.5, shape: square, size: 0.05, layer: [0.2, 1.2], seed: 3}
sun: {zenith: 45, azimuth: 180}
sensor: {zenith: {from: -60, to: 60, step: 15}, rays: 65536}
radiosity: {)" + radiosity + "}\n";
}

struct LargeFaces {
  std::filesystem::path dir = fresh_temp_dir("large_faces");
  LargeFaces() { std::ofstream(dir / "soil.obj") << soil_obj; }
  Experiment load(const std::string& ground, const std::string& radiosity) const {
    std::ofstream(dir / "x.yaml") << experiment(ground, radiosity);
    return load_experiment(dir / "x.yaml");
  }
  ~LargeFaces() { std::filesystem::remove_all(dir); }
};

// |a - b| within max(0.3% of b, 3 combined standard errors) at every view and band.
void expect_agree(const std::vector<BrfView>& a, const std::vector<BrfView>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t v = 0; v < a.size(); ++v)
    for (std::size_t k = 0; k < a[v].bands.size(); ++k) {
      const BrfBand &x = a[v].bands[k], &y = b[v].bands[k];
      const double se = std::hypot(x.standard_error, y.standard_error);
      EXPECT_NEAR(x.brf, y.brf, std::max(0.003 * y.brf, 3 * se)) << what << " band " << k << " vza " << a[v].view.vza_deg;
      std::printf("%s band %zu vza %+5.1f: %.5f +- %.5f against %.5f +- %.5f (%+.2f%%)\n", what, k, a[v].view.vza_deg,
                  x.brf, x.standard_error, y.brf, y.standard_error, 100 * (x.brf / y.brf - 1));
    }
}

}  // namespace

TEST(Elements, TheSunOnATwoTriangleSoilIsCheckedAndSplitting) {
  const LargeFaces f;
  // Whole faces: 16 shadow rays on 2 m^2 each; the check names the soil.
  const Experiment whole = f.load("  mesh: {file: soil.obj}", "element_size: off");
  EXPECT_FALSE(whole.world.elements().split());
  const RadiativeSolution a = RadiositySolver(whole.radiosity).solve(whole.world);
  const SunFluxCheck ca = check_sun_flux(whole.world, a);
  EXPECT_NE(ca.warning.find("soil"), std::string::npos) << ca.warning;
  EXPECT_NE(ca.warning.find("radiosity.element_size"), std::string::npos) << ca.warning;
  // Elements of 10 cm (twice the leaves' size): the soil's direct sun agrees with the sun rays.
  const Experiment split = f.load("  mesh: {file: soil.obj}", "");
  EXPECT_NEAR(split.element_size_m, 0.1, 1e-6);
  EXPECT_EQ(split.world.elements().patches, 2402u);
  EXPECT_EQ(split.world.elements().elements(), 2400u + 2 * 15 * 15);
  const RadiativeSolution b = RadiositySolver(split.radiosity).solve(split.world);
  const SunFluxCheck cb = check_sun_flux(split.world, b);
  EXPECT_EQ(cb.warning, "");
  const auto soil = *split.world.geometry().find_component("soil");
  EXPECT_NEAR(cb.solution[soil], cb.reference[soil], 0.005 * cb.top);
}

TEST(Elements, RadiosityOnATwoTriangleSoilAgreesWithPhotons) {
  // At the default quality: two replicates sharing 64 rays per side, 64 sun samples and the sensor's rays.
  const LargeFaces f;
  const Experiment x = f.load("  mesh: {file: soil.obj}", "");
  ASSERT_EQ(x.setup.replicates, 2);
  const SolverRun radiosity = solve_and_sense(*make_solvers(x).front(), x, x.world);
  PhotonOptions po = x.photon;
  po.photons = 1 << 21;
  po.photons_per_batch = 1 << 16;
  const RadiativeSolution photons = trace_photons(x.world, x.views, po);
  expect_agree(radiosity.brf, photons.brf_estimates, "radiosity vs photons");
  // The replicates' spread is in the error bars. Each view's NIR variance is the sensor's plus phi times its
  // multiple scattering squared, phi the replicates' relative variance pooled over the views (two replicates:
  // the standard error of their mean is half their difference). Taken out again, what is left is the sensor's
  // noise, which matches that of one solution with the whole budget (the same sensor rays) to the precision of
  // 32 batches over 9 views. Whether the spread is larger or smaller than the sensor's noise is itself a draw
  // (one degree of freedom, nearly the same in every view), so it is not asserted.
  const Experiment single = f.load("  mesh: {file: soil.obj}", "replicates: 1");
  const SolverRun alone = solve_and_sense(*make_solvers(single).front(), single, single.world);
  double variance = 0, multiple2 = 0;
  for (const BrfView& v : radiosity.brf) {
    const BrfBand& x = v.bands[1];
    ASSERT_EQ(x.replicate_multiple.size(), 2u);
    variance += std::pow((x.replicate_multiple[0] - x.replicate_multiple[1]) / 2, 2);
    multiple2 += x.multiple_and_sky * x.multiple_and_sky;
  }
  const double phi = variance / multiple2;
  EXPECT_GT(phi, 0.0);
  double two = 0, sensor = 0, one = 0;
  for (std::size_t v = 0; v < alone.brf.size(); ++v) {
    const BrfBand& x = radiosity.brf[v].bands[1];
    two += x.standard_error;
    sensor += std::sqrt(x.standard_error * x.standard_error - phi * x.multiple_and_sky * x.multiple_and_sky);
    one += alone.brf[v].bands[1].standard_error;
  }
  std::printf("NIR stderr summed over views: %.5f with two replicates (%.5f without their spread, phi %.3g), %.5f with one\n",
              two, sensor, phi, one);
  EXPECT_GT(two, sensor);
  EXPECT_NEAR(sensor / one, 1.0, 0.2);
}

TEST(Elements, ACoarseGroundGivesTheBrfOfAFineOne) {
  const LargeFaces f;
  const Experiment coarse = f.load("  ground: {facet: 2}", "");
  const Experiment fine = f.load("  ground: {facet: 0.05}", "");
  EXPECT_EQ(coarse.world.elements().patches, 2401u);  // one facet for the tile
  EXPECT_TRUE(coarse.world.elements().split());
  const SolverRun a = solve_and_sense(*make_solvers(coarse).front(), coarse, coarse.world);
  const SolverRun b = solve_and_sense(*make_solvers(fine).front(), fine, fine.world);
  expect_agree(a.brf, b.brf, "coarse vs fine ground");
}
