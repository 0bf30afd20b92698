#include <sylva/radiosity/sunlit.hpp>

#include <atomic>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/radiosity/form_factors.hpp>
#include <sylva/radiosity/partition.hpp>

namespace sylva {

DirectSun compute_direct_sun(const RadiativeScene& world, int samples, std::uint64_t seed, Progress* progress,
                             const PatchPartition* partition) {
  const Scene& scene = world.geometry();
  const RayCaster& caster = world.caster();
  const Vec3 sun = world.light().sun_direction();
  if (samples < 1 || samples > 1 << 20) throw InputError(fmt::format("sun samples per patch {} is outside [1, 2^20]", samples));
  const std::size_t n = scene.patch_count();
  DirectSun d;
  d.sunlit.assign(n, 0.0f);
  d.cos_front.assign(n, 0.0);
  d.cos_back.assign(n, 0.0);
  // Plain ints, not a structured binding: lambdas below use them (clang 14 cannot capture bindings).
  const std::pair<int, int> grid = stratified_grid(samples);
  const int nx = grid.first, ny = grid.second;
  const int m = nx * ny;
  std::atomic<std::uint64_t> cast{0};
  // Patches near each other in turn; over several ranks, this rank's.
  const std::vector<PatchId> own_order = partition ? std::vector<PatchId>() : spatial_patch_order(scene);
  const std::span<const PatchId> order = partition ? partition->order() : std::span<const PatchId>(own_order);
  const std::size_t first = partition ? partition->begin() : 0, last = partition ? partition->end() : n;
  parallel_for_chunks(last - first, 128, [&](std::size_t b, std::size_t e, std::size_t) {
    const std::size_t begin = first + b, end = first + e;
    std::vector<Point2> pts(m);
    std::vector<SurfacePoint> points(m);
    std::vector<Ray> rays;
    std::vector<double> cosines;
    std::vector<std::uint8_t> blocked(m);
    for (std::size_t k = begin; k < end; ++k) {
      const std::size_t i = order[k];
      // A stream of its own, apart from the form factors' streams of the same seed.
      Rng rng = Rng::for_task(seed ^ 0x73756e6c6974ULL, i);
      stratified_2d(rng, nx, ny, pts);
      scene.sample_points(PatchId(i), pts, points);
      const ComponentOptics& optics = world.optics_of(PatchId(i));
      rays.clear();
      cosines.clear();
      for (const SurfacePoint& sp : points) {
        const double c = dot(sp.normal, sun);
        // No ray from the inside of a closed solid: the sun entering an open end is left out (a soil's
        // black back, lit on a slope, still absorbs its share).
        if (c == 0 || (c < 0 && optics.back_interior)) continue;
        // The sun deposited here is what the scene's realisation of a stochastic surface at the point
        // intercepts (a porous facet's gap field), so that it is the light passing the point misses.
        rays.push_back(Ray::leaving(sp, sun));
        rays.back().realised_origin = true;
        cosines.push_back(c);
      }
      // Together: parallel rays from one patch (RayCaster::occluded on a batch).
      caster.occluded(rays, std::span<std::uint8_t>(blocked.data(), rays.size()));
      int lit = 0;
      double cf = 0, cb = 0;
      for (std::size_t q = 0; q < rays.size(); ++q) {
        if (blocked[q]) continue;
        ++lit;
        (cosines[q] > 0 ? cf : cb) += std::abs(cosines[q]);
      }
      d.sunlit[i] = float(double(lit) / m);
      d.cos_front[i] = cf / m;
      d.cos_back[i] = cb / m;
      cast += std::uint64_t(rays.size());
    }
    if (progress) progress->add(std::uint64_t(end - begin) * m);
  });
  d.rays = cast;
  if (partition && partition->distributed()) {
    partition->share(std::span<float>(d.sunlit), 1);
    partition->share(std::span<double>(d.cos_front), 1);
    partition->share(std::span<double>(d.cos_back), 1);
    ranks().sum_exact(std::span<std::uint64_t>(&d.rays, 1));
  }
  return d;
}

}  // namespace sylva
