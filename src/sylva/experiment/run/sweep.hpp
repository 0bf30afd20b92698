#pragma once
// Sweeps: growth phases and look-up tables. A `sweep:` section of an experiment file varies values of the
// file, each given by its key path, over a list or a range:
//   sweep:
//     sun.zenith: [30, 45, 60]
//     scene.random_leaves.lai: {from: 0.5, to: 3.0, step: 0.5}
// A key may name an entry of a list by its index: `scene.plants[0].lai`. Every combination runs (the first
// key varies slowest), and its rows equal a separate run of the file with those values. What does not
// change is reused: the scene when building it would read the same values (experiment.hpp, BuildCache),
// its form factors while the solver's options are the same too, the sunlit fractions while the sun is.
// One brf.csv gathers all runs, with a leading column per swept key; energy.csv likewise.
// Over several ranks (core/distributed.hpp) each rank runs a block of consecutive combinations on its own
// (what they share is reused within the block), and rank 0 gathers their rows in combination order and
// alone writes the folder: the same tables as one process's.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <sylva/experiment/run/run.hpp>

namespace sylva {

struct SweepAxis {
  std::string key;                  // dotted path, e.g. "sun.zenith"
  std::vector<std::string> values;  // as YAML scalars
};

// The axes of the file's sweep section (empty if it has none); InputError on a bad entry.
std::vector<SweepAxis> read_sweep(const std::filesystem::path& file);
std::vector<SweepAxis> read_sweep(const ExperimentSpec& spec);

struct SweepResult {
  // Scenes built and primary solvers made (each builds its own form factors): summed over the ranks.
  std::size_t runs = 0, scenes_built = 0, solvers_made = 0;
  double seconds_total = 0;
  std::vector<std::filesystem::path> files;
};

// Collective over the active ranks; rank 0's result lists the files written (the others' none).
SweepResult run_sweep(const std::filesystem::path& file, const RunOptions& options);
SweepResult run_sweep(const ExperimentSpec& spec, const RunOptions& options);

// One combination of a sweep solved in memory: its values (as the axes list them, in axis order), the
// experiment it built and its run (the primary solver's, as a sweep runs no second one).
struct SweepRun {
  std::vector<std::string> values;
  std::shared_ptr<Experiment> experiment;
  RunResult result;
};

// Every combination in this process, in order (the last axis fastest), nothing written; the same reuse and
// the same numbers as run_sweep. `counts`, if given, gets the runs, scenes built, solvers made and seconds.
// InputError for a specification without a sweep section.
std::vector<SweepRun> solve_sweep(const ExperimentSpec& spec, SweepResult* counts = nullptr);

}  // namespace sylva
