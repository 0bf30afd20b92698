#pragma once
// Internal to radiosity/: the per-patch terms the hit-list solver (solver.cpp) and the dense-matrix solver
// (dense.cpp) both build, so that the two solve the same equations from the same code.
// Arrays are [side][band] with side = 2 * patch + (0 front, 1 back), or [patch][band]. W/m^2.

#include <cstddef>
#include <vector>

#include <sylva/radiosity/illumination.hpp>
#include <sylva/radiosity/sunlit.hpp>
#include <sylva/scene/optics.hpp>
#include <sylva/scene/scene.hpp>

namespace sylva::radiosity_detail {

// Front/back reflectance and transmittance of light arriving on that side, [patch][band].
struct PatchOptics {
  std::vector<double> rf, tf, rb, tb;
};

inline PatchOptics patch_optics(const Scene& scene, const std::vector<const ComponentOptics*>& optics, std::size_t nb) {
  const std::size_t n = scene.patch_count();
  PatchOptics o;
  for (auto* v : {&o.rf, &o.tf, &o.rb, &o.tb}) v->resize(n * nb);
  for (std::size_t i = 0; i < n; ++i) {
    const ComponentOptics& c = *optics[scene.patch(PatchId(i)).component];
    for (std::size_t k = 0; k < nb; ++k) {
      o.rf[i * nb + k] = c.front.reflectance[k];
      o.tf[i * nb + k] = c.front.transmittance[k];
      o.rb[i * nb + k] = c.back.reflectance[k];
      o.tb[i * nb + k] = c.back.transmittance[k];
    }
  }
  return o;
}

// B of patch i from its two sides' H: B_front = rf H_front + tb H_back, B_back = rb H_back + tf H_front.
inline void scatter_patch(const PatchOptics& o, std::size_t nb, std::size_t i, const double* h, double* b) {
  for (std::size_t k = 0; k < nb; ++k) {
    const std::size_t p = i * nb + k;
    const double hf = h[(2 * i) * nb + k], hb = h[(2 * i + 1) * nb + k];
    b[(2 * i) * nb + k] = o.rf[p] * hf + o.tb[p] * hb;
    b[(2 * i + 1) * nb + k] = o.rb[p] * hb + o.tf[p] * hf;
  }
}

// The sources of every side: `direct` = E_dir from the sun on its sunlit part, `h0` = E_dir + E_sky V, V the
// side's sky view, sky_view(side) (both resized to sides x nb).
template <typename SkyView>
void source_irradiance(std::size_t n, std::size_t nb, const DirectSun& sun, const Illumination& light, SkyView&& sky_view,
                       std::vector<double>& direct, std::vector<double>& h0) {
  direct.assign(2 * n * nb, 0.0);
  h0.assign(2 * n * nb, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < nb; ++k) {
      const double es = light.sun_normal_irradiance(k), sky = light.sky_irradiance(k);
      direct[(2 * i) * nb + k] = es * sun.cos_front[i];
      direct[(2 * i + 1) * nb + k] = es * sun.cos_back[i];
      h0[(2 * i) * nb + k] = direct[(2 * i) * nb + k] + sky * sky_view(2 * i);
      h0[(2 * i + 1) * nb + k] = direct[(2 * i + 1) * nb + k] + sky * sky_view(2 * i + 1);
    }
}

}  // namespace sylva::radiosity_detail
