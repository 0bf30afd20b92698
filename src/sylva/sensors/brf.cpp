#include <sylva/sensors/brf.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/distributed.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/core/statistics.hpp>

namespace sylva {
namespace {

// One batch of one view: sums of pi L / E_h per band over its rays, and what the rays saw.
struct Accum {
  std::vector<double> total, single_canopy, single_ground, multiple;
  std::vector<double> replicate_multiple;  // [replicate * bands + band]
  ViewFractions seen;  // counts of rays, turned into fractions at the end
  int rays = 0;
  Accum(std::size_t nb, std::size_t replicates)
      : total(nb), single_canopy(nb), single_ground(nb), multiple(nb), replicate_multiple(replicates * nb) {}
};

// An Accum as a fixed-width block of doubles, to bring every rank's batches to every rank: the four sums
// per band, the replicates' sums, the five counts of what the rays saw, and the ray count (the counts are
// integers below 2^53, exact as doubles).
std::size_t accum_width(std::size_t nb, std::size_t replicates) { return (4 + replicates) * nb + 6; }

void pack(const Accum& a, double* out) {
  for (const std::vector<double>* v : {&a.total, &a.single_canopy, &a.single_ground, &a.multiple, &a.replicate_multiple})
    out = std::copy(v->begin(), v->end(), out);
  for (double x : {a.seen.sunlit_leaf, a.seen.shaded_leaf, a.seen.sunlit_soil, a.seen.shaded_soil, a.seen.other}) *out++ = x;
  *out = double(a.rays);
}

void unpack(const double* in, Accum& a) {
  for (std::vector<double>* v : {&a.total, &a.single_canopy, &a.single_ground, &a.multiple, &a.replicate_multiple}) {
    std::copy(in, in + v->size(), v->begin());
    in += v->size();
  }
  for (double* x : {&a.seen.sunlit_leaf, &a.seen.shaded_leaf, &a.seen.sunlit_soil, &a.seen.shaded_soil, &a.seen.other}) *x = *in++;
  a.rays = int(*in);
}

// Every task's Accum on every rank, after each rank filled those of its block.
void share_accums(std::vector<Accum>& acc, const Blocks& blocks, std::size_t nb, std::size_t replicates) {
  const Ranks& r = ranks();
  if (!r.distributed()) return;
  const std::size_t width = accum_width(nb, replicates);
  std::vector<double> flat(acc.size() * width, 0.0);
  for (std::size_t task = blocks.begin(r.rank()); task < blocks.end(r.rank()); ++task) pack(acc[task], &flat[task * width]);
  r.share_blocks(std::span<double>(flat), blocks, width);
  for (std::size_t task = 0; task < acc.size(); ++task) unpack(&flat[task * width], acc[task]);
}

// The ray toward a stratified point u of the view's footprint.
Ray view_ray(const BrfSensorOptions& o, const Tile& tile, double z_top, const Vec3& v, const Frame& vf, const Point2& u) {
  Ray r;
  if (o.projection == Projection::orthographic) {
    r.origin = {tile.x0 + u.x * tile.size_x(), tile.y0 + u.y * tile.size_y(), z_top};
    r.direction = -v;
    return r;
  }
  const Vec3 aim{0.5 * (tile.x0 + tile.x1), 0.5 * (tile.y0 + tile.y1), 0.0};
  r.origin = aim + v * o.distance_m;
  // Uniform in solid angle over the cone around -v.
  const double cos_max = std::cos(radians(0.5 * o.fov_deg));
  const double cz = 1 - u.x * (1 - cos_max), sz = std::sqrt(std::max(0.0, 1 - cz * cz));
  const double phi = 2 * pi * u.y;
  r.direction = -vf.to_world({sz * std::cos(phi), sz * std::sin(phi), cz});
  return r;
}

void add_sample(const RadianceSample& rs, const std::vector<double>& single, const std::vector<double>& multiple,
                const std::vector<double>& replicate_multiple, Accum& a) {
  if (rs.kind == RadianceSample::Kind::none) {
    a.seen.other += 1;
    return;
  }
  const bool soil = rs.kind == RadianceSample::Kind::soil;
  if (soil) (rs.sunlit ? a.seen.sunlit_soil : a.seen.shaded_soil) += 1;
  else (rs.sunlit ? a.seen.sunlit_leaf : a.seen.shaded_leaf) += 1;
  for (std::size_t b = 0; b < single.size(); ++b) {
    a.total[b] += single[b] + multiple[b];
    (soil ? a.single_ground : a.single_canopy)[b] += single[b];
    a.multiple[b] += multiple[b];
  }
  for (std::size_t i = 0; i < replicate_multiple.size(); ++i) a.replicate_multiple[i] += replicate_multiple[i];
}

// The view's BRF from its batches: the parts over all rays, the standard error from the batches' spread.
BrfView reduce_view(const ViewDirection& view, std::span<const Accum> batches, std::size_t nb) {
  BrfView bv;
  bv.view = view;
  bv.bands.resize(nb);
  double n_total = 0;
  for (const Accum& a : batches) n_total += a.rays;
  for (std::size_t b = 0; b < nb; ++b) {
    BrfBand& r = bv.bands[b];
    for (const Accum& a : batches) {
      r.single_canopy += a.single_canopy[b];
      r.single_ground += a.single_ground[b];
      r.multiple_and_sky += a.multiple[b];
    }
    r.single_canopy /= n_total;
    r.single_ground /= n_total;
    r.multiple_and_sky /= n_total;
    const std::size_t replicates = batches.front().replicate_multiple.size() / nb;
    r.replicate_multiple.assign(replicates, 0.0);
    for (std::size_t k = 0; k < replicates; ++k) {
      for (const Accum& a : batches) r.replicate_multiple[k] += a.replicate_multiple[k * nb + b];
      r.replicate_multiple[k] /= n_total;
    }
    r.brf = r.single_canopy + r.single_ground + r.multiple_and_sky;
    const auto spread = [&](double mean, const auto& part) {
      return batch_standard_error(batches.size(), mean, [&](std::size_t g) { return part(batches[g])[b] / batches[g].rays; });
    };
    r.standard_error = spread(r.brf, [](const Accum& a) -> const std::vector<double>& { return a.total; });
    r.single_canopy_stderr = spread(r.single_canopy, [](const Accum& a) -> const std::vector<double>& { return a.single_canopy; });
    r.single_ground_stderr = spread(r.single_ground, [](const Accum& a) -> const std::vector<double>& { return a.single_ground; });
    r.multiple_stderr = spread(r.multiple_and_sky, [](const Accum& a) -> const std::vector<double>& { return a.multiple; });
  }
  ViewFractions& f = bv.fractions;
  for (const Accum& a : batches) {
    f.sunlit_leaf += a.seen.sunlit_leaf;
    f.shaded_leaf += a.seen.shaded_leaf;
    f.sunlit_soil += a.seen.sunlit_soil;
    f.shaded_soil += a.seen.shaded_soil;
    f.other += a.seen.other;
  }
  for (double* x : {&f.sunlit_leaf, &f.shaded_leaf, &f.sunlit_soil, &f.shaded_soil, &f.other}) *x /= n_total;
  return bv;
}

// The choices RadianceField::evaluate makes from the optics and the solution along a ray: which sides emit
// and which transmit (per optics slot), which sides re-emit. A tape is valid for another call only if
// they are the same.
std::vector<std::uint8_t> choices_along_rays(const RadiativeScene& scene, const RadiativeSolution& sol) {
  std::vector<std::uint8_t> out;
  for (std::size_t slot = 0; slot < scene.optics_slots(); ++slot) {
    const ComponentOptics& c = scene.slot_optics(slot);
    std::uint8_t bits = std::uint8_t(c.emits(Side::back) ? 1 : 0);
    for (int s = 0; s < 2; ++s)
      for (double t : c.side(s ? Side::back : Side::front).transmittance)
        if (t > 0) bits |= std::uint8_t(2 << s);
    out.push_back(bits);
  }
  for (std::size_t side = 0; side < sol.re_emission.size(); ++side) out.push_back(sol.re_emits(side) ? 1 : 0);
  return out;
}

}  // namespace

struct BrfSensorPaths::State {
  std::optional<RadiativeScene> scene;  // whose geometry the tapes follow
  std::vector<ViewDirection> views;
  BrfSensorOptions options;
  std::size_t first_task = 0, replicates = 0;
  std::vector<std::uint8_t> choices;
  Vec3 sun;
  std::vector<RayTape> tapes;  // this rank's tasks, from first_task
  bool complete = false;       // every tape recorded whole (a call stopped half way leaves it false)

  bool same_rays(const RadiativeScene& s, std::span<const ViewDirection> v, const BrfSensorOptions& o, std::size_t first,
                 std::size_t reps, std::size_t mine) const {
    return complete && scene && scene->shares_geometry(s) && std::equal(views.begin(), views.end(), v.begin(), v.end()) &&
           options == o && first_task == first && replicates == reps && tapes.size() == mine;
  }
  std::size_t bytes() const {
    std::size_t n = 0;
    for (const RayTape& t : tapes) n += t.hits.capacity() * sizeof(RayTape::Met) + t.lit.capacity() + 4 * t.lit_hit.capacity();
    return n;
  }
};

BrfSensorPaths::BrfSensorPaths(std::size_t max_bytes) : m_max_bytes(max_bytes) {}
BrfSensorPaths::~BrfSensorPaths() = default;
std::size_t BrfSensorPaths::bytes() const { return m_state ? m_state->bytes() : 0; }

namespace {

// How this call uses the paths: play them back (the sun's shadow rays too, or those traced again), record
// them, or neither (none given, or more hits than they may keep).
std::optional<RayTape::Mode> tape_mode(BrfSensorPaths::State* st, std::size_t max_bytes, const RadiativeScene& scene,
                                       const RadiativeSolution& sol, std::span<const ViewDirection> views,
                                       const BrfSensorOptions& o, std::size_t first, std::size_t mine,
                                       std::size_t replicates, std::uint64_t rays) {
  if (!st) return std::nullopt;
  const std::vector<std::uint8_t> choices = choices_along_rays(scene, sol);
  const Vec3 sun = scene.light().sun_direction();
  if (st->same_rays(scene, views, o, first, replicates, mine) && st->choices == choices) {
    const bool sun_moved = !(st->sun.x == sun.x && st->sun.y == sun.y && st->sun.z == sun.z);
    st->sun = sun;
    return sun_moved ? RayTape::Mode::replay_hits : RayTape::Mode::replay;
  }
  // A view ray meets one point and its gather rays one each a side; each point is lit or not.
  const std::uint64_t hits = rays * std::uint64_t(1 + 2 * std::max(0, o.gather_rays));
  *st = BrfSensorPaths::State{};
  if (hits * (sizeof(RayTape::Met) + 5) > max_bytes) return std::nullopt;
  st->scene.emplace(scene);
  st->views.assign(views.begin(), views.end());
  st->options = o;
  st->first_task = first;
  st->replicates = replicates;
  st->choices = choices;
  st->sun = sun;
  st->tapes.resize(mine);
  return RayTape::Mode::record;
}

}  // namespace

std::span<const Option<BrfSensorOptions>> sensor_options() {
  using O = BrfSensorOptions;
  static constexpr std::string_view projections[] = {"orthographic", "perspective"};
  static const Option<O> rows[] = {
      {{"type", OptionKind::choice, 0, 0, "", "the projection: parallel rays over the whole tile, or a camera's cone", projections},
       SYLVA_OPTION_FIELD(O, projection)},
      {{"fov", OptionKind::real, 1e-3, 89, "degrees", "perspective: full cone angle"}, SYLVA_OPTION_FIELD(O, fov_deg)},
      {{"distance", OptionKind::real, 1e-3, 1e7, "m", "perspective: from the tile centre on the ground"},
       SYLVA_OPTION_FIELD(O, distance_m)},
      {{"rays", OptionKind::integer, 1, 1 << 26, "rays", "rays per view direction, stratified; at least `batches`"},
       SYLVA_OPTION_FIELD(O, rays_per_view)},
      {{"batches", OptionKind::integer, 2, 1024, "", "independent replicates of the rays that give the standard error"},
       SYLVA_OPTION_FIELD(O, batches)},
      {{"final_gather", OptionKind::integer, 0, 4096, "rays",
        "rays per side of each seen point that gather its multiple scattering from the radiosity solution's exitances "
        "and the sky (docs/physics.md); 0 takes the seen patch side's mean instead (faster, about 1% high in the NIR)"},
       SYLVA_OPTION_FIELD(O, gather_rays)},
  };
  return rows;
}

void BrfSensorOptions::validate() const {
  check_options(*this, sensor_options(), "sensor");
  if (batches > rays_per_view)
    throw InputError(fmt::format("sensor.batches = {} is more than sensor.rays = {}", batches, rays_per_view));
}

std::vector<BrfView> compute_brf(const RadiativeScene& scene, const RadiativeSolution& sol,
                                 std::span<const ViewDirection> views, const BrfSensorOptions& o,
                                 std::span<const RadiativeSolution> replicates, BrfSensorPaths* paths) {
  o.validate();
  const RadianceField field(scene, sol, o.gather_rays, replicates);
  const std::size_t nb = field.bands();
  const Tile& tile = scene.geometry().tile();
  const int per_batch = (o.rays_per_view + o.batches - 1) / o.batches;
  // Plain ints, not a structured binding: lambdas below use them (clang 14 cannot capture bindings).
  const std::pair<int, int> grid = stratified_grid(per_batch);
  const int nx = grid.first, ny = grid.second;
  const std::size_t tasks = views.size() * std::size_t(o.batches);
  std::vector<Accum> acc(tasks, Accum(nb, replicates.size()));
  // This rank's tasks: a block of consecutive (view, batch) pairs, each with its own stream, so that the
  // result does not depend on the number of ranks.
  const Blocks blocks(tasks, 1, ranks().size());
  const std::size_t first = blocks.begin(ranks().rank()), mine = blocks.end(ranks().rank()) - first;

  // The rays this rank casts: whole stratification grids per batch, which may exceed rays_per_view.
  const std::uint64_t rays = std::uint64_t(mine) * std::uint64_t(nx) * std::uint64_t(ny);
  if (paths && !paths->m_state) paths->m_state = std::make_unique<BrfSensorPaths::State>();
  BrfSensorPaths::State* st = paths ? paths->m_state.get() : nullptr;
  const std::optional<RayTape::Mode> mode =
      tape_mode(st, paths ? paths->m_max_bytes : 0, scene, sol, views, o, first, mine, replicates.size(), rays);
  if (st) st->complete = false;  // until every tape is whole
  Progress progress(mode && *mode != RayTape::Mode::record ? "BRF (rays played back)" : "BRF", rays, "rays");
  parallel_for_chunks(mine, 1, [&](std::size_t begin, std::size_t end, std::size_t) {
    std::vector<Point2> pts(std::size_t(nx) * ny);
    std::vector<double> single(nb), multiple(nb), replicate_multiple(nb * replicates.size());
    for (std::size_t task = first + begin; task < first + end; ++task) {
      RayTape* tape = mode ? &st->tapes[task - first] : nullptr;
      if (tape) tape->rewind(*mode);
      if (tape && *mode == RayTape::Mode::replay_hits) field.retrace_sun(*tape);
      const Vec3 v = views[task / o.batches].direction();
      const Frame vf = Frame::from_normal(v);
      Rng rng = Rng::for_task(o.seed ^ 0x62726673656e73ULL, task);
      stratified_2d(rng, nx, ny, pts);
      for (const Point2& u : pts) {
        const Ray ray = view_ray(o, tile, field.z_top(), v, vf, u);
        add_sample(field.evaluate(ray, single, multiple, &rng, replicate_multiple, tape), single, multiple,
                   replicate_multiple, acc[task]);
      }
      acc[task].rays = int(pts.size());
    }
    progress.add(std::uint64_t(end - begin) * pts.size());
  });
  progress.finish();  // this rank's rays, before it waits for the others
  if (mode) {
    st->complete = true;
    if (*mode != RayTape::Mode::record) ++paths->m_replays;
  }
  share_accums(acc, blocks, nb, replicates.size());

  std::vector<BrfView> out;
  for (std::size_t vi = 0; vi < views.size(); ++vi)
    out.push_back(reduce_view(views[vi], std::span<const Accum>(acc).subspan(vi * o.batches, std::size_t(o.batches)), nb));
  return out;
}

}  // namespace sylva
