// RAMI-scale leaf-cloud scenes by radiosity. The bench writes the leaf-cloud and crown files and the
// experiment into a folder, runs it like `sylva run`, and prints the estimate made before the work, the stage
// times and the peak memory. Results: docs/performance.md.
//
//   het01 (default): a 100 m x 100 m tile, 15 spherical crowns of radius 10 m, each the same cloud of 49,999
//     randomly oriented disc leaves of radius 0.1 m (749,985 leaves, one Embree copy, instanced), over a
//     Lambertian soil of 1 m facets; red and NIR; 76 view zeniths (-75..75 by 2) in the principal plane.
//   het04: HET04-sized: 600 crowns on a 270 m x 270 m tile, half spheres of radius 3.5 m centred 10 m up, half
//     vertical cylinders of radius 2.5 m from 6.5 to 13.5 m; every crown 23,333 random disc leaves of radius
//     5 cm (spherical LAD, uniform in the volume; three distinct clouds of each shape, each instanced 100 times):
//     14.0 M leaves, LAI 1.51; soil of 1 m facets; NIR only; the same 76 views. `--crowns N` keeps the density
//     and shrinks the tile with N (a quick run of the same canopy).
//
// Usage: rami_bench [het01 | het04 [--crowns N]] [--rays K] [DIR]
//   (DIR default: a folder under the system's temporary directory; K: rays per side, default the solver's.)

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include <sylva/core/parallel.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/experiment/run/estimate.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/run/run.hpp>

using namespace sylva;
namespace fs = std::filesystem;

namespace {

struct Shape {
  bool sphere = true;
  double radius = 1, height = 0;  // m; height: a cylinder's, its centre at the crown's origin
  bool contains(const Vec3& p) const {
    return sphere ? length(p) <= radius : p.x * p.x + p.y * p.y <= radius * radius && std::abs(p.z) <= height / 2;
  }
};

// `n` discs of radius `r` (m) uniform in the shape, normals uniform on the sphere (a spherical LAD), in the RAMI
// leaf-cloud format (R Xc Yc Zc Dx Dy Dz).
void write_cloud(const fs::path& file, const Shape& s, int n, double r, Rng& rng) {
  std::ofstream l(file);
  l << fmt::format("# R Xc Yc Zc Dx Dy Dz: {} discs of radius {} m in a {} of radius {} m\n", n, r,
                   s.sphere ? "sphere" : "vertical cylinder", s.radius);
  const double hz = s.sphere ? s.radius : s.height / 2;
  for (int k = 0; k < n;) {
    const Vec3 p{s.radius * (2 * rng.uniform() - 1), s.radius * (2 * rng.uniform() - 1), hz * (2 * rng.uniform() - 1)};
    if (!s.contains(p)) continue;
    const Vec3 d = sample_uniform_sphere(rng.uniform(), rng.uniform());
    l << fmt::format("{} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f}\n", r, p.x, p.y, p.z, d.x, d.y, d.z);
    ++k;
  }
}

// Crown centres uniform on a periodic tile of side `tile` (m), crown i of horizontal radius radii[i] clear of the
// others across the walls; returns (x, y, radius) per crown.
std::vector<Vec3> place_crowns(const std::vector<double>& radii, double tile, Rng& rng) {
  std::vector<Vec3> at;
  for (std::size_t i = 0, tries = 0; i < radii.size(); ++tries) {
    if (tries > 1000 * radii.size()) throw std::runtime_error("rami_bench: the crowns do not fit on the tile");
    const Vec3 c{tile * (rng.uniform() - 0.5), tile * (rng.uniform() - 0.5), radii[i]};
    bool clear = true;
    for (const Vec3& o : at) {
      double dx = std::abs(c.x - o.x), dy = std::abs(c.y - o.y);
      dx = std::min(dx, tile - dx);
      dy = std::min(dy, tile - dy);
      clear = clear && std::sqrt(dx * dx + dy * dy) >= c.z + o.z;
    }
    if (clear) {
      at.push_back(c);
      ++i;
    }
  }
  return at;
}

void write_positions(const fs::path& file, const std::vector<Vec3>& at, std::size_t begin, std::size_t end, double z) {
  std::ofstream c(file);
  for (std::size_t i = begin; i < end; ++i) c << fmt::format("{:.4f} {:.4f} {:.4f}\n", at[i].x, at[i].y, z);
}

std::string rays_line(int rays) { return rays > 0 ? fmt::format("radiosity: {{rays_per_side: {}}}\n", rays) : ""; }

fs::path write_het01(const fs::path& dir, int rays) {
  Rng rng(2007, 0);
  write_cloud(dir / "leaves.txt", {true, 10, 0}, 49'999, 0.1, rng);
  // 15 crowns, centres at least 20 m apart across the periodic walls, 15 m above the soil.
  const auto at = place_crowns(std::vector<double>(15, 10.0), 100, rng);
  write_positions(dir / "crowns.txt", at, 0, at.size(), 15);
  std::ofstream x(dir / "rami.yaml");
  x << "# RAMI-scale floating spheres (bench/rami het01); optics of the RAMI abstract canopies (red, NIR).\n"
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
       "sensor: {plane: principal, zenith: {from: -75, to: 75, step: 2}, rays: 16384}\n"
    << rays_line(rays);
  return dir / "rami.yaml";
}

fs::path write_het04(const fs::path& dir, int crowns, int rays) {
  Rng rng(2004, 0);
  const Shape sphere{true, 3.5, 0}, cylinder{false, 2.5, 7.0};
  const int per_crown = 23'333, variants = 3;
  const double tile = 270 * std::sqrt(crowns / 600.0);
  std::vector<double> radii;
  for (int i = 0; i < crowns; ++i) radii.push_back(i % 2 == 0 ? sphere.radius : cylinder.radius);
  const auto at = place_crowns(radii, tile, rng);
  std::string clouds;
  for (int v = 0; v < 2 * variants; ++v) {
    const bool is_sphere = v < variants;
    const std::string leaves = fmt::format("{}{}.txt", is_sphere ? "sphere" : "cylinder", v % variants);
    write_cloud(dir / leaves, is_sphere ? sphere : cylinder, per_crown, 0.05, rng);
    // Crown i is a sphere when i is even; variant v takes every variants-th crown of its shape.
    std::ofstream c(dir / ("at_" + leaves));
    for (int i = 0; i < crowns; ++i)
      if ((i % 2 == 0) == is_sphere && (i / 2) % variants == v % variants)
        c << fmt::format("{:.4f} {:.4f} {:.4f}\n", at[i].x, at[i].y, 10.0);
    clouds += fmt::format("    - {{leaves: {}, crowns: at_{}, component: leaf}}\n", leaves, leaves);
  }
  std::ofstream x(dir / "het04.yaml");
  x << "# HET04-sized leaf clouds (bench/rami het04): spheres and vertical cylinders of disc leaves; NIR optics of\n"
       "# the RAMI abstract canopies.\n"
       "seed: 1\n"
       "bands: [{name: nir, nm: 860}]\n"
       "materials:\n"
       "  soil: {reflectance: [0.159]}\n"
       "  leaf: {reflectance: [0.4957], transmittance: [0.4409]}\n"
    << fmt::format("scene:\n  tile: [{:.4f}, {:.4f}]\n  leaf_clouds:\n", tile, tile) << clouds
    << "  ground: {facet: 1.0}\n"
       "sun: {zenith: 20, azimuth: 180}\n"
       "sensor: {plane: principal, zenith: {from: -75, to: 75, step: 2}, rays: 16384}\n"
    << rays_line(rays);
  return dir / "het04.yaml";
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene = "het01";
  int crowns = 600, rays = 0;
  fs::path dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "het01" || a == "het04") scene = a;
    else if (a == "--crowns" && i + 1 < argc) crowns = std::stoi(argv[++i]);
    else if (a == "--rays" && i + 1 < argc) rays = std::stoi(argv[++i]);
    else dir = a;
  }
  if (dir.empty()) dir = fs::temp_directory_path() / ("sylva_rami_bench_" + scene);
  fs::create_directories(dir);
  const fs::path file = scene == "het04" ? write_het04(dir, crowns, rays) : write_het01(dir, rays);
  const auto t0 = std::chrono::steady_clock::now();
  const Experiment x = load_experiment(file);
  const double t_scene = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const RunEstimate e = estimate_run(x);
  std::printf("%s\n", e.summary(x.world.elements()).c_str());
  std::fflush(stdout);
  fs::remove_all(dir / "out");
  const RunResult r = run_experiment(x, {dir / "out", true});
  const double t_all = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double worst_se = 0;
  const SolverRun& run = r.primary();
  const RadiosityReport& rad = *run.solution.radiosity;
  for (const BrfView& v : run.brf)
    for (const BrfBand& b : v.bands) worst_se = std::max(worst_se, b.standard_error);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double peak = ru.ru_maxrss * 1024.0;
  std::printf("%zu patches, %zu views, %zu bands, %d threads\n", x.world.geometry().patch_count(), x.views.size(),
              x.bands.size(), thread_count());
  std::printf("scene %.1f s; form factors %.1f s (%.3g rays, hit lists %.0f MB; inversion %.1f s), sunlit %.1f s, iteration %.1f s "
              "(%d orders, Chebyshev rho %.3f); BRF %.1f s; total %.1f s\n",
              t_scene, rad.seconds_form_factors, double(rad.form_factor_rays), rad.form_factor_bytes / 1e6, rad.seconds_inversion,
              rad.seconds_sun, rad.seconds_iteration, rad.iterations, rad.chebyshev_rho, run.seconds_brf, t_all);
  std::printf("largest BRF standard error %.4f; peak memory %.0f MB; estimate %.0f MB (%+.0f%%)\n", worst_se, peak / 1e6,
              e.total_bytes() / 1e6, 100.0 * (double(e.total_bytes()) / peak - 1));
  return 0;
}
