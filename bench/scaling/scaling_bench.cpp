// How the radiosity solution's cost grows with the scene: random canopies of disc leaves (radius 5 cm,
// LAI 2, spherical LAD, leaves in 0.5-2.5 m) over soil of 0.5 m facets, the tile grown with the leaf count
// so that the canopy stays the same, at 10^4, 10^5 and 10^6 patches; ray caster build plus the radiosity
// solve (64 rays per side, 16 sun samples, two bands) in wall time and peak memory, and the exponent of a
// least-squares fit of time against patches on log-log axes. Results: docs/performance.md.
// Usage: scaling_bench [largest leaf count, default 10^6]

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/experiment/experiment.hpp>

using namespace sylva;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  Progress::set_default_mode(ProgressMode::Quiet);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a line at a time, into a file too
  const double largest = argc > 1 ? std::atof(argv[1]) : 1e6;
  const fs::path dir = fs::temp_directory_path() / "sylva_scaling_bench";
  fs::create_directories(dir);
  std::vector<double> logn, logt;
  std::printf("%d threads\n%10s %10s %10s %12s %12s\n", thread_count(), "leaves", "patches", "tile (m)", "time (s)", "us/patch");
  for (double leaves = 1e4; leaves <= largest * 1.0001; leaves *= 10) {
    const double area = 3.141592653589793 * 0.05 * 0.05;
    const double side = std::sqrt(leaves * area / 2.0);
    const fs::path f = dir / fmt::format("canopy_{:.0f}.yaml", leaves);
    std::ofstream(f) << fmt::format(
        "bands: [{{name: red, nm: 670}}, {{name: nir, nm: 860}}]\n"
        "materials:\n  soil: {{reflectance: [0.127, 0.159]}}\n"
        "  leaf: {{reflectance: [0.0546, 0.4957], transmittance: [0.0149, 0.4409]}}\n"
        "scene:\n  tile: [{0:.4f}, {0:.4f}]\n"
        "  random_leaves: {{count: {1:.0f}, shape: disc, size: 0.05, layer: [0.5, 2.5], seed: 3}}\n"
        "  ground: {{facet: 0.5}}\n"
        "sun: {{zenith: 30, azimuth: 180}}\n",
        side, leaves);
    const Experiment x = load_experiment(f);
    const auto t0 = std::chrono::steady_clock::now();
    x.world.caster();  // built on first use: inside the timing, as before
    RadiosityOptions options = x.radiosity;
    options.keep_form_factors = true;  // read below
    RadiositySolver solver(options);
    const RadiativeSolution r = solver.solve(x.world);
    const RadiosityReport& rad = *r.radiosity;
    const std::size_t patches = x.world.geometry().patch_count();
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf("%10.0f %10zu %10.1f %12.2f %12.2f   (peak %0.f MB, %d orders)\n", leaves, patches, side, t,
                1e6 * t / double(patches), ru.ru_maxrss / 1024.0, rad.iterations);
    const FormFactors& ff = *solver.form_factors();
    std::printf("%10s form factors %.2f s (casting %.2f, inversion %.2f), sunlit %.2f s, iteration %.2f s\n", "",
                rad.seconds_form_factors, ff.seconds_casting(), ff.seconds_inversion(), rad.seconds_sun,
                rad.seconds_iteration);
    logn.push_back(std::log(double(patches)));
    logt.push_back(std::log(t));
  }
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < logn.size(); ++i) mx += logn[i] / logn.size(), my += logt[i] / logn.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < logn.size(); ++i) sxy += (logn[i] - mx) * (logt[i] - my), sxx += (logn[i] - mx) * (logn[i] - mx);
  if (sxx > 0) std::printf("time ~ patches^%.3f\n", sxy / sxx);
  return 0;
}
