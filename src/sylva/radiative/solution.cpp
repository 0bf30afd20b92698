#include <sylva/radiative/solution.hpp>

#include <sylva/core/parallel.hpp>
#include <sylva/radiative/patch_optics.hpp>

namespace sylva {

double RadiativeSolution::absorbed(const RadiativeScene& scene, PatchId p, std::size_t b) const {
  const ComponentOptics& c = scene.optics_of(p);
  const double af = 1 - c.front.reflectance[b] - c.front.transmittance[b];
  const double ab = 1 - c.back.reflectance[b] - c.back.transmittance[b];
  return scene.geometry().patch(p).area * (af * H(p, Side::front, b) + ab * H(p, Side::back, b));
}

std::vector<double> scatter_once(const RadiativeScene& scene, const std::vector<double>& h) {
  const PatchOptics o(scene);
  const std::size_t n = scene.geometry().patch_count();
  std::vector<double> b(h.size(), 0.0);
  parallel_for_chunks(n, 4096, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t i = begin; i < end; ++i) o.scatter(i, h.data(), b.data());
  });
  return b;
}

std::vector<std::vector<double>> absorbed_by_component(const RadiativeScene& scene, const std::vector<double>& h) {
  const PatchOptics o(scene);
  const Scene& g = scene.geometry();
  const std::size_t n = g.patch_count(), nb = o.bands;
  std::vector<std::vector<double>> out(g.components().size(), std::vector<double>(nb, 0.0));
  for (std::size_t i = 0; i < n; ++i) {
    const Patch& p = g.patch(PatchId(i));
    auto& a = out[p.component];
    for (std::size_t k = 0; k < nb; ++k) a[k] += p.area * o.absorbed(i, k, h.data());
  }
  return out;
}

namespace {

// Fills the optics of n patches, entry i for patch_of(i).
template <typename PatchOf>
void fill_optics(PatchOptics& o, const RadiativeScene& scene, std::size_t n, PatchOf&& patch_of) {
  for (auto* v : {&o.rf, &o.tf, &o.rb, &o.tb}) v->resize(n * o.bands);
  for (std::size_t i = 0; i < n; ++i) {
    const ComponentOptics& c = scene.optics_of(patch_of(i));
    for (std::size_t k = 0; k < o.bands; ++k) {
      o.rf[i * o.bands + k] = c.front.reflectance[k];
      o.tf[i * o.bands + k] = c.front.transmittance[k];
      o.rb[i * o.bands + k] = c.back.reflectance[k];
      o.tb[i * o.bands + k] = c.back.transmittance[k];
    }
  }
}

}  // namespace

PatchOptics::PatchOptics(const RadiativeScene& scene) : bands(scene.bands().size()) {
  fill_optics(*this, scene, scene.geometry().patch_count(), [](std::size_t i) { return PatchId(i); });
}

PatchOptics::PatchOptics(const RadiativeScene& scene, std::span<const PatchId> patches) : bands(scene.bands().size()) {
  fill_optics(*this, scene, patches.size(), [&](std::size_t i) { return patches[i]; });
}

}  // namespace sylva
