#include <sylva/experiment/run/estimate.hpp>

#include <algorithm>
#include <iterator>

#include <fmt/format.h>

#include <sylva/core/distributed.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/experiment/run/solvers.hpp>
#include <sylva/raycast/ray_caster.hpp>

namespace sylva {
namespace {
std::uint64_t output_bytes(const Experiment& x, const OutputSelection& outputs) {
  const std::uint64_t bands = x.bands.size(), buffers = 4u << 20;
  const OutputPlan plan(outputs, x.world.elements().patches);
  std::uint64_t bytes = buffers;
  // PatchTotals: area, sunlit fraction, and per side and band irradiance, direct irradiance and exitance,
  // and per band the absorbed flux.
  if (plan.has("patches.csv") && x.world.elements().split())
    bytes += x.world.elements().patches * (2 * sizeof(double) + sizeof(float) + (6 + 1) * bands * sizeof(double));
  std::uint64_t pixels = 0;
  if (plan.has("images"))
    for (const ImageSpec& im : x.images) pixels = std::max(pixels, std::uint64_t(im.width) * std::uint64_t(im.height));
  return bytes + pixels * bands * sizeof(float);
}

}  // namespace

RunEstimate estimate_run(const Experiment& x) { return estimate_run(x, x.outputs); }

RunEstimate estimate_run(const Experiment& x, const OutputSelection& outputs) {
  RunEstimate e;
  const Scene& s = x.world.geometry();
  const std::uint64_t patches = s.patch_count();
  e.scene_bytes = patches * sizeof(Patch) + s.triangles().size() * (sizeof(Triangle) + sizeof(Vec3f) + sizeof(float)) +
                  s.vertices().size() * sizeof(Vec3f) + s.discs().size() * sizeof(Disc) +
                  s.outlines().size() * sizeof(std::uint32_t) + s.copies().size() * sizeof(Scene::Copy) + estimate_caster_bytes(s);
  for (const SolverEntry& solver : solver_entries())
    if (solver.used(x.solver)) solver.estimate(x, e);
  e.output_bytes = output_bytes(x, outputs);
  return e;
}

std::string RunEstimate::summary(const ElementMap& elements) const {
  std::string rays = fmt::format("{} rays", Progress::human(double(total_rays())));
  if (photons) rays += fmt::format(", {} photons", Progress::human(double(photons)));
  const std::string patches = elements.split() ? fmt::format("{} patches ({} elements)", elements.patches, elements.elements())
                                               : fmt::format("{} patches", elements.patches);
  const std::string per_rank = ranks().distributed() ? fmt::format(" per rank (of {}; the scene on every rank)", ranks().size()) : "";
  // The parts are those held at the peak; form-factor lists released before it are named beside them.
  const std::string lists = form_factor_list_bytes > form_factor_bytes
                                ? fmt::format("; the form-factor lists, {}, are released before it", format_bytes(form_factor_list_bytes))
                                : "";
  return fmt::format("estimate: {}, {} of memory{} at its peak (scene {}, form factors {}, solution {}, outputs {}{}), {}", patches,
                     format_bytes(total_bytes()), per_rank, format_bytes(scene_bytes), format_bytes(form_factor_bytes),
                     format_bytes(solution_bytes + photon_bytes), format_bytes(output_bytes), lists, rays);
}

void check_run_memory(const Experiment& x, const OutputSelection& outputs) {
  const RunEstimate e = estimate_run(x, outputs);
  const std::string replicates = x.setup.replicates > 1 ? fmt::format(" in each of {} replicates", x.setup.replicates) : "";
  const std::string detail =
      x.solver == SolverKind::photon
          ? fmt::format("photon tallies {} for {} batches", format_bytes(e.photon_bytes), x.photon.batches())
          : fmt::format("form factors {} for {} patch sides x {} rays{}", format_bytes(e.form_factor_bytes),
                        2 * x.world.geometry().patch_count(), x.radiosity_replicate(0).form_factors.rays_per_side,
                        replicates);
  check_memory(e.total_bytes(), fmt::format("the run ({}; {})", e.summary(x.world.elements()), detail));
}

}  // namespace sylva
