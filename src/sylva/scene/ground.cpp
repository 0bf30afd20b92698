#include <sylva/scene/ground.hpp>

#include <cmath>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/core/resources.hpp>

namespace sylva {

std::size_t add_ground(Scene& scene, ComponentId component, double facet_size, double z) {
  const Tile& t = scene.tile();
  if (!(facet_size > 0) || !std::isfinite(facet_size))
    throw InputError(fmt::format("ground facet size {} m is not positive", facet_size));
  // A facet within 1e-9 of the edge is not worth a sliver row.
  // Counted in doubles first: a huge tile would overflow the integer counts.
  const auto cells = [&](double size) { return std::max(1.0, std::ceil(size / facet_size - 1e-9)); };
  const double cx = cells(t.size_x()), cy = cells(t.size_y());
  if (!(cx * cy <= 1e8))
    throw InputError(fmt::format("ground facet size {} m gives {} x {} facets, above the limit of 10^8", facet_size, cx, cy));
  const auto nx = std::size_t(cx), ny = std::size_t(cy);
  // A quad patch, its two triangles, four vertices and its share of the ray-casting structure.
  check_memory(std::uint64_t(nx * ny) * 600, fmt::format("a ground of {} x {} facets of {} m", nx, ny, facet_size));
  for (std::size_t j = 0; j < ny; ++j) {
    const double ya = t.y0 + j * facet_size, yb = std::min(t.y1, t.y0 + (j + 1) * facet_size);
    for (std::size_t i = 0; i < nx; ++i) {
      const double xa = t.x0 + i * facet_size, xb = std::min(t.x1, t.x0 + (i + 1) * facet_size);
      scene.add_quad({xa, ya, z}, {xb, ya, z}, {xb, yb, z}, {xa, yb, z}, component);
    }
  }
  return nx * ny;
}

}  // namespace sylva
