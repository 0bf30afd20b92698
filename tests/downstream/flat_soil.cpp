// Builds a flat soil of reflectance 0.25 under the sun with the installed library, solves its radiosity and
// takes its BRF: a Lambertian ground alone reflects its reflectance toward every view.
#include <cmath>
#include <cstdio>

#include <sylva/radiative/radiative_scene.hpp>
#include <sylva/radiosity/solver.hpp>
#include <sylva/scene/ground.hpp>
#include <sylva/sensors/brf.hpp>

int main() {
  using namespace sylva;
  Scene scene(Tile::centred(2, 2));
  add_ground(scene, scene.add_component("soil"), 0.5);
  OpticalTable optics(BandSet({{"nir", 867}}));
  optics.add(ComponentOptics::ground("soil", {0.25}));
  Illumination light;
  light.sun_zenith_deg = 30;
  const RadiativeScene world(std::move(scene), std::move(optics), light);
  RadiosityOptions options;
  options.form_factors.rays_per_side = 16;
  RadiositySolver solver(options);
  const RadiativeSolution solution = solver.solve(world);
  BrfSensorOptions sensor;
  sensor.rays_per_view = 256;
  const std::vector<ViewDirection> views = {{0, 0}, {-45, 0}, {60, 180}};
  int bad = 0;
  for (const BrfView& v : compute_brf(world, solution, views, sensor)) {
    const double brf = v.bands[0].brf;
    std::printf("vza %g vaa %g: BRF %.12f\n", v.view.vza_deg, v.view.vaa_deg, brf);
    if (!(std::abs(brf - 0.25) < 1e-9)) ++bad;
  }
  std::printf("%s\n", bad ? "FAIL: a flat soil's BRF is not its reflectance" : "ok");
  return bad ? 1 : 0;
}
