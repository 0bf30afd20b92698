// sylva compare RUN_A RUN_B -o DIR: the normal difference nd = (A - B) / (A + B) of two runs' BRF.

#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/experiment/run/compare.hpp>

#include "commands.hpp"

namespace sylva::cli {
namespace {
struct CompareArgs {
  std::string a, b, out;
  bool force = false;
};
}  // namespace

Command add_compare_command(CLI::App& app, const GlobalOptions&) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand("compare", "Normal difference of two runs' BRF (A taken as the brighter, r_max)");
  sub->add_option("run_a", args->a, "Output folder of run A (r_max)")->required();
  sub->add_option("run_b", args->b, "Output folder of run B")->required();
  sub->add_option("-o,--output", args->out, "Output folder")->required();
  sub->add_flag("--force", args->force, "Overwrite nd.csv, nd.png and nd.svg if they exist");
  return {sub, [args] {
            namespace fs = std::filesystem;
            const auto a = read_brf_csv(fs::path(args->a) / "brf.csv");
            const auto b = read_brf_csv(fs::path(args->b) / "brf.csv");
            const auto rows = normal_difference(a, b);
            fs::create_directories(args->out);
            if (!args->force && fs::exists(fs::path(args->out) / "nd.csv"))
              throw InputError(fmt::format("'{}' exists; use --force to overwrite it", (fs::path(args->out) / "nd.csv").string()));
            write_comparison(rows, fmt::format("normal difference: {} vs {}", fs::path(args->a).filename().string(),
                                               fs::path(args->b).filename().string()),
                             args->out);
            fmt::print("wrote nd.csv, nd.png and nd.svg in {} ({} rows)\n", args->out, rows.size());
          }};
}

}  // namespace sylva::cli
