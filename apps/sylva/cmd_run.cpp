// sylva run EXPERIMENT -o DIR: scene -> radiosity -> BRF, with tables, plots and pictures in DIR.

#include <memory>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/experiment/run/estimate.hpp>
#include <sylva/experiment/output/writers.hpp>
#include <sylva/experiment/run/run.hpp>
#include <sylva/experiment/run/sweep.hpp>
#include <sylva/report/report.hpp>

#include "commands.hpp"
#include "outputs.hpp"

namespace sylva::cli {
namespace {

// What --force took away: an earlier run's files that this one did not write again.
void print_removed(const std::vector<std::string>& removed, const std::string& out) {
  if (removed.empty()) return;
  std::string names;
  for (const std::string& n : removed) names += (names.empty() ? "" : ", ") + n;
  fmt::print("note: removed {} file{} an earlier run left in {}: {}\n", removed.size(), removed.size() == 1 ? "" : "s", out, names);
}
struct RunArgs {
  std::string file;
  std::string out;
  bool force = false;
  bool report = false;
  bool resume = false;
  std::string outputs;  // --outputs: overrides the experiment's `outputs:`
};
}  // namespace

Command add_run_command(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "Run an experiment file: radiosity and BRF, tables, plots and pictures");
  sub->add_option("experiment", args->file, "Experiment file (YAML, see docs/experiment.md)")->required();
  sub->add_option("-o,--output", args->out, "Output folder")->required();
  sub->add_flag("--force", args->force, "Write into an existing, non-empty output folder");
  sub->add_flag("--resume", args->resume,
                "A sweep: continue the one recorded in the output folder from its completed combinations");
  sub->add_flag("--report", args->report, "Then write report.html in the folder (as sylva report does)");
  sub->add_option("--outputs", args->outputs,
                  "Files to write, comma-separated (brf.csv,brf.nc,fractions.csv,energy.csv,patches.csv,scene.ply,"
                  "compare.csv,plots,images; default; all); overrides the experiment's outputs:");
  return {sub, [args, &global] {
            std::optional<OutputSelection> outputs;
            if (!args->outputs.empty()) outputs = parse_output_flag(args->outputs);
            if (!read_sweep(args->file).empty()) {
              if (outputs)
                throw InputError(fmt::format("{}: --outputs: a sweep writes brf.csv, energy.csv, lut.nc and run.json", args->file));
              SweepResult r;
              watch_outputs(
                  args->out, [] { return std::vector<std::string>{"brf.csv", "energy.csv", "lut.nc", "run.json"}; },
                  [&] { r = run_sweep(args->file, {args->out, args->force, std::nullopt, args->resume}); });
              fmt::print("sweep: {} runs ({} from the folder's record), {} scenes built, {} solvers made, {:.2f} s; wrote {} files in {}\n",
                         r.runs, r.resumed, r.scenes_built, r.solvers_made, r.seconds_total, r.files.size(), args->out);
              print_removed(r.removed, args->out);
              if (args->report) print_report_result(write_report(args->out));
              return;
            }
            if (args->resume)
              throw InputError(fmt::format("{}: --resume: only a sweep resumes; this file has no sweep section", args->file));
            std::optional<Experiment> loaded;
            RunResult r;
            watch_outputs(
                args->out, [&] { return loaded ? planned_outputs(*loaded, {args->out, args->force, outputs}) : std::vector<std::string>{}; },
                [&] {
                  loaded = load_experiment(args->file);
                  const Experiment& x = *loaded;
                  if (!global.quiet) {
                    for (const auto& l : x.scene_report.lines) fmt::print(stderr, "{}\n", l);
                    fmt::print(stderr, "scene: {} patches, {} bands, {} views\n", x.world.elements().patches, x.bands.size(),
                               x.views.size());
                  }
                  const RunOptions options{args->out, args->force, outputs};
                  fmt::print("{}\n", estimate_run(x, options.outputs_of(x)).summary(x.world.elements()));
                  r = run_experiment(x, options);
                });
            const Experiment& x = *loaded;
            const RadiativeSolution& s = r.primary().solution;
            if (const auto& rep = s.radiosity)
              fmt::print("radiosity: {} orders, {} (largest residual {:.1e}), {:.2f} s\n", rep->iterations,
                         rep->converged ? "converged" : "NOT converged",
                         *std::max_element(rep->residual.begin(), rep->residual.end()),
                         rep->seconds_form_factors + rep->seconds_sun + rep->seconds_iteration);
            else
              fmt::print("photon tracing (the albedos below are its estimates)\n");
            for (std::size_t b = 0; b < x.bands.size(); ++b)
              fmt::print("  {:<8} albedo {:.4f}\n", x.bands[b].name, s.energy.albedo(b));
            fmt::print("BRF: {} views x {} bands, {:.2f} s; total {:.2f} s\n", x.views.size(), x.bands.size(),
                       r.primary().seconds_brf, r.seconds_total);
            for (const std::string& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
            for (const std::string& s : r.skipped) fmt::print("note: {}\n", s);
            print_removed(r.removed, args->out);
            std::optional<ReportResult> report;
            if (args->report) report = write_report(args->out);
            fmt::print("wrote {} files in {}\n", r.files.size() + (report ? 1 : 0), args->out);
            if (report) print_report_result(*report);
          }};
}

}  // namespace sylva::cli
