// Physics checks of the photon tracer: the radiosity solver's analytic cases, and the two solvers against
// each other on a canopy. Tolerances come from the photons' own standard errors (batches).

#include <gtest/gtest.h>

#include "paper_fixture.hpp"
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sylva/core/angles.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/experiment/run.hpp>
#include <sylva/photon/compare.hpp>
#include <sylva/photon/tracer.hpp>
#include <sylva/scene/ground.hpp>
#include <sylva/scene/random_canopy.hpp>

using namespace sylva;
using namespace sylva::testing;

namespace {

PhotonOptions photons(std::uint64_t n, int per_batch = 1024) {
  PhotonOptions o;
  o.photons = n;
  o.photons_per_batch = per_batch;
  return o;
}

PhotonSolution trace(const Scene& s, const OpticalTable& t, const Illumination& l,
                     const std::vector<ViewDirection>& views, const PhotonOptions& o) {
  const auto rc = make_ray_caster(s);
  return trace_photons(s, *rc, t, l, views, o);
}

// A hair above round-off, for estimates whose standard error is (exactly) zero.
double tol(double se) { return 3 * se + 1e-12; }

}  // namespace

TEST(Photon, FlatLambertianSoilGivesItsReflectance) {
  Scene s(Tile::centred(2, 2));
  add_ground(s, s.add_component("soil"), 0.25);
  const OpticalTable t = paper_optics();
  const auto views = plane_sweep(180, -65, 65, 13);
  for (double diffuse : {0.0, 0.3}) {
    const PhotonSolution r = trace(s, t, light(45, diffuse), views, photons(1 << 16));
    for (std::size_t b = 0; b < 4; ++b) {
      const double rho = t.find("soil")->front.reflectance[b];
      for (const BrfView& v : r.brf) {
        EXPECT_NEAR(v.bands[b].brf, rho, tol(v.bands[b].standard_error)) << v.view.vza_deg;
        EXPECT_NEAR(v.bands[b].single_soil, rho * (1 - diffuse), 1e-9);
        EXPECT_EQ(v.bands[b].single_leaf, 0.0);
      }
      EXPECT_NEAR(r.energy.incident[b], r.energy.nominal_incident[b], 1e-12 * r.energy.nominal_incident[b]);
      EXPECT_NEAR(r.energy.albedo(b), rho, tol(r.albedo_stderr[b]));
      EXPECT_GT(r.albedo_stderr[b], 0.0);
      EXPECT_LT(r.albedo_stderr[b], 0.01 * rho);
      EXPECT_NEAR(r.energy.absorbed_fraction(0, b), 1 - rho, 1e-12);
      EXPECT_EQ(r.energy.lost[b], 0.0);
      // The sun's photons fall on a grid aligned with the facets (exact); the sky's are Poisson on each.
      const double sky_per_facet = double(r.photons) * diffuse / double(s.patch_count());
      const double h_tol = diffuse > 0 ? 5 * diffuse / std::sqrt(sky_per_facet) : 1e-9;
      for (PatchId p = 0; p < s.patch_count(); ++p) ASSERT_NEAR(r.H(p, Side::front, b), 1.0, h_tol) << p;
    }
  }
}

TEST(Photon, WhiteFurnaceReflectsEverythingAndIsIsotropicUnderASky) {
  const Scene s = canopy(2.0);
  OpticalTable t(BandSet({{"white", 550, {}}}));
  t.add(ComponentOptics::ground("soil", {1.0}));
  t.add(ComponentOptics::two_sided("leaf", {0.6}, {0.4}));
  const auto views = plane_sweep(180, -60, 60, 30);
  {
    const PhotonSolution r = trace(s, t, light(30, 0.25), {}, photons(1 << 14));
    EXPECT_NEAR(r.energy.albedo(0), 1.0, 1e-9);
    for (std::size_t c = 0; c < 2; ++c) EXPECT_EQ(r.energy.absorbed_fraction(c, 0), 0.0);
    EXPECT_EQ(r.energy.lost[0], 0.0);
    EXPECT_EQ(r.energy.unconverged[0], 0.0);
    EXPECT_NEAR(r.energy.closure(0), 0.0, 1e-9 * r.energy.incident[0]);
  }
  // Under an isotropic sky alone the radiance everywhere is the sky's: HDRF = 1 at every view.
  const PhotonSolution r = trace(s, t, light(30, 1.0), views, photons(1 << 15));
  for (const BrfView& v : r.brf) {
    EXPECT_NEAR(v.bands[0].brf, 1.0, 3 * v.bands[0].standard_error) << v.view.vza_deg;
    EXPECT_LT(v.bands[0].standard_error, 0.02);
  }
}

TEST(Photon, SingleHorizontalLeafOverBlackSoil) {
  // Inside the tile, and across its south-east corner (found through the images of the neighbouring tiles).
  for (const Vec3 centre : {Vec3{0.3, -0.2, 1.0}, Vec3{1.9, -1.95, 1.0}}) {
    Scene s(Tile::centred(4, 4));
    add_ground(s, s.add_component("soil"), 0.5);
    const PatchId leaf = s.add_disc(centre, {0, 0, 1}, 0.2, s.add_component("leaf"));
    OpticalTable t(BandSet({{"green", 557, {}}, {"nir", 867, {}}}));
    t.add(ComponentOptics::ground("soil", {0.0, 0.0}));
    t.add(ComponentOptics::two_sided("leaf", {0.1, 0.45}, {0.05, 0.40}));
    const PhotonSolution r = trace(s, t, light(30, 0.2), plane_sweep(180, -60, 60, 30), photons(1 << 18, 4096));
    const double a = s.patch(leaf).area, tile = s.tile().area();
    for (std::size_t b = 0; b < 2; ++b) {
      const double rho = t.find("leaf")->front.reflectance[b], tau = t.find("leaf")->front.transmittance[b];
      // Everything the leaf reflects reaches the sky: reflected = rho A_leaf E_h.
      EXPECT_NEAR(r.energy.reflected[b], rho * a, tol(r.albedo_stderr[b] * tile)) << centre.x;
      EXPECT_NEAR(r.energy.absorbed[1][b], (1 - rho - tau) * a, tol(r.absorbed_stderr[1][b] * tile)) << centre.x;
      EXPECT_NEAR(r.H(leaf, Side::front, b), 1.0, 0.02);
      EXPECT_EQ(r.H(leaf, Side::back, b), 0.0);
      // Seen from anywhere above, the leaf's top is all there is: BRF = rho A_leaf / A_tile.
      for (const BrfView& v : r.brf)
        EXPECT_NEAR(v.bands[b].brf, rho * a / tile, tol(v.bands[b].standard_error)) << v.view.vza_deg;
    }
    EXPECT_NEAR(r.sunlit[leaf], 1.0, 0.02);
  }
}

TEST(Photon, SingleScatteringMatchesTheTurbidMediumFormula) {
  // As in brf_test.cpp: disc leaves, spherical LAD (G = 1/2) over black soil, views away from the hotspot;
  // only first collisions are needed, so paths stop there.
  RandomCanopyParams p;
  p.tile = Tile::centred(4, 4);
  p.leaf_size = 0.025;
  p.leaves = std::size_t(std::llround(3.0 * 16 / (pi * p.leaf_size * p.leaf_size)));
  p.z_bottom = 0.5;
  p.z_top = 2.5;
  p.ground_facet = 0.5;
  const Scene s = make_random_canopy(p);
  const double lai = s.area_index(*s.find_component("leaf"));
  const double rho = 0.5143, tau = 0.4324;
  OpticalTable t(BandSet({{"nir", 867, {}}}));
  t.add(ComponentOptics::ground("soil", {0.0}));
  t.add(ComponentOptics::two_sided("leaf", {rho}, {tau}));
  PhotonOptions o = photons(1 << 18, 4096);
  o.max_scatterings = 1;
  const Illumination l = light(40, 0.0);
  const std::vector<ViewDirection> views = {{-65, 0}, {-30, 0}, {0, 180}, {65, 90}};
  const PhotonSolution r = trace(s, t, l, views, o);
  const Vec3 sd = l.sun_direction();
  for (const BrfView& v : r.brf) {
    const Vec3 vd = v.view.direction();
    // Q by midpoint quadrature over leaf normals uniform on the sphere.
    double q = 0;
    const int nt = 400, np = 800;
    for (int i = 0; i < nt; ++i) {
      const double z = -1 + (i + 0.5) * 2.0 / nt, sz = std::sqrt(1 - z * z);
      for (int j = 0; j < np; ++j) {
        const double phi = (j + 0.5) * 2 * pi / np;
        const Vec3 n{sz * std::cos(phi), sz * std::sin(phi), z};
        const double x = dot(n, sd), y = dot(n, vd);
        q += std::abs(x * y) * (x * y > 0 ? rho : tau);
      }
    }
    q /= double(nt) * np;
    const double g = 0.5, expected = q / (g * vd.z + g * sd.z) * (1 - std::exp(-lai * g * (1 / sd.z + 1 / vd.z)));
    EXPECT_NEAR(v.bands[0].single_leaf, expected, 0.03 * expected + 3 * v.bands[0].standard_error) << v.view.vza_deg;
    EXPECT_EQ(v.bands[0].multiple, 0.0);
    std::printf("photon single scattering vza %+5.1f vaa %5.1f: %.4f +- %.4f, turbid %.4f (%+.2f%%)\n", v.view.vza_deg,
                v.view.vaa_deg, v.bands[0].single_leaf, v.bands[0].standard_error, expected,
                100 * (v.bands[0].single_leaf / expected - 1));
  }
}

TEST(Photon, ResultsDoNotDependOnThreadCount) {
  const Scene s = canopy(1.5, 1.5);
  const auto views = plane_sweep(180, -60, 60, 20);
  set_thread_count(1);
  const PhotonSolution one = trace(s, paper_optics(), light(45, 0.2), views, photons(1 << 14, 512));
  set_thread_count(2);
  const PhotonSolution two = trace(s, paper_optics(), light(45, 0.2), views, photons(1 << 14, 512));
  set_thread_count(0);
  EXPECT_EQ(one.irradiance, two.irradiance);
  EXPECT_EQ(one.energy.reflected, two.energy.reflected);
  EXPECT_EQ(one.energy.absorbed, two.energy.absorbed);
  ASSERT_EQ(one.brf.size(), two.brf.size());
  for (std::size_t v = 0; v < one.brf.size(); ++v)
    for (std::size_t b = 0; b < 4; ++b) {
      EXPECT_EQ(one.brf[v].bands[b].brf, two.brf[v].bands[b].brf);
      EXPECT_EQ(one.brf[v].bands[b].standard_error, two.brf[v].bands[b].standard_error);
    }
  // Another stream is another, independent replicate.
  PhotonOptions o = photons(1 << 14, 512);
  o.stream = 1;
  const PhotonSolution other = trace(s, paper_optics(), light(45, 0.2), views, o);
  EXPECT_NE(other.energy.reflected, one.energy.reflected);
}

namespace {

// Radiosity (with its BRF sensor) and photons on the same scene and optics, for each light: every band and
// view within 3 combined standard errors or 1% of the BRF, whichever is larger; albedo and absorbed fraction
// per component within 0.5% of the incident flux (0.005). Any scene: a random canopy here, the paper's aspen
// stands when they exist.
void expect_solvers_agree(const Scene& s, const OpticalTable& t, const std::vector<Illumination>& lights,
                          const std::vector<ViewDirection>& views, const RadiosityOptions& ro,
                          const BrfSensorOptions& so, const PhotonOptions& po) {
  const auto rc = make_ray_caster(s);
  RadiositySolver solver(s, *rc, ro);
  const BandSet& bands = t.bands();
  for (const Illumination& l : lights) {
    std::printf("sun zenith %g, diffuse fraction %g\n", l.sun_zenith_deg, l.diffuse_fraction);
    const RadiositySolution rad = solver.solve(t, l);
    ASSERT_TRUE(rad.converged);
    const auto brf_rad = compute_brf(s, *rc, t, rad, l, views, so);
    const PhotonSolution pho = trace_photons(s, *rc, t, l, views, po);
    std::printf("photon: %llu photons, %llu collisions, %llu path + %llu visibility rays, %.1f s\n",
                (unsigned long long)pho.photons, (unsigned long long)pho.collisions, (unsigned long long)pho.path_rays,
                (unsigned long long)pho.visibility_rays, pho.seconds);
    double worst = 0, worst_rel = 0;
    for (const SolverComparison& c : compare_solvers(brf_rad, pho.brf)) {
      const double rel = c.difference / c.brf_photon;
      std::printf("%-6s vza %+5.1f: radiosity %.5f photon %.5f diff %+.5f (%+.2f%%, %.2f sigma, se %.5f)\n",
                  bands[c.band].name.c_str(), c.view.vza_deg, c.brf_radiosity, c.brf_photon, c.difference, 100 * rel,
                  c.sigmas(), c.combined_stderr);
      worst = std::max(worst, c.sigmas());
      worst_rel = std::max(worst_rel, std::abs(rel));
      EXPECT_LE(std::abs(c.difference), std::max(3 * c.combined_stderr, 0.01 * c.brf_photon))
          << bands[c.band].name << " vza " << c.view.vza_deg;
    }
    std::printf("BRF: worst %.2f combined standard errors, worst relative difference %.2f%%\n", worst, 100 * worst_rel);
    for (std::size_t b = 0; b < bands.size(); ++b) {
      const double ar = rad.energy.albedo(b), ap = pho.energy.albedo(b);
      std::printf("%-6s albedo %.5f / %.5f +- %.5f (%+.5f)", bands[b].name.c_str(), ar, ap, pho.albedo_stderr[b],
                  ar - ap);
      EXPECT_NEAR(ar, ap, 0.005) << bands[b].name;
      for (std::size_t c = 0; c < s.components().size(); ++c) {
        const double xr = rad.energy.absorbed_fraction(c, b), xp = pho.energy.absorbed_fraction(c, b);
        std::printf("; %s %.5f / %.5f +- %.5f (%+.5f)", s.components()[c].c_str(), xr, xp, pho.absorbed_stderr[c][b],
                    xr - xp);
        EXPECT_NEAR(xr, xp, 0.005) << bands[b].name << " " << s.components()[c];
      }
      // The photons' budget closes within its noise (the roulette conserves energy on average).
      const double closure = pho.energy.closure(b) / pho.energy.incident[b];
      std::printf("; photon closure %+.1e\n", closure);
      EXPECT_LT(std::abs(closure),
                5 * std::hypot(pho.albedo_stderr[b], pho.absorbed_stderr[0][b], pho.absorbed_stderr[1][b]));
    }
  }
}

}  // namespace

TEST(Photon, AgreesWithRadiosityOnARandomCanopyWithTable1Optics) {
  // The radiosity solution has Monte Carlo noise of its own that its BRF standard error leaves out: that of
  // the form factors and of the sunlit fractions (at the defaults, 64 rays per side and 16 sun samples, about
  // 0.3% in the NIR BRF from seed to seed, more than the photons' error). More rays make it negligible here.
  const Scene s = canopy(2.0);
  RadiosityOptions ro;
  ro.form_factors.rays_per_side = 1024;
  ro.sun_samples = 256;
  BrfSensorOptions so;
  so.rays_per_view = 1 << 17;
  expect_solvers_agree(s, paper_optics(), {light(45, 0.0), light(30, 0.3)}, plane_sweep(180, -60, 60, 15), ro, so,
                       photons(1 << 18, 4096));
}

namespace {

const char* experiment_text = R"(seed: 3
bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}
  soil: {reflectance: [0.19, 0.56]}
scene:
  tile: [1.0, 1.0]
  random_leaves: {lai: 1.0, size: 0.05, layer: [0.3, 1.0]}
  ground: {facet: 0.25}
sun: {zenith: 30, azimuth: 180}
radiosity: {rays_per_side: 16}
sensor: {zenith: {from: -60, to: 60, step: 30}, rays: 256}
)";

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string error_of(const std::string& text) {
  try {
    parse_experiment(text, "x.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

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
  EXPECT_NE(error_of(base + "solver: fast\n").find("'fast' is not radiosity, photon or both"), std::string::npos);
  EXPECT_NE(error_of(base + "photon: {photon: 10}\n").find("unknown key"), std::string::npos);
  EXPECT_NE(error_of(base + "photon: {photons_per_batch: 4}\n").find("photons_per_batch"), std::string::npos);
  std::string perspective = base;
  perspective.replace(perspective.find("sensor: {"), 9, "sensor: {type: perspective, ");
  EXPECT_NE(error_of(perspective + "solver: both\n").find("orthographic"), std::string::npos);
  EXPECT_NE(error_of(base + "solver: photon\nimages: [{zenith: 0, band: red, width: 16}]\n").find("images"),
            std::string::npos);
}

TEST(Photon, RunWithBothSolversWritesTheComparison) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("sylva_photon_run_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string photon = "photon: {photons: 8192, photons_per_batch: 512}\n";
  const RunResult both = run_experiment(
      parse_experiment(std::string(experiment_text) + "solver: both\n" + photon, "x.yaml"), {out / "both"});
  ASSERT_TRUE(both.photon.has_value());
  for (const char* f : {"brf.csv", "fractions.csv", "energy.csv", "patches.csv", "scene.ply", "brf_photon.csv",
                        "energy_photon.csv", "patches_photon.csv", "compare.csv", "compare.png", "run.json"})
    EXPECT_TRUE(fs::exists(out / "both" / f)) << f;
  const std::string compare = read(out / "both" / "compare.csv");
  EXPECT_EQ(compare.substr(0, compare.find('\n')), "band,vza,brf_radiosity,brf_photon,difference,combined_stderr");
  EXPECT_EQ(std::count(compare.begin(), compare.end(), '\n'), 1 + 2 * 5);
  EXPECT_NE(compare.find("\nnir,-60,"), std::string::npos);
  EXPECT_NE(read(out / "both" / "energy_photon.csv").find("albedo_stderr"), std::string::npos);
  EXPECT_NE(read(out / "both" / "run.json").find("\"visibility_rays\""), std::string::npos);

  // Photons alone: the same photon results (same seed and stream) as the main tables; no radiosity.
  const RunResult alone = run_experiment(
      parse_experiment(std::string(experiment_text) + "solver: photon\n" + photon, "x.yaml"), {out / "photon"});
  EXPECT_EQ(read(out / "photon" / "brf.csv"), read(out / "both" / "brf_photon.csv"));
  EXPECT_EQ(read(out / "photon" / "energy.csv"), read(out / "both" / "energy_photon.csv"));
  EXPECT_FALSE(fs::exists(out / "photon" / "fractions.csv"));
  EXPECT_FALSE(fs::exists(out / "photon" / "compare.csv"));
  EXPECT_EQ(alone.radiosity.residual.size(), 2u);
  fs::remove_all(out);
}

TEST(Photon, AgreesWithRadiosityOnThePapersScenes) {
  // The acceptance of the photon solver on the study's two 4 m scenes, with the radiosity sensor's final
  // gather (its default): without it, radiosity's NIR BRF is 1.0-1.2% above the photons' at a few views,
  // because it takes each seen leaf's mean multiple scattering (docs/photon.md). About 3-4 minutes.
  for (const char* file : {"paper-aspen-soil.yaml", "paper-aspen-grass.yaml"}) {
    std::printf("%s\n", file);
    Experiment x = load_experiment(std::filesystem::path(SYLVA_SOURCE_DIR) / "examples" / file);
    x.radiosity.form_factors.rays_per_side = 256;
    x.radiosity.sun_samples = 64;
    expect_solvers_agree(x.scene, x.optics, {x.light}, x.views, x.radiosity, x.sensor, photons(1 << 18, 4096));
  }
}
