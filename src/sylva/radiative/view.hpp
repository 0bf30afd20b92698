#pragma once
// View directions of a sensor, in the convention of docs/physics.md:
// a plane sweep uses a signed view zenith; for a plane of azimuth phi_p, vza > 0 puts the sensor at
// azimuth phi_p and vza < 0 at phi_p + 180. In the principal plane (phi_p = sun azimuth) vza > 0 is the
// sun's side (backscatter; the hotspot at vza = +sun zenith). Degrees.

#include <vector>

#include <sylva/core/vec.hpp>

namespace sylva {

struct ViewDirection {
  double vza_deg = 0;  // signed view zenith, (-90, 90)
  double vaa_deg = 0;  // the sensor's actual azimuth, [0, 360)
  double zenith_deg() const;  // |vza|
  Vec3 direction() const;     // unit, from the scene toward the sensor
  bool operator==(const ViewDirection&) const = default;
};

// Views in a plane of azimuth `plane_azimuth_deg`, vza from `from` to `to` (inclusive) by `step`.
// Throws InputError on |vza| >= 90, a non-positive step or an empty range.
std::vector<ViewDirection> plane_sweep(double plane_azimuth_deg, double from, double to, double step);

// Views in a plane of azimuth `plane_azimuth_deg` at the given signed zeniths. Throws InputError on |vza| >= 90.
std::vector<ViewDirection> plane_views(double plane_azimuth_deg, const std::vector<double>& zeniths);

// The azimuth of the plane a view lies in: its own for vza >= 0, the opposite one for vza < 0, in [0, 360).
double plane_of(const ViewDirection& view);

// A hemispherical grid: zeniths 0..max by zenith_step, azimuths 0..360 by azimuth_step (vza >= 0).
std::vector<ViewDirection> hemisphere_grid(double max_zenith_deg, double zenith_step, double azimuth_step);

}  // namespace sylva
