// What a look-up table's combination costs against a separate run of it: examples/lut-sentinel2-lai.yaml
// (the study's aspen plot, five Sentinel-2A bands from spectra, five views of 65536 rays), swept over the
// aspens' LAI and the sun's zenith, then over optics and sky alone (the bark's reflectance, the sky's
// diffuse fraction). A separate run is build() and solve_experiment() of the combination's own file, in
// this process (its folder not written: a smaller denominator than `sylva run`'s). Per combination: the
// seconds of each kind (a new scene; the same scene under another sun; the same scene and sun under other
// optics or sky) and their ratio to the separate run. Results: docs/performance.md.
// Usage: lut_bench [--without-kept-rays] [experiment file, default examples/lut-sentinel2-lai.yaml]
// --without-kept-rays: a 200 MB memory cap, whose quarter is too little for the sensor to keep this plot's rays
// (70 MB), so that every combination traces them (the sweep as it was before BrfSensorPaths).

#include <chrono>
#include <cstdio>
#include <map>
#include <string>

#include <fmt/format.h>

#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/run/sweep.hpp>

using namespace sylva;

namespace {

using Clock = std::chrono::steady_clock;

// The file's text with its sweep section replaced by `sweep` (the section ends the file).
std::string with_sweep(const std::string& text, const std::string& sweep) {
  const std::size_t at = text.find("\nsweep:");
  return (at == std::string::npos ? text : text.substr(0, at + 1)) + sweep;
}

// Seconds of build() and solve_experiment() of `text` alone, the best of `repeats`.
double separate_run(const std::string& text, const std::string& name, int repeats) {
  double best = 1e30;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    const Experiment x = build(ExperimentSpec::parse(text, name));
    solve_experiment(x);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

// The mean seconds of the sweep's combinations of each kind, `kind_of(i)` naming combination i's.
template <class KindOf>
std::map<std::string, std::pair<double, int>> sweep_seconds(const std::string& text, const std::string& name, KindOf kind_of) {
  const std::vector<SweepRun> runs = solve_sweep(ExperimentSpec::parse(text, name));
  std::map<std::string, std::pair<double, int>> out;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto& [sum, n] = out[kind_of(i)];
    sum += runs[i].seconds;
    ++n;
  }
  return out;
}

void print(const std::map<std::string, std::pair<double, int>>& kinds, double separate) {
  for (const auto& [kind, v] : kinds)
    std::printf("  %-44s %3d combinations  %7.3f s each  %5.3f of a separate run\n", kind.c_str(), v.second,
                v.first / v.second, v.first / v.second / separate);
}

}  // namespace

int main(int argc, char** argv) {
  Progress::set_default_mode(ProgressMode::Quiet);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::string file = SYLVA_SOURCE_DIR "/examples/lut-sentinel2-lai.yaml";
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--without-kept-rays") set_memory_cap(200'000'000);
    else file = argv[i];
  }
  const ExperimentSpec base = ExperimentSpec::load(file);
  std::printf("%s, %d threads%s\n", file.c_str(), thread_count(), memory_cap() ? ", the sensor's rays not kept" : "");
  const std::string single = with_sweep(base.text, "").replace(base.text.find("lai: 1.26"), 9, "lai: 2.0");
  const double separate = separate_run(single, file, 3);
  std::printf("separate run (LAI 2, sun zenith 45): %.3f s (best of 3)\n", separate);

  // LAI x sun zenith: the scene's dimension runs slowest, so each LAI's first combination builds it.
  const int suns = 3;
  std::printf("LAI (4) x sun zenith (%d):\n", suns);
  print(sweep_seconds(with_sweep(base.text, "sweep:\n  scene.plants[0].lai: [1.0, 2.0, 3.0, 4.0]\n  sun.zenith: [30, 45, 60]\n"),
                      file, [&](std::size_t i) { return i % suns == 0 ? "a new scene" : "the same scene, another sun"; }),
        separate);
  std::printf("optics and sky at LAI 2:\n");
  print(sweep_seconds(with_sweep(single, "sweep:\n  materials.bark.reflectance: [0.2, 0.25, 0.3]\n  sky.diffuse_fraction: [0, 0.1, 0.2]\n"),
                      file, [&](std::size_t i) { return i == 0 ? "the first (the scene built)" : "the same scene and sun, other optics or sky"; }),
        separate);
  return 0;
}
