#include <sylva/radiosity/form_factors.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/raycast/emission.hpp>
#include <sylva/radiosity/partition.hpp>

namespace sylva {
namespace {
constexpr std::uint32_t to_sky = 0xFFFFFFFFu;
constexpr std::uint32_t to_nothing = 0xFFFFFFFEu;
constexpr std::uint32_t to_itself = 0xFFFFFFFDu;  // returned to the side it left (porous facets)

// 21 bits of x spread to every third bit.
std::uint64_t spread3(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

}  // namespace

std::vector<PatchId> spatial_patch_order(const Scene& scene) {
  const std::size_t n = scene.patch_count();
  const Bounds b = scene.bounds();
  const Vec3 size{std::max(b.hi.x - b.lo.x, 1e-9), std::max(b.hi.y - b.lo.y, 1e-9), std::max(b.hi.z - b.lo.z, 1e-9)};
  std::vector<std::pair<std::uint64_t, PatchId>> keys(n);
  parallel_for_chunks(n, 65536, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3& c = scene.patch(PatchId(i)).centroid;
      const auto q = [](double v) { return std::uint64_t((v > 0 ? (v < 1 ? v : 1.0) : 0.0) * 2097151.0); };
      keys[i] = {spread3(q((c.x - b.lo.x) / size.x)) | spread3(q((c.y - b.lo.y) / size.y)) << 1 |
                     spread3(q((c.z - b.lo.z) / size.z)) << 2,
                 PatchId(i)};
    }
  });
  std::sort(keys.begin(), keys.end());
  std::vector<PatchId> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = keys[i].second;
  return order;
}

namespace {

// How one side's K rays ended: the attempts drawn (rays that left plus returns), and among them the sky,
// lost and returned ones; buried counts the draws not kept because they started inside a closed solid.
struct SideCounts {
  std::uint32_t attempts = 0, sky = 0, lost = 0, returned = 0;
  std::uint64_t buried = 0;
};

// The stratified emission of one side: K rays, each written to `out` as the side it reached (or to_sky,
// to_nothing, to_itself). A ray returned to the side is drawn again, up to `tries` times, from a new point
// in a new direction: the side's K rays leave, and the returns are counted for the solver.
// A ray that meets the inside of a closed solid (a branch, Patch::back_interior with opaque optics) did not
// leave from the plant's surface, or it passes through a hole in the mesh: it left from a part of the side
// buried in the solid (the foot of a branch inside its parent, internodes overlapping at a bend, the soil
// under a trunk, a petiole's end in its twig) or it enters an internode's open end. A buried part is no
// surface: it receives no light (its sun rays and every ray towards it are stopped there), and its share
// of the side's rays would carry the side's mean exitance into the black inside. So such a ray is drawn
// again from a new point in a new direction, up to `tries` times, and not counted: the side's flux leaves
// through its exposed part. (An open end is a hole of the mesh, not of the plant: its rays are drawn again
// too. The photon tracer absorbs the light that enters one: docs/physics.md, closed branches.)
class SideEmitter {
 public:
  SideEmitter(const RadiativeScene& world, std::pair<int, int> grid, int tries)
      : m_world(world), m_scene(world.geometry()), m_caster(world.caster()), m_nx(grid.first), m_ny(grid.second),
        m_k(std::min(65535, m_nx * m_ny)), m_tries(tries), m_pts(std::size_t(m_nx) * m_ny), m_dirs(m_pts.size()),
        m_perm(m_pts.size()), m_points(m_pts.size()), m_rank(block_ranks(m_nx, m_ny)), m_by_rank(m_pts.size()), m_rays(m_pts.size()), m_batch(m_pts.size()),
        m_hits(m_pts.size()), m_batch_hits(m_pts.size()), m_solids(world.has_solids()) {}

  SideCounts emit(std::size_t side, std::uint64_t seed, std::uint32_t* out) {
    const auto patch = PatchId(side / 2);
    const bool back = (side & 1u) != 0;
    Rng rng = Rng::for_task(seed, side);
    stratified_2d(rng, m_nx, m_ny, m_pts);
    stratified_2d(rng, m_nx, m_ny, m_dirs);
    // Pair point and direction strata at random (a Latin pairing of the two grids).
    for (std::uint32_t i = 0; i < m_perm.size(); ++i) m_perm[i] = i;
    for (std::size_t i = m_perm.size(); i > 1; --i) std::swap(m_perm[i - 1], m_perm[rng.uniform_int(std::uint32_t(i))]);
    m_scene.sample_points(patch, m_pts, m_points);
    // The side's first rays in one batch; returns and redraws one by one after, in the rays' order, so the
    // random stream is the same as one ray at a time.
    cast_first_rays(back);
    // A new draw: a point and a direction at random.
    const auto draw = [&](std::uint32_t) {
      const SurfacePoint sp = m_scene.sample_point(patch, rng.uniform(), rng.uniform());
      const Point2 u{rng.uniform(), rng.uniform()};
      return leaving(sp, u, back);
    };
    SideCounts n;
    for (int r = 0; r < m_k; ++r) {
      Emission e = continue_emission(m_caster, std::uint32_t(m_tries), draw, m_rays[r], m_hits[r]);
      for (int t = 1; t < m_tries && enters_a_solid(e); ++t) {
        ++n.buried;
        e = cast_emission(m_caster, std::uint32_t(m_tries), draw);
      }
      n.attempts += e.returns + (e.left() ? 1 : 0);
      n.returned += e.returns;
      out[r] = record(e, n);
    }
    if (n.returned == n.attempts) {
      // Nothing left this side (it intercepts next to nothing): its light is counted as lost rather than
      // returned for ever.
      std::fill_n(out, m_k, to_nothing);
      n = {std::uint32_t(m_k), 0, std::uint32_t(m_k), 0, n.buried};
    }
    return n;
  }

 private:
  // The direction strata in blocks of 4 x 4 cells: the rank of each cell (j nx + i), block by block. A block
  // maps to directions in one wedge of the hemisphere (sample_disk_concentric keeps a square's quadrants in
  // the disc's quadrants), so consecutive ranks make packets of rays with similar directions.
  static std::vector<std::uint32_t> block_ranks(int nx, int ny) {
    constexpr int b = 4;
    std::vector<std::uint32_t> rank(std::size_t(nx) * std::size_t(ny));
    std::uint32_t next = 0;
    for (int bj = 0; bj < ny; bj += b)
      for (int bi = 0; bi < nx; bi += b)
        for (int j = bj; j < std::min(ny, bj + b); ++j)
          for (int i = bi; i < std::min(nx, bi + b); ++i) rank[std::size_t(j) * nx + i] = next++;
    return rank;
  }

  // The first ray of each of the side's K rays (its stratified point and direction) cast in one batch, in the
  // order of their directions' blocks (the caster traces consecutive rays in packets): m_rays and m_hits by ray.
  void cast_first_rays(bool back) {
    std::fill(m_by_rank.begin(), m_by_rank.end(), no_ray);
    for (int r = 0; r < m_k; ++r) m_by_rank[m_rank[m_perm[r]]] = std::uint32_t(r);
    std::size_t n = 0;
    for (const std::uint32_t r : m_by_rank)
      if (r != no_ray) {
        m_rays[r] = leaving(m_points[r], m_dirs[m_perm[r]], back);
        m_batch[n++] = m_rays[r];
      }
    m_caster.intersect(std::span<const Ray>(m_batch.data(), n), std::span<Hit>(m_batch_hits.data(), n));
    n = 0;
    for (const std::uint32_t r : m_by_rank)
      if (r != no_ray) m_hits[r] = m_batch_hits[n++];
  }

  // The ray from sp on this side (the back's normal is -sp.normal) along the cosine-distributed direction of u.
  static Ray leaving(const SurfacePoint& sp, Point2 u, bool back) {
    const Vec3 normal = back ? -sp.normal : sp.normal;
    return Ray::leaving(sp, Frame::from_normal(normal).to_world(sample_cosine_hemisphere(u.x, u.y)));
  }

  bool enters_a_solid(const Emission& e) const {
    return m_solids && e.hit.hit() && e.hit.side == Side::back && m_world.optics_of(e.hit.patch).back_interior;
  }

  static std::uint32_t record(const Emission& e, SideCounts& n) {
    if (!e.left()) return to_itself;
    if (e.hit.hit()) return side_index(e.hit.patch, e.hit.side);
    if (e.hit.kind == HitKind::sky) return ++n.sky, to_sky;
    return ++n.lost, to_nothing;
  }

  const RadiativeScene& m_world;
  const Scene& m_scene;
  const RayCaster& m_caster;
  int m_nx, m_ny, m_k, m_tries;
  std::vector<Point2> m_pts, m_dirs;
  std::vector<std::uint32_t> m_perm;
  std::vector<SurfacePoint> m_points;
  std::vector<std::uint32_t> m_rank, m_by_rank;  // block_ranks, and the ray (or no_ray) of each rank
  std::vector<Ray> m_rays, m_batch;             // by ray, and in the batch's order
  std::vector<Hit> m_hits, m_batch_hits;
  bool m_solids;
  static constexpr std::uint32_t no_ray = 0xFFFFFFFFu;
};

// The hit lists' code (FormFactors::for_each_source reads it): a receiver's first source as its zig-zagged
// distance from the receiver's slot, then each source's step from the one before; a number in one 16-bit
// unit, or from 0xFFFF on as the unit 0xFFFF and three more (48 bits).
constexpr std::uint16_t escape = 0xFFFFu;

std::uint64_t zigzag(std::int64_t d) { return d >= 0 ? std::uint64_t(d) << 1 : (std::uint64_t(-(d + 1)) << 1) | 1u; }

std::size_t step_units(std::uint64_t v) { return v < escape ? 1 : 4; }

std::uint16_t* put_step(std::uint64_t v, std::uint16_t* out) {
  if (v < escape) {
    *out++ = std::uint16_t(v);
    return out;
  }
  *out++ = escape;
  for (int i = 0; i < 3; ++i) *out++ = std::uint16_t(v >> (16 * i));
  return out;
}

// Units of one list (sources ascending) of the receiver at `slot`; with `out`, the list is written there.
std::size_t code_list(std::uint64_t slot, const std::uint32_t* src, std::size_t n, std::uint16_t* out) {
  if (n == 0) return 0;
  std::uint64_t v = zigzag(std::int64_t(src[0]) - std::int64_t(slot));
  std::size_t units = step_units(v);
  if (out) out = put_step(v, out);
  for (std::size_t i = 1; i < n; ++i) {
    v = src[i] - src[i - 1];
    units += step_units(v);
    if (out) out = put_step(v, out);
  }
  return units;
}

// Codes the lists of the receivers [lo, hi) (local slots; receiver t's sources are src[first[t] - first[lo]...
// first[t + 1] - first[lo]), ascending; slot_base + t its slot) into `lists` from unit `at` on, in parallel,
// setting offsets[t]; returns the unit after them. Sizes first, then each list at its place.
std::uint64_t code_lists(std::size_t lo, std::size_t hi, std::size_t slot_base, const std::vector<std::uint64_t>& first,
                         const std::uint32_t* src, std::uint64_t at, std::vector<std::uint64_t>& offsets,
                         UninitVector<std::uint16_t>& lists) {
  const auto list = [&](std::size_t t) { return src + (first[t] - first[lo]); };
  parallel_for_chunks(hi - lo, 4096, [&](std::size_t b, std::size_t e, std::size_t) {
    for (std::size_t t = lo + b; t < lo + e; ++t) offsets[t + 1] = code_list(slot_base + t, list(t), first[t + 1] - first[t], nullptr);
  });
  offsets[lo] = at;
  for (std::size_t t = lo; t < hi; ++t) offsets[t + 1] += offsets[t];
  parallel_for_chunks(hi - lo, 4096, [&](std::size_t b, std::size_t e, std::size_t) {
    for (std::size_t t = lo + b; t < lo + e; ++t)
      code_list(slot_base + t, list(t), first[t + 1] - first[t], lists.data() + offsets[t]);
  });
  return offsets[hi];
}

// Room for the coded lists of `entries` rays: four units each at most (an escaped step); only the pages the
// code is written to become resident, and the size is set to what was written at the end.
void reserve_lists(UninitVector<std::uint16_t>& lists, std::uint64_t entries) {
  UninitVector<std::uint16_t>().swap(lists);
  lists.resize(std::max<std::uint64_t>(1, 4 * entries));
}

// The targets' sides (K per slot; slots without rays skipped) as slots, in place, the ends (to_sky and the
// others) kept: the one pass of random reads of the positions, so that the inversion's scans read the
// targets alone.
template <typename SlotOf>
void targets_to_slots(UninitVector<std::uint32_t>& targets, const std::vector<std::uint16_t>& rays, int k, SlotOf&& slot_of) {
  parallel_for_chunks(rays.size(), 4096, [&](std::size_t b, std::size_t e, std::size_t) {
    for (std::size_t s = b; s < e; ++s) {
      if (!rays[s]) continue;
      for (std::uint32_t& t : std::span<std::uint32_t>(targets.data() + s * std::size_t(k), std::size_t(k)))
        if (t < to_itself) t = slot_of(t);
    }
  });
}

// Per-receiver coded lists of the sources of `targets` (K slots per slot; slots without rays skipped),
// sources in increasing order, coded as they are met: the targets are read in source order, so each
// receiver's sources come in increasing order, each a step from the one before. Two scans of the targets:
// the units of each list (so that each has its exact place), then the code. The receivers are split into
// ranges, one task each: every task reads all the targets (a stream) and codes only its own receivers' rays
// (the random writes), so the result does not depend on the threads. The targets are gone on return.
void invert_targets(UninitVector<std::uint32_t>& targets, const std::vector<std::uint16_t>& rays, int k,
                    std::vector<std::uint64_t>& offsets, UninitVector<std::uint16_t>& lists) {
  const std::size_t slots = rays.size();
  const std::size_t parts = std::min<std::size_t>(slots, std::size_t(std::max(1, thread_count())));
  // op(t, s) for every ray of slot s that reached slot t, in increasing s for each t, each task over its
  // range of receivers.
  const auto for_each_ray = [&](const auto& op) {
    parallel_for_chunks(parts, 1, [&](std::size_t begin, std::size_t end, std::size_t) {
      for (std::size_t part = begin; part < end; ++part) {
        const std::size_t r_lo = slots * part / parts, r_hi = slots * (part + 1) / parts;
        for (std::size_t s = 0; s < slots; ++s) {
          if (!rays[s]) continue;
          for (int r = 0; r < k; ++r) {
            const std::uint32_t t = targets[s * k + r];  // to_itself and the other ends are above every slot
            if (t >= r_lo && t < r_hi) op(t, s);
          }
        }
      }
    });
  };
  // The step that codes source s of receiver t after its source `last` (none: its first).
  constexpr std::uint32_t none = 0xFFFFFFFFu;
  const auto step = [](std::uint32_t t, std::uint32_t last, std::size_t s) {
    return last == none ? zigzag(std::int64_t(s) - std::int64_t(t)) : std::uint64_t(s - last);
  };
  std::vector<std::uint32_t> last(slots, none);
  offsets.assign(slots + 1, 0);
  for_each_ray([&](std::uint32_t t, std::size_t s) {
    offsets[t + 1] += step_units(step(t, last[t], s));
    last[t] = std::uint32_t(s);
  });
  for (std::size_t t = 0; t < slots; ++t) offsets[t + 1] += offsets[t];
  UninitVector<std::uint16_t>().swap(lists);
  lists.resize(offsets[slots]);
  // Each list written from its start, offsets[t] its write position (then its end, and offsets[t + 1]).
  std::fill(last.begin(), last.end(), none);
  for_each_ray([&](std::uint32_t t, std::size_t s) {
    offsets[t] = std::uint64_t(put_step(step(t, last[t], s), lists.data() + offsets[t]) - lists.data());
    last[t] = std::uint32_t(s);
  });
  for (std::size_t t = slots; t > 0; --t) offsets[t] = offsets[t - 1];
  offsets[0] = 0;
  UninitVector<std::uint32_t>().swap(targets);
}

}  // namespace

namespace {

// The per-slot counts of a build.
struct CountArrays {
  std::vector<std::uint16_t>&rays, &sky, &lost, &returned;
};

// Casts the rays of both sides of the patches at positions [begin, end) of `order` (the sides that emit):
// the side in slot t (2 * position + side bit) writes its K targets to target_of(t - 2 * begin) and its
// counts into `counts` at t. Returns the buried draws.
template <typename TargetOf>
std::uint64_t cast_sides(const RadiativeScene& world, const FormFactorOptions& options, std::span<const std::uint8_t> emits,
                         std::span<const PatchId> order, std::size_t begin, std::size_t end, TargetOf&& target_of,
                         CountArrays counts, Progress* progress) {
  const std::pair<int, int> grid = stratified_grid(options.rays_per_side);
  const int k = std::min(65535, grid.first * grid.second);
  const int tries = std::clamp(65535 / k, 1, 64);  // draws per ray when a caster returns rays (porous facets)
  std::atomic<std::uint64_t> buried_total{0};
  // One random stream per side, so results do not depend on the chunking, the threads or the ranks; the
  // sides in the patches' spatial order.
  parallel_for_chunks(2 * (end - begin), 64, [&](std::size_t b, std::size_t e, std::size_t) {
    SideEmitter emitter(world, grid, tries);
    std::uint64_t buried = 0;
    for (std::size_t i = b; i < e; ++i) {
      const std::size_t s = 2 * std::size_t(order[begin + i / 2]) + (i & 1u), t = 2 * begin + i;
      if (!emits[s]) continue;
      const SideCounts n = emitter.emit(s, options.seed, target_of(i));
      counts.rays[t] = std::uint16_t(n.attempts);
      counts.sky[t] = std::uint16_t(n.sky);
      counts.lost[t] = std::uint16_t(n.lost);
      counts.returned[t] = std::uint16_t(n.returned);
      buried += n.buried;
    }
    buried_total += buried;
    if (progress) progress->add(std::uint64_t(e - b) * k);
  });
  return buried_total;
}

// The rays of this rank's slots (targets, K per slot, from the rank's first slot on) sent to the ranks that
// own their receivers, as (receiver slot << 32 | source slot) pairs; what the others sent to this rank
// comes back.
std::vector<std::vector<std::uint64_t>> send_to_receivers(const PatchPartition& part, UninitVector<std::uint32_t>& targets,
                                                          const std::vector<std::uint16_t>& rays, int k) {
  const auto for_each_ray = [&](const auto& op) {
    for (std::size_t s = 2 * part.begin(); s < 2 * part.end(); ++s) {
      if (!rays[s]) continue;
      for (int r = 0; r < k; ++r) {
        const std::uint32_t side = targets[(s - 2 * part.begin()) * std::size_t(k) + std::size_t(r)];
        if (side < to_itself) op(2 * part.position_of(PatchId(side / 2)) + (side & 1u), s);
      }
    }
  };
  const Blocks& blocks = part.blocks();
  std::vector<std::size_t> count(std::size_t(part.parts()), 0);
  for_each_ray([&](std::uint32_t t, std::size_t) { ++count[std::size_t(blocks.owner(t / 2))]; });
  std::vector<std::vector<std::uint64_t>> send(std::size_t(part.parts()));
  for (std::size_t r = 0; r < send.size(); ++r) send[r].reserve(count[r]);
  for_each_ray([&](std::uint32_t t, std::size_t s) {
    send[std::size_t(blocks.owner(t / 2))].push_back(std::uint64_t(t) << 32 | std::uint64_t(s));
  });
  UninitVector<std::uint32_t>().swap(targets);
  return ranks().exchange(send);
}

// Per-receiver coded lists of the received (receiver, source) slot pairs, sources in increasing order as on
// one rank; offsets over this rank's slots only (from its first slot).
void invert_received(const PatchPartition& part, std::vector<std::vector<std::uint64_t>>& received,
                              std::vector<std::uint64_t>& offsets, UninitVector<std::uint16_t>& lists) {
  const std::size_t first_slot = 2 * part.begin(), slots = 2 * part.own_patches();
  std::vector<std::uint64_t> first(slots + 1, 0);
  for (const auto& from : received)
    for (std::uint64_t pair : from) ++first[(pair >> 32) - first_slot + 1];
  for (std::size_t s = 0; s < slots; ++s) first[s + 1] += first[s];
  UninitVector<std::uint32_t> sources(first[slots]);
  std::vector<std::uint64_t> fill(first.begin(), first.end() - 1);
  for (auto& from : received) {
    for (std::uint64_t pair : from) sources[fill[(pair >> 32) - first_slot]++] = std::uint32_t(pair);
    std::vector<std::uint64_t>().swap(from);
  }
  parallel_for_chunks(slots, 512, [&](std::size_t b, std::size_t e, std::size_t) {
    for (std::size_t slot = b; slot < e; ++slot)
      std::sort(sources.begin() + std::ptrdiff_t(first[slot]), sources.begin() + std::ptrdiff_t(first[slot + 1]));
  });
  offsets.assign(slots + 1, 0);
  reserve_lists(lists, first[slots]);
  lists.resize(code_lists(0, slots, first_slot, first, sources.data(), 0, offsets, lists));
}

}  // namespace

FormFactors FormFactors::build(const RadiativeScene& world, const FormFactorOptions& options,
                               std::span<const std::uint8_t> emits, Progress* progress, const PatchPartition* partition) {
  const Scene& scene = world.geometry();
  if (options.rays_per_side < 1 || options.rays_per_side > max_rays_per_side)
    throw InputError(fmt::format("rays per side {} is outside [1, {}]", options.rays_per_side, max_rays_per_side));
  const std::size_t sides = 2 * scene.patch_count();
  SYLVA_CHECK(emits.size() == sides, "{} emission flags for {} sides", emits.size(), sides);
  SYLVA_CHECK(!partition || partition->patch_count() == scene.patch_count(), "a partition of {} patches for {}",
              partition ? partition->patch_count() : 0, scene.patch_count());
  const std::pair<int, int> grid = stratified_grid(options.rays_per_side);
  const int k = std::min(65535, grid.first * grid.second);
  if (sides > std::size_t(to_itself) - 1) throw LimitError(fmt::format("{} patch sides exceed the 32-bit side index", sides));

  FormFactors ff;
  ff.m_k = k;
  ff.m_rays.assign(sides, 0);
  ff.m_sky.assign(sides, 0);
  ff.m_lost.assign(sides, 0);
  ff.m_returned.assign(sides, 0);
  const CountArrays counts{ff.m_rays, ff.m_sky, ff.m_lost, ff.m_returned};
  const auto t0 = std::chrono::steady_clock::now();
  if (partition) ff.m_order.assign(partition->order().begin(), partition->order().end());
  else ff.m_order = spatial_patch_order(scene);
  ff.m_position.resize(scene.patch_count());
  for (std::size_t at = 0; at < ff.m_order.size(); ++at) ff.m_position[ff.m_order[at]] = std::uint32_t(at);
  const bool split = partition && partition->distributed();
  const std::size_t first = split ? partition->begin() : 0, last = split ? partition->end() : scene.patch_count();
  // Uninitialised: the slots of sides that cast no rays (a one-sided soil's back) are never written or read,
  // and their pages never made resident.
  UninitVector<std::uint32_t> targets(2 * (last - first) * std::size_t(k));
  std::uint64_t buried = cast_sides(
      world, options, emits, ff.m_order, first, last, [&](std::size_t local) { return targets.data() + local * std::size_t(k); },
      counts, progress);
  if (split) {
    for (std::vector<std::uint16_t>* v : {&ff.m_rays, &ff.m_sky, &ff.m_lost, &ff.m_returned})
      ranks().share_blocks(std::span<std::uint16_t>(*v), partition->blocks(), 2);
    ranks().sum_exact(std::span<std::uint64_t>(&buried, 1));
  }
  ff.m_buried = buried;
  const auto t1 = std::chrono::steady_clock::now();
  ff.m_seconds_casting = std::chrono::duration<double>(t1 - t0).count();
  for (std::size_t s = 0; s < sides; ++s) ff.m_total_rays += ff.m_rays[s];
  if (!split) {
    targets_to_slots(targets, ff.m_rays, k, [&](std::uint32_t side) { return ff.slot_of(side); });
    invert_targets(targets, ff.m_rays, k, ff.m_offsets, ff.m_lists);
  } else {
    std::vector<std::vector<std::uint64_t>> received = send_to_receivers(*partition, targets, ff.m_rays, k);
    for (std::size_t r = 0; r < received.size(); ++r)
      if (int(r) != ranks().rank()) ff.m_exchanged += received[r].size() * sizeof(std::uint64_t);
    invert_received(*partition, received, ff.m_offsets, ff.m_lists);
    ff.m_first_slot = 2 * partition->begin();
  }
  ff.m_seconds_inversion = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  return ff;
}

std::vector<std::uint32_t> FormFactors::incoming(std::uint32_t side) const {
  const std::size_t slot = slot_of(side);
  SYLVA_CHECK(slot >= m_first_slot && slot + 1 - m_first_slot < m_offsets.size(), "side {} is another rank's receiver", side);
  std::vector<std::uint32_t> out;
  for_each_source(slot, [&](std::uint32_t source) { out.push_back(side_at(source)); });
  return out;
}


double FormFactors::factor(std::uint32_t from, std::uint32_t to) const {
  const std::uint32_t f = slot_of(from);
  if (!m_rays[f]) return 0.0;
  std::size_t hits = 0;
  for_each_source(slot_of(to), [&](std::uint32_t source) { hits += source == f ? 1 : 0; });
  return double(hits) / m_rays[f];
}

std::size_t FormFactors::memory_bytes() const {
  return m_offsets.size() * sizeof(std::uint64_t) + list_bytes() +
         (m_order.size() + m_position.size()) * sizeof(std::uint32_t) + 4 * m_rays.size() * sizeof(std::uint16_t);
}

}  // namespace sylva
