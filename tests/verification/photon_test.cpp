// Physics checks of the photon tracer: the radiosity solver's analytic cases, and the two solvers against
// each other on a canopy. Tolerances come from the photons' own standard errors (batches).

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sylva/core/angles.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/experiment/run/run.hpp>
#include <sylva/photon/compare.hpp>
#include <sylva/photon/tracer.hpp>
#include <sylva/scene/ground.hpp>
#include <sylva/scene/random_canopy.hpp>

#include "support/experiments.hpp"
#include "support/paper.hpp"
#include "support/turbid.hpp"

using namespace sylva;
using namespace sylva::test;

namespace {

PhotonOptions photons(std::uint64_t n, int per_batch = 1024) {
  PhotonOptions o;
  o.photons = n;
  o.photons_per_batch = per_batch;
  return o;
}

RadiativeSolution trace(const RadiativeScene& world, const std::vector<ViewDirection>& views, const PhotonOptions& o) {
  RadiativeSolution r = trace_photons(world, views, o);
  // The tests read the tracer's report and standard errors: their absence is a failure, not undefined
  // behaviour.
  if (!r.photon) throw std::logic_error("photon solution without its report");
  if (!r.energy.has_stderr()) throw std::logic_error("photon solution without standard errors");
  return r;
}

// A hair above round-off, for estimates whose standard error is (exactly) zero.
double tol(double se) { return 3 * se + 1e-12; }

}  // namespace

TEST(Photon, FlatLambertianSoilGivesItsReflectance) {
  Scene ground(Tile::centred(2, 2));
  add_ground(ground, ground.add_component("soil"), 0.25);
  const OpticalTable t = paper_optics();
  const RadiativeScene soil(std::move(ground), t, light(45, 0));
  const Scene& s = soil.geometry();
  const auto views = plane_sweep(180, -65, 65, 13);
  for (double diffuse : {0.0, 0.3}) {
    const RadiativeSolution r = trace(soil.with_sources(t, light(45, diffuse)), views, photons(1 << 16));
    ASSERT_EQ(r.brf_estimates.size(), views.size());
    for (std::size_t b = 0; b < 4; ++b) {
      const double rho = t.find("soil")->front.reflectance[b];
      for (const BrfView& v : r.brf_estimates) {
        EXPECT_NEAR(v.bands[b].brf, rho, tol(v.bands[b].standard_error)) << v.view.vza_deg;
        EXPECT_NEAR(v.bands[b].single_ground, rho * (1 - diffuse), 1e-9);
        EXPECT_EQ(v.bands[b].single_canopy, 0.0);
      }
      EXPECT_NEAR(r.energy.incident[b], r.energy.nominal_incident[b], 1e-12 * r.energy.nominal_incident[b]);
      EXPECT_NEAR(r.energy.albedo(b), rho, tol(r.energy.albedo_stderr[b]));
      EXPECT_GT(r.energy.albedo_stderr[b], 0.0);
      EXPECT_LT(r.energy.albedo_stderr[b], 0.01 * rho);
      EXPECT_NEAR(r.energy.absorbed_fraction(0, b), 1 - rho, 1e-12);
      EXPECT_EQ(r.energy.lost[b], 0.0);
      // The sun's photons fall on a grid aligned with the facets (exact); the sky's are Poisson on each.
      const double sky_per_facet = double(r.photon->photons) * diffuse / double(s.patch_count());
      const double h_tol = diffuse > 0 ? 5 * diffuse / std::sqrt(sky_per_facet) : 1e-9;
      for (PatchId p = 0; p < s.patch_count(); ++p) ASSERT_NEAR(r.H(p, Side::front, b), 1.0, h_tol) << p;
    }
  }
}

TEST(Photon, WhiteFurnaceReflectsEverythingAndIsIsotropicUnderASky) {
  OpticalTable t(BandSet({{"white", 550, {}}}));
  t.add(ComponentOptics::ground("soil", {1.0}));
  t.add(ComponentOptics::two_sided("leaf", {0.6}, {0.4}));
  const RadiativeScene world(canopy(2.0), t, light(30, 0.25));
  const auto views = plane_sweep(180, -60, 60, 30);
  {
    const RadiativeSolution r = trace(world, {}, photons(1 << 14));
    EXPECT_NEAR(r.energy.albedo(0), 1.0, 1e-9);
    for (std::size_t c = 0; c < 2; ++c) EXPECT_EQ(r.energy.absorbed_fraction(c, 0), 0.0);
    EXPECT_EQ(r.energy.lost[0], 0.0);
    EXPECT_EQ(r.energy.unconverged[0], 0.0);
    EXPECT_NEAR(r.energy.closure(0), 0.0, 1e-9 * r.energy.incident[0]);
  }
  // Under an isotropic sky alone the radiance everywhere is the sky's: HDRF = 1 at every view.
  const RadiativeSolution r = trace(world.with_sources(t, light(30, 1.0)), views, photons(1 << 15));
  ASSERT_EQ(r.brf_estimates.size(), views.size());
  for (const BrfView& v : r.brf_estimates) {
    EXPECT_NEAR(v.bands[0].brf, 1.0, 3 * v.bands[0].standard_error) << v.view.vza_deg;
    EXPECT_LT(v.bands[0].standard_error, 0.02);
  }
}

TEST(Photon, SingleHorizontalLeafOverBlackSoil) {
  // Inside the tile, and across its south-east corner (found through the images of the neighbouring tiles).
  for (const Vec3 centre : {Vec3{0.3, -0.2, 1.0}, Vec3{1.9, -1.95, 1.0}}) {
    Scene one_leaf(Tile::centred(4, 4));
    add_ground(one_leaf, one_leaf.add_component("soil"), 0.5);
    const PatchId leaf = one_leaf.add_disc(centre, {0, 0, 1}, 0.2, one_leaf.add_component("leaf"));
    OpticalTable t(BandSet({{"green", 557, {}}, {"nir", 867, {}}}));
    t.add(ComponentOptics::ground("soil", {0.0, 0.0}));
    t.add(ComponentOptics::two_sided("leaf", {0.1, 0.45}, {0.05, 0.40}));
    const RadiativeScene world(std::move(one_leaf), t, light(30, 0.2));
    const Scene& s = world.geometry();
    const auto views = plane_sweep(180, -60, 60, 30);
    const RadiativeSolution r = trace(world, views, photons(1 << 18, 4096));
    ASSERT_EQ(r.brf_estimates.size(), views.size());
    const double a = s.patch(leaf).area, tile = s.tile().area();
    for (std::size_t b = 0; b < 2; ++b) {
      const double rho = t.find("leaf")->front.reflectance[b], tau = t.find("leaf")->front.transmittance[b];
      // Everything the leaf reflects reaches the sky: reflected = rho A_leaf E_h.
      EXPECT_NEAR(r.energy.reflected[b], rho * a, tol(r.energy.albedo_stderr[b] * tile)) << centre.x;
      EXPECT_NEAR(r.energy.absorbed[1][b], (1 - rho - tau) * a, tol(r.energy.absorbed_stderr[1][b] * tile)) << centre.x;
      EXPECT_NEAR(r.H(leaf, Side::front, b), 1.0, 0.02);
      EXPECT_EQ(r.H(leaf, Side::back, b), 0.0);
      // Seen from anywhere above, the leaf's top is all there is: BRF = rho A_leaf / A_tile.
      for (const BrfView& v : r.brf_estimates)
        EXPECT_NEAR(v.bands[b].brf, rho * a / tile, tol(v.bands[b].standard_error)) << v.view.vza_deg;
    }
    EXPECT_NEAR(r.sunlit[leaf], 1.0, 0.02);
  }
}

TEST(Photon, SingleScatteringMatchesTheTurbidMediumFormula) {
  // As in brf_test.cpp: disc leaves, spherical LAD (G = 1/2) over black soil, views away from the hotspot;
  // only first collisions are needed, so paths stop there.
  const double rho = 0.5143, tau = 0.4324;
  OpticalTable t(BandSet({{"nir", 867, {}}}));
  t.add(ComponentOptics::ground("soil", {0.0}));
  t.add(ComponentOptics::two_sided("leaf", {rho}, {tau}));
  PhotonOptions o = photons(1 << 18, 4096);
  o.max_scatterings = 1;
  const Illumination l = light(40, 0.0);
  const RadiativeScene world(random_discs(4, 0.025, 3.0, 0.5, 2.5, 0.5), t, l);
  const Scene& s = world.geometry();
  const double lai = s.area_index(*s.find_component("leaf"));
  const std::vector<ViewDirection> views = {{-65, 0}, {-30, 0}, {0, 180}, {65, 90}};
  const RadiativeSolution r = trace(world, views, o);
  ASSERT_EQ(r.brf_estimates.size(), views.size());
  const Vec3 sd = l.sun_direction();
  for (const BrfView& v : r.brf_estimates) {
    const Vec3 vd = v.view.direction();
    const double expected = turbid_single_scattering(lai, sd, vd, rho, tau);
    EXPECT_NEAR(v.bands[0].single_canopy, expected, 0.03 * expected + 3 * v.bands[0].standard_error) << v.view.vza_deg;
    EXPECT_EQ(v.bands[0].multiple_and_sky, 0.0);
    std::printf("photon single scattering vza %+5.1f vaa %5.1f: %.4f +- %.4f, turbid %.4f (%+.2f%%)\n", v.view.vza_deg,
                v.view.vaa_deg, v.bands[0].single_canopy, v.bands[0].standard_error, expected,
                100 * (v.bands[0].single_canopy / expected - 1));
  }
}

TEST(Photon, ResultsDoNotDependOnThreadCount) {
  const RadiativeScene world(canopy(1.5, 1.5), paper_optics(), light(45, 0.2));
  const auto views = plane_sweep(180, -60, 60, 20);
  set_thread_count(1);
  const RadiativeSolution one = trace(world, views, photons(1 << 14, 512));
  set_thread_count(2);
  const RadiativeSolution two = trace(world, views, photons(1 << 14, 512));
  set_thread_count(0);
  EXPECT_EQ(one.irradiance, two.irradiance);
  EXPECT_EQ(one.energy.reflected, two.energy.reflected);
  EXPECT_EQ(one.energy.absorbed, two.energy.absorbed);
  ASSERT_EQ(one.brf_estimates.size(), views.size());
  ASSERT_EQ(one.brf_estimates.size(), two.brf_estimates.size());
  for (std::size_t v = 0; v < one.brf_estimates.size(); ++v)
    for (std::size_t b = 0; b < 4; ++b) {
      EXPECT_EQ(one.brf_estimates[v].bands[b].brf, two.brf_estimates[v].bands[b].brf);
      EXPECT_EQ(one.brf_estimates[v].bands[b].standard_error, two.brf_estimates[v].bands[b].standard_error);
    }
  // Another stream is another, independent replicate.
  PhotonOptions o = photons(1 << 14, 512);
  o.stream = 1;
  const RadiativeSolution other = trace(world, views, o);
  EXPECT_NE(other.energy.reflected, one.energy.reflected);
}

namespace {

// How many combined standard errors n independent normal differences stay within, all of them, with
// probability 99% (two-sided): erfc(z / sqrt 2) = 0.01 / n; at least 3.
double family_sigmas(std::size_t n) {
  double lo = 3, hi = 8;
  if (std::erfc(lo / std::sqrt(2.0)) <= 0.01 / double(n)) return lo;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::erfc(mid / std::sqrt(2.0)) > 0.01 / double(n) ? lo : hi) = mid;
  }
  return hi;
}

// The parts of the BRF (radiative/brf_view.hpp, docs/physics.md "The parts of the BRF": single scattering by
// the canopy and by the ground of the direct sun, the rest) as the radiosity sensor and the photons' local
// estimates make them, for every band and view: within family_sigmas of their combined standard errors or
// `floor` of the view's BRF.
void expect_parts_agree(const BandSet& bands, const std::vector<BrfView>& rad, const std::vector<BrfView>& pho, double floor) {
  ASSERT_EQ(rad.size(), pho.size());
  struct PartOf {
    const char* name;
    double BrfBand::*value;
    double BrfBand::*stderr_;
  };
  const PartOf parts[] = {{"single_canopy", &BrfBand::single_canopy, &BrfBand::single_canopy_stderr},
                          {"single_ground", &BrfBand::single_ground, &BrfBand::single_ground_stderr},
                          {"multiple", &BrfBand::multiple_and_sky, &BrfBand::multiple_stderr}};
  const double z = family_sigmas(3 * rad.size() * bands.size());
  for (const PartOf& part : parts) {
    double worst = 0, sum_z2 = 0;
    for (std::size_t v = 0; v < rad.size(); ++v)
      for (std::size_t b = 0; b < bands.size(); ++b) {
        const BrfBand &r = rad[v].bands[b], &p = pho[v].bands[b];
        const double d = r.*part.value - p.*part.value, se = std::hypot(r.*part.stderr_, p.*part.stderr_);
        const double sigmas = se > 0 ? std::abs(d) / se : (d == 0 ? 0.0 : INFINITY);
        worst = std::max(worst, sigmas);
        sum_z2 += sigmas * sigmas;
        EXPECT_LE(std::abs(d), std::max(z * se, floor * p.brf))
            << part.name << " " << bands[b].name << " vza " << rad[v].view.vza_deg << ": radiosity " << r.*part.value
            << " photon " << p.*part.value << " se " << se;
      }
    std::printf("%-13s worst %.2f combined standard errors (bound %.2f), RMS %.2f\n", part.name, worst, z,
                std::sqrt(sum_z2 / double(rad.size() * bands.size())));
  }
}

// A radiosity BRF and energy budget against the photons' on the same scene and sources: every band and view
// within family_sigmas(bands x views) combined standard errors (3.9 for 108 comparisons, where 3 would fail
// one run in four by chance alone) or `floor` of the BRF, whichever is larger; albedo and absorbed fraction
// per component within 0.5% of the incident flux (0.005); the photons' budget closes within its noise.
void expect_agree_with_photons(const Scene& s, const BandSet& bands, const std::vector<BrfView>& brf_rad,
                               const EnergyBudget& rad, const RadiativeSolution& pho, double floor) {
  double worst = 0, worst_rel = 0;
  const std::vector<SolverComparison> rows = compare_solvers(brf_rad, pho.brf_estimates);
  const double z = family_sigmas(rows.size());
  double sum_z2 = 0;
  for (const SolverComparison& c : rows) {
    const double rel = c.difference / c.brf_photon;
    std::printf("%-6s vza %+5.1f: radiosity %.5f photon %.5f diff %+.5f (%+.2f%%, %.2f sigma, se %.5f)\n",
                bands[c.band].name.c_str(), c.view.vza_deg, c.brf_radiosity, c.brf_photon, c.difference, 100 * rel,
                c.sigmas(), c.combined_stderr);
    worst = std::max(worst, c.sigmas());
    worst_rel = std::max(worst_rel, std::abs(rel));
    sum_z2 += c.sigmas() * c.sigmas();
    EXPECT_LE(std::abs(c.difference), std::max(z * c.combined_stderr, floor * c.brf_photon))
        << bands[c.band].name << " vza " << c.view.vza_deg;
  }
  std::printf("BRF: worst %.2f combined standard errors (bound %.2f), RMS %.2f, worst relative difference %.2f%%\n", worst,
              z, std::sqrt(sum_z2 / double(rows.size())), 100 * worst_rel);
  expect_parts_agree(bands, brf_rad, pho.brf_estimates, floor);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const double ar = rad.albedo(b), ap = pho.energy.albedo(b);
    std::printf("%-6s albedo %.5f / %.5f +- %.5f (%+.5f)", bands[b].name.c_str(), ar, ap, pho.energy.albedo_stderr[b],
                ar - ap);
    EXPECT_NEAR(ar, ap, 0.005) << bands[b].name;
    for (std::size_t c = 0; c < s.components().size(); ++c) {
      const double xr = rad.absorbed_fraction(c, b), xp = pho.energy.absorbed_fraction(c, b);
      std::printf("; %s %.5f / %.5f +- %.5f (%+.5f)", s.components()[c].c_str(), xr, xp,
                  pho.energy.absorbed_stderr[c][b], xr - xp);
      EXPECT_NEAR(xr, xp, 0.005) << bands[b].name << " " << s.components()[c];
    }
    // The photons' budget closes within its noise (the roulette conserves energy on average).
    const double closure = pho.energy.closure(b) / pho.energy.incident[b];
    std::printf("; photon closure %+.1e\n", closure);
    EXPECT_LT(std::abs(closure), 5 * std::hypot(pho.energy.albedo_stderr[b], pho.energy.absorbed_stderr[0][b],
                                                pho.energy.absorbed_stderr[1][b]));
  }
}

void print_photon_work(const RadiativeSolution& pho) {
  std::printf("photon: %llu photons, %llu collisions, %llu path + %llu visibility rays, %.1f s\n",
              (unsigned long long)pho.photon->photons, (unsigned long long)pho.photon->collisions,
              (unsigned long long)pho.photon->path_rays, (unsigned long long)pho.photon->visibility_rays,
              pho.photon->seconds);
}

// Radiosity (with its BRF sensor) and photons on the same scene and optics, for each light in turn as the
// sources of `scene` (its own optics and light are replaced), within 1% or 3 combined standard errors.
void expect_solvers_agree(const RadiativeScene& scene, const OpticalTable& t, const std::vector<Illumination>& lights,
                          const std::vector<ViewDirection>& views, const RadiosityOptions& ro,
                          const BrfSensorOptions& so, const PhotonOptions& po) {
  RadiositySolver solver(ro);
  for (const Illumination& l : lights) {
    std::printf("sun zenith %g, diffuse fraction %g\n", l.sun_zenith_deg, l.diffuse_fraction);
    const RadiativeScene world = scene.with_sources(t, l);
    const RadiativeSolution rad = solver.solve(world);
    ASSERT_TRUE(rad.radiosity.has_value());
    ASSERT_TRUE(rad.radiosity->converged);
    const auto brf_rad = compute_brf(world, rad, views, so);
    const RadiativeSolution pho = trace(world, views, po);
    print_photon_work(pho);
    expect_agree_with_photons(scene.geometry(), t.bands(), brf_rad, rad.energy, pho, 0.01);
  }
}

}  // namespace

TEST(Photon, AgreesWithRadiosityOnARandomCanopyWithTable1Optics) {
  // The radiosity solution has Monte Carlo noise of its own that its BRF standard error leaves out: that of
  // the form factors and of the sunlit fractions (at the defaults, 64 rays per side and 16 sun samples, about
  // 0.3% in the NIR BRF from seed to seed, more than the photons' error). More rays make it negligible here.
  const RadiativeScene world(canopy(2.0), paper_optics(), light(45, 0.0));
  RadiosityOptions ro;
  ro.form_factors.rays_per_side = 1024;
  ro.sun_samples = 256;
  BrfSensorOptions so;
  so.rays_per_view = 1 << 17;
  expect_solvers_agree(world, paper_optics(), {light(45, 0.0), light(30, 0.3)}, plane_sweep(180, -60, 60, 15), ro, so,
                       photons(1 << 18, 4096));
}

namespace {

const char* const experiment_text = small_canopy_yaml;

}  // namespace

TEST(Photon, ExperimentFilesChooseTheSolver) {
  EXPECT_EQ(parse_experiment(experiment_text, "x.yaml").solver, SolverKind::radiosity);
  const Experiment x = parse_experiment(
      std::string(experiment_text) + "solver: photon\nphoton: {photons: 5000, photons_per_batch: 1000, stream: 2}\n",
      "x.yaml");
  EXPECT_EQ(x.solver, SolverKind::photon);
  EXPECT_EQ(x.photon.photons, 5000u);
  EXPECT_EQ(x.photon.photons_per_batch, 1000);
  EXPECT_EQ(x.photon.stream, 2u);
  EXPECT_EQ(x.photon.seed, 3u);
  const std::string base = experiment_text;
  EXPECT_NE(experiment_error(base + "solver: fast\n").find("'fast' is not radiosity, photon or both"), std::string::npos);
  EXPECT_NE(experiment_error(base + "photon: {photon: 10}\n").find("unknown key"), std::string::npos);
  EXPECT_NE(experiment_error(base + "photon: {photons_per_batch: 4}\n").find("photons_per_batch"), std::string::npos);
  std::string perspective = base;
  perspective.replace(perspective.find("sensor: {"), 9, "sensor: {type: perspective, ");
  EXPECT_NE(experiment_error(perspective + "solver: both\n").find("orthographic"), std::string::npos);
  EXPECT_NE(experiment_error(base + "solver: photon\nimages: [{zenith: 0, band: red, width: 16}]\n").find("images"),
            std::string::npos);
}

TEST(Photon, RunWithBothSolversWritesTheComparison) {
  namespace fs = std::filesystem;
  const fs::path out = fresh_temp_dir("photon_run");
  const std::string photon = "photon: {photons: 8192, photons_per_batch: 512}\n";
  const RunResult both = run_experiment(
      parse_experiment(std::string(experiment_text) + "solver: both\n" + photon, "x.yaml"), {out / "both"});
  ASSERT_EQ(both.runs.size(), 2u);
  ASSERT_NE(both.photon(), nullptr);
  EXPECT_EQ(both.primary().solution.solver, "radiosity");
  for (const char* f : {"brf.csv", "brf.nc", "fractions.csv", "energy.csv", "patches.csv", "scene.ply", "brf_photon.csv",
                        "brf_photon.nc", "energy_photon.csv", "patches_photon.csv", "compare.csv", "compare.png", "run.json"})
    EXPECT_TRUE(fs::exists(out / "both" / f)) << f;
  const std::string compare = read_text(out / "both" / "compare.csv");
  EXPECT_EQ(compare.substr(0, compare.find('\n')), "band,vza_deg,vaa_deg,brf_radiosity,brf_photon,difference,combined_stderr");
  EXPECT_EQ(std::count(compare.begin(), compare.end(), '\n'), 1 + 2 * 5);
  EXPECT_NE(compare.find("\nnir,-60,"), std::string::npos);
  EXPECT_NE(read_text(out / "both" / "energy_photon.csv").find("albedo_stderr"), std::string::npos);
  EXPECT_NE(read_text(out / "both" / "run.json").find("\"visibility_rays\""), std::string::npos);

  // Photons alone: the same photon results (same seed and stream) as the main tables; no radiosity.
  const RunResult alone = run_experiment(
      parse_experiment(std::string(experiment_text) + "solver: photon\n" + photon, "x.yaml"), {out / "photon"});
  EXPECT_EQ(read_text(out / "photon" / "brf.csv"), read_text(out / "both" / "brf_photon.csv"));
  EXPECT_EQ(read_text(out / "photon" / "energy.csv"), read_text(out / "both" / "energy_photon.csv"));
  EXPECT_FALSE(fs::exists(out / "photon" / "fractions.csv"));
  EXPECT_FALSE(fs::exists(out / "photon" / "compare.csv"));
  // The photon run is the primary one, alone, with its budget in both bands.
  ASSERT_EQ(alone.runs.size(), 1u);
  EXPECT_EQ(alone.photon(), &alone.primary());
  EXPECT_FALSE(alone.primary().solution.radiosity.has_value());
  EXPECT_EQ(alone.primary().solution.energy.albedo_stderr.size(), 2u);
  fs::remove_all(out);
}

TEST(Photon, AgreesWithRadiosityOnThePapersScenes) {
  // Issue 17's acceptance on the study's two 4 m scenes: radiosity at the default quality, as `sylva run`
  // makes it (two replicates sharing 64 rays per side, 64 sun samples per element and the sensor's rays;
  // their error bars cover the solution's noise), within 0.3% or 3 combined standard errors of the photon
  // tracer in all four bands at every view. About 3 minutes.
  for (const char* file : {"paper-aspen-soil.yaml", "paper-aspen-grass.yaml"}) {
    std::printf("%s\n", file);
    const Experiment x = load_experiment(std::filesystem::path(SYLVA_SOURCE_DIR) / "examples" / file);
    ASSERT_EQ(x.setup.replicates, 2);
    const SolverRun rad = solve_and_sense(*make_solvers(x).front(), x, x.world);
    ASSERT_TRUE(rad.solution.radiosity && rad.solution.radiosity->converged);
    // The examples' sensor (65,536 rays per view in 32 batches) keeps every error bar within 0.002.
    for (const BrfView& v : rad.brf)
      for (std::size_t b = 0; b < v.bands.size(); ++b) EXPECT_LE(v.bands[b].standard_error, 0.002) << file << " vza " << v.view.vza_deg;
    const RadiativeSolution pho = trace(x.world, x.views, photons(1 << 20, 8192));
    print_photon_work(pho);
    expect_agree_with_photons(x.world.geometry(), x.bands, rad.brf, rad.solution.energy, pho, 0.003);
  }
}
