// Where the noise of a radiosity BRF comes from. The bench solves an experiment R times, changing one
// random stream at a time (the form-factor rays, the shadow rays of the sunlit fractions, the sensor's
// rays) and all three together, and prints per band the spread of the BRF from run to run (the RMS over
// the views of each view's standard deviation, relative to the BRF) beside the standard error that a
// single run reports (the sensor's batches). What a single run's error bar leaves out is the difference.
// The last row is whole runs as `sylva run` makes them (radiosity.replicates solutions sharing the rays),
// whose reported error should match their spread.
// Results: docs/performance.md ("The solution's noise").
// Usage: noise_bench EXPERIMENT.yaml [--replicates 8]

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/run/run.hpp>
#include <sylva/radiative/replicates.hpp>
#include <sylva/radiosity/solver.hpp>
#include <sylva/sensors/brf.hpp>

using namespace sylva;

namespace {

enum Stream { form_factors = 1, shadow_rays = 2, sensor = 4 };

struct Spread {
  std::vector<double> relative_sd;      // [band]: RMS over views of sd / mean
  std::vector<double> reported_stderr;  // [band]: RMS over views of the runs' stderr / mean
  std::vector<double> lowest, highest;  // [band]: of the runs' own RMS over views of stderr / mean
};

// One radiosity solution and its BRF with the given streams changed for run r, at the whole budget.
std::vector<BrfView> single_solve(const Experiment& x, int streams, int r) {
  RadiosityOptions o = x.radiosity;
  BrfSensorOptions so = x.sensor;
  const std::uint64_t base = x.radiosity.form_factors.seed;
  o.sun_seed = (streams & shadow_rays) ? replicate_seed(base + 17, r) : base + 17;
  if (streams & form_factors) o.form_factors.seed = replicate_seed(base, r);
  if (streams & sensor) so.seed = replicate_seed(x.sensor.seed, r);
  return compute_brf(x.world, RadiositySolver(o).solve(x.world), x.views, so);
}

// The run as `sylva run` makes it (radiosity.replicates solutions sharing the budget), from seeds of run r.
std::vector<BrfView> whole_run(const Experiment& x, int r) {
  Experiment y = x;
  y.radiosity.form_factors.seed = replicate_seed(x.radiosity.form_factors.seed + 99, r);
  y.sensor.seed = replicate_seed(x.sensor.seed + 99, r);
  return solve_and_sense(*make_solvers(y).front(), y, y.world).brf;
}

// streams == 0: whole runs.
Spread spread(const Experiment& x, int streams, int replicates) {
  const std::size_t nb = x.world.bands().size(), nv = x.views.size();
  std::vector<std::vector<BrfView>> runs;
  for (int r = 0; r < replicates; ++r) runs.push_back(streams ? single_solve(x, streams, r) : whole_run(x, r));
  Spread s{std::vector<double>(nb), std::vector<double>(nb), std::vector<double>(nb, 1e300), std::vector<double>(nb, 0)};
  for (std::size_t b = 0; b < nb; ++b) {
    for (const auto& run : runs) {
      double e = 0;
      for (std::size_t v = 0; v < nv; ++v) e += std::pow(run[v].bands[b].standard_error / run[v].bands[b].brf, 2);
      s.lowest[b] = std::min(s.lowest[b], std::sqrt(e / double(nv)));
      s.highest[b] = std::max(s.highest[b], std::sqrt(e / double(nv)));
    }
    double sd2 = 0, se2 = 0;
    for (std::size_t v = 0; v < nv; ++v) {
      double m = 0, q = 0, e = 0;
      for (const auto& run : runs) m += run[v].bands[b].brf;
      m /= replicates;
      for (const auto& run : runs) {
        q += std::pow(run[v].bands[b].brf - m, 2);
        e += std::pow(run[v].bands[b].standard_error, 2);
      }
      sd2 += q / (replicates - 1) / (m * m);
      se2 += e / replicates / (m * m);
    }
    s.relative_sd[b] = std::sqrt(sd2 / double(nv));
    s.reported_stderr[b] = std::sqrt(se2 / double(nv));
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file;
  int replicates = 8;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--replicates") && i + 1 < argc)
      replicates = std::atoi(argv[++i]);
    else
      file = argv[i];
  }
  if (file.empty() || replicates < 2) {
    std::fprintf(stderr, "usage: noise_bench EXPERIMENT.yaml [--replicates R >= 2]\n");
    return 2;
  }
  const Experiment x = load_experiment(file);
  std::printf("%s: %zu patches, %zu elements, %zu views, %d runs per row; RMS over views, %% of the BRF\n", file.c_str(),
              x.world.elements().patches, x.world.geometry().patch_count(), x.views.size(), replicates);
  std::printf("%-28s", "streams changed");
  for (const Band& b : x.world.bands()) std::printf(" %8s sd", b.name.c_str());
  std::printf("   reported stderr (runs' lowest-highest)\n");
  const std::pair<const char*, int> rows[] = {{"form-factor rays", form_factors},
                                              {"shadow rays (sunlit)", shadow_rays},
                                              {"sensor rays", sensor},
                                              {"all three", form_factors | shadow_rays | sensor},
                                              {"the run (its replicates)", 0}};
  for (const auto& [name, streams] : rows) {
    const Spread s = spread(x, streams, replicates);
    std::printf("%-28s", name);
    for (double v : s.relative_sd) std::printf(" %10.3f%%", 100 * v);
    std::printf("  ");
    for (std::size_t b = 0; b < s.reported_stderr.size(); ++b)
      std::printf(" %.3f%% (%.3f-%.3f)", 100 * s.reported_stderr[b], 100 * s.lowest[b], 100 * s.highest[b]);
    std::printf("\n");
  }
}
