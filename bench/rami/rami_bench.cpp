// A RAMI-scale scene by radiosity: a 100 m x 100 m tile, 15 spherical crowns of radius 10 m, each the same
// cloud of 49,999 randomly oriented disc leaves of radius 0.1 m (749,985 leaves, one Embree copy, instanced),
// over a Lambertian soil of 1 m facets; radiosity and the BRF of 76 view zeniths (-75..75 by 2) in the
// principal plane, red and NIR. The bench writes the leaf-cloud and crown files and the experiment into a
// folder, runs it like `sylva run`, and prints the stage times and the peak memory.
// Usage: rami_bench [DIR] (default: a folder under the system's temporary directory). Results: docs/performance.md.

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include <sylva/core/parallel.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/run.hpp>

using namespace sylva;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "sylva_rami_bench";
  fs::create_directories(dir);
  {
    // Leaf centres uniform in the sphere, normals uniform on the sphere (a spherical LAD).
    Rng rng(2007, 0);
    std::ofstream l(dir / "leaves.txt");
    l << "# R Xc Yc Zc Dx Dy Dz: 49,999 discs of radius 0.1 m in a sphere of radius 10 m\n";
    for (int n = 0; n < 49'999;) {
      const Vec3 p{10 * (2 * rng.uniform() - 1), 10 * (2 * rng.uniform() - 1), 10 * (2 * rng.uniform() - 1)};
      if (length(p) > 10) continue;
      const Vec3 d = sample_uniform_sphere(rng.uniform(), rng.uniform());
      l << fmt::format("0.1 {:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f}\n", p.x, p.y, p.z, d.x, d.y, d.z);
      ++n;
    }
    // 15 crowns, centres at least 20 m apart across the periodic walls, 15 m above the soil.
    std::vector<Vec3> at;
    while (at.size() < 15) {
      const Vec3 c{100 * rng.uniform() - 50, 100 * rng.uniform() - 50, 15};
      bool clear = true;
      for (const Vec3& o : at) {
        double dx = std::abs(c.x - o.x), dy = std::abs(c.y - o.y);
        dx = std::min(dx, 100 - dx);
        dy = std::min(dy, 100 - dy);
        clear = clear && dx * dx + dy * dy >= 400;
      }
      if (clear) at.push_back(c);
    }
    std::ofstream c(dir / "crowns.txt");
    for (const Vec3& p : at) c << fmt::format("{:.4f} {:.4f} {:.4f}\n", p.x, p.y, p.z);
    std::ofstream x(dir / "rami.yaml");
    x << "# RAMI-scale floating spheres (bench/rami); optics of the RAMI abstract canopies (red, NIR).\n"
         "seed: 1\n"
         "bands: [{name: red, nm: 670}, {name: nir, nm: 860}]\n"
         "materials:\n"
         "  soil: {reflectance: [0.127, 0.159]}\n"
         "  leaf: {reflectance: [0.0546, 0.4957], transmittance: [0.0149, 0.4409]}\n"
         "scene:\n"
         "  tile: [100, 100]\n"
         "  leaf_clouds: [{leaves: leaves.txt, crowns: crowns.txt, component: leaf}]\n"
         "  ground: {facet: 1.0}\n"
         "sun: {zenith: 20, azimuth: 180}\n"
         "sensor: {plane: principal, zenith: {from: -75, to: 75, step: 2}, rays: 16384}\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Experiment x = load_experiment(dir / "rami.yaml");
  const double t_scene = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const RunResult r = run_experiment(x, {dir / "out", true});
  const double t_all = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double worst_se = 0;
  const SolverRun& run = r.primary();
  const RadiosityReport& rad = *run.solution.radiosity;
  for (const BrfView& v : run.brf)
    for (const BrfBand& b : v.bands) worst_se = std::max(worst_se, b.standard_error);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("%zu patches, %zu views, %d threads\n", x.world.geometry().patch_count(), x.views.size(), thread_count());
  std::printf("scene %.1f s; form factors %.1f s (%.3g rays, hit lists %.0f MB), sunlit %.1f s, iteration %.1f s (%d orders); "
              "BRF %.1f s; total %.1f s\n",
              t_scene, rad.seconds_form_factors, double(rad.form_factor_rays), rad.form_factor_bytes / 1e6, rad.seconds_sun,
              rad.seconds_iteration, rad.iterations, run.seconds_brf, t_all);
  std::printf("largest BRF standard error %.4f; peak memory %.0f MB\n", worst_se, ru.ru_maxrss / 1024.0);
  return 0;
}
