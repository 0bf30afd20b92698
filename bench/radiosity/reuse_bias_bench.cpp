// The reuse bias of hit-list radiosity, measured by doubling K. One Monte Carlo estimate F^ of the form
// factors serves every order of scattering, so the solution sums powers of rho F^, and E[(rho F^)^n]
// differs from (rho F)^n when a light path uses the same side's rays twice: an excess of order 1/K that
// grows with the number of orders (NIR). The bench solves an experiment's scene with K rays per side for
// several K, R replicates each (independent form-factor streams), with the same shadow rays and the same
// sensor rays for every solution (common random numbers), so that the difference between two K's means is
// the form factors' doing alone. For every band it prints the albedo and the mean BRF over the views, their
// difference to the largest K, and the fitted c of excess(K) = c (1/K - 1/K_max): the bias at K is c / K.
// Results: docs/performance.md ("The reuse bias").
// Usage: reuse_bias_bench EXPERIMENT.yaml [--k 16,32,64,128,256] [--replicates 8]

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <sylva/experiment/experiment.hpp>
#include <sylva/radiative/replicates.hpp>
#include <sylva/radiosity/solver.hpp>
#include <sylva/sensors/brf.hpp>

using namespace sylva;

namespace {

struct Args {
  std::string experiment;
  std::vector<int> k = {16, 32, 64, 128, 256};
  int replicates = 8;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--k") && i + 1 < argc) {
      a.k.clear();
      for (char* t = std::strtok(argv[++i], ","); t; t = std::strtok(nullptr, ",")) a.k.push_back(std::atoi(t));
    } else if (!std::strcmp(argv[i], "--replicates") && i + 1 < argc) {
      a.replicates = std::atoi(argv[++i]);
    } else {
      a.experiment = argv[i];
    }
  }
  if (a.experiment.empty() || a.k.size() < 2 || a.replicates < 2) {
    std::fprintf(stderr, "usage: reuse_bias_bench EXPERIMENT.yaml [--k 16,32,64,...] [--replicates R >= 2]\n");
    std::exit(2);
  }
  return a;
}

// Mean and standard error of the mean.
struct Stat {
  double mean = 0, se = 0;
};

Stat stat(const std::vector<double>& x) {
  double m = 0, v = 0;
  for (double e : x) m += e;
  m /= double(x.size());
  for (double e : x) v += (e - m) * (e - m);
  return {m, std::sqrt(v / double(x.size() - 1) / double(x.size()))};
}

// Per replicate and band: the albedo and the BRF averaged over the views.
struct Sample {
  std::vector<std::vector<double>> albedo, brf;  // [band][replicate]
};

Sample solve_at(const Experiment& x, int k, int replicates) {
  const std::size_t bands = x.world.bands().size();
  Sample s{std::vector<std::vector<double>>(bands), std::vector<std::vector<double>>(bands)};
  for (int r = 0; r < replicates; ++r) {
    RadiosityOptions o = x.radiosity;
    o.form_factors.rays_per_side = k;
    o.form_factors.seed = replicate_seed(x.radiosity.form_factors.seed + 1000 * std::uint64_t(k), r);
    o.sun_seed = 0x5eed;  // the same shadow rays for every solution
    const RadiativeSolution sol = RadiositySolver(o).solve(x.world);
    const std::vector<BrfView> brf = compute_brf(x.world, sol, x.views, x.sensor);  // the same sensor rays
    for (std::size_t b = 0; b < bands; ++b) {
      double mean = 0;
      for (const BrfView& v : brf) mean += v.bands[b].brf;
      s.albedo[b].push_back(sol.energy.albedo(b));
      s.brf[b].push_back(mean / double(brf.size()));
    }
  }
  return s;
}

// Least squares of d_i = c (1/k_i - 1/k_max), weighted by 1/se_i^2; returns c and its standard error.
Stat fit(const std::vector<int>& k, const std::vector<Stat>& d) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i + 1 < k.size(); ++i) {
    const double u = 1.0 / k[i] - 1.0 / k.back(), w = 1.0 / (d[i].se * d[i].se);
    num += w * u * d[i].mean;
    den += w * u * u;
  }
  return {num / den, 1 / std::sqrt(den)};
}

void report(const char* what, const std::vector<int>& k, const std::vector<std::vector<double>>& per_k) {
  const Stat last = stat(per_k.back());
  std::vector<Stat> d;
  for (std::size_t i = 0; i < k.size(); ++i) {
    const Stat s = stat(per_k[i]);
    const Stat diff{s.mean - last.mean, std::hypot(s.se, last.se)};
    d.push_back(diff);
    std::printf("    %-6s K %4d: %.6f +- %.6f   vs K %d: %+.4f%% +- %.4f%%\n", what, k[i], s.mean, s.se, k.back(),
                100 * diff.mean / last.mean, 100 * diff.se / last.mean);
  }
  const Stat c = fit(k, d);
  std::printf("    %-6s fitted bias at K = 64: %+.4f%% +- %.4f%% of the value\n", what, 100 * c.mean / 64 / last.mean,
              100 * c.se / 64 / last.mean);
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  const Experiment x = load_experiment(a.experiment);
  std::printf("%s: %zu patches, %zu elements, %zu views, %d replicates per K\n", a.experiment.c_str(),
              x.world.elements().patches, x.world.geometry().patch_count(), x.views.size(), a.replicates);
  std::vector<Sample> samples;
  for (int k : a.k) {
    std::fprintf(stderr, "K = %d\n", k);
    samples.push_back(solve_at(x, k, a.replicates));
  }
  for (std::size_t b = 0; b < x.world.bands().size(); ++b) {
    std::printf("  band %s\n", x.world.bands()[b].name.c_str());
    std::vector<std::vector<double>> albedo, brf;
    for (const Sample& s : samples) {
      albedo.push_back(s.albedo[b]);
      brf.push_back(s.brf[b]);
    }
    report("albedo", a.k, albedo);
    report("BRF", a.k, brf);
  }
}
