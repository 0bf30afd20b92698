#include <sylva/radiosity/setup.hpp>

#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/sampling.hpp>

namespace sylva::radiosity_detail {

bool GeometryCache::needs_form_factors(const RadiativeScene& scene, const std::vector<std::uint8_t>& emits) {
  const bool same = m_scene && m_scene->shares_geometry(scene) && emits == m_emits;
  m_scene = scene;
  m_emits = emits;
  return !same;
}

const DirectSun& GeometryCache::direct_sun(const RadiativeScene& scene, const RadiosityOptions& o) {
  const Vec3 sun = scene.light().sun_direction();
  if (!m_sun_scene || !m_sun_scene->shares_geometry(scene) || length(m_sun_scene->light().sun_direction() - sun) > 1e-12) {
    const auto t0 = Clock::now();
    const PatchPartition& part = partition(scene);
    Progress progress("sunlit fractions", std::uint64_t(part.own_patches()) * stratified_count(o.sun_samples), "rays");
    m_direct = compute_direct_sun(scene, o.sun_samples, o.sun_seed ? o.sun_seed : o.form_factors.seed, &progress, &part);
    m_sun_scene = scene;
    m_seconds_sun = seconds_since(t0);
  }
  return m_direct;
}

const PatchPartition& GeometryCache::partition(const RadiativeScene& scene) {
  if (!m_partition || !m_partition_scene->shares_geometry(scene) || m_partition->parts() != ranks().size()) {
    m_partition.emplace(scene.geometry());
    m_partition_scene = scene;
  }
  return *m_partition;
}

std::vector<std::uint8_t> emitting_sides(const RadiativeScene& scene) {
  const std::size_t n = scene.geometry().patch_count();
  std::vector<std::uint8_t> emits(2 * n, 1);
  for (std::size_t i = 0; i < n; ++i)
    if (!scene.optics_of(PatchId(i)).emits(Side::back)) emits[2 * i + 1] = 0;
  return emits;
}

void check_solvable(const RadiativeScene& scene) {
  if (scene.geometry().patch_count() == 0) throw InputError("the scene has no patches");
  if (scene.bands().size() == 0) throw InputError("no bands to solve");
}

std::vector<double> patch_areas(const Scene& scene) {
  std::vector<double> area(scene.patch_count());
  for (std::size_t i = 0; i < area.size(); ++i) area[i] = scene.patch(PatchId(i)).area;
  return area;
}

void add_direct_terms(const RadiativeScene& scene, const PatchOptics& optics, const DirectSun& sun, RadiativeSolution& sol) {
  const std::size_t n = scene.geometry().patch_count(), nb = scene.bands().size();
  const Illumination& light = scene.light();
  sol.direct_irradiance.assign(2 * n * nb, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < nb; ++k) {
      const double es = light.sun_normal_irradiance(k);
      sol.direct_irradiance[(2 * i) * nb + k] = es * sun.cos_front[i];
      sol.direct_irradiance[(2 * i + 1) * nb + k] = es * sun.cos_back[i];
    }
  sol.first_exitance.assign(2 * n * nb, 0.0);
  scatter_all(optics, sol.direct_irradiance, sol.first_exitance);
}

void end_solution(const RadiativeScene& scene, const PatchOptics& optics, const DirectSun& sun, RadiativeSolution& sol) {
  add_direct_terms(scene, optics, sun, sol);
  const Scene& g = scene.geometry();
  const std::size_t nb = optics.bands;
  sol.energy.absorbed.assign(g.components().size(), std::vector<double>(nb, 0.0));
  for (std::size_t i = 0; i < g.patch_count(); ++i) {
    const Patch& p = g.patch(PatchId(i));
    auto& a = sol.energy.absorbed[p.component];
    for (std::size_t k = 0; k < nb; ++k) a[k] += p.area * optics.absorbed(i, k, sol.irradiance.data());
  }
}

void scatter_all(const PatchOptics& optics, const std::vector<double>& h, std::vector<double>& b) {
  parallel_for_chunks(h.size() / (2 * optics.bands), 4096, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t i = begin; i < end; ++i) optics.scatter(i, h.data(), b.data());
  });
}

std::vector<double> source_irradiance(const RadiativeScene& scene, const DirectSun& sun, const std::vector<double>& sky_view) {
  const std::size_t n = scene.geometry().patch_count(), nb = scene.bands().size();
  const Illumination& light = scene.light();
  std::vector<double> h0(2 * n * nb, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < nb; ++k) {
      const double es = light.sun_normal_irradiance(k), sky = light.sky_irradiance(k);
      h0[(2 * i) * nb + k] = es * sun.cos_front[i] + sky * sky_view[2 * i];
      h0[(2 * i + 1) * nb + k] = es * sun.cos_back[i] + sky * sky_view[2 * i + 1];
    }
  return h0;
}

}  // namespace sylva::radiosity_detail
