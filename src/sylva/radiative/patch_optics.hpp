#pragma once
// The optics of every patch of a scene, flat per patch and band for the inner loops of the solvers, and
// the one-patch scattering they all apply. Arrays are [patch][band]; per-side values [side][band] with
// side = 2 * patch + (0 front, 1 back). W/m^2.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <sylva/radiative/radiative_scene.hpp>

namespace sylva {

// Reflectance and transmittance of light arriving on the front (rf, tf) and on the back (rb, tb), per optics
// slot (RadiativeScene::optics_slot: a component, or a component whose back is a solid's inside) and band, and
// each patch's slot: a few values per component, not per patch, so that they cost 4 bytes a patch.
struct PatchOptics {
  std::size_t bands = 0;
  std::vector<double> rf, tf, rb, tb;  // [slot][band]
  std::vector<std::uint32_t> slot;     // per patch

  explicit PatchOptics(const RadiativeScene& scene);

  // Index of patch i's band k in rf, tf, rb and tb.
  std::size_t at(std::size_t i, std::size_t k) const { return std::size_t(slot[i]) * bands + k; }
  // B of patch i from its two sides' H: B_front = rf H_front + tb H_back, B_back = rb H_back + tf H_front
  // (reflection returns light to the side it arrived on, transmission passes it to the other side).
  void scatter(std::size_t i, const double* h, double* b) const {
    for (std::size_t k = 0; k < bands; ++k) {
      const std::size_t p = at(i, k);
      const double hf = h[(2 * i) * bands + k], hb = h[(2 * i + 1) * bands + k];
      b[(2 * i) * bands + k] = rf[p] * hf + tb[p] * hb;
      b[(2 * i + 1) * bands + k] = rb[p] * hb + tf[p] * hf;
    }
  }
  // The same for patch i's two sides held apart from the per-side arrays: h and b point to its front's bands
  // followed by its back's (2 x bands values each).
  void scatter_sides(std::size_t i, const double* h, double* b) const {
    for (std::size_t k = 0; k < bands; ++k) {
      const std::size_t p = at(i, k);
      const double hf = h[k], hb = h[bands + k];
      b[k] = rf[p] * hf + tb[p] * hb;
      b[bands + k] = rb[p] * hb + tf[p] * hf;
    }
  }
  // What patch i absorbs per unit area in band k from its sides' H: (1 - rf - tf) H_f + (1 - rb - tb) H_b.
  double absorbed(std::size_t i, std::size_t k, const double* h) const {
    const std::size_t p = at(i, k);
    return (1 - rf[p] - tf[p]) * h[(2 * i) * bands + k] + (1 - rb[p] - tb[p]) * h[(2 * i + 1) * bands + k];
  }
};

}  // namespace sylva
