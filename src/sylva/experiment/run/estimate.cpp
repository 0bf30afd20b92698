#include <sylva/experiment/run/estimate.hpp>

#include <algorithm>
#include <iterator>

#include <fmt/format.h>

#include <sylva/core/distributed.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/core/sampling.hpp>

namespace sylva {
namespace {
// Embree's structures per primitive it stores (its BVH nodes and its copy of the primitive), from Embree's own
// memory count (run.json memory.ray_caster_bytes; docs/performance.md, "Where a patch's bytes go"): 92.5 bytes a
// triangle on the 27 m stand, about 64 a disc of the HET04-sized clouds; an instance's node and transform.
constexpr std::uint64_t bvh_bytes_per_triangle = 96, bvh_bytes_per_disc = 64, bvh_bytes_per_instance = 512;
// Bytes a ray takes in the delta-coded hit lists, in hundredths, counting every ray cast: 2.37 measured on the
// 27 m stand and 2.81 on the hectare (docs/performance.md, "Delta-coded hit lists" and "A hectare of forest":
// more of its steps are escaped), rounded up; fewer where many rays reach the sky.
constexpr std::uint64_t coded_bytes_per_ray = 285;

// Embree's bytes for the scene: an instanced leaf cloud stores its leaves once, and one instance per crown;
// a repeated group of patches its prototype's triangles once (the scene stores no others), one instance a copy.
std::uint64_t ray_caster_bytes(const Scene& s) {
  std::uint64_t discs = s.discs().size(), instances = s.copies().size();
  const std::vector<std::uint8_t> instanced = s.instanced_clouds();
  for (std::size_t c = 0; c < instanced.size(); ++c)
    if (instanced[c]) {
      const Scene::DiscCloud& cl = s.disc_clouds()[c];
      discs -= std::uint64_t(cl.leaves) * (cl.origins.size() - 1);
      instances += cl.origins.size();
    }
  return s.triangles().size() * bvh_bytes_per_triangle + discs * bvh_bytes_per_disc + instances * bvh_bytes_per_instance;
}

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

// The patch sides that cast form-factor rays: not a black back (ComponentOptics::emits).
std::uint64_t emitting_sides(const RadiativeScene& world) {
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < world.geometry().patch_count(); ++i) n += world.optics_of(PatchId(i)).emits(Side::back) ? 2 : 1;
  return n;
}

// The hit-list radiosity's memory beside the scene at its peak, as the form factors' part and the rest.
struct RadiosityPeak {
  std::uint64_t form_factors = 0, solution = 0;
};

// A radiosity run (radiosity/solver.hpp, replicates.hpp) passes through three phases, and the last replicate's
// are the largest. Per replicate (each with its share of the rays per side):
// - its form factors are built: a 4-byte target per emitted ray while casting, then the delta-coded lists
//   beside them (counted as if every ray reached a side: an upper bound) and each receiver's last source in
//   four bytes while they are coded (FormFactors::build), and per slot its offsets and counts. Over N ranks
//   a rank casts its 1/N of the rays and keeps the lists of its 1/N of the receivers, but while they are
//   exchanged it holds its rays as (receiver, source) pairs both sent and received: 16 bytes a ray.
// - it iterates over its lists with four per-side arrays of doubles (irradiance, exitance, the order's
//   exitance and its flux; over several ranks every rank holds them whole, and one more to share them), and
//   the last step in floats when the series is accelerated (counted for every band, an upper bound: only the
//   bands that converge slowly take steps, the NIR of a canopy, and the others hold none).
// - at the end, the solution's four (with E_dir and B1), and with R >= 2 replicates each one's exitance and
//   B1 for the BRF; the lists are released unless the run keeps them (a sweep).
// Between replicates the sum's irradiance and each earlier replicate's exitance are held (the mean exitance is
// made from them at the end), and
// every replicate's solver keeps its sunlit fractions (a float and two doubles a patch).
// k: rays per emitting side in one replicate; emitting: the sides that cast them.
RadiosityPeak radiosity_peak(const Experiment& x, std::uint64_t k, std::uint64_t emitting) {
  const Scene& s = x.world.geometry();
  const std::uint64_t patches = s.patch_count(), sides = 2 * patches, bands = x.bands.size();
  const std::uint64_t array = sides * bands * sizeof(double);
  const std::uint64_t replicates = std::uint64_t(x.setup.replicates);
  const std::uint64_t r_n = std::uint64_t(ranks().size());
  const std::uint64_t rays = (emitting * k + r_n - 1) / r_n, target = sizeof(std::uint32_t);
  const std::uint64_t build = r_n > 1 ? rays * 2 * sizeof(std::uint64_t) : rays * target + sides * sizeof(std::uint32_t);
  const std::uint64_t lists = rays * coded_bytes_per_ray / 100 + sides * (sizeof(std::uint64_t) + 4 * sizeof(std::uint16_t));
  const std::uint64_t slots = patches * 2 * sizeof(std::uint32_t);  // the spatial order's maps
  const std::uint64_t earlier_lists = x.radiosity.keep_form_factors ? (replicates - 1) * lists : 0;
  const std::uint64_t held = (replicates > 1 ? replicates : 0) * array;  // the sum's irradiance, R - 1 exitances
  const std::uint64_t sunlit = replicates * patches * (sizeof(float) + 2 * sizeof(double));
  const std::uint64_t iteration =
      (4 + (r_n > 1 ? 1 : 0)) * array + (x.radiosity.accelerate ? array / 2 : 0) + patches * sizeof(double);  // and the areas
  const std::uint64_t end = (replicates > 1 ? 4 + 2 * replicates : 4) * array;
  const RadiosityPeak phases[] = {
      {earlier_lists + lists + build + slots, held + sunlit},
      {earlier_lists + lists + slots, held + sunlit + iteration},
      {x.radiosity.keep_form_factors ? replicates * lists : 0, end + sunlit},
  };
  return *std::max_element(std::begin(phases), std::end(phases), [](const RadiosityPeak& a, const RadiosityPeak& b) {
    return a.form_factors + a.solution < b.form_factors + b.solution;
  });
}

}  // namespace

RunEstimate estimate_run(const Experiment& x) { return estimate_run(x, x.outputs); }

RunEstimate estimate_run(const Experiment& x, const OutputSelection& outputs) {
  RunEstimate e;
  const Scene& s = x.world.geometry();
  const std::uint64_t patches = s.patch_count(), sides = 2 * patches, bands = x.bands.size();
  e.scene_bytes = patches * sizeof(Patch) + s.triangles().size() * (sizeof(Triangle) + sizeof(Vec3f) + sizeof(float)) +
                  s.vertices().size() * sizeof(Vec3f) + s.discs().size() * sizeof(Disc) +
                  s.outlines().size() * sizeof(std::uint32_t) + s.copies().size() * sizeof(Scene::Copy) + ray_caster_bytes(s);
  if (x.solver != SolverKind::photon) {
    const RadiosityOptions one = x.radiosity_replicate(0);
    const auto [nx, ny] = stratified_grid(one.form_factors.rays_per_side);
    const std::uint64_t k = std::min(65535, nx * ny), replicates = std::uint64_t(x.setup.replicates);
    const std::uint64_t emitting = emitting_sides(x.world);
    const RadiosityPeak peak = radiosity_peak(x, k, emitting);
    e.form_factor_bytes = peak.form_factors;
    e.solution_bytes = peak.solution;
    e.form_factor_rays = emitting * k * replicates;
    e.sun_rays = patches * std::uint64_t(one.sun_samples) * replicates;
    e.brf_rays = std::uint64_t(x.views.size()) * std::uint64_t(x.sensor.rays_per_view) * 2;  // a ray and its shadow ray
  }
  if (x.solver != SolverKind::radiosity) {
    e.photons = x.photon.traced();
    // Per-batch tallies of every view (a few terms each) and component, per band, for the standard
    // errors; fixed-point accumulators per patch side and band; the solution's four per-side arrays.
    const std::uint64_t components = s.components().size();
    e.photon_bytes = x.photon.batches() * (4 * std::uint64_t(x.views.size()) + 2 * components + 4) * bands * sizeof(double) +
                     sides * bands * sizeof(std::int64_t) + sides * sizeof(std::int64_t) + 4 * sides * bands * sizeof(double);
  }
  e.output_bytes = output_bytes(x, outputs);
  return e;
}

std::string RunEstimate::summary(const ElementMap& elements) const {
  std::string rays = fmt::format("{} rays", Progress::human(double(total_rays())));
  if (photons) rays += fmt::format(", {} photons", Progress::human(double(photons)));
  const std::string patches = elements.split() ? fmt::format("{} patches ({} elements)", elements.patches, elements.elements())
                                               : fmt::format("{} patches", elements.patches);
  const std::string per_rank = ranks().distributed() ? fmt::format(" per rank (of {}; the scene on every rank)", ranks().size()) : "";
  return fmt::format("estimate: {}, {} of memory{} (scene {}, form factors {}, solution {}, outputs {}), {}", patches, format_bytes(total_bytes()), per_rank,
                     format_bytes(scene_bytes), format_bytes(form_factor_bytes),
                     format_bytes(solution_bytes + photon_bytes), format_bytes(output_bytes), rays);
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
