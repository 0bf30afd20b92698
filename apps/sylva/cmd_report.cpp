// sylva report RUN_DIR [--max-patches N]: writes RUN_DIR/report.html, the run's report for a browser.

#include <fmt/format.h>

#include <memory>
#include <sylva/report/report.hpp>

#include "commands.hpp"

namespace sylva::cli {
namespace {
struct ReportArgs {
  std::string dir;
  ReportOptions options;
};
}  // namespace

void print_report_result(const ReportResult& r) {
  for (const std::string& n : r.notes) fmt::print("note: {}\n", n);
  const std::string scene = r.patches_total == 0 ? ""
                            : r.patches_shown == r.patches_total
                                ? fmt::format(", 3D view of all {} patches", r.patches_total)
                                : fmt::format(", 3D view of {} of {} patches", r.patches_shown, r.patches_total);
  fmt::print("wrote {} ({:.1f} MB{}) in {:.2f} s\n", r.path.string(), double(r.bytes) / 1e6, scene, r.seconds);
}

Command add_report_command(CLI::App& app, const GlobalOptions&) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand("report", "Write RUN_DIR/report.html: the run's report, one file for a browser");
  sub->add_option("run_dir", args->dir, "Output folder of sylva run (or of sylva compare)")->required();
  sub->add_option("--max-patches", args->options.max_patches,
                  "Most patches the 3D view shows; larger scenes are thinned (default 200000)")
      ->check(CLI::PositiveNumber);
  return {sub, [args] { print_report_result(write_report(args->dir, args->options)); }};
}

}  // namespace sylva::cli
