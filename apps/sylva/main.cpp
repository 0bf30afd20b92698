// sylva: the command-line front end. It parses arguments, calls the library and reports; no physics here.
// Exit codes: 0 success, 1 bad input (the message names file, line and value), 2 bad command line,
// 3 an I/O error, 4 a limit reached (a memory estimate above --max-memory or the available memory, a
// string or patch limit), 70 an internal error (a bug: please report it), 130 interrupted by SIGINT,
// 143 by SIGTERM (128 + the signal; docs/reliability.md).

#include <exception>
#include <iostream>

#include <fmt/format.h>

#include <sylva/core/cancel.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/version_info.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace sylva;
  CLI::App app{"sylva: radiation regime of 3D vegetation canopies", "sylva"};
  app.require_subcommand(0, 1);
  cli::GlobalOptions global;
  bool version = false;
  app.add_flag("--version", version, "Print the version and the git revision, then exit");
  app.add_flag("-q,--quiet", global.quiet, "No progress output");
  app.add_option("-j,--threads", global.threads, "Worker threads (0 = all cores)")->check(CLI::NonNegativeNumber);
  std::string max_memory;
  app.add_option("--max-memory", max_memory, "Refuse work whose memory estimate exceeds this (e.g. 4G, 512M)");
  app.fallthrough();
  std::vector<cli::Command> commands;
  commands.push_back(cli::add_run_command(app, global));
  commands.push_back(cli::add_compare_command(app, global));
  commands.push_back(cli::add_scene_command(app, global));
  // (further subcommands: one line each, below)
  commands.push_back(cli::add_lsystem_command(app, global));
  commands.push_back(cli::add_goms_command(app, global));
  commands.push_back(cli::add_report_command(app, global));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (version) {
    fmt::print("sylva {} (git {})\n", SYLVA_VERSION_STRING, SYLVA_GIT_REVISION);
    return 0;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
    return 2;
  }
  // Subcommands run from their callbacks, invoked here so errors are translated in one place.
  try {
    if (global.quiet) Progress::set_default_mode(ProgressMode::Quiet);
    set_thread_count(global.threads);
    if (!max_memory.empty()) set_memory_cap(parse_bytes(max_memory));
    install_cancel_handlers();
    for (const auto& c : commands)
      if (c.app->parsed()) c.run();
  } catch (const InputError& e) {
    fmt::print(stderr, "sylva: error: {}\n", e.what());
    return 1;
  } catch (const IoError& e) {
    fmt::print(stderr, "sylva: error: {}\n", e.what());
    return 3;
  } catch (const LimitError& e) {
    fmt::print(stderr, "sylva: error: {}\n", e.what());
    return 4;
  } catch (const Cancelled& e) {
    fmt::print(stderr, "sylva: {}\n", e.what());
    return 128 + (e.signal() ? e.signal() : 2);
  } catch (const std::exception& e) {
    fmt::print(stderr, "sylva: internal error: {}\n", e.what());
    return 70;
  }
  return 0;
}
