#pragma once
// Each subcommand registers itself on the application; main() only dispatches and translates errors.

#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

namespace sylva {
struct ReportResult;
}

namespace sylva::cli {

// Options every subcommand shares.
struct GlobalOptions {
  bool quiet = false;
  int threads = 0;  // 0 = all cores
};

// A subcommand and what runs when it is chosen (after parsing, inside main's error translation).
struct Command {
  CLI::App* app;
  std::function<void()> run;
};

Command add_run_command(CLI::App& app, const GlobalOptions& global);
Command add_compare_command(CLI::App& app, const GlobalOptions& global);
Command add_scene_command(CLI::App& app, const GlobalOptions& global);
// (further subcommands: one declaration each, below)
Command add_lsystem_command(CLI::App& app, const GlobalOptions& global);
Command add_goms_command(CLI::App& app, const GlobalOptions& global);
Command add_report_command(CLI::App& app, const GlobalOptions& global);
Command add_options_command(CLI::App& app, const GlobalOptions& global);

// What `sylva report` and `sylva run --report` print about the report they wrote.
void print_report_result(const ReportResult& result);

}  // namespace sylva::cli
