#pragma once
// Writing a run folder: one row per file of the catalogue (formats/outputs.hpp) and solver run, each with when
// it applies and its writer; planned_outputs() and write_outputs() walk the same rows, in the same order.

#include <filesystem>
#include <string>
#include <vector>

#include <sylva/experiment/run/run.hpp>

namespace sylva {

// The names of the files run_experiment writes in its folder, in the order it writes them: those of its
// output choice (`outputs:`, experiment/spec/outputs.hpp), and run.json.
std::vector<std::string> planned_outputs(const Experiment& experiment, const RunOptions& options = {});

// Writes every planned file but run.json from the run's results, recording each in result.files (and the
// files the default left out in result.skipped). An interruption stops between two files (Cancelled).
void write_outputs(const Experiment& experiment, const RunOptions& options, RunResult& result);

// After a run wrote `written` into `dir` (with --force, over an earlier run's folder): removes every file an
// earlier sylva run, sweep or report wrote there that this one did not (a file of the catalogue,
// formats/outputs.hpp; lut.nc and a sweep's record, combinations/; report.html), so that the folder holds the
// files of the run that wrote it alone. Other files are left. Returns the names removed, in order.
std::vector<std::string> remove_stale_outputs(const std::filesystem::path& dir,
                                              const std::vector<std::filesystem::path>& written);

}  // namespace sylva
