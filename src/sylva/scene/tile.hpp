#pragma once
// The periodic tile: the scene is one repeating unit of an infinite canopy.
// Frame: x east, y north, z up, metres. The tile is x in [x0, x1), y in [y0, y1); a ray leaving through
// a side wall re-enters through the opposite wall with the same direction (see raycast/ray_caster.hpp, RayCasterOptions::periodic).

#include <cmath>

#include <sylva/core/vec.hpp>

namespace sylva {

struct Tile {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // metres

  static Tile centred(double size_x, double size_y) {
    return {-0.5 * size_x, 0.5 * size_x, -0.5 * size_y, 0.5 * size_y};
  }
  double size_x() const { return x1 - x0; }
  double size_y() const { return y1 - y0; }
  double area() const { return size_x() * size_y(); }  // m^2
  bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }

  // The image of p inside the tile, same z.
  Vec3 wrap(const Vec3& p) const {
    return {wrap_coord(p.x, x0, size_x()), wrap_coord(p.y, y0, size_y()), p.z};
  }
  static double wrap_coord(double v, double lo, double size) {
    double r = std::fmod(v - lo, size);
    if (r < 0) r += size;
    if (r >= size) r = 0;  // fmod rounding at the upper end
    return lo + r;
  }
};

}  // namespace sylva
