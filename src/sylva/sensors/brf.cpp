#include <sylva/sensors/brf.hpp>

#include <cmath>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/sensors/radiance.hpp>

namespace sylva {
namespace {

struct Accum {
  std::vector<double> total, single_leaf, single_soil, multiple;  // per band, sums of pi L / E_h
  double sunlit_leaf = 0, shaded_leaf = 0, sunlit_soil = 0, shaded_soil = 0, other = 0;
  explicit Accum(std::size_t nb) : total(nb), single_leaf(nb), single_soil(nb), multiple(nb) {}
};

}  // namespace

std::vector<BrfView> compute_brf(const Scene& scene, const RayCaster& caster, const OpticalTable& table,
                                 const RadiositySolution& sol, const Illumination& light,
                                 const std::vector<ViewDirection>& views, const BrfSensorOptions& o,
                                 Progress* progress) {
  if (o.rays_per_view < 1) throw InputError(fmt::format("rays per view {} is not positive", o.rays_per_view));
  if (o.batches < 2 || o.batches > o.rays_per_view)
    throw InputError(fmt::format("sensor batches {} is outside [2, rays per view = {}]", o.batches, o.rays_per_view));
  if (o.projection == Projection::perspective && !(o.fov_deg > 0 && o.fov_deg < 90))
    throw InputError(fmt::format("field of view {} degrees is outside (0, 90)", o.fov_deg));
  if (o.projection == Projection::perspective && !(o.distance_m > 0))
    throw InputError(fmt::format("sensor distance {} m is not positive", o.distance_m));
  const RadianceEvaluator eval(scene, caster, table, sol, light, o.gather_rays);
  const std::size_t nb = table.bands().size();
  SYLVA_CHECK(sol.patch_count == scene.patch_count(), "solution of {} patches for a scene of {}", sol.patch_count,
              scene.patch_count());
  const Tile& tile = scene.tile();
  const Bounds box = scene.bounds();
  const double z_top = box.empty() ? 1.0 : box.hi.z + 1.0;
  const int per_batch = (o.rays_per_view + o.batches - 1) / o.batches;
  // Plain ints, not a structured binding: lambdas below use them (clang 14 cannot capture bindings).
  const std::pair<int, int> grid = stratified_grid(per_batch);
  const int nx = grid.first, ny = grid.second;
  const std::size_t tasks = views.size() * std::size_t(o.batches);
  std::vector<Accum> acc(tasks, Accum(nb));
  std::vector<int> rays_done(tasks, 0);

  parallel_for_chunks(tasks, 1, [&](std::size_t begin, std::size_t end, std::size_t) {
    std::vector<Point2> pts(std::size_t(nx) * ny);
    std::vector<double> single(nb), multiple(nb);
    for (std::size_t task = begin; task < end; ++task) {
      const ViewDirection& view = views[task / o.batches];
      const Vec3 v = view.direction();
      const Frame vf = Frame::from_normal(v);
      Rng rng = Rng::for_task(o.seed ^ 0x62726673656e73ULL, task);
      stratified_2d(rng, nx, ny, pts);
      Accum& a = acc[task];
      for (const Point2& u : pts) {
        Ray r;
        if (o.projection == Projection::orthographic) {
          r.origin = {tile.x0 + u.x * tile.size_x(), tile.y0 + u.y * tile.size_y(), z_top};
          r.direction = -v;
        } else {
          const Vec3 aim{0.5 * (tile.x0 + tile.x1), 0.5 * (tile.y0 + tile.y1), 0.0};
          r.origin = aim + v * o.distance_m;
          // Uniform in solid angle over the cone around -v.
          const double cos_max = std::cos(radians(0.5 * o.fov_deg));
          const double cz = 1 - u.x * (1 - cos_max), sz = std::sqrt(std::max(0.0, 1 - cz * cz));
          const double phi = 2 * pi * u.y;
          r.direction = -vf.to_world({sz * std::cos(phi), sz * std::sin(phi), cz});
        }
        const RadianceSample rs = eval.evaluate(r, single, multiple, &rng);
        if (rs.kind == RadianceSample::Kind::none) {
          a.other += 1;
          continue;
        }
        const bool soil = rs.kind == RadianceSample::Kind::soil;
        if (soil) (rs.sunlit ? a.sunlit_soil : a.shaded_soil) += 1;
        else (rs.sunlit ? a.sunlit_leaf : a.shaded_leaf) += 1;
        for (std::size_t b = 0; b < nb; ++b) {
          a.total[b] += single[b] + multiple[b];
          (soil ? a.single_soil : a.single_leaf)[b] += single[b];
          a.multiple[b] += multiple[b];
        }
      }
      rays_done[task] = int(pts.size());
    }
    if (progress) progress->add(std::uint64_t(end - begin) * pts.size());
  });

  std::vector<BrfView> out;
  for (std::size_t vi = 0; vi < views.size(); ++vi) {
    BrfView bv;
    bv.view = views[vi];
    bv.bands.resize(nb);
    double n_total = 0;
    for (int g = 0; g < o.batches; ++g) n_total += rays_done[vi * o.batches + g];
    for (std::size_t b = 0; b < nb; ++b) {
      BrfBand& r = bv.bands[b];
      std::vector<double> means;
      for (int g = 0; g < o.batches; ++g) {
        const Accum& a = acc[vi * o.batches + g];
        const double n = rays_done[vi * o.batches + g];
        means.push_back(a.total[b] / n);
        r.single_leaf += a.single_leaf[b];
        r.single_soil += a.single_soil[b];
        r.multiple += a.multiple[b];
      }
      r.single_leaf /= n_total;
      r.single_soil /= n_total;
      r.multiple /= n_total;
      r.brf = r.single_leaf + r.single_soil + r.multiple;
      double q = 0;
      for (double m : means) q += (m - r.brf) * (m - r.brf);
      r.standard_error = std::sqrt(q / (means.size() - 1) / means.size());
    }
    ViewFractions& f = bv.fractions;
    for (int g = 0; g < o.batches; ++g) {
      const Accum& a = acc[vi * o.batches + g];
      f.sunlit_leaf += a.sunlit_leaf;
      f.shaded_leaf += a.shaded_leaf;
      f.sunlit_soil += a.sunlit_soil;
      f.shaded_soil += a.shaded_soil;
      f.other += a.other;
    }
    f.sunlit_leaf /= n_total;
    f.shaded_leaf /= n_total;
    f.sunlit_soil /= n_total;
    f.shaded_soil /= n_total;
    f.other /= n_total;
    out.push_back(bv);
  }
  return out;
}

}  // namespace sylva
