#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/sampling.hpp>
#include <sylva/photon/tracer.hpp>

namespace sylva {
namespace {

using Clock = std::chrono::steady_clock;

// Per-patch tallies are summed by all batches at once, in fixed point: integer addition is associative, so
// the totals do not depend on the order in which threads add to them. One photon's source weight (about
// 1) is 2^28 units: 4e-9 resolution, and room for 3e10 photons' weight on a single patch side.
constexpr double fixed_scale = 268435456.0;  // 2^28

void add_fixed(std::vector<std::int64_t>& v, std::size_t i, double x) {
  if (x <= 0) return;
  std::atomic_ref<std::int64_t>(v[i]).fetch_add(std::llround(x * fixed_scale), std::memory_order_relaxed);
}

// Offsets of one batch's tallies in its block of doubles. Every tally is a fraction of the batch's
// incident flux E_h A: the batch is a complete estimate on its own.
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
enum Part { single_leaf = 0, single_soil = 1, multiple = 2 };

struct BatchCounts {
  std::uint64_t collisions = 0, path_rays = 0, visibility_rays = 0;
};

// Optics of a component per side and band, flat for the inner loop: [side][band].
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

}  // namespace

std::uint64_t PhotonOptions::batches() const {
  const std::uint64_t g = std::uint64_t(std::max(1, photons_per_batch));
  return std::max<std::uint64_t>(2, (photons + g - 1) / g);
}

double PhotonSolution::absorbed(const Scene& scene, const std::vector<const ComponentOptics*>& optics, PatchId p,
                                std::size_t b) const {
  const ComponentOptics& c = *optics[scene.patch(p).component];
  const double af = 1 - c.front.reflectance[b] - c.front.transmittance[b];
  const double ab = 1 - c.back.reflectance[b] - c.back.transmittance[b];
  return scene.patch(p).area * (af * H(p, Side::front, b) + ab * H(p, Side::back, b));
}

PhotonSolution trace_photons(const Scene& scene, const RayCaster& caster, const OpticalTable& table,
                             const Illumination& light, const std::vector<ViewDirection>& views, const PhotonOptions& o,
                             Progress* progress) {
  const auto t0 = Clock::now();
  const BandSet& bands = table.bands();
  light.validate(bands);
  const auto optics = table.resolve(scene);
  const std::size_t n = scene.patch_count(), nb = bands.size(), nv = views.size(), nc = scene.components().size();
  if (n == 0) throw InputError("the scene has no patches");
  if (nb == 0) throw InputError("no bands to trace");
  if (o.photons_per_batch < 16 || o.photons_per_batch > (1 << 24))
    throw InputError(fmt::format("photons per batch {} is outside [16, 2^24]", o.photons_per_batch));
  if (o.photons < 1 || o.photons > (std::uint64_t(1) << 34))
    throw InputError(fmt::format("photon count {} is outside [1, 2^34]", o.photons));
  if (o.max_scatterings < 1) throw InputError(fmt::format("max scatterings {} is not positive", o.max_scatterings));

  const std::size_t G = std::size_t(o.photons_per_batch);
  const std::size_t batches = std::size_t(o.batches());
  const double d = light.diffuse_fraction;
  // A fixed split of each batch between sun and sky photons, so the sources' shares carry no noise.
  std::size_t n_sun = G;
  if (d >= 1)
    n_sun = 0;
  else if (d > 0)
    n_sun = std::clamp<std::size_t>(std::size_t(std::llround(double(G) * (1 - d))), 1, G - 1);
  const std::size_t n_sky = G - n_sun;
  // Source weights in photon units (a batch holds G units of incident flux).
  const double unit_sun = n_sun ? (1 - d) * double(G) / double(n_sun) : 0.0;
  const double unit_sky = n_sky ? d * double(G) / double(n_sky) : 0.0;

  std::vector<SideTable> comp(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const ComponentOptics& co = *optics[c];
    for (int s = 0; s < 2; ++s) {
      const SideOptics& so = co.side(s == 0 ? Side::front : Side::back);
      comp[c].rho[s].assign(so.reflectance.begin(), so.reflectance.end());
      comp[c].tau[s].assign(so.transmittance.begin(), so.transmittance.end());
    }
    comp[c].one_sided = co.one_sided;
  }
  std::vector<Vec3> vdir(nv);
  std::vector<double> inv_mu(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    vdir[v] = views[v].direction();
    inv_mu[v] = 1.0 / vdir[v].z;
  }
  const Vec3 sun = light.sun_direction();
  const Tile& tile = scene.tile();
  const Bounds box = scene.bounds();
  const double z_top = box.hi.z + 1.0;
  const Layout L{nb, nv, nc};
  std::vector<double> tally(batches * L.size(), 0.0);
  std::vector<BatchCounts> counts(batches);
  std::vector<std::int64_t> side_acc(2 * n * nb, 0), sun_acc(n, 0);
  const std::uint64_t base = mix64(o.seed ^ 0x70686f746f6e73ULL) ^ mix64(o.stream + 0x5851f42d4c957f2dULL);

  parallel_for_chunks(batches, 1, [&](std::size_t begin, std::size_t end, std::size_t) {
    std::vector<Point2> pos, dir;
    std::vector<std::uint32_t> cells;
    std::vector<double> w(nb), contrib(nb);
    for (std::size_t batch = begin; batch < end; ++batch) {
      Rng rng = Rng::for_task(base, batch);
      double* t = &tally[batch * L.size()];
      BatchCounts& cnt = counts[batch];
      const double inv_g = 1.0 / double(G);
      for (int source = 0; source < 2; ++source) {
        const bool from_sun = source == 0;
        const std::size_t count = from_sun ? n_sun : n_sky;
        if (count == 0) continue;
        stratified_points(rng, count, pos, cells);
        if (!from_sun) stratified_points(rng, count, dir, cells);
        const double unit = from_sun ? unit_sun : unit_sky;
        const double W = unit * inv_g;  // the photon's share of the batch's incident flux
        for (std::size_t k = 0; k < count; ++k) {
          Ray ray;
          ray.origin = {tile.x0 + pos[k].x * tile.size_x(), tile.y0 + pos[k].y * tile.size_y(), z_top};
          if (from_sun) {
            ray.direction = -sun;
          } else {
            const Vec3 c = sample_cosine_hemisphere(dir[k].x, dir[k].y);
            ray.direction = {c.x, c.y, -c.z};
          }
          std::fill(w.begin(), w.end(), 1.0);
          SurfacePoint from{};  // where the photon was last scattered, and the side's normal
          Vec3 from_n{};
          int returns = 0;
          for (int order = 0;; ++order) {
            const Hit hit = caster.intersect(ray);
            ++cnt.path_rays;
            if (order > 0 && is_return(hit, ray)) {
              // Returned to the side it left (a porous facet, ray.hpp): no interaction, emitted again from
              // there, with the local estimates of that emission (multiple scattering, as the radiosity
              // sensor counts it).
              for (std::size_t v = 0; v < nv; ++v) {
                const double cv = dot(from_n, vdir[v]);
                if (cv <= 0) continue;
                ++cnt.visibility_rays;
                if (caster.occluded(Ray::leaving(from, vdir[v]))) continue;
                const double f = W * cv * inv_mu[v];
                for (std::size_t b = 0; b < nb; ++b) t[L.brf(v, b, multiple)] += f * w[b];
              }
              if (++returns > 100000) {
                for (std::size_t b = 0; b < nb; ++b) t[L.unconverged(b)] += W * w[b];
                break;
              }
              const double u1 = rng.uniform(), u2 = rng.uniform();
              ray = Ray::leaving(from, Frame::from_normal(from_n).to_world(sample_cosine_hemisphere(u1, u2)));
              --order;
              continue;
            }
            if (!hit.hit()) {
              if (order == 0) break;  // through a gap: never reached a patch, not incident
              const bool up = hit.kind == HitKind::sky;
              for (std::size_t b = 0; b < nb; ++b) t[up ? L.reflected(b) : L.lost(b)] += W * w[b];
              break;
            }
            ++cnt.collisions;
            const std::size_t ci = scene.patch(hit.patch).component;
            const SideTable& ct = comp[ci];
            const int s = hit.side == Side::front ? 0 : 1;
            const std::vector<double>& rho = ct.rho[s];
            const std::vector<double>& tau = ct.tau[s];
            if (order == 0) {
              for (std::size_t b = 0; b < nb; ++b) t[L.incident(b)] += W;
              if (from_sun) add_fixed(sun_acc, hit.patch, unit);
            }
            // What arrives: the side's irradiance and, by weight, its absorption.
            const std::size_t side_at = (2 * std::size_t(hit.patch) + s) * nb;
            for (std::size_t b = 0; b < nb; ++b) {
              add_fixed(side_acc, side_at + b, unit * w[b]);
              t[L.absorbed(ci, b)] += W * w[b] * (1 - rho[b] - tau[b]);
            }
            const SurfacePoint sp = hit.surface_point();        // on the periodic image that was hit
            const Vec3 ns = s == 0 ? hit.normal : -hit.normal;  // the arrival side's normal
            // Local estimates: what this collision scatters straight to each sensor.
            const int part = order == 0 && from_sun ? (ct.one_sided ? single_soil : single_leaf) : multiple;
            for (std::size_t v = 0; v < nv; ++v) {
              const double cv = dot(ns, vdir[v]);
              if (cv == 0) continue;
              const std::vector<double>& chi = cv > 0 ? rho : tau;
              const double f = W * std::abs(cv) * inv_mu[v];
              bool any = false;
              for (std::size_t b = 0; b < nb; ++b) {
                contrib[b] = f * w[b] * chi[b];
                any = any || contrib[b] > 0;
              }
              if (!any) continue;
              ++cnt.visibility_rays;
              if (caster.occluded(Ray::leaving(sp, vdir[v]))) continue;
              for (std::size_t b = 0; b < nb; ++b) t[L.brf(v, b, part)] += contrib[b];
            }
            if (order + 1 >= o.max_scatterings) {
              for (std::size_t b = 0; b < nb; ++b) t[L.unconverged(b)] += W * w[b] * (rho[b] + tau[b]);
              break;
            }
            // Scattering, with band-independent choices (see tracer.hpp): roulette, then reflect or transmit.
            double m = 0, r_sum = 0, t_sum = 0;
            for (std::size_t b = 0; b < nb; ++b) {
              m = std::max(m, w[b] * (rho[b] + tau[b]));
              r_sum += w[b] * rho[b];
              t_sum += w[b] * tau[b];
            }
            if (!(m > 0)) break;
            double q = 1;
            if (m < 1) {
              if (rng.uniform() >= m) break;
              q = m;
            }
            const double p_r = r_sum / (r_sum + t_sum);
            const bool reflect = rng.uniform() < p_r;
            const std::vector<double>& chosen = reflect ? rho : tau;
            const double scale = 1.0 / (q * (reflect ? p_r : 1 - p_r));
            for (std::size_t b = 0; b < nb; ++b) w[b] *= chosen[b] * scale;
            const double u1 = rng.uniform(), u2 = rng.uniform();
            from = sp;
            from_n = reflect ? ns : -ns;
            ray = Ray::leaving(sp, Frame::from_normal(from_n).to_world(sample_cosine_hemisphere(u1, u2)));
          }
        }
      }
      if (progress) progress->add(G);
    }
  });

  PhotonSolution sol;
  sol.bands = bands;
  sol.patch_count = n;
  sol.photons = std::uint64_t(batches) * G;
  sol.batches = batches;
  for (const BatchCounts& c : counts) {
    sol.collisions += c.collisions;
    sol.path_rays += c.path_rays;
    sol.visibility_rays += c.visibility_rays;
  }
  const double nbat = double(batches);
  auto mean_se = [&](auto&& value) {
    double m = 0, q = 0;
    for (std::size_t i = 0; i < batches; ++i) m += value(&tally[i * L.size()]);
    m /= nbat;
    for (std::size_t i = 0; i < batches; ++i) {
      const double x = value(&tally[i * L.size()]) - m;
      q += x * x;
    }
    return std::pair{m, std::sqrt(q / (nbat - 1) / nbat)};
  };

  sol.brf.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    BrfView& bv = sol.brf[v];
    bv.view = views[v];
    bv.bands.resize(nb);
    for (std::size_t b = 0; b < nb; ++b) {
      BrfBand& r = bv.bands[b];
      r.single_leaf = mean_se([&](const double* t) { return t[L.brf(v, b, single_leaf)]; }).first;
      r.single_soil = mean_se([&](const double* t) { return t[L.brf(v, b, single_soil)]; }).first;
      r.multiple = mean_se([&](const double* t) { return t[L.brf(v, b, multiple)]; }).first;
      r.brf = r.single_leaf + r.single_soil + r.multiple;
      r.standard_error = mean_se([&](const double* t) {
                           return t[L.brf(v, b, single_leaf)] + t[L.brf(v, b, single_soil)] + t[L.brf(v, b, multiple)];
                         }).second;
    }
  }

  EnergyBudget& e = sol.energy;
  e.components.assign(scene.components().begin(), scene.components().end());
  const double area = tile.area();
  auto flux = [&](std::size_t b, auto&& index) {
    return mean_se([&](const double* t) { return t[index]; }).first * light.horizontal(b) * area;
  };
  e.absorbed.assign(nc, std::vector<double>(nb, 0.0));
  sol.absorbed_stderr.assign(nc, std::vector<double>(nb, 0.0));
  sol.albedo_stderr.assign(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    e.nominal_incident.push_back(light.horizontal(b) * area);
    e.incident.push_back(flux(b, L.incident(b)));
    e.reflected.push_back(flux(b, L.reflected(b)));
    e.lost.push_back(flux(b, L.lost(b)));
    e.unconverged.push_back(flux(b, L.unconverged(b)));
    for (std::size_t c = 0; c < nc; ++c) e.absorbed[c][b] = flux(b, L.absorbed(c, b));
    // Errors of the ratios x / incident by linearisation: the spread of the batches' x_i - ratio * incident_i.
    const double inc = mean_se([&](const double* t) { return t[L.incident(b)]; }).first;
    if (inc > 0) {
      const double albedo = e.albedo(b);
      sol.albedo_stderr[b] =
          mean_se([&](const double* t) { return t[L.reflected(b)] - albedo * t[L.incident(b)]; }).second / inc;
      for (std::size_t c = 0; c < nc; ++c) {
        const double a = e.absorbed_fraction(c, b);
        sol.absorbed_stderr[c][b] =
            mean_se([&](const double* t) { return t[L.absorbed(c, b)] - a * t[L.incident(b)]; }).second / inc;
      }
    }
  }

  // Per patch: the batches hold batches * G photon units in all, which together carry E_h A.
  const double units = nbat * double(G) * fixed_scale;
  sol.irradiance.assign(2 * n * nb, 0.0);
  sol.sunlit.assign(n, 0.0f);
  const double mu_s = sun.z;
  for (std::size_t i = 0; i < n; ++i) {
    const Patch& p = scene.patch(PatchId(i));
    for (std::size_t k = 0; k < 2 * nb; ++k) {
      const std::size_t b = k % nb;
      sol.irradiance[2 * i * nb + k] = double(side_acc[2 * i * nb + k]) / units * light.horizontal(b) * area / p.area;
    }
    const double cs = std::abs(dot(p.normal, sun));
    if (d < 1 && cs > 0) sol.sunlit[i] = float(double(sun_acc[i]) / units * area * mu_s / ((1 - d) * cs * p.area));
  }
  sol.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return sol;
}

}  // namespace sylva
