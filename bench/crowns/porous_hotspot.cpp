// The hotspot of porous crowns on the study's 4 m aspen plot (docs/paper-simplified.md): the realistic
// plot (examples/paper-aspen-soil.yaml) against its simplified crowns (examples/paper-simplified-aspen.yaml)
// with the frozen gap field of the leaves' size, and without it (element_size: 0, trials per ray).
//   sylva_porous_hotspot SOURCE_DIR OUT_DIR [SEED]
// (SEED replaces the examples' seed: 1, for the spread between runs.)
// Prints the NIR BRF per view (and its standard error), each band's RMSE against the realistic plot with and without the hotspot
// view, and the run times (solve and sensor); writes OUT_DIR/simplified-aspen-hotspot-nir.png.
// Not a test: about a minute and a half on a 2-core machine.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/output/plot.hpp>
#include <sylva/radiosity/solver.hpp>
#include <sylva/sensors/brf.hpp>

namespace {

struct Run {
  std::string label;
  std::vector<sylva::BrfView> brf;
  double solve_s = 0, sensor_s = 0;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

Run run(const std::string& label, const sylva::Experiment& x) {
  Run r;
  r.label = label;
  auto t = std::chrono::steady_clock::now();
  sylva::RadiositySolver solver(x.radiosity);
  const sylva::RadiativeSolution sol = solver.solve(x.world);
  r.solve_s = seconds_since(t);
  t = std::chrono::steady_clock::now();
  r.brf = sylva::compute_brf(x.world, sol, x.views, x.sensor);
  r.sensor_s = seconds_since(t);
  return r;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot open " + p.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// RMSE relative to the reference's mean over the views, all of them or all but the hotspot (vza 45).
double rmse(const Run& a, const Run& ref, std::size_t band, bool with_hotspot) {
  double sq = 0, mean = 0;
  int n = 0;
  for (std::size_t v = 0; v < ref.brf.size(); ++v) {
    mean += ref.brf[v].bands[band].brf / double(ref.brf.size());
    if (!with_hotspot && std::abs(ref.brf[v].view.vza_deg - 45) < 1e-9) continue;
    const double d = a.brf[v].bands[band].brf - ref.brf[v].bands[band].brf;
    sq += d * d;
    ++n;
  }
  return std::sqrt(sq / n) / mean;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: %s SOURCE_DIR OUT_DIR [SEED]\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path examples = std::filesystem::path(argv[1]) / "examples", out = argv[2];
    const std::string seed = argc > 3 ? argv[3] : "1";
    // The examples' text with the experiment's seed replaced, and `insert` after the line `after`.
    const auto example = [&](const std::string& file, const std::string& after, const std::string& insert) {
      std::string text = read_text(examples / file);
      const auto at = text.find("\nseed: 1\n");
      if (at == std::string::npos) throw std::runtime_error(file + " has no `seed: 1` line");
      text.replace(at, 9, "\nseed: " + seed + "\n");
      if (!after.empty()) {
        const auto a = text.find(after);
        if (a == std::string::npos) throw std::runtime_error(file + " has no line `" + after + "`");
        text.insert(a + after.size(), insert);
      }
      return sylva::parse_experiment(text, file);
    };
    std::vector<Run> runs;
    runs.push_back(run("realistic", example("paper-aspen-soil.yaml", "", "")));
    runs.push_back(run("gap field", example("paper-simplified-aspen.yaml", "", "")));
    runs.push_back(run("trials per ray",
                       example("paper-simplified-aspen.yaml", "      lad: spherical\n", "      element_size: 0\n")));

    const std::size_t nir = 3;
    std::printf("| vza | realistic | gap field | trials per ray |\n|---|---|---|---|\n");
    for (std::size_t v = 0; v < runs[0].brf.size(); ++v) {
      std::printf("| %+g |", runs[0].brf[v].view.vza_deg);
      for (const Run& r : runs) std::printf(" %.4f +- %.4f |", r.brf[v].bands[nir].brf, r.brf[v].bands[nir].standard_error);
      std::printf("\n");
    }
    std::printf("\n| band | RMSE gap field | without the hotspot view | RMSE trials per ray | without the hotspot view |\n"
                "|---|---|---|---|---|\n");
    for (std::size_t b = 0; b < runs[0].brf[0].bands.size(); ++b)
      std::printf("| %zu | %.1f%% | %.1f%% | %.1f%% | %.1f%% |\n", b, 100 * rmse(runs[1], runs[0], b, true),
                  100 * rmse(runs[1], runs[0], b, false), 100 * rmse(runs[2], runs[0], b, true),
                  100 * rmse(runs[2], runs[0], b, false));
    std::printf("\n| run | solve (s) | sensor (s) |\n|---|---|---|\n");
    for (const Run& r : runs) std::printf("| %s | %.2f | %.2f |\n", r.label.c_str(), r.solve_s, r.sensor_s);

    sylva::PlotSpec p;
    p.title = "4 m aspen plot, NIR: realistic trees and porous crowns with and without the gap field";
    p.x_label = "view zenith (deg, > 0 on the sun's side)";
    p.y_label = "BRF";
    p.marker_x = 45;
    p.marker_label = "sun";
    for (const Run& r : runs) {
      sylva::PlotSeries s;
      s.label = r.label;
      for (const sylva::BrfView& v : r.brf) {
        s.x.push_back(v.view.vza_deg);
        s.y.push_back(v.bands[nir].brf);
      }
      p.series.push_back(s);
    }
    std::filesystem::create_directories(out);
    sylva::write_plot(p, out / "simplified-aspen-hotspot-nir.png");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
