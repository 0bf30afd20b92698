// sylva: the command-line front end. It parses arguments, calls the library and reports; no physics here.
// Exit codes: 0 success, 1 bad input (the message names file, line and value), 2 bad command line,
// 3 an I/O error, 4 a limit reached (a memory estimate above --max-memory or the available memory, a
// string or patch limit), 70 an internal error (a bug: please report it), 130 interrupted by SIGINT,
// 143 by SIGTERM (128 + the signal; docs/reliability.md).
// Under an MPI launcher (mpirun -np R sylva run ...; docs/distributed.md) every rank runs the same command:
// rank 0 alone shows progress, prints and writes the outputs, and an error on any rank ends the whole job
// with that rank's message and exit code (MPI_Abort), so no rank is left waiting.

#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>
#include <thread>

#include <fmt/format.h>

#include <sylva/core/cancel.hpp>
#include <sylva/core/distributed.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/version_info.hpp>

#include "commands.hpp"

namespace {

// The end of a run that failed: the exit code, after the message. Over several ranks the job ends on every
// rank with it. An input error is the same on every rank (they read the same files), so only rank 0 says
// it; another rank waits for rank 0 to end the job, and ends it itself (with its message) if rank 0 did
// not fail.
int fail(const std::string& message, int code, bool same_on_every_rank = false) {
  using namespace sylva;
  const Ranks& r = ranks();
  if (!r.distributed()) {
    fmt::print(stderr, "{}\n", message);
    return code;
  }
  if (r.root()) r.abort(message, code);
  if (same_on_every_rank) std::this_thread::sleep_for(std::chrono::seconds(10));
  r.abort(fmt::format("sylva: rank {} of {}: {}", r.rank(), r.size(), message.substr(message.find(':') + 2)), code);
}

// Worker threads per rank: all cores, or with several ranks on one node, an equal share of them.
int default_threads() {
  const int node = sylva::ranks_on_this_node();
  if (node <= 1) return 0;
  return std::max(1, int(std::thread::hardware_concurrency()) / node);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sylva;
  start_ranks(argc, argv);
  struct StopRanks {
    ~StopRanks() { stop_ranks(); }
  } stop;  // every normal return ends MPI (a failure ends the job in fail())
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
  commands.push_back(cli::add_options_command(app, global));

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
  if (!ranks().root()) {
    global.quiet = true;  // rank 0 reports
    if (!std::freopen("/dev/null", "w", stdout)) return fail("sylva: error: cannot silence a rank's output", 3);
  }
  try {
    if (global.quiet) Progress::set_default_mode(ProgressMode::Quiet);
    set_thread_count(global.threads ? global.threads : default_threads());
    if (!max_memory.empty()) set_memory_cap(parse_bytes(max_memory));
    install_cancel_handlers();
    for (const auto& c : commands)
      if (c.app->parsed()) c.run();
  } catch (const InputError& e) {
    return fail(fmt::format("sylva: error: {}", e.what()), 1, true);
  } catch (const IoError& e) {
    return fail(fmt::format("sylva: error: {}", e.what()), 3);
  } catch (const LimitError& e) {
    return fail(fmt::format("sylva: error: {}", e.what()), 4, true);
  } catch (const Cancelled& e) {
    // Under a launcher, a SIGTERM is how mpirun stops the ranks when one of them failed or it was interrupted.
    const std::string why = ranks().distributed() && e.signal() == 15
                                ? " (the launcher stops every rank this way when a rank fails or the job is interrupted: its "
                                  "message above or below says which)"
                                : "";
    return fail(fmt::format("sylva: {}{}", e.what(), why), 128 + (e.signal() ? e.signal() : 2), true);
  } catch (const std::exception& e) {
    return fail(fmt::format("sylva: internal error: {}", e.what()), 70);
  }
  return 0;
}
