// Photon tracing throughput on the ray-casting benchmark's scene (a 20 m tile, 10^5 disc leaves over ground
// facets, bench/raycast): photons/s and rays/s of trace_photons, energy only and with the local estimates
// toward 27 views, against bare loops over the same ray caster: closest hits of sensor-like rays (as
// bench/raycast), closest hits of rays like the photons' scattered flights (from points on random patches,
// cosine-weighted about either side's normal), and occlusion rays like the local estimates' (from points on
// random patches toward views up to 65 degrees). Results: docs/performance.md, "Photon tracing".

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <sylva/core/angles.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/photon/tracer.hpp>
#include <sylva/radiative/radiative_scene.hpp>
#include <sylva/raycast/ray_caster.hpp>
#include <sylva/scene/random_canopy.hpp>
#include <vector>

using namespace sylva;

namespace {

constexpr std::size_t ray_count = 1 << 20;

struct Fixture {
  RadiativeScene world;  // sun at zenith 45, azimuth 180
  const RayCaster* caster = nullptr;
  std::vector<Ray> rays, scattered, visibility;

  Fixture() {
    Progress::set_default_mode(ProgressMode::Quiet);  // the tracer's progress lines would break up the table
    RandomCanopyParams p;
    p.tile = Tile::centred(20, 20);
    p.leaves = 100000;
    p.leaf_size = 0.03;
    p.z_bottom = 1;
    p.z_top = 5;
    p.ground_facet = 0.5;
    OpticalTable optics(BandSet({{"blue", 446, {}}, {"green", 557, {}}, {"red", 671, {}}, {"nir", 867, {}}}));
    // Table 1 of the aspen study.
    optics.add(ComponentOptics::ground("soil", {0.0506, 0.1455, 0.1880, 0.5624}));
    optics.add(ComponentOptics::two_sided("leaf", {0.0537, 0.1220, 0.0702, 0.5143}, {0.095, 0.081, 0.033, 0.4324}));
    world = RadiativeScene(make_random_canopy(p), std::move(optics), Illumination{});
    caster = &world.caster();
    const Scene& scene = world.geometry();
    Rng rng(1, 0);
    rays.resize(ray_count);
    for (Ray& r : rays) {
      const double zen = std::acos(1 - rng.uniform() * 0.5), az = 2 * pi * rng.uniform();
      r.origin = {rng.uniform(-10, 10), rng.uniform(-10, 10), 5.5};
      r.direction = -direction_from_angles(zen, az);
    }
    scattered.resize(ray_count);
    visibility.resize(ray_count);
    for (std::size_t i = 0; i < ray_count; ++i) {
      const PatchId p = rng.uniform_int(std::uint32_t(scene.patch_count()));
      const SurfacePoint sp = scene.sample_point(p, rng.uniform(), rng.uniform());
      const Vec3 n = rng.uniform() < 0.5 ? sp.normal : -sp.normal;
      const Vec3 c = sample_cosine_hemisphere(rng.uniform(), rng.uniform());
      scattered[i] = Ray::leaving(sp, Frame::from_normal(n).to_world(c));
      const double zen = radians(65) * rng.uniform(), az = 2 * pi * rng.uniform();
      visibility[i] = Ray::leaving(sp, direction_from_angles(zen, az));
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

const std::vector<Ray>& rays_of(const Fixture& f, int kind) {
  return kind == 0 ? f.rays : (kind == 1 ? f.scattered : f.visibility);
}

// state.range(0): 0 sensor-like rays, 1 scattered-like rays.
void bare_intersect(benchmark::State& state) {
  Fixture& f = fixture();
  const std::vector<Ray>& rays = rays_of(f, int(state.range(0)));
  std::size_t hits = 0;
  for (auto _ : state)
    for (const Ray& r : rays) hits += f.caster->intersect(r).hit();
  benchmark::DoNotOptimize(hits);
  state.counters["rays/s"] = benchmark::Counter(double(state.iterations() * rays.size()), benchmark::Counter::kIsRate);
}

// Visibility-like rays.
void bare_occluded(benchmark::State& state) {
  Fixture& f = fixture();
  std::size_t blocked = 0;
  for (auto _ : state)
    for (const Ray& r : f.visibility) blocked += f.caster->occluded(r);
  benchmark::DoNotOptimize(blocked);
  state.counters["rays/s"] =
      benchmark::Counter(double(state.iterations() * f.visibility.size()), benchmark::Counter::kIsRate);
}

// state.range(0): views (0 = energy only); state.range(1): threads.
void photons(benchmark::State& state) {
  Fixture& f = fixture();
  set_thread_count(int(state.range(1)));
  const std::vector<ViewDirection> views = state.range(0) ? plane_sweep(180, -65, 65, 5) : std::vector<ViewDirection>{};
  PhotonOptions o;
  o.photons = state.range(0) ? 1 << 14 : 1 << 17;
  o.photons_per_batch = 1024;
  std::uint64_t n = 0, rays = 0, collisions = 0;
  for (auto _ : state) {
    const RadiativeSolution s = trace_photons(f.world, views, o);
    n += s.photon->photons;
    rays += s.photon->path_rays + s.photon->visibility_rays;
    collisions += s.photon->collisions;
    benchmark::DoNotOptimize(s.energy.reflected.data());
  }
  set_thread_count(0);
  state.counters["photons/s"] = benchmark::Counter(double(n), benchmark::Counter::kIsRate);
  state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
  state.counters["collisions/photon"] = double(collisions) / double(n);
  state.counters["rays/photon"] = double(rays) / double(n);
}

}  // namespace

BENCHMARK(bare_intersect)->ArgName("scattered")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(bare_occluded)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(photons)
    ->ArgNames({"views", "threads"})
    ->Args({0, 1})
    ->Args({27, 1})
    ->Args({0, 2})
    ->Args({27, 2})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->UseRealTime();

BENCHMARK_MAIN();
