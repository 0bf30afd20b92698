// The radiosity solver on the study's 4 m aspen + grass scene at default quality: time of each stage,
// peak memory, and the form-factor ray rate against bare Embree loops over the same scene, in one run
// and one thread. The bare loops trace rays of the solver's kind (cosine-weighted from stratified points,
// side after side, 64 per side) in two ways: alone in space (rays stop at the scene's edge) and through
// the periodic tile (the tile's triangles plus copies of those crossing its walls, each ray cast one
// tile at a time, as any periodic Embree code must). The same rays go through our caster as well.
// Scenes of more than 300,000 patches (a forest stand: pass its experiment file) skip the full solve and
// the open-scene loops; their form factors take 8 rays per side unless `--rays-per-side K` says otherwise.
// The form factors are also built with two threads (wall time, and whether the hit lists are identical).
// Results: docs/performance.md.
// Usage: radiosity_bench [EXPERIMENT.yaml] [--rays-per-side K]

#include <embree3/rtcore.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <sylva/core/parallel.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/experiment/experiment.hpp>

using namespace sylva;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// CPU seconds of this process: with one thread, a rate that other programs on the machine do not skew.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct BareScene {
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene scene = rtcNewScene(device);
  ~BareScene() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
};

// The scene's triangles, and with `periodic` a copy of each wall-crossing triangle shifted into the tile.
void build(BareScene& b, const Scene& s, bool periodic) {
  std::vector<Vec3f> v;
  const Tile& t = s.tile();
  for (const Triangle& tri : s.triangles()) {
    Vec3f lo = s.vertices()[tri.v[0]], hi = lo;
    for (int k = 1; k < 3; ++k) {
      const Vec3f& p = s.vertices()[tri.v[k]];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), lo.z};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), hi.z};
    }
    for (int j = -1; j <= 1; ++j)
      for (int i = -1; i <= 1; ++i) {
        if ((i || j) && !periodic) continue;
        const float ox = float(i * t.size_x()), oy = float(j * t.size_y());
        if (lo.x + ox > t.x1 || hi.x + ox < t.x0 || lo.y + oy > t.y1 || hi.y + oy < t.y0) continue;
        for (int k = 0; k < 3; ++k) {
          const Vec3f& p = s.vertices()[tri.v[k]];
          v.push_back({p.x + ox, p.y + oy, p.z});
        }
      }
  }
  RTCGeometry g = rtcNewGeometry(b.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, v.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, v.size() / 3));
  for (std::size_t i = 0; i < v.size(); ++i) {
    vb[3 * i] = v[i].x;
    vb[3 * i + 1] = v[i].y;
    vb[3 * i + 2] = v[i].z;
    ib[i] = unsigned(i);
  }
  rtcCommitGeometry(g);
  rtcAttachGeometry(b.scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(b.scene);
}

struct BareRay {
  Vec3 o, d;
};

// One ray through the periodic tile with bare Embree: a query per tile column until a hit or the top.
bool trace_periodic(RTCScene sc, const Tile& t, double zlo, double zhi, Vec3 o, const Vec3& d) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  o = t.wrap(o);
  for (int wraps = 0; wraps < 1000; ++wraps) {
    const double inf = INFINITY;
    const double tx = d.x > 0 ? (t.x1 - o.x) / d.x : (d.x < 0 ? (t.x0 - o.x) / d.x : inf);
    const double ty = d.y > 0 ? (t.y1 - o.y) / d.y : (d.y < 0 ? (t.y0 - o.y) / d.y : inf);
    const double tz = d.z > 0 ? (zhi - o.z) / d.z : (d.z < 0 ? (zlo - o.z) / d.z : inf);
    const double texit = std::max(0.0, std::min({tx, ty, tz}));
    RTCRayHit rh;
    rh.ray = {float(o.x), float(o.y), float(o.z), 0.0f, float(d.x), float(d.y), float(d.z), 0.0f, float(texit), ~0u, 0, 0};
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(sc, &ctx, &rh);
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) return true;
    if (texit == tz) return false;
    o = o + d * texit;
    if (texit == tx) o.x = d.x > 0 ? t.x0 : t.x1;
    if (texit == ty) o.y = d.y > 0 ? t.y0 : t.y1;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  Progress::set_default_mode(ProgressMode::Quiet);
  set_thread_count(1);
  std::filesystem::path file = std::filesystem::path(SYLVA_SOURCE_DIR) / "examples/paper-aspen-grass.yaml";
  int rays_per_side = 0;  // 0: the experiment's
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rays-per-side" && i + 1 < argc) rays_per_side = std::atoi(argv[++i]);
    else file = a;
  }
  auto t0 = Clock::now();
  Experiment x = load_experiment(file);
  const double t_scene = seconds_since(t0);
  const Scene& s = x.world.geometry();
  // A large scene (a forest stand): no full solve in one thread; form factors with fewer rays per side.
  const bool large = s.patch_count() > 300'000;
  if (rays_per_side == 0) rays_per_side = large ? 8 : x.radiosity.form_factors.rays_per_side;
  t0 = Clock::now();
  const RayCaster& rc = x.world.caster();  // built on first use: here, timed
  const double t_build = seconds_since(t0);
  RadiativeSolution r;
  if (!large) {
    RadiositySolver solver(x.radiosity);
    r = solver.solve(x.world);
  }
  // The form factors again, alone, timed in CPU seconds (one thread), then in wall seconds with two.
  const std::vector<std::uint8_t> emits(2 * s.patch_count(), 1);
  FormFactorOptions fo = x.radiosity.form_factors;
  fo.rays_per_side = rays_per_side;
  double c0 = cpu_seconds();
  t0 = Clock::now();
  const FormFactors ff = FormFactors::build(x.world, fo, emits);
  const double ff_rate = double(ff.total_rays()) / (cpu_seconds() - c0);
  const double wall1 = seconds_since(t0);
  set_thread_count(2);
  t0 = Clock::now();
  const FormFactors ff2 = FormFactors::build(x.world, fo, emits);
  const double wall2 = seconds_since(t0);
  set_thread_count(1);
  bool same = ff.total_rays() == ff2.total_rays();
  for (std::uint32_t side = 0; same && side < ff.side_count(); ++side) {
    const auto a = ff.incoming(side), b = ff2.incoming(side);
    same = ff.sky_hits(side) == ff2.sky_hits(side) && a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
  }

  // Rays of the solver's kind: 64 per side, stratified points and cosine directions, over up to 40,000
  // sides spread evenly through the scene's patch order.
  constexpr int per_side = 64;
  const std::size_t all_sides = 2 * s.patch_count();
  const std::size_t sides = std::min<std::size_t>(all_sides, 40'000);
  const std::size_t stride = all_sides / sides;
  std::vector<BareRay> bare;
  std::vector<Ray> ours;
  bare.reserve(sides * per_side);
  ours.reserve(sides * per_side);
  std::vector<Point2> pts(per_side), dirs(per_side);
  std::vector<SurfacePoint> points(per_side);
  for (std::size_t i = 0; i < sides; ++i) {
    const std::size_t side = i * stride;
    Rng rng = Rng::for_task(7, side);
    stratified_2d(rng, 8, 8, pts);
    stratified_2d(rng, 8, 8, dirs);
    s.sample_points(PatchId(side / 2), pts, points);
    for (int k = 0; k < per_side; ++k) {
      const Vec3 n = (side & 1) ? -points[k].normal : points[k].normal;
      const Vec3 d = Frame::from_normal(n).to_world(sample_cosine_hemisphere(dirs[k].x, dirs[k].y));
      bare.push_back({points[k].position + n * 1e-4, d});
      ours.push_back(Ray::leaving(points[k], d));
    }
  }
  const std::size_t n = bare.size();

  const Bounds bb = s.bounds();
  const double eps = 1e-5 * std::max({bb.hi.x - bb.lo.x, bb.hi.y - bb.lo.y, bb.hi.z - bb.lo.z, 1.0});
  std::size_t hits_alone = 0, hits_periodic = 0;
  double bare_alone = 0, bare_periodic = 0;
  if (!large) {
    BareScene b;
    build(b, s, false);
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    c0 = cpu_seconds();
    for (const BareRay& br : bare) {
      RTCRayHit rh;
      rh.ray = {float(br.o.x), float(br.o.y), float(br.o.z), 0.0f, float(br.d.x), float(br.d.y), float(br.d.z), 0.0f, INFINITY, ~0u, 0, 0};
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(b.scene, &ctx, &rh);
      hits_alone += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
    bare_alone = n / (cpu_seconds() - c0);
  }
  {
    BareScene b;
    build(b, s, true);
    c0 = cpu_seconds();
    for (const BareRay& br : bare) hits_periodic += trace_periodic(b.scene, s.tile(), bb.lo.z - eps, bb.hi.z + eps, br.o, br.d);
    bare_periodic = n / (cpu_seconds() - c0);
  }
  auto rate_of = [&](const RayCaster& c, std::size_t& hit_count) {
    hit_count = 0;
    const double t = cpu_seconds();
    for (const Ray& ray : ours) hit_count += c.intersect(ray).hit();
    return n / (cpu_seconds() - t);
  };
  std::size_t ours_alone_hits = 0, ours_periodic_hits = 0;
  const double ours_alone = large ? 0.0 : rate_of(*x.world.make_caster({.periodic = false}), ours_alone_hits);
  const double ours_periodic = rate_of(rc, ours_periodic_hits);

  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("scene %s: %zu patches, %zu triangles (built in %.2f s, ray caster %.2f s)\n", file.filename().c_str(),
              s.patch_count(), s.triangles().size(), t_scene, t_build);
  if (!large)
    std::printf("form factors: %.3g rays in %.2f s, sunlit %.2f s, iteration %.2f s (%d orders), hit lists %.1f MB\n",
                double(r.radiosity->form_factor_rays), r.radiosity->seconds_form_factors, r.radiosity->seconds_sun,
                r.radiosity->seconds_iteration, r.radiosity->iterations, r.radiosity->form_factor_bytes / 1e6);
  std::printf("%zu rays of the solver's kind from %zu sides (every %zu-th), one thread (rays per CPU second):\n", n, sides, stride);
  if (!large)
    std::printf("  alone in space:    bare Embree %.3g (%.0f%% hit), our caster %.3g: ratio %.2f\n", bare_alone,
                100.0 * hits_alone / n, ours_alone, ours_alone / bare_alone);
  std::printf("  periodic tile:     bare Embree %.3g (%.0f%% hit), our caster %.3g (%.0f%% hit): ratio %.2f\n", bare_periodic,
              100.0 * hits_periodic / n, ours_periodic, 100.0 * ours_periodic_hits / n, ours_periodic / bare_periodic);
  std::printf("  form factors (all %.3g rays, %d per side, with sampling and hit lists) %.3g: ratio %.2f to bare periodic",
              double(ff.total_rays()), rays_per_side, ff_rate, ff_rate / bare_periodic);
  if (!large) std::printf(", %.2f to bare alone in space", ff_rate / bare_alone);
  std::printf("\nform factors, wall: %.2f s with 1 thread, %.2f s with 2: %.2fx; hit lists %s\n", wall1, wall2,
              wall1 / wall2, same ? "identical" : "DIFFERENT");
  std::printf("peak memory %.0f MB\n", ru.ru_maxrss / 1024.0);
  return 0;
}
