#include <sylva/radiative/sun_check.hpp>

#include <cmath>

#include <fmt/format.h>

#include <sylva/core/parallel.hpp>
#include <sylva/core/sampling.hpp>

namespace sylva {
namespace {

// Per component, how many of the n stratified sun rays (n: `rays` rounded to a full grid) hit it first.
std::vector<double> sun_ray_hits(const RadiativeScene& scene, std::pair<int, int> grid, std::uint64_t seed) {
  const Scene& g = scene.geometry();
  const Tile& tile = g.tile();
  const Vec3 sun = scene.light().sun_direction();
  const Bounds box = g.bounds();
  const double z_top = box.empty() ? 1.0 : box.hi.z + 1.0;
  const std::size_t nc = g.components().size(), n = std::size_t(grid.first) * grid.second;
  std::vector<Point2> pts(n);
  Rng rng = Rng::for_task(seed, 0x53554e);
  stratified_2d(rng, grid.first, grid.second, pts);
  return parallel_sum_chunks(n, nc, 1024, [&](std::size_t begin, std::size_t end, double* hits) {
    for (std::size_t i = begin; i < end; ++i) {
      Ray r;
      r.origin = {tile.x0 + pts[i].x * tile.size_x(), tile.y0 + pts[i].y * tile.size_y(), z_top};
      r.direction = -sun;
      const Hit h = scene.caster().intersect(r);
      if (h.hit()) hits[g.patch(h.patch).component] += 1;
    }
  });
}

}  // namespace

SunFluxCheck check_sun_flux(const RadiativeScene& scene, const RadiativeSolution& sol, double tolerance, int rays,
                            std::uint64_t seed) {
  const Scene& g = scene.geometry();
  const Illumination& light = scene.light();
  SunFluxCheck c;
  c.top = light.sun_normal_irradiance(0) * light.sun_direction().z * g.tile().area();
  const std::size_t nc = g.components().size();
  c.components.assign(g.components().begin(), g.components().end());
  c.solution.assign(nc, 0.0);
  for (std::size_t p = 0; p < g.patch_count(); ++p) {
    const auto id = PatchId(p);
    const double e = sol.direct_irradiance[sol.at(id, Side::front, 0)] + sol.direct_irradiance[sol.at(id, Side::back, 0)];
    c.solution[g.patch(id).component] += e * g.patch(id).area;
  }
  if (!(c.top > 0)) return c;
  const std::pair<int, int> grid = stratified_grid(rays);
  const std::vector<double> hits = sun_ray_hits(scene, grid, seed);
  const double n = double(grid.first) * grid.second;
  c.reference.resize(nc);
  for (std::size_t k = 0; k < nc; ++k) c.reference[k] = c.top * hits[k] / n;
  c.reference_stderr = c.top * 0.5 / std::sqrt(n);
  std::string off;
  for (std::size_t k = 0; k < nc; ++k) {
    const double d = c.solution[k] - c.reference[k];
    if (std::abs(d) > tolerance * c.top && std::abs(d) > 4 * c.reference_stderr)
      off += fmt::format("{}{} {:.4g} W against {:.4g} W", off.empty() ? "" : "; ", c.components[k], c.solution[k],
                         c.reference[k]);
  }
  if (!off.empty())
    c.warning = fmt::format(
        "the direct sun on the patches differs from {} sun rays by more than {:g}% of the {:.4g} W through the "
        "top ({}): their sunlit fractions are sampled too coarsely; split large patches (radiosity.element_size) "
        "or raise radiosity.sun_samples",
        std::size_t(n), 100 * tolerance, c.top, off);
  return c;
}

}  // namespace sylva
