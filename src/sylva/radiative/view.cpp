#include <sylva/radiative/view.hpp>

#include <cmath>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>

namespace sylva {

double ViewDirection::zenith_deg() const { return std::abs(vza_deg); }

Vec3 ViewDirection::direction() const { return direction_from_angles(radians(zenith_deg()), radians(vaa_deg)); }

namespace {
double wrap360(double a) {
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}
}  // namespace

std::vector<ViewDirection> plane_sweep(double plane, double from, double to, double step) {
  if (!(step > 0)) throw InputError(fmt::format("view zenith step {} degrees is not positive", step));
  if (!(to >= from)) throw InputError(fmt::format("view zenith range [{}, {}] degrees is empty", from, to));
  if (std::abs(from) >= 90 || std::abs(to) >= 90)
    throw InputError(fmt::format("view zenith range [{}, {}] degrees reaches the horizon (|vza| must be below 90)", from, to));
  const int n = int(std::floor((to - from) / step + 1e-9));
  if (n > 100000) throw InputError(fmt::format("view zenith step {} gives more than 10^5 views", step));
  std::vector<double> zeniths;
  for (int i = 0; i <= n; ++i) zeniths.push_back(from + i * step);
  return plane_views(plane, zeniths);
}

std::vector<ViewDirection> plane_views(double plane, const std::vector<double>& zeniths) {
  std::vector<ViewDirection> out;
  for (double vza : zeniths) {
    if (!(std::abs(vza) < 90))
      throw InputError(fmt::format("view zenith {} degrees reaches the horizon (|vza| must be below 90)", vza));
    out.push_back({vza, wrap360(vza < 0 ? plane + 180 : plane)});
  }
  return out;
}

double plane_of(const ViewDirection& v) { return v.vza_deg < 0 ? wrap360(v.vaa_deg - 180) : wrap360(v.vaa_deg); }

std::vector<ViewDirection> hemisphere_grid(double max_zenith, double zstep, double astep) {
  if (!(zstep > 0) || !(astep > 0)) throw InputError("hemisphere grid steps must be positive");
  if (!(max_zenith >= 0 && max_zenith < 90)) throw InputError(fmt::format("hemisphere grid zenith {} is outside [0, 90)", max_zenith));
  std::vector<ViewDirection> out{{0, 0}};
  for (double z = zstep; z <= max_zenith + 1e-9; z += zstep)
    for (double a = 0; a < 360 - 1e-9; a += astep) out.push_back({z, a});
  return out;
}

}  // namespace sylva
