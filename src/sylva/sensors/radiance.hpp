#pragma once
// The radiance field of a solution: the radiance leaving the canopy along any view ray, from the solution's
// per-side exitances (see brf.hpp for the model). What the BRF sensor and the pictures query; it reads the
// solution's documented fields (radiative/solution.hpp), whichever solver made it.

#include <span>
#include <vector>

#include <sylva/core/rng.hpp>
#include <sylva/radiative/solution.hpp>

namespace sylva {

// What a view ray sees, with its radiance as pi L / E_h per band (a BRF contribution).
struct RadianceSample {
  enum class Kind { none, leaf, soil } kind = Kind::none;  // leaf: any surface that is not ground
  bool sunlit = false;  // the seen side is lit directly by the sun
  PatchId patch = no_patch;
};

// What one task's view rays met, in the order evaluate() met it: every hit of a view ray and of its
// final-gather rays, and whether the sun reached each point lit or shaded. Recorded when the rays are traced,
// played back to evaluate the same rays again without tracing them, under other optics, exitances or (with
// its shadow rays traced again) another sun. Valid only while every choice evaluate() makes from the optics
// and the solution is the same (BrfSensorPaths, brf.hpp, checks that); a hit costs 64 bytes, a sun answer 5.
struct RayTape {
  enum class Mode { record, replay, replay_hits };  // replay_hits: the sun moved, its shadow rays are traced again
  struct Met {
    HitKind kind = HitKind::none;
    Side side = Side::front;
    std::int16_t image_dx = 0, image_dy = 0;
    PatchId patch = no_patch;
    std::uint32_t triangle = no_index;
    Vec3 point, normal;

    // What evaluate() reads of a hit (not its distance nor its wraps), and the hit again.
    static Met of(const Hit& h) { return {h.kind, h.side, h.image_dx, h.image_dy, h.patch, h.triangle, h.point, h.normal}; }
    Hit hit() const {
      Hit h;
      h.kind = kind;
      h.side = side;
      h.image_dx = image_dx;
      h.image_dy = image_dy;
      h.patch = patch;
      h.triangle = triangle;
      h.point = point;
      h.normal = normal;
      return h;
    }
  };
  std::vector<Met> hits;
  std::vector<std::uint8_t> lit;
  std::vector<std::uint32_t> lit_hit;  // the hit each `lit` answer is for
  Mode mode = Mode::record;
  std::size_t next_hit = 0, next_lit = 0;

  void rewind(Mode m);
};

class RadianceField {
 public:
  // Both must outlive the field. gather_rays > 0: the multiple scattering of a seen point is gathered at the
  // point itself, with that many cosine-weighted rays per side that look up the exitance of what they meet
  // (a final gather); 0: it is the seen patch side's mean, B - B1, as in the solution. Throws InputError for
  // gather_rays outside [0, 4096]; InternalError for a solution of another scene or without its exitances.
  RadianceField(const RadiativeScene& scene, const RadiativeSolution& solution, int gather_rays = 0);
  // The same, with independent replicates of the solution (whose mean `solution` is, radiative/replicates.hpp)
  // whose multiple scattering evaluate() also gives along the same rays: the differences between them are
  // the solution's noise alone, without the sensor's. They must outlive the field.
  RadianceField(const RadiativeScene& scene, const RadiativeSolution& solution, int gather_rays,
                std::span<const RadiativeSolution> replicates);

  const RadiativeScene& scene() const { return m_scene; }
  std::size_t bands() const { return m_nb; }
  std::size_t replicates() const { return m_reps.size(); }
  int gather_rays() const { return m_gather; }
  // Height above the scene from which view rays start, m.
  double z_top() const { return m_z_top; }

  // Traces one view ray; writes per band the single-scattering and the multiple-scattering parts of
  // pi L / E_h (both zero when the ray sees nothing, or a side no light leaves: ComponentOptics::emits).
  // `rng` draws the gather rays' directions; without one the patch mean is used whatever gather_rays is.
  // With replicates, `replicate_multiple` (replicates() x bands(), replicate-major) receives each one's
  // multiple-scattering part along the same ray and gather rays.
  // With a tape, its hits are recorded, or played back in place of tracing (RayTape).
  // A tape whose sun moved (RayTape::Mode::replay_hits): its shadow rays traced again toward this field's
  // sun, in packets, and the tape made one to play back whole.
  void retrace_sun(RayTape& tape) const;
  RadianceSample evaluate(const Ray& ray, std::span<double> single, std::span<double> multiple, Rng* rng = nullptr,
                          std::span<double> replicate_multiple = {}, RayTape* tape = nullptr) const;

 private:
  // The caster's hit for `ray`, or the tape's next one.
  Hit trace(const Ray& ray, RayTape* tape) const;
  // Whether the sun reaches the point `h` met (cn = n . sun, nonzero): a shadow ray, or the tape's answer.
  bool sun_reaches(const Hit& h, double cn, RayTape* tape) const;
  // The sun's single scattering from the point and side `h` met, as pi L / E_h per band (zero in shade:
  // one shadow ray); true when the sun lights the side met.
  bool direct(const Hit& h, std::span<double> out, RayTape* tape) const;
  // Adds to `hd` the diffuse irradiance (per band, over E_h) on side `n` at `sp`, gathered by m_gather rays,
  // and to `hd_reps` (replicate-major) the same from each replicate's exitances.
  void gather(const SurfacePoint& sp, const Vec3& n, Rng& rng, std::span<double> hd, std::span<double> hd_reps,
              RayTape* tape) const;
  // The multiple scattering of side `idx` (its first band's index) of solution `s`, B - B1 over E_h.
  void patch_multiple(const RadiativeSolution& s, std::size_t idx, std::span<double> out) const;
  // The seen side's multiple scattering from solution `s`'s patch mean (no gather).
  void seen_mean(const RadiativeSolution& s, const Hit& h, std::span<const double> single, bool re_emits,
                 std::span<double> out) const;
  // The seen point's multiple scattering gathered, from the solution into `multiple` and from each
  // replicate into `reps`.
  void gathered(const Hit& h, const ComponentOptics& c, Rng& rng, std::span<double> multiple, std::span<double> reps,
                RayTape* tape) const;

  const RadiativeScene& m_scene;
  const RayCaster& m_caster;
  const RadiativeSolution& m_sol;
  std::span<const RadiativeSolution> m_reps;
  std::vector<double> m_sun_over_eh, m_inv_eh;  // per band: E_sun / E_h and 1 / E_h
  std::vector<double> m_sky_over_eh;            // per band: E_sky / E_h, what a gather ray that reaches the sky brings
  Vec3 m_sun;
  std::size_t m_nb;
  int m_gather = 0;
  double m_z_top = 1;
};

}  // namespace sylva
