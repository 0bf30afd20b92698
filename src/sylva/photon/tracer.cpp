#include <sylva/photon/tracer.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include <sylva/core/distributed.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/core/statistics.hpp>
#include <sylva/raycast/emission.hpp>

namespace sylva {
namespace {

using Clock = std::chrono::steady_clock;

// Per-side tallies are summed by all batches at once, in fixed point: integer addition is associative, so
// the totals do not depend on the order in which threads (or ranks) add to them. One photon's source
// weight (about 1) is 2^28 units: 4e-9 resolution, and room for 3e10 photons' weight on a single patch side.
constexpr double fixed_scale = 268435456.0;  // 2^28

void add_fixed(std::vector<std::int64_t>& v, std::size_t i, double x) {
  if (x <= 0) return;
  std::atomic_ref<std::int64_t>(v[i]).fetch_add(std::llround(x * fixed_scale), std::memory_order_relaxed);
}

// Offsets of one batch's tallies in its block of doubles. Every tally is a fraction of the batch's
// incident flux E_h A: the batch is a complete estimate on its own.
enum Part { single_canopy = 0, single_ground = 1, multiple_and_sky = 2 };
struct Layout {
  std::size_t nb, nv, nc;
  std::size_t brf(std::size_t view, std::size_t band, int part) const { return (view * nb + band) * 3 + part; }
  std::size_t incident(std::size_t b) const { return nv * nb * 3 + b; }
  std::size_t reflected(std::size_t b) const { return nv * nb * 3 + nb + b; }
  std::size_t lost(std::size_t b) const { return nv * nb * 3 + 2 * nb + b; }
  std::size_t unconverged(std::size_t b) const { return nv * nb * 3 + 3 * nb + b; }
  std::size_t absorbed(std::size_t c, std::size_t b) const { return nv * nb * 3 + (4 + c) * nb + b; }
  std::size_t size() const { return nv * nb * 3 + (4 + nc) * nb; }
};

struct BatchCounts {
  std::uint64_t collisions = 0, path_rays = 0, visibility_rays = 0;
};

// Optics of one optics slot (RadiativeScene::slot_optics) per side and band, flat for the inner loop.
struct SideTable {
  std::vector<double> rho[2], tau[2];
  bool one_sided = false;
};

// n points of [0,1)^2, stratified: one in each of n cells drawn at random (without replacement) from the
// smallest square-ish grid of at least n cells. Every point is uniform on its own, and they are in random order.
void stratified_points(Rng& rng, std::size_t n, std::vector<Point2>& out, std::vector<std::uint32_t>& cells) {
  const auto [nx, ny] = stratified_grid(int(n));
  cells.resize(std::size_t(nx) * ny);
  std::iota(cells.begin(), cells.end(), 0u);
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + rng.uniform_int(std::uint32_t(cells.size() - i));
    std::swap(cells[i], cells[j]);
    const std::uint32_t c = cells[i];
    out[i] = {((c % nx) + rng.uniform()) / nx, ((c / nx) + rng.uniform()) / ny};
  }
}

// The shares of each batch between sun and sky photons (fixed, so the sources' shares carry no noise) and
// their weights in photon units (a batch holds G units of incident flux).
struct Sources {
  std::size_t n_sun = 0, n_sky = 0;
  double unit_sun = 0, unit_sky = 0;

  Sources(std::size_t g, double d) {
    n_sun = g;
    if (d >= 1)
      n_sun = 0;
    else if (d > 0)
      n_sun = std::clamp<std::size_t>(std::size_t(std::llround(double(g) * (1 - d))), 1, g - 1);
    n_sky = g - n_sun;
    unit_sun = n_sun ? (1 - d) * double(g) / double(n_sun) : 0.0;
    unit_sky = n_sky ? d * double(g) / double(n_sky) : 0.0;
  }
};

// One run of the tracer: what every batch shares, the batches' tallies, and the per-side accumulators.
class Tracing {
 public:
  Tracing(const RadiativeScene& scene, std::span<const ViewDirection> views, const PhotonOptions& o)
      : m_scene(scene), m_geometry(scene.geometry()), m_caster(scene.caster()), m_views(views), m_o(o),
        m_nb(scene.bands().size()), m_nv(views.size()), m_nc(m_geometry.components().size()),
        m_g(std::size_t(o.photons_per_batch)), m_batches(std::size_t(o.batches())), m_layout{m_nb, m_nv, m_nc},
        m_blocks(m_batches, 1, ranks().size()), m_sources(m_g, scene.light().diffuse_fraction),
        m_sun(scene.light().sun_direction()),
        m_z_top(m_geometry.bounds().hi.z + 1.0), m_tally(m_batches * m_layout.size(), 0.0), m_counts(m_batches),
        m_side_flux(2 * m_geometry.patch_count() * m_nb, 0), m_side_sun(2 * m_geometry.patch_count(), 0) {
    m_optics.resize(scene.optics_slots());
    for (std::size_t i = 0; i < m_optics.size(); ++i) {
      const ComponentOptics& co = scene.slot_optics(i);
      for (int s = 0; s < 2; ++s) {
        const SideOptics& so = co.side(s == 0 ? Side::front : Side::back);
        m_optics[i].rho[s].assign(so.reflectance.begin(), so.reflectance.end());
        m_optics[i].tau[s].assign(so.transmittance.begin(), so.transmittance.end());
      }
      m_optics[i].one_sided = co.one_sided;
    }
    for (const ViewDirection& v : views) {
      m_view_dir.push_back(v.direction());
      m_inv_mu.push_back(1.0 / m_view_dir.back().z);
    }
    m_base_seed = mix64(o.seed ^ 0x70686f746f6e73ULL) ^ mix64(o.stream + 0x5851f42d4c957f2dULL);
  }

  // Photons this rank traces: a block of whole batches.
  std::uint64_t photons_here() const {
    const int r = ranks().rank();
    return std::uint64_t(m_blocks.end(r) - m_blocks.begin(r)) * m_g;
  }

  // Traces this rank's batches, then brings every rank's batches to every rank.
  void trace(Progress& progress) {
    const std::size_t first = m_blocks.begin(ranks().rank());
    parallel_for_chunks(m_blocks.end(ranks().rank()) - first, 1, [&](std::size_t begin, std::size_t end, std::size_t) {
      for (std::size_t batch = first + begin; batch < first + end; ++batch) {
        trace_batch(batch);
        progress.add(m_g);
      }
    });
    progress.finish();  // this rank's photons, before it waits for the others
    share();
  }

  RadiativeSolution solution() const;

 private:
  // The state of one photon's path.
  struct Path {
    std::vector<double> w;   // weight per band
    SurfacePoint from{};     // where it was last scattered
    Vec3 from_n{};           // and the normal of the side it left
    double W = 0;            // its share of the batch's incident flux
    bool from_sun = true;
  };

  void trace_batch(std::size_t batch);
  void trace_path(Ray ray, Path& p, double unit, Rng& rng, double* t, BatchCounts& cnt);
  // Local estimates of an arrival on side s at sp with normal ns, and what it leaves: false ends the path.
  bool collide(const Hit& hit, int order, Path& p, double unit, Rng& rng, double* t, BatchCounts& cnt, Ray& next);
  // The local estimates of an emission again from p.from (a returned photon): chi = 1, multiple scattering.
  void estimate_return(const Path& p, double* t, BatchCounts& cnt) const;
  Ray source_ray(bool from_sun, const Point2& pos, const Point2& dir) const;

  void share();
  RadiativeSolution budget_and_brf() const;
  void per_side(RadiativeSolution& sol) const;
  MeanError of_batches(const std::function<double(const double*)>& value) const {
    return batch_mean(m_batches, [&](std::size_t i) { return value(&m_tally[i * m_layout.size()]); });
  }

  const RadiativeScene& m_scene;
  const Scene& m_geometry;
  const RayCaster& m_caster;
  std::span<const ViewDirection> m_views;
  const PhotonOptions& m_o;
  std::size_t m_nb, m_nv, m_nc, m_g, m_batches;
  Layout m_layout;
  Blocks m_blocks;  // the batches of each rank
  Sources m_sources;
  Vec3 m_sun;
  double m_z_top;
  std::vector<SideTable> m_optics;
  std::vector<Vec3> m_view_dir;
  std::vector<double> m_inv_mu;
  std::uint64_t m_base_seed = 0;
  std::vector<double> m_tally;
  std::vector<BatchCounts> m_counts;
  std::vector<std::int64_t> m_side_flux, m_side_sun;  // per side and band; per side (the sun's first arrivals)
};

void Tracing::share() {
  const Ranks& r = ranks();
  if (!r.distributed()) return;
  // The batches' tallies and counts are copied; the per-side fixed-point tallies are integer sums,
  // associative, so they are the same bits as one process's.
  r.share_blocks(std::span<double>(m_tally), m_blocks, m_layout.size());
  r.share_blocks(std::span<BatchCounts>(m_counts), m_blocks, 1);
  r.sum_exact(std::span<std::int64_t>(m_side_flux));
  r.sum_exact(std::span<std::int64_t>(m_side_sun));
}

Ray Tracing::source_ray(bool from_sun, const Point2& pos, const Point2& dir) const {
  const Tile& tile = m_geometry.tile();
  Ray ray;
  ray.origin = {tile.x0 + pos.x * tile.size_x(), tile.y0 + pos.y * tile.size_y(), m_z_top};
  if (from_sun) {
    ray.direction = -m_sun;
  } else {
    const Vec3 c = sample_cosine_hemisphere(dir.x, dir.y);
    ray.direction = {c.x, c.y, -c.z};
  }
  return ray;
}

void Tracing::trace_batch(std::size_t batch) {
  std::vector<Point2> pos, dir;
  std::vector<std::uint32_t> cells;
  Rng rng = Rng::for_task(m_base_seed, batch);
  double* t = &m_tally[batch * m_layout.size()];
  BatchCounts& cnt = m_counts[batch];
  const double inv_g = 1.0 / double(m_g);
  Path p;
  p.w.resize(m_nb);
  for (int source = 0; source < 2; ++source) {
    const bool from_sun = source == 0;
    const std::size_t count = from_sun ? m_sources.n_sun : m_sources.n_sky;
    if (count == 0) continue;
    stratified_points(rng, count, pos, cells);
    if (!from_sun) stratified_points(rng, count, dir, cells);
    const double unit = from_sun ? m_sources.unit_sun : m_sources.unit_sky;
    p.W = unit * inv_g;
    p.from_sun = from_sun;
    for (std::size_t k = 0; k < count; ++k) {
      std::fill(p.w.begin(), p.w.end(), 1.0);
      p.from = {};
      p.from_n = {};
      trace_path(source_ray(from_sun, pos[k], from_sun ? Point2{} : dir[k]), p, unit, rng, t, cnt);
    }
  }
}

void Tracing::trace_path(Ray ray, Path& p, double unit, Rng& rng, double* t, BatchCounts& cnt) {
  for (int order = 0;; ++order) {
    // A photon returned to the side it left (a porous facet) has not interacted: it is emitted again from
    // there, with the local estimates of that emission, up to 100000 times.
    const Emission e = cast_emission(
        m_caster, order > 0 ? 100001u : 1u,
        [&](std::uint32_t draw) {
          if (draw == 0) return ray;
          const double u1 = rng.uniform(), u2 = rng.uniform();
          return Ray::leaving(p.from, Frame::from_normal(p.from_n).to_world(sample_cosine_hemisphere(u1, u2)));
        },
        [&](const Ray&) { estimate_return(p, t, cnt); });
    cnt.path_rays += e.returns + (e.left() ? 1 : 0);
    if (!e.left()) {
      for (std::size_t b = 0; b < m_nb; ++b) t[m_layout.unconverged(b)] += p.W * p.w[b];
      return;
    }
    const Hit& hit = e.hit;
    if (!hit.hit()) {
      if (order == 0) return;  // through a gap: never reached a patch, not incident
      const bool up = hit.kind == HitKind::sky;
      for (std::size_t b = 0; b < m_nb; ++b) t[up ? m_layout.reflected(b) : m_layout.lost(b)] += p.W * p.w[b];
      return;
    }
    if (!collide(hit, order, p, unit, rng, t, cnt, ray)) return;
  }
}

void Tracing::estimate_return(const Path& p, double* t, BatchCounts& cnt) const {
  for (std::size_t v = 0; v < m_nv; ++v) {
    const double cv = dot(p.from_n, m_view_dir[v]);
    if (cv <= 0) continue;
    ++cnt.visibility_rays;
    if (m_caster.occluded(Ray::leaving(p.from, m_view_dir[v]))) continue;
    const double f = p.W * cv * m_inv_mu[v];
    for (std::size_t b = 0; b < m_nb; ++b) t[m_layout.brf(v, b, multiple_and_sky)] += f * p.w[b];
  }
}

bool Tracing::collide(const Hit& hit, int order, Path& p, double unit, Rng& rng, double* t, BatchCounts& cnt, Ray& next) {
  ++cnt.collisions;
  const std::size_t ci = m_geometry.patch(hit.patch).component;
  const SideTable& ct = m_optics[m_scene.optics_slot(hit.patch)];
  const int s = hit.side == Side::front ? 0 : 1;
  const std::vector<double>& rho = ct.rho[s];
  const std::vector<double>& tau = ct.tau[s];
  const std::size_t side = 2 * std::size_t(hit.patch) + s;
  if (order == 0) {
    for (std::size_t b = 0; b < m_nb; ++b) t[m_layout.incident(b)] += p.W;
    if (p.from_sun) add_fixed(m_side_sun, side, unit);
  }
  // What arrives: the side's irradiance and, by weight, its absorption.
  for (std::size_t b = 0; b < m_nb; ++b) {
    add_fixed(m_side_flux, side * m_nb + b, unit * p.w[b]);
    t[m_layout.absorbed(ci, b)] += p.W * p.w[b] * (1 - rho[b] - tau[b]);
  }
  const SurfacePoint sp = hit.surface_point();        // on the periodic image that was hit
  const Vec3 ns = s == 0 ? hit.normal : -hit.normal;  // the arrival side's normal
  // Local estimates: what this collision scatters straight to each sensor.
  const int part = order == 0 && p.from_sun ? (ct.one_sided ? single_ground : single_canopy) : multiple_and_sky;
  thread_local std::vector<double> contrib;
  contrib.resize(m_nb);
  for (std::size_t v = 0; v < m_nv; ++v) {
    const double cv = dot(ns, m_view_dir[v]);
    if (cv == 0) continue;
    const std::vector<double>& chi = cv > 0 ? rho : tau;
    const double f = p.W * std::abs(cv) * m_inv_mu[v];
    bool any = false;
    for (std::size_t b = 0; b < m_nb; ++b) {
      contrib[b] = f * p.w[b] * chi[b];
      any = any || contrib[b] > 0;
    }
    if (!any) continue;
    ++cnt.visibility_rays;
    if (m_caster.occluded(Ray::leaving(sp, m_view_dir[v]))) continue;
    for (std::size_t b = 0; b < m_nb; ++b) t[m_layout.brf(v, b, part)] += contrib[b];
  }
  if (order + 1 >= m_o.max_scatterings) {
    for (std::size_t b = 0; b < m_nb; ++b) t[m_layout.unconverged(b)] += p.W * p.w[b] * (rho[b] + tau[b]);
    return false;
  }
  // Scattering, with band-independent choices (see tracer.hpp): roulette, then reflect or transmit.
  double m = 0, r_sum = 0, t_sum = 0;
  for (std::size_t b = 0; b < m_nb; ++b) {
    m = std::max(m, p.w[b] * (rho[b] + tau[b]));
    r_sum += p.w[b] * rho[b];
    t_sum += p.w[b] * tau[b];
  }
  if (!(m > 0)) return false;
  double q = 1;
  if (m < 1) {
    if (rng.uniform() >= m) return false;
    q = m;
  }
  const double p_r = r_sum / (r_sum + t_sum);
  const bool reflect = rng.uniform() < p_r;
  const std::vector<double>& chosen = reflect ? rho : tau;
  const double scale = 1.0 / (q * (reflect ? p_r : 1 - p_r));
  for (std::size_t b = 0; b < m_nb; ++b) p.w[b] *= chosen[b] * scale;
  const double u1 = rng.uniform(), u2 = rng.uniform();
  p.from = sp;
  p.from_n = reflect ? ns : -ns;
  next = Ray::leaving(sp, Frame::from_normal(p.from_n).to_world(sample_cosine_hemisphere(u1, u2)));
  return true;
}

RadiativeSolution Tracing::solution() const {
  RadiativeSolution sol = budget_and_brf();
  per_side(sol);
  PhotonReport& rep = sol.photon.emplace();
  rep.photons = std::uint64_t(m_batches) * m_g;
  rep.batches = m_batches;
  for (const BatchCounts& c : m_counts) {
    rep.collisions += c.collisions;
    rep.path_rays += c.path_rays;
    rep.visibility_rays += c.visibility_rays;
  }
  return sol;
}

RadiativeSolution Tracing::budget_and_brf() const {
  RadiativeSolution sol;
  sol.solver = "photon";
  sol.bands = m_scene.bands();
  sol.patch_count = m_geometry.patch_count();
  const Layout& L = m_layout;
  sol.brf_estimates.resize(m_nv);
  for (std::size_t v = 0; v < m_nv; ++v) {
    BrfView& bv = sol.brf_estimates[v];
    bv.view = m_views[v];
    bv.bands.resize(m_nb);
    for (std::size_t b = 0; b < m_nb; ++b) {
      BrfBand& r = bv.bands[b];
      const auto part = [&](Part p) { return of_batches([&](const double* t) { return t[L.brf(v, b, p)]; }); };
      const MeanError sc = part(single_canopy), sg = part(single_ground), ms = part(multiple_and_sky);
      r.single_canopy = sc.mean;
      r.single_ground = sg.mean;
      r.multiple_and_sky = ms.mean;
      r.single_canopy_stderr = sc.standard_error;
      r.single_ground_stderr = sg.standard_error;
      r.multiple_stderr = ms.standard_error;
      r.brf = r.single_canopy + r.single_ground + r.multiple_and_sky;
      r.standard_error = of_batches([&](const double* t) {
                           return t[L.brf(v, b, single_canopy)] + t[L.brf(v, b, single_ground)] +
                                  t[L.brf(v, b, multiple_and_sky)];
                         }).standard_error;
    }
  }
  EnergyBudget& e = sol.energy;
  e.components.assign(m_geometry.components().begin(), m_geometry.components().end());
  const double area = m_geometry.tile().area();
  const Illumination& light = m_scene.light();
  const auto flux = [&](std::size_t b, std::size_t index) {
    return of_batches([&](const double* t) { return t[index]; }).mean * light.horizontal(b) * area;
  };
  e.absorbed.assign(m_nc, std::vector<double>(m_nb, 0.0));
  e.absorbed_stderr.assign(m_nc, std::vector<double>(m_nb, 0.0));
  e.albedo_stderr.assign(m_nb, 0.0);
  for (std::size_t b = 0; b < m_nb; ++b) {
    e.nominal_incident.push_back(light.horizontal(b) * area);
    e.incident.push_back(flux(b, L.incident(b)));
    e.reflected.push_back(flux(b, L.reflected(b)));
    e.lost.push_back(flux(b, L.lost(b)));
    e.unconverged.push_back(flux(b, L.unconverged(b)));
    for (std::size_t c = 0; c < m_nc; ++c) e.absorbed[c][b] = flux(b, L.absorbed(c, b));
    // Errors of the ratios x / incident by linearisation: the spread of the batches' x_i - ratio * incident_i.
    const double inc = of_batches([&](const double* t) { return t[L.incident(b)]; }).mean;
    if (!(inc > 0)) continue;
    const double albedo = e.albedo(b);
    e.albedo_stderr[b] =
        of_batches([&](const double* t) { return t[L.reflected(b)] - albedo * t[L.incident(b)]; }).standard_error / inc;
    for (std::size_t c = 0; c < m_nc; ++c) {
      const double a = e.absorbed_fraction(c, b);
      e.absorbed_stderr[c][b] =
          of_batches([&](const double* t) { return t[L.absorbed(c, b)] - a * t[L.incident(b)]; }).standard_error / inc;
    }
  }
  return sol;
}

void Tracing::per_side(RadiativeSolution& sol) const {
  // The batches hold batches * G photon units in all, which together carry E_h A.
  const std::size_t n = m_geometry.patch_count();
  const double units = double(m_batches) * double(m_g) * fixed_scale;
  const double area = m_geometry.tile().area(), d = m_scene.light().diffuse_fraction, mu_s = m_sun.z;
  const Illumination& light = m_scene.light();
  sol.irradiance.assign(2 * n * m_nb, 0.0);
  sol.direct_irradiance.assign(2 * n * m_nb, 0.0);
  sol.sunlit.assign(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const Patch& p = m_geometry.patch(PatchId(i));
    for (std::size_t k = 0; k < 2 * m_nb; ++k) {
      const std::size_t b = k % m_nb, s = 2 * i + k / m_nb;
      sol.irradiance[2 * i * m_nb + k] = double(m_side_flux[2 * i * m_nb + k]) / units * light.horizontal(b) * area / p.area;
      sol.direct_irradiance[2 * i * m_nb + k] = double(m_side_sun[s]) / units * light.horizontal(b) * area / p.area;
    }
    // The sunlit fraction: direct sun flux / (E_sun |n . sun| area).
    const double cs = std::abs(dot(p.normal, m_sun));
    if (d < 1 && cs > 0)
      sol.sunlit[i] = float(double(m_side_sun[2 * i] + m_side_sun[2 * i + 1]) / units * area * mu_s / ((1 - d) * cs * p.area));
  }
  sol.exitance = scatter_once(m_scene, sol.irradiance);
  sol.first_exitance = scatter_once(m_scene, sol.direct_irradiance);
}

}  // namespace

std::uint64_t PhotonOptions::batches() const {
  const std::uint64_t g = std::uint64_t(std::max(1, photons_per_batch));
  return std::max<std::uint64_t>(2, (photons + g - 1) / g);
}

std::span<const Option<PhotonOptions>> photon_options() {
  using O = PhotonOptions;
  static const Option<O> rows[] = {
      {{"photons", OptionKind::integer, 1, 0x1.0p34, "photons",
        "photons traced; one path carries every band; rounded up to whole batches, at least two"},
       SYLVA_OPTION_FIELD(O, photons)},
      {{"photons_per_batch", OptionKind::integer, 16, 1 << 24, "photons",
        "each batch is an independent estimate with its own random stream, and the standard errors are the spread of "
        "the batches"},
       SYLVA_OPTION_FIELD(O, photons_per_batch)},
      {{"stream", OptionKind::integer, 0, 1e15, "",
        "another value gives an independent replicate with the same `seed` (the rest of the run unchanged)"},
       SYLVA_OPTION_FIELD(O, stream)},
      {{"max_scatterings", OptionKind::integer, 1, 1e9, "collisions",
        "collisions after which a path is cut; what it still carried is reported as `unconverged`"},
       SYLVA_OPTION_FIELD(O, max_scatterings)},
  };
  return rows;
}

void PhotonOptions::validate() const { check_options(*this, photon_options(), "photon"); }

PhotonTracer::PhotonTracer(PhotonOptions options) : m_options(options) { m_options.validate(); }

RadiativeSolution trace_photons(const RadiativeScene& scene, std::span<const ViewDirection> views, const PhotonOptions& o) {
  const auto t0 = Clock::now();
  if (scene.geometry().patch_count() == 0) throw InputError("the scene has no patches");
  if (scene.bands().size() == 0) throw InputError("no bands to trace");
  o.validate();
  Tracing tracing(scene, views, o);
  {
    Progress progress("photons", tracing.photons_here(), "photons");
    tracing.trace(progress);
  }
  RadiativeSolution sol = tracing.solution();
  sol.photon->seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return sol;
}

std::uint64_t estimate_photon_bytes(const RadiativeScene& scene, std::size_t views, const PhotonOptions& o) {
  const std::uint64_t sides = 2 * scene.geometry().patch_count(), bands = scene.bands().size();
  const std::uint64_t components = scene.geometry().components().size();
  return o.batches() * (4 * std::uint64_t(views) + 2 * components + 4) * bands * sizeof(double) +
         sides * bands * sizeof(std::int64_t) + sides * sizeof(std::int64_t) + 4 * sides * bands * sizeof(double);
}

}  // namespace sylva
