// Dense-matrix radiosity (radiosity/dense.hpp) side by side with the hit-list solver (radiosity/solver.hpp) on
// the scenes of bench/scaling: random canopies of disc leaves (radius 5 cm, LAI 2, spherical LAD, 0.5-2.5 m)
// over 0.5 m soil facets, the tile grown with the leaf count, red and NIR, sun at zenith 30, 64 rays per side,
// 16 sun samples, tolerance 1e-6. Per patch count, three runs, each in its own child process so that its peak
// RSS is its own: the hit lists, the dense matrix with Jacobi (parallel rows), the dense matrix with
// Gauss-Seidel (serial). Each reports the wall time of form factors + sunlit fractions + iteration (the ray
// caster, common to all, apart), of the iteration alone, the view-factor storage, the peak RSS, and the
// dense runs the largest relative difference of their irradiances from the hit lists' (per side and band).
// The sizes grow while the matrix fits in half the available memory and a dense run is predicted under the
// step limit. Then the patch counts at which each method runs out of this machine's memory, from the
// measured bytes, and the dense solver's own refusal at that count. Results: docs/performance.md.
// Usage: dense_bench [largest patch count, default 40000] [step limit in seconds, default 300]
//                    [smallest patch count, default 1000]

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/radiosity/dense.hpp>

using namespace sylva;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

enum Method { lists = 0, jacobi = 1, gauss_seidel = 2 };
const char* const method_name[] = {"hit lists", "dense Jacobi", "dense Gauss-Seidel"};

// What a child sends back through its pipe (plain data).
struct Step {
  int ok = 0;
  char error[1024] = {};
  std::size_t patches = 0;
  int threads = 0, iterations = 0;
  double seconds_caster = 0, seconds_total = 0, seconds_ff = 0, seconds_fill = 0, seconds_sun = 0, seconds_solve = 0;
  std::uint64_t storage = 0;
  double albedo[2] = {0, 0};
  double closure = 0;      // largest |closure| / incident over the bands
  double difference = -1;  // largest relative difference of H from the hit lists' (dense runs)
  long peak_kb = 0;        // filled in by the parent (wait4)
};

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The leaf count that gives about `patches` patches with the soil facets (1.57% of the leaves at LAI 2).
std::string canopy_yaml(double patches) {
  const double leaves = std::round(patches / (1.0 + 3.141592653589793 * 0.05 * 0.05 / 2.0 / 0.25));
  const double side = std::sqrt(leaves * 3.141592653589793 * 0.05 * 0.05 / 2.0);
  return fmt::format(
      "bands: [{{name: red, nm: 670}}, {{name: nir, nm: 860}}]\n"
      "materials:\n  soil: {{reflectance: [0.127, 0.159]}}\n"
      "  leaf: {{reflectance: [0.0546, 0.4957], transmittance: [0.0149, 0.4409]}}\n"
      "scene:\n  tile: [{0:.4f}, {0:.4f}]\n"
      "  random_leaves: {{count: {1:.0f}, shape: disc, size: 0.05, layer: [0.5, 2.5], seed: 3}}\n"
      "  ground: {{facet: 0.5}}\n"
      "sun: {{zenith: 30, azimuth: 180}}\n",
      side, leaves);
}

fs::path irradiance_file(const fs::path& dir, double patches) { return dir / fmt::format("h_{:.0f}.bin", patches); }

Step run_step(double patches, Method method, const fs::path& dir) {
  Step st;
  const Experiment x = parse_experiment(canopy_yaml(patches), "dense_bench.yaml");
  st.patches = x.world.geometry().patch_count();
  st.threads = thread_count();
  auto t0 = Clock::now();
  x.world.caster();  // built on first use: here, so that its time stays apart
  st.seconds_caster = seconds_since(t0);
  t0 = Clock::now();
  RadiativeSolution r;
  if (method == lists) {
    RadiositySolver solver(x.radiosity);
    r = solver.solve(x.world);
    st.seconds_total = seconds_since(t0);
    st.seconds_ff = r.radiosity->seconds_form_factors;
    std::ofstream(irradiance_file(dir, patches), std::ios::binary)
        .write(reinterpret_cast<const char*>(r.irradiance.data()),
               std::streamsize(r.irradiance.size() * sizeof(double)));
  } else {
    DenseRadiositySolver solver(x.radiosity, method == jacobi ? DenseIteration::jacobi : DenseIteration::gauss_seidel);
    r = solver.solve(x.world);
    st.seconds_total = seconds_since(t0);
    st.seconds_ff = r.radiosity->seconds_form_factors;
    st.seconds_fill = solver.seconds_fill();
    std::vector<double> ref(r.irradiance.size());
    std::ifstream in(irradiance_file(dir, patches), std::ios::binary);
    if (in.read(reinterpret_cast<char*>(ref.data()), std::streamsize(ref.size() * sizeof(double)))) {
      st.difference = 0;
      for (std::size_t i = 0; i < ref.size(); ++i)
        st.difference = std::max(st.difference, std::abs(r.irradiance[i] - ref[i]) / std::max(ref[i], 1e-9));
    }
  }
  const RadiosityReport& report = *r.radiosity;
  st.storage = report.form_factor_bytes;
  st.seconds_sun = report.seconds_sun;
  st.seconds_solve = report.seconds_iteration;
  st.iterations = report.iterations;
  for (std::size_t k = 0; k < 2; ++k) {
    st.albedo[k] = r.energy.albedo(k);
    st.closure = std::max(st.closure, std::abs(r.energy.closure(k)) / r.energy.incident[k]);
  }
  st.ok = 1;
  return st;
}

// Runs one step in a child process (fork before the parent starts any thread); its peak RSS from wait4.
Step run_child(double patches, Method method, const fs::path& dir) {
  int fd[2];
  if (pipe(fd) != 0) std::exit(1);
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    Step st;
    try {
      st = run_step(patches, method, dir);
    } catch (const std::exception& e) {
      std::snprintf(st.error, sizeof st.error, "%s", e.what());
    }
    if (write(fd[1], &st, sizeof st) != ssize_t(sizeof st)) _exit(2);
    _exit(0);
  }
  close(fd[1]);
  Step st;
  const ssize_t got = read(fd[0], &st, sizeof st);
  close(fd[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  if (got != ssize_t(sizeof st)) {
    st = Step{};
    std::snprintf(st.error, sizeof st.error, "child ended without a result (status %d%s)", status,
                  WIFSIGNALED(status) ? fmt::format(", signal {}", WTERMSIG(status)).c_str() : "");
  }
  st.peak_kb = ru.ru_maxrss;
  return st;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  in >> a >> b >> c;
  return fmt::format("{:.2f} {:.2f} {:.2f}", a, b, c);
}

// MB and GB in powers of 1024, as format_bytes and the LimitError messages print them.
double mb(double bytes) { return bytes / 1048576.0; }
double gb(double bytes) { return bytes / 1073741824.0; }
double peak_bytes(const Step& s) { return double(s.peak_kb) * 1024.0; }  // ru_maxrss is in KiB

}  // namespace

int main(int argc, char** argv) {
  Progress::set_default_mode(ProgressMode::Quiet);
  const double largest = argc > 1 ? std::atof(argv[1]) : 40000;
  const double step_limit = argc > 2 ? std::atof(argv[2]) : 300;
  const double smallest = argc > 3 ? std::atof(argv[3]) : 1000;
  const fs::path dir = fs::temp_directory_path() / "sylva_dense_bench";
  fs::create_directories(dir);
  const std::uint64_t total_memory = std::uint64_t(sysconf(_SC_PHYS_PAGES)) * std::uint64_t(sysconf(_SC_PAGESIZE));
  std::printf("load average at start: %s; memory %s total, %s available (powers of 1024, as in LimitError)\n",
              load_average().c_str(), format_bytes(total_memory).c_str(),
              format_bytes(available_memory_bytes()).c_str());

  struct Row {
    double target;
    Step s[3];
  };
  std::vector<Row> rows;
  std::vector<double> sizes = {1000, 2000, 5000, 10000, 20000};
  for (double n = 25000; n <= largest * 1.0001; n *= 1.25) sizes.push_back(n);
  double last_dense_seconds = 0, last_n = 0;
  for (double n : sizes) {
    if (n > largest * 1.0001) break;
    if (n < smallest * 0.9999) continue;
    const double half = 0.5 * double(available_memory_bytes());
    if (double(dense_matrix_bytes(std::size_t(n))) > half) {
      std::printf("stop before %.0f patches: the %.2f GB matrix exceeds half the available memory (%.2f GB)\n", n,
                  gb(double(dense_matrix_bytes(std::size_t(n)))), gb(half));
      break;
    }
    const double predicted = last_n > 0 ? last_dense_seconds * (n / last_n) * (n / last_n) : 0;
    if (predicted > step_limit) {
      std::printf("stop before %.0f patches: a dense run is predicted to take %.0f s, over %.0f s\n", n, predicted,
                  step_limit);
      break;
    }
    Row row{n, {}};
    for (int m = 0; m < 3; ++m) {
      row.s[m] = run_child(n, Method(m), dir);
      const Step& s = row.s[m];
      if (!s.ok) {
        std::printf("%8.0f %-20s failed: %s\n", n, method_name[m], s.error);
        continue;
      }
      std::printf(
          "%8zu %-20s total %8.2f s (form factors %7.2f s, fill %6.2f s, sun %5.2f s, iteration %8.2f s, %3d sweeps)"
          "  storage %9.1f MB  peak %9.1f MB  albedo %.5f %.5f  closure %.1e  max |dH|/H %.1e  (%d threads, caster "
          "%.2f s)\n",
          s.patches, method_name[m], s.seconds_total, s.seconds_ff, s.seconds_fill, s.seconds_sun, s.seconds_solve,
          s.iterations, mb(double(s.storage)), mb(peak_bytes(s)), s.albedo[0], s.albedo[1], s.closure, s.difference,
          s.threads, s.seconds_caster);
      std::fflush(stdout);
    }
    rows.push_back(row);
    last_dense_seconds = std::max(row.s[jacobi].seconds_total, row.s[gauss_seidel].seconds_total);
    last_n = n;
    if (!row.s[jacobi].ok || !row.s[gauss_seidel].ok) break;
  }
  // One larger hit-list run, for the hit lists' bytes per patch.
  const double big = 200000;
  const Step big_lists = run_child(big, lists, dir);
  if (big_lists.ok)
    std::printf("%8zu %-20s total %8.2f s (iteration %.2f s)  storage %9.1f MB  peak %9.1f MB\n", big_lists.patches,
                method_name[lists], big_lists.seconds_total, big_lists.seconds_solve, mb(double(big_lists.storage)),
                mb(peak_bytes(big_lists)));
  std::printf("load average at end: %s\n\n", load_average().c_str());

  std::printf(
      "| patches | method | form factors + sunlit + iteration | iteration alone | sweeps | view-factor storage "
      "| peak RSS | max rel. diff. of H |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const Row& r : rows)
    for (int m = 0; m < 3; ++m) {
      const Step& s = r.s[m];
      if (!s.ok) continue;
      std::printf("| %zu | %s | %.2f s | %.3f s | %d | %.2f MB | %.1f MB | %s |\n", s.patches, method_name[m],
                  s.seconds_total, s.seconds_solve, s.iterations, mb(double(s.storage)), mb(peak_bytes(s)),
                  m == lists ? "" : fmt::format("{:.1e}", s.difference).c_str());
    }
  std::printf(
      "\nRatios, dense / hit lists (Jacobi; Gauss-Seidel):\n| patches | total time | iteration time | storage | "
      "peak RSS |\n| --- | --- | --- | --- | --- |\n");
  for (const Row& r : rows) {
    const Step &a = r.s[lists], &j = r.s[jacobi], &g = r.s[gauss_seidel];
    if (!a.ok || !j.ok || !g.ok) continue;
    std::printf("| %zu | %.1f; %.1f | %.1f; %.1f | %.0f | %.1f; %.1f |\n", a.patches, j.seconds_total / a.seconds_total,
                g.seconds_total / a.seconds_total, j.seconds_solve / a.seconds_solve, g.seconds_solve / a.seconds_solve,
                double(j.storage) / double(a.storage), double(j.peak_kb) / double(a.peak_kb),
                double(g.peak_kb) / double(a.peak_kb));
  }

  // Out of memory. Dense: the peak RSS above the hit-list run's, per matrix entry, at the largest size.
  const Row* last = nullptr;
  for (const Row& r : rows)
    if (r.s[lists].ok && r.s[jacobi].ok) last = &r;
  if (!last) return 1;
  const double n_last = double(last->s[jacobi].patches);
  const double per_entry = (peak_bytes(last->s[jacobi]) - peak_bytes(last->s[lists])) / (4 * n_last * n_last);
  const double available = double(available_memory_bytes());
  const auto dense_oom = [&](double bytes) { return std::sqrt(bytes / (4 * per_entry)); };
  std::printf(
      "\ndense: %.3f bytes of peak RSS per matrix entry (%.0f patches); runs out at about %.0f patches with "
      "the %.2f GB available now, %.0f patches with all %.2f GB of the machine\n",
      per_entry, n_last, dense_oom(available), gb(available), dense_oom(double(total_memory)),
      gb(double(total_memory)));
  // Hit lists: peak RSS per patch between the largest dense size and the larger hit-list run.
  if (big_lists.ok) {
    const Step& a = last->s[lists];
    const double per_patch = (peak_bytes(big_lists) - peak_bytes(a)) / double(big_lists.patches - a.patches);
    const double base = peak_bytes(a) - per_patch * double(a.patches);
    std::printf(
        "hit lists: %.0f bytes of peak RSS per patch (%zu to %zu patches; of which the lists %.0f); run out at "
        "about %.2e patches with the %.2f GB available, %.2e with all %.2f GB\n",
        per_patch, a.patches, big_lists.patches, double(big_lists.storage) / double(big_lists.patches),
        (available - base) / per_patch, gb(available), (double(total_memory) - base) / per_patch,
        gb(double(total_memory)));
  }
  // The dense solver asked for a scene just past the limit: it refuses before casting or allocating.
  const double n_oom = std::ceil(dense_oom(available) / 1000) * 1000;
  const Experiment x = parse_experiment(canopy_yaml(n_oom), "dense_bench.yaml");
  const RadiosityOptions options = x.radiosity;
  std::printf("asking the dense solver for %zu patches (memory limit %.2f GB):\n", x.world.geometry().patch_count(),
              gb(double(memory_limit())));
  try {
    // The check DenseRadiositySolver::solve makes first, before it casts or allocates anything; solving
    // here would cast the whole scene when the estimate fits.
    DenseRadiositySolver solver(options);
    check_dense_memory(x.world.geometry().patch_count(), options.form_factors.rays_per_side);
    std::printf("  accepted (the estimate fits)\n");
  } catch (const LimitError& e) {
    std::printf("  LimitError: %s\n", e.what());
  }
  return 0;
}
