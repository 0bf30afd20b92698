#include <sylva/experiment/run/run.hpp>

#include <chrono>

#include <fmt/format.h>

#include <sylva/core/distributed.hpp>
#include <sylva/experiment/output/run_record.hpp>
#include <sylva/experiment/output/tables.hpp>
#include <sylva/experiment/output/writers.hpp>
#include <sylva/experiment/run/estimate.hpp>
#include <sylva/experiment/run/solvers.hpp>
#include <sylva/photon/tracer.hpp>
#include <sylva/radiative/replicates.hpp>
#include <sylva/radiative/sun_check.hpp>
#include <sylva/radiosity/replicates.hpp>

namespace sylva {
namespace {


using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void prepare_folder(const std::filesystem::path& out, bool force) {
  namespace fs = std::filesystem;
  if (fs::exists(out)) {
    if (!fs::is_directory(out)) throw InputError(fmt::format("output '{}' exists and is not a folder", out.string()));
    if (!fs::is_empty(out) && !force)
      throw InputError(fmt::format("output folder '{}' exists and is not empty; use --force to write into it", out.string()));
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw IoError(fmt::format("cannot create '{}': {}", out.string(), ec.message()));
}


}  // namespace

const SolverRun* RunResult::photon() const {
  for (const SolverRun& r : runs)
    if (r.solution.photon) return &r;
  return nullptr;
}

SolverRun solve_and_sense(Solver& solver, const Experiment& x, const RadiativeScene& scene, BrfSensorPaths* paths) {
  const auto t0 = Clock::now();
  SolverRun run;
  run.solution = solver.solve(scene, x.views);
  if (!run.solution.brf_estimates.empty()) {
    run.brf = run.solution.brf_estimates;
    run.seconds_brf = since(t0);
    return run;
  }
  // One BRF with the whole sensor budget; over replicates, it also follows each replicate along the same
  // rays for the solution's noise.
  const auto t1 = Clock::now();
  run.brf = compute_brf(scene, run.solution, x.views, x.sensor, solver.replicates(), paths);
  if (!solver.replicates().empty()) add_solution_noise(run.brf);
  run.seconds_brf = since(t1);
  return run;
}


namespace {

void refuse_sweep(const Experiment& x) {
  if (x.sweep_section)
    throw InputError(*x.sweep_section, "sweep: this file is a sweep; run_sweep (sylva run, sylva.run_sweep) runs its "
                                       "combinations, and a single run would run its base values only");
}

// The folder's files from a solved run, run.json last (its total time includes the writing).
void write_folder(const Experiment& x, RunResult& res, const RunOptions& o, Clock::time_point t0) {
  write_outputs(x, o, res);
  res.seconds_total += since(t0);
  write_text(o.out / "run.json", run_record(x, res));
  res.files.push_back(o.out / "run.json");
  res.removed = remove_stale_outputs(o.out, res.files);  // last: an interrupted run leaves the earlier files
}

// Every solver's run, with the sun's check on the primary one; nothing written.
RunResult solve_run(const Experiment& x) {
  const auto t0 = Clock::now();
  RunResult res;
  x.world.caster();  // the acceleration structure, built now so that its time counts as the scene's
  res.seconds_scene = since(t0);
  for (const auto& solver : make_solvers(x)) res.runs.push_back(solve_and_sense(*solver, x, x.world));
  if (ranks().root() && res.primary().solution.radiosity) {
    const SunFluxCheck sun = check_sun_flux(x.world, res.primary().solution, 0.005, 1 << 16, x.seed);
    if (!sun.warning.empty()) res.warnings.push_back(sun.warning);
  }
  res.seconds_total = since(t0);
  return res;
}

}  // namespace

RunResult solve_experiment(const Experiment& x) {
  refuse_sweep(x);
  check_run_memory(x);
  return solve_run(x);
}

void write_run(const Experiment& x, RunResult& result, const RunOptions& o) {
  if (!ranks().root()) return;
  const auto t0 = Clock::now();
  prepare_folder(o.out, o.force);
  result.files.clear();
  write_folder(x, result, o, t0);
}

RunResult run_experiment(const Experiment& x, const RunOptions& o) {
  refuse_sweep(x);
  check_run_memory(x, o.outputs_of(x));  // refuse up front, before the folder is touched
  // Over several ranks (core/distributed.hpp) every rank solves its share and holds the whole result; rank 0
  // alone touches the folder and writes.
  if (ranks().root()) prepare_folder(o.out, o.force);
  RunResult res = solve_run(x);
  if (ranks().root()) write_folder(x, res, o, Clock::now());
  return res;
}

}  // namespace sylva
