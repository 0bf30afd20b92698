#pragma once
// What a run will cost, estimated before it starts from the built scene and the experiment's settings:
// memory (scene and ray-casting structure, form-factor hit lists, per-side radiosity arrays, photon
// tallies) and rays. run_experiment() refuses a run whose estimate exceeds the memory limit
// (core/resources.hpp); the CLI prints the estimate in its summary.

#include <algorithm>
#include <cstdint>
#include <string>

#include <sylva/experiment/experiment.hpp>

namespace sylva {

struct RunEstimate {
  std::uint64_t scene_bytes = 0;         // patches, triangles, discs, and the ray caster's acceleration structure
  // Radiosity's peak beside the scene (the largest of its phases: the lists built, the iteration, the end;
  // estimate.cpp), as what the form factors hold then (per-ray targets and the lists) and the rest (the
  // solution's and the iteration's per-side, per-band arrays, the sunlit fractions).
  std::uint64_t form_factor_bytes = 0;   // held at the peak
  std::uint64_t form_factor_list_bytes = 0;  // the lists when built (more than the above when released before the peak)
  std::uint64_t solution_bytes = 0;
  std::uint64_t photon_bytes = 0;        // photon tallies (per view, per patch side, per band and batch)
  // The writers' own (after the solve, when the hit lists are gone): per-patch sums of split elements for
  // patches.csv, the pictures' pixels, and the streaming writers' buffers.
  std::uint64_t output_bytes = 0;
  std::uint64_t form_factor_rays = 0, sun_rays = 0, brf_rays = 0, photons = 0;

  std::uint64_t total_bytes() const {
    return scene_bytes + std::max(form_factor_bytes, output_bytes) + solution_bytes + photon_bytes;
  }
  std::uint64_t total_rays() const { return form_factor_rays + sun_rays + brf_rays; }
  // "estimate: 12000 patches, 120.3 MB of memory (form factors 95.0 MB), 2.1M rays"
  std::string summary(const ElementMap& elements) const;
};

// `outputs`: the files the run writes (the experiment's `outputs:` when not given).
RunEstimate estimate_run(const Experiment& experiment);
RunEstimate estimate_run(const Experiment& experiment, const OutputSelection& outputs);

// Throws LimitError with the estimate if it exceeds the memory limit (available memory or --max-memory).
void check_run_memory(const Experiment& experiment, const OutputSelection& outputs);
inline void check_run_memory(const Experiment& experiment) { check_run_memory(experiment, experiment.outputs); }

}  // namespace sylva
