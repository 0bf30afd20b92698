// Porous simplified crowns (crowns/porous_caster.hpp): the gap fraction that ray casting gives through a
// crown against Beer's law over the crown's chords, and the energy budget of scenes of porous crowns.
// Tolerances from the sample counts: n Bernoulli trials of probabilities p_i have a count of mean sum p_i
// and variance sum p_i (1 - p_i); the tests allow 4 standard deviations.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sylva/core/angles.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/crowns/crown.hpp>
#include <sylva/crowns/porous_caster.hpp>
#include <sylva/experiment/assembly/crowns_file.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/photon/compare.hpp>
#include <sylva/photon/tracer.hpp>
#include <sylva/radiosity/solver.hpp>
#include <sylva/scene/ground.hpp>
#include <sylva/sensors/brf.hpp>

#include "support/fixtures.hpp"

using namespace sylva;

namespace {

struct OneCrown {
  Scene scene{Tile::centred(20, 20)};
  std::shared_ptr<CrownSet> set = std::make_shared<CrownSet>();
  std::unique_ptr<RayCaster> caster;
  // element: the gap field's element size; 0 (the default) for trials drawn per ray, whose rules the
  // tests below check ray by ray along one line.
  OneCrown(double leaf_area, const char* lad = "spherical", int shells = 1, double element = 0) {
    CrownSpec s;
    s.leaf_area = leaf_area;
    s.shells = shells;
    s.element_size = element;
    s.trunk_radius = 0;
    s.rings = 12;
    s.segments = 24;
    s.lad = LeafAngleDistribution::named(lad);
    set->add(scene, s);
    caster = make_porous_caster(make_ray_caster(scene, {.periodic = false}), scene, set, 11);
  }
  const Crown& crown() const { return set->crowns()[0]; }
};

// Parallel rays along -d over a square grid covering the crown's projection.
template <typename Fn>
void rays_through(const Crown& c, const Vec3& d, int n, Fn&& fn) {
  const Frame f = Frame::from_normal(d);
  const Vec3 o = c.envelope.shape().centre;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = -2.5 + 5.0 * (i + 0.5) / n, v = -2.5 + 5.0 * (j + 0.5) / n;
      Ray r;
      r.origin = o + d * 10.0 + f.s * u + f.t * v;
      r.direction = -d;
      fn(r, c.envelope.chord(r.origin, d));
    }
}
// A ray that left the crown: neither stopped by a facet nor returned to the side it left.
bool escaped(const Hit& h) { return !h.hit() && h.kind != HitKind::returned; }
}  // namespace

TEST(PorousCrown, GapFractionIsBeersLawOverTheChords) {
  // With the frozen gap field of 1 cm elements: its cells' diagonal (1.2 cm) is below the rays' spacing
  // (2.5 cm), so no two rays share a trial and the binomial tolerance holds.
  for (const char* lad : {"spherical", "erectophile"})
    for (double favd : {0.3, 1.5}) {
      OneCrown one(1.0, lad);
      const double leaf_area = favd * one.crown().envelope.volume();
      // Two nested shells (the default of experiment files) for one LAD: four crossings per line.
      OneCrown st(leaf_area, lad, lad[0] == 's' ? 2 : 1, 0.01);
      for (double zen : {0.0, 45.0, 80.0}) {
        const Vec3 d = direction_from_angles(radians(zen), radians(30));
        double expected = 0, variance = 0;
        int passed = 0, crossing = 0, occluded_mismatch = 0;
        rays_through(st.crown(), d, 200, [&](const Ray& r, double s) {
          if (s <= 0) return;
          ++crossing;
          const double p = std::exp(-st.crown().g(d) * st.crown().favd * s);
          expected += p;
          variance += p * (1 - p);
          const bool through = !st.caster->intersect(r).hit();
          passed += through;
          occluded_mismatch += st.caster->occluded(r) == through;  // the same trials both ways
        });
        ASSERT_GT(crossing, 8000);
        EXPECT_NEAR(passed, expected, 4 * std::sqrt(variance) + 1) << lad << " favd " << favd << " zenith " << zen;
        std::printf("%s favd %.1f zenith %2.0f: %d of %d rays passed, Beer's law %.1f\n", lad, favd, zen, passed,
                    crossing, expected);
        EXPECT_EQ(occluded_mismatch, 0);
      }
    }
}

TEST(PorousCrown, OneChordRepeated) {
  OneCrown st(15.0);
  const Crown& c = st.crown();
  const Vec3 d = direction_from_angles(radians(60), radians(200));
  const Vec3 o = c.envelope.shape().centre + Vec3{0.3, -0.2, 0.4};
  const double s = c.envelope.chord(o, d), p = c.gap(d, s);
  ASSERT_GT(s, 1.0);
  const int n = 40000;
  int passed = 0;
  for (int k = 0; k < n; ++k) {
    Ray r;
    r.origin = o + d * (10.0 + 1e-4 * k);  // a different origin along the line: an independent trial
    r.direction = -d;
    passed += !st.caster->intersect(r).hit();
  }
  EXPECT_NEAR(double(passed) / n, p, 4 * std::sqrt(p * (1 - p) / n));
  EXPECT_NEAR(p, std::exp(-0.5 * c.favd * s), 1e-3);

  // With the frozen gap field the line's outcome is the line's: every ray along it agrees, both ways.
  OneCrown frozen(15.0, "spherical", 1, 0.05);
  int agree = 0;
  Ray first;
  first.origin = o + d * 10.0;
  first.direction = -d;
  const bool through = !frozen.caster->intersect(first).hit();
  for (int k = 0; k < 1000; ++k) {
    Ray r;
    r.origin = o + d * (10.0 + 1e-4 * k);
    r.direction = -d;
    Ray back;
    back.origin = o - d * (10.0 + 1e-4 * k);
    back.direction = d;
    agree += (!frozen.caster->intersect(r).hit()) == through && (!frozen.caster->intersect(back).hit()) == through;
  }
  EXPECT_EQ(agree, 1000);
}

// A facet's interception along d at a point: a = 1 - exp(-G FAVD s / 2), s the chord of the line.
static double layer(const Crown& c, const Vec3& x, const Vec3& d) { return 1 - c.gap(d, 0.5 * c.envelope.chord(x, d)); }

TEST(PorousCrown, LightFromInsideCrossesTheCrownWithTheFarLayersGap) {
  // Rays leaving the inner side of a facet leave it with a, then stop on the inner side of the far facet
  // with a again or pass out of the crown; the rest return to the facet, for nothing to stay trapped.
  OneCrown st(10.0);
  const Crown& c = st.crown();
  const PatchId f = c.first_facet + 40;
  const SurfacePoint sp = st.scene.sample_point(f, 0.3, 0.3);
  const Frame fr = Frame::from_normal(-sp.normal);
  for (const Vec3 local : {Vec3{0, 0, 1}, normalize(Vec3{0.6, 0.2, 0.5})}) {
    const Vec3 dir = fr.to_world(local);
    const double a = layer(c, sp.position, dir);
    ASSERT_GT(a, 0.1);
    const int n = 20000;
    int out = 0, far = 0, returned = 0;
    for (int k = 0; k < n; ++k) {
      SurfacePoint q = sp;
      q.position = sp.position + sp.normal * (1e-9 * k);
      const Ray ray = Ray::leaving(q, dir);
      const Hit h = st.caster->intersect(ray);
      if (h.kind == HitKind::returned) {
        ++returned;
        EXPECT_EQ(h.patch, f);
        EXPECT_EQ(h.side, Side::back);
      } else if (escaped(h)) {
        ++out;
      } else {
        ASSERT_TRUE(h.hit());
        ++far;
        EXPECT_EQ(h.side, Side::back);
        EXPECT_EQ(st.set->crown_of_facet(h.patch), 0u);
        EXPECT_NEAR(h.distance, c.envelope.exit_distance(sp.position, dir), 1e-4);
      }
    }
    const auto near = [&](int count, double p) {
      EXPECT_NEAR(double(count) / n, p, 4 * std::sqrt(p * (1 - p) / n) + 1e-3) << local.x;
    };
    near(returned, 1 - a);
    near(far, a * a);
    near(out, a * (1 - a));
  }
}

TEST(PorousCrown, LightFromAnOverlappingCrownCrossesTheOtherWithItsGap) {
  // Two overlapping crowns: light leaving a facet of one that lies inside the other leaves with that
  // facet's a, then passes the other's far side with that side's 1 - a.
  Scene scene(Tile::centred(20, 20));
  auto set = std::make_shared<CrownSet>();
  for (double x : {0.0, 1.0}) {
    CrownSpec s;
    s.base = {x, 0, 0};
    s.leaf_area = 12;
    s.trunk_radius = 0;
    s.element_size = 0;  // trials per ray: the test draws them along one line
    set->add(scene, s);
  }
  const auto caster = make_porous_caster(make_ray_caster(scene, {.periodic = false}), scene, set, 2);
  const Crown& a = set->crowns()[0];
  const Crown& b = set->crowns()[1];
  // A facet of crown 0 on its east side, inside crown 1.
  PatchId f = no_patch;
  for (PatchId p = a.first_facet; p < a.end_facet && f == no_patch; ++p)
    if (scene.patch(p).normal.x > 0.9 && b.envelope.contains(scene.patch(p).centroid)) f = p;
  ASSERT_NE(f, no_patch);
  const SurfacePoint sp = scene.sample_point(f, 0.5, 0.5);
  const Vec3 d = sp.normal;  // out of crown 0, east through crown 1
  const double ahead = b.envelope.exit_distance(sp.position, d), whole = b.envelope.chord(sp.position, d);
  ASSERT_GT(whole, ahead + 0.1);
  const int n = 40000;
  int out = 0;
  for (int k = 0; k < n; ++k) {
    SurfacePoint q = sp;
    q.position.y += 1e-7 * (k % 400);
    q.position.z += 1e-7 * (k / 400);
    out += escaped(caster->intersect(Ray::leaving(q, d)));
  }
  const double expected = layer(a, sp.position, d) * b.gap(d, 0.5 * whole);
  EXPECT_NEAR(double(out) / n, expected, 4 * std::sqrt(0.25 / n) + 2e-3);
}

TEST(PorousCrown, EmissionOfAnOuterSideIsWeightedByWhatItWouldIntercept) {
  // A ray leaving a facet's outer side along d escapes with a(d), else it is returned to the facet's front.
  OneCrown st(8.0);
  const Crown& c = st.crown();
  const PatchId f = c.first_facet + 40;
  const SurfacePoint sp = st.scene.sample_point(f, 0.5, 0.5);
  const Frame fr = Frame::from_normal(sp.normal);
  for (const Vec3 local : {Vec3{0, 0, 1}, normalize(Vec3{0.9, 0, 0.3}), normalize(Vec3{-0.5, 0.7, 0.2})}) {
    const Vec3 d = fr.to_world(local);
    const double a = layer(c, sp.position, d);
    const int n = 20000;
    int left = 0, returned = 0;
    for (int k = 0; k < n; ++k) {
      SurfacePoint q = sp;
      q.position = sp.position + sp.normal * (1e-9 * k);
      const Ray ray = Ray::leaving(q, d);
      const Hit h = st.caster->intersect(ray);
      if (escaped(h))
        ++left;
      else
        returned += h.kind == HitKind::returned && h.patch == f && h.side == Side::front;
    }
    EXPECT_EQ(left + returned, n);
    EXPECT_NEAR(double(left) / n, a, 4 * std::sqrt(a * (1 - a) / n) + 1e-3);
  }
}

TEST(PorousCrown, DirectLightOnAFacetIsWhatItIntercepts) {
  // The shadow query from a facet toward the sun succeeds with a along the sun's line from an outer side,
  // and with a (1 - a) from an inner side (the near facet passes the light first).
  OneCrown st(20.0);
  const Crown& c = st.crown();
  const Vec3 sun = direction_from_angles(radians(30), radians(180));
  int checked_outer = 0, checked_inner = 0;
  for (PatchId f = c.first_facet; f < c.end_facet; f += 7) {
    const SurfacePoint sp = st.scene.sample_point(f, 0.4, 0.6);
    const bool outer = dot(sp.normal, sun) > 0;
    const double a = layer(c, sp.position, sun);
    const double expected = outer ? a : a * (1 - a);
    const int n = 4000;
    int lit = 0;
    for (int k = 0; k < n; ++k) {
      SurfacePoint q = sp;
      q.position.z += 1e-9 * k;
      lit += !st.caster->occluded(Ray::leaving(q, sun));
    }
    EXPECT_NEAR(double(lit) / n, expected, 4 * std::sqrt(expected * (1 - expected) / n) + 2e-3) << f;
    ++(outer ? checked_outer : checked_inner);
  }
  EXPECT_GT(checked_outer, 5);
  EXPECT_GT(checked_inner, 5);
}

namespace {
// A periodic 8 m stand of four porous crowns over soil (shells as given), two bands, under a sun at 40
// degrees; the porous trials drawn from seed 5.
RadiativeScene porous_stand(double lai, int shells) {
  Scene scene(Tile::centred(8, 8));
  auto set = std::make_shared<CrownSet>();
  for (const Vec3& p : {Vec3{-2, -2, 0}, Vec3{2, -1.5, 0}, Vec3{-1.5, 2, 0}, Vec3{1.8, 2.2, 0}}) {
    CrownSpec s;
    s.base = p;
    s.height = 6;
    s.crown_base = 2;
    s.horizontal_radius = 1.3;
    s.leaf_area = lai * 64 / 4;
    s.shells = shells;
    set->add(scene, s);
  }
  add_ground(scene, scene.add_component("soil"), 0.25, 0.0);
  OpticalTable optics{BandSet({{"red", 671, {}}, {"nir", 867, {}}})};
  optics.add(ComponentOptics::two_sided("leaf", BandValues({0.07, 0.51}), BandValues({0.03, 0.43})));
  optics.add(ComponentOptics::opaque("bark", BandValues({0.2, 0.5})));
  optics.add(ComponentOptics::ground("soil", BandValues({0.19, 0.56})));
  Illumination l;
  l.sun_zenith_deg = 40;
  return RadiativeScene(std::move(scene), std::move(optics), l, std::move(set), 5);
}
}  // namespace

TEST(PorousCrown, RadiosityAndPhotonsAgree) {
  // The two solvers share only the porous caster: radiosity sums the returns to a facet as a geometric
  // series (1 / (1 - f)), the photons are emitted again one by one. BRF within 3 combined standard
  // errors or 3% (the BRF sensor takes a porous facet's multiple scattering as its patch mean, the
  // photons see it point by point), albedo and absorption within 0.005 of the incident flux.
  const RadiativeScene world = porous_stand(1.0, 2);
  ASSERT_TRUE(world.has_porous_crowns());
  RadiosityOptions ro;
  ro.sun_samples = 64;
  RadiositySolver solver(ro);
  const RadiativeSolution rad = solver.solve(world);
  ASSERT_TRUE(rad.radiosity.has_value());
  ASSERT_TRUE(rad.radiosity->converged);
  ASSERT_FALSE(rad.re_emission.empty());
  const auto views = plane_sweep(180, -60, 60, 20);
  BrfSensorOptions so;
  so.rays_per_view = 16384;
  const auto brf = compute_brf(world, rad, views, so);
  PhotonOptions po;
  po.photons = 1 << 18;
  const RadiativeSolution pho = trace_photons(world, views, po);
  ASSERT_EQ(pho.brf_estimates.size(), views.size());
  for (const SolverComparison& c : compare_solvers(brf, pho.brf_estimates)) {
    std::printf("band %zu vza %+3.0f: radiosity %.5f photons %.5f (%.2f sigma)\n", c.band, c.view.vza_deg,
                c.brf_radiosity, c.brf_photon, c.sigmas());
    EXPECT_LE(std::abs(c.difference), std::max(3 * c.combined_stderr, 0.03 * c.brf_photon))
        << c.band << " " << c.view.vza_deg;
  }
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_NEAR(rad.energy.albedo(b), pho.energy.albedo(b), 0.005) << b;
    for (std::size_t c = 0; c < world.geometry().components().size(); ++c)
      EXPECT_NEAR(rad.energy.absorbed_fraction(c, b), pho.energy.absorbed_fraction(c, b), 0.005) << b << " " << c;
  }
}

TEST(PorousCrown, EnergyClosesAndTheSunIsCountedOnce) {
  // A periodic stand of porous crowns over soil: absorbed + reflected = incident to round-off, and the
  // sun the patches receive equals the sun that falls on the tile (light intercepted by a facet does not
  // also reach the ground, nor light passed through a crown its far side).
  for (double lai : {0.3, 3.0})
    for (int shells : {1, 3}) {
      const RadiativeScene world = porous_stand(lai, shells);
      ASSERT_TRUE(world.has_porous_crowns());
      RadiosityOptions o;
      o.sun_samples = 64;
      RadiositySolver solver(o);
      const RadiativeSolution r = solver.solve(world);
      for (std::size_t b = 0; b < 2; ++b) {
        EXPECT_NEAR(r.energy.closure(b) / r.energy.incident[b], 0.0, 1e-9);
        EXPECT_NEAR(r.energy.incident[b] / r.energy.nominal_incident[b], 1.0, 0.01) << "lai " << lai;
        double absorbed = 0;
        for (const auto& a : r.energy.absorbed) absorbed += a[b];
        // What the last order left unfollowed is below the solver's tolerance.
        EXPECT_NEAR((absorbed + r.energy.reflected[b]) / r.energy.incident[b], 1.0, 1e-5);
        std::printf("lai %.1f shells %d band %zu: incident / nominal %.5f, albedo %.4f\n", lai, shells, b,
                    r.energy.incident[b] / r.energy.nominal_incident[b], r.energy.albedo(b));
      }
    }
}

TEST(PorousCrown, ConvertedAspensMatchTheRealisticPlotInTheNir) {
  // The study's 4 m aspen plot, realistic (examples/paper-aspen-soil.yaml) and converted into porous crowns
  // (examples/paper-simplified-aspen.yaml): BRF RMSE over the 27 views of the principal plane, relative to
  // the realistic mean, within 10% in the NIR (docs/paper-simplified.md: 7%; the missing hotspot is half of
  // it). The runs' BRF standard errors in the NIR are 0.3% (realistic) and 0.8% (simplified) of the BRF on
  // average, 1.1% at most: the RMSE is not noise.
  std::vector<std::vector<BrfView>> runs;
  for (const char* file : {"paper-aspen-soil.yaml", "paper-simplified-aspen.yaml"}) {
    const Experiment x = load_experiment(std::filesystem::path(SYLVA_SOURCE_DIR) / "examples" / file);
    RadiositySolver solver(x.radiosity);
    const RadiativeSolution r = solver.solve(x.world);
    ASSERT_TRUE(r.radiosity.has_value()) << file;
    ASSERT_TRUE(r.radiosity->converged) << file;
    runs.push_back(compute_brf(x.world, r, x.views, x.sensor));
  }
  const auto& real = runs[0];
  const auto& simple = runs[1];
  ASSERT_EQ(real.size(), 27u);
  ASSERT_EQ(simple.size(), real.size());
  for (std::size_t b = 0; b < real[0].bands.size(); ++b) {
    double sq = 0, sq_off = 0, mean = 0;
    std::size_t hot = 0;
    for (std::size_t v = 0; v < real.size(); ++v) {
      const double d = simple[v].bands[b].brf - real[v].bands[b].brf;
      sq += d * d;
      mean += real[v].bands[b].brf / real.size();
      if (std::abs(real[v].view.vza_deg - 45) < 1e-9) hot = v;
      else sq_off += d * d;
    }
    const double rmse = std::sqrt(sq / real.size()) / mean;
    std::printf("band %zu: RMSE %.1f%% of the realistic mean %.4f (%.1f%% without the hotspot view); at the hotspot "
                "%.4f simplified, %.4f realistic\n",
                b, 100 * rmse, mean, 100 * std::sqrt(sq_off / (real.size() - 1)) / mean, simple[hot].bands[b].brf,
                real[hot].bands[b].brf);
    if (b == 3)
      EXPECT_LT(rmse, 0.10);  // NIR
    else
      EXPECT_LT(rmse, 0.25);  // visible (13-17%)
  }
}
