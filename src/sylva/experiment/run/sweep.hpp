#pragma once
// Sweeps: growth phases and look-up tables. A `sweep:` section of an experiment file varies values of the
// file, each given by its key path, over a list or a range, alone or zipped with others (sweep_plan.hpp).
// Every combination runs, and its rows equal a separate run of the file with those values. What does not
// change is reused: the scene when building it would read the same values (experiment.hpp, BuildCache),
// its form factors while the solver's options are the same too, the sunlit fractions while the sun is.
// Combinations that share a scene run one after the other whatever the section's order.
// One brf.csv gathers all runs, with a leading column per swept key; energy.csv likewise; lut.nc holds
// them as one cube (output/lut_netcdf.hpp). Each combination is recorded in the folder as it completes
// (sweep_record.hpp), and the folder's files are put together from the records.
// Over several ranks (core/distributed.hpp) each rank runs a block of consecutive combinations on its own
// (what they share is reused within the block) and records it; rank 0 gathers their records and alone
// writes the tables: the same as one process's.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <sylva/experiment/run/run.hpp>
#include <sylva/experiment/run/sweep_plan.hpp>

namespace sylva {

// The axes of the file's sweep section (empty if it has none); InputError on a bad entry.
std::vector<SweepAxis> read_sweep(const std::filesystem::path& file);
std::vector<SweepAxis> read_sweep(const ExperimentSpec& spec);

// Checks every combination's settings and materials (experiment.hpp, check_settings), which is fast,
// and with `built`, its numbers at the places the last scene built read them with a range
// (BuildCache::check_ranges): InputError at the value's line in the sweep section, naming the combination.
void check_combinations(const SweepPlan& plan, const ExperimentSpec& base, const BuildCache* built);

struct SweepResult {
  // Scenes built and primary solvers made (each builds its own form factors): summed over the ranks.
  std::size_t runs = 0, scenes_built = 0, solvers_made = 0;
  std::size_t resumed = 0;  // combinations taken from the folder's record (--resume)
  double seconds_total = 0;
  std::vector<std::filesystem::path> files;
  std::vector<std::string> removed;  // an earlier run's files the sweep did not write, removed (--force)
};

// Collective over the active ranks; rank 0's result lists the files written (the others' none). With
// options.resume, continues the sweep recorded in the folder (sweep_record.hpp), refusing it if the
// experiment changed.
SweepResult run_sweep(const std::filesystem::path& file, const RunOptions& options);
SweepResult run_sweep(const ExperimentSpec& spec, const RunOptions& options);

// One combination of a sweep solved in memory: its values (as the axes list them, in axis order), the
// experiment it built, its run (the primary solver's, as a sweep runs no second one) and its time.
struct SweepRun {
  std::vector<std::string> values;
  std::shared_ptr<Experiment> experiment;
  RunResult result;
  double seconds = 0;
};

// Every combination in this process, in order (the last dimension fastest), nothing written; the same
// reuse and the same numbers as run_sweep. `counts`, if given, gets the runs, scenes built, solvers made
// and seconds. InputError for a specification without a sweep section.
std::vector<SweepRun> solve_sweep(const ExperimentSpec& spec, SweepResult* counts = nullptr);

}  // namespace sylva
