#pragma once
// run.json: what a run was given and what it did: the input's text, version, seed, the scene's counts,
// every option used, the solvers' reports, timings, memory against its estimate, the files written
// (docs/experiment.md, "Outputs of sylva run").

#include <string>

#include <sylva/experiment/run/run.hpp>

namespace sylva {

// The JSON text of run.json, indented.
std::string run_record(const Experiment& x, const RunResult& result);

}  // namespace sylva
