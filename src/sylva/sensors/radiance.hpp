#pragma once
// Radiance leaving the canopy along a view ray, from the radiosity solution (see brf.hpp for the model).

#include <span>
#include <vector>

#include <sylva/core/rng.hpp>
#include <sylva/radiosity/solver.hpp>

namespace sylva {

// What a view ray sees, with its radiance as pi L / E_h per band (a BRF contribution).
struct RadianceSample {
  enum class Kind { none, leaf, soil } kind = Kind::none;
  bool sunlit = false;  // the seen side is lit directly by the sun
  PatchId patch = no_patch;
};

class RadianceEvaluator {
 public:
  // `optics` must resolve every component of the scene; all references must outlive the evaluator.
  // gather_rays > 0: the multiple scattering of a seen point is gathered at the point itself, with that
  // many cosine-weighted rays per side that look up the exitance of what they meet (a final gather);
  // 0: it is the seen patch side's mean, B - B1, as in the radiosity solution.
  RadianceEvaluator(const Scene& scene, const RayCaster& caster, const OpticalTable& optics,
                    const RadiositySolution& solution, const Illumination& light, int gather_rays = 0);

  std::size_t bands() const { return m_nb; }
  // Traces one view ray; writes per band the single-scattering and the multiple-scattering parts of
  // pi L / E_h (both zero when the ray sees nothing).
  // `rng` draws the gather rays' directions; without one the patch mean is used whatever gather_rays is.
  RadianceSample evaluate(const Ray& ray, std::span<double> single, std::span<double> multiple, Rng* rng = nullptr) const;
  int gather_rays() const { return m_gather; }

 private:
  const Scene& m_scene;
  const RayCaster& m_caster;
  const RadiositySolution& m_sol;
  std::vector<const ComponentOptics*> m_optics;
  std::vector<double> m_sun_over_eh, m_inv_eh;  // per band: E_sun / E_h and 1 / E_h
  Vec3 m_sun;
  std::size_t m_nb;
  int m_gather = 0;
  std::vector<double> m_sky_over_eh;  // per band: E_sky / E_h, what a gather ray that reaches the sky brings

  // Adds to `hd` the diffuse irradiance (per band, over E_h) on side `n` at `sp`, gathered by m_gather rays.
  void gather(const SurfacePoint& sp, const Vec3& n, Rng& rng, std::span<double> hd) const;
};

}  // namespace sylva
