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

PatchOptics::PatchOptics(const RadiativeScene& scene) : bands(scene.bands().size()) {
  const std::size_t n = scene.geometry().patch_count(), slots = scene.optics_slots();
  for (auto* v : {&rf, &tf, &rb, &tb}) v->resize(slots * bands);
  for (std::size_t s = 0; s < slots; ++s) {
    const ComponentOptics& c = scene.slot_optics(s);
    for (std::size_t k = 0; k < bands; ++k) {
      rf[s * bands + k] = c.front.reflectance[k];
      tf[s * bands + k] = c.front.transmittance[k];
      rb[s * bands + k] = c.back.reflectance[k];
      tb[s * bands + k] = c.back.transmittance[k];
    }
  }
  slot.resize(n);
  for (std::size_t i = 0; i < n; ++i) slot[i] = std::uint32_t(scene.optics_slot(PatchId(i)));
}

}  // namespace sylva
