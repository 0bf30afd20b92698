#include <sylva/radiosity/memory.hpp>

#include <algorithm>
#include <iterator>

#include <sylva/core/sampling.hpp>
#include <sylva/radiosity/form_factors.hpp>

namespace sylva {
namespace {

// Bytes a ray takes in the delta-coded hit lists, in hundredths, counting every ray cast: 2.37 measured on the
// 27 m stand and 2.81 on the hectare (docs/performance.md, "Delta-coded hit lists" and "A hectare of forest":
// more of its steps are escaped), rounded up; fewer where many rays reach the sky.
constexpr std::uint64_t coded_bytes_per_ray = 285;

// The patch sides that cast form-factor rays: not a black back (ComponentOptics::emits).
std::uint64_t emitting_sides(const RadiativeScene& world) {
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < world.geometry().patch_count(); ++i) n += world.optics_of(PatchId(i)).emits(Side::back) ? 2 : 1;
  return n;
}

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
RadiosityMemory peak_of(const RadiativeScene& world, const RadiosityOptions& o, std::uint64_t replicates, std::uint64_t r_n,
                        std::uint64_t k, std::uint64_t emitting) {
  const Scene& s = world.geometry();
  const std::uint64_t patches = s.patch_count(), sides = 2 * patches, bands = world.bands().size();
  const std::uint64_t array = sides * bands * sizeof(double);
  const std::uint64_t rays = (emitting * k + r_n - 1) / r_n, target = sizeof(std::uint32_t);
  const std::uint64_t build = r_n > 1 ? rays * 2 * sizeof(std::uint64_t) : rays * target + sides * sizeof(std::uint32_t);
  const std::uint64_t lists = rays * coded_bytes_per_ray / 100 + sides * (sizeof(std::uint64_t) + 4 * sizeof(std::uint16_t));
  const std::uint64_t slots = patches * 2 * sizeof(std::uint32_t);  // the spatial order's maps
  const std::uint64_t earlier_lists = o.keep_form_factors ? (replicates - 1) * lists : 0;
  const std::uint64_t held = (replicates > 1 ? replicates : 0) * array;  // the sum's irradiance, R - 1 exitances
  const std::uint64_t sunlit = replicates * patches * (sizeof(float) + 2 * sizeof(double));
  const std::uint64_t iteration =
      (4 + (r_n > 1 ? 1 : 0)) * array + (o.accelerate ? array / 2 : 0) + patches * sizeof(double);  // and the areas
  const std::uint64_t end = (replicates > 1 ? 4 + 2 * replicates : 4) * array;
  const RadiosityMemory phases[] = {
      {earlier_lists + lists + build + slots, held + sunlit},
      {earlier_lists + lists + slots, held + sunlit + iteration},
      {o.keep_form_factors ? replicates * lists : 0, end + sunlit},
  };
  RadiosityMemory peak = *std::max_element(std::begin(phases), std::end(phases), [](const RadiosityMemory& a, const RadiosityMemory& b) {
    return a.form_factors + a.solution < b.form_factors + b.solution;
  });
  peak.lists = o.keep_form_factors ? replicates * lists : lists;
  return peak;
}

}  // namespace

RadiosityMemory estimate_radiosity_memory(const RadiativeScene& world, const RadiosityOptions& replicate, int replicates,
                                          int ranks) {
  const auto [nx, ny] = stratified_grid(replicate.form_factors.rays_per_side);
  const std::uint64_t k = std::uint64_t(std::min(max_rays_per_side, nx * ny)), r = std::uint64_t(replicates);
  const std::uint64_t emitting = emitting_sides(world);
  RadiosityMemory m = peak_of(world, replicate, r, std::uint64_t(ranks), k, emitting);
  m.form_factor_rays = emitting * k * r;
  m.sun_rays = world.geometry().patch_count() * std::uint64_t(replicate.sun_samples) * r;
  return m;
}

}  // namespace sylva
