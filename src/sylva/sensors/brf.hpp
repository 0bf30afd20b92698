#pragma once
// The canopy BRF sensor: the "graphics" half of the radiosity-graphics combined model.
//
// BRF(view) = pi L(view) / E_h per band, L the mean radiance leaving the periodic tile toward the sensor,
// E_h the horizontal irradiance at the top (with a diffuse sky the same ratio is the HDRF).
// The radiance of a view ray's hit point x on side s of patch i (sensors/radiance.hpp) is
//   L = [ sunlit(x) E_sun |n . sun| chi + (B_i^s - B1_i^s) ] / pi,
// the single scattering of the direct sun computed at x itself with a shadow ray (so the hotspot is
// resolved at the scale of the point, not of the patch), plus the multiple scattering: by default
// gathered at x (rho_s H_d(x, s) + tau H_d(x, -s), H_d the diffuse irradiance that rays from x find in
// the solution's exitances and the sky), or the patch side's B - B1 (B1 its first-order direct part). chi is the reflectance of side s when
// the sun lights side s, else the transmittance of light arriving on the other side.
// Components whose optics are one-sided (the ground) count as ground (soil), all others as canopy.
//
// The work is (view, batch) tasks, each with its own random stream; over several ranks
// (core/distributed.hpp) each rank traces a block of consecutive tasks and every rank then holds every
// task's sums, so every rank returns the whole result, the same bits for any number of ranks.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <sylva/core/options.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/radiative/brf_view.hpp>
#include <sylva/sensors/radiance.hpp>

namespace sylva {

enum class Projection {
  orthographic,  // parallel rays over the whole tile: the infinite periodic canopy
  perspective,   // a camera at `distance_m` from the tile centre with a field of view
};

struct BrfSensorOptions {
  Projection projection = Projection::orthographic;
  int rays_per_view = 16384;  // stratified over the tile (or the field of view)
  int batches = 16;           // independent replicates; the standard error is their spread
  // Final gather: cosine-weighted rays per side of each seen point that gather its multiple scattering
  // from the exitance of what they meet; 0 takes the seen patch side's mean instead, which biases the
  // NIR BRF of leaves by about 1% (a leaf's exposed parts receive less scattered light than its mean).
  int gather_rays = 1;
  double fov_deg = 10;        // perspective: full cone angle
  double distance_m = 100;    // perspective: from the aim point (tile centre on the ground)
  std::uint64_t seed = 1;

  bool operator==(const BrfSensorOptions&) const = default;
  // Throws InputError naming the value when one is out of range (sensor_options()), or when there are
  // fewer rays than batches.
  void validate() const;
};

// The user-settable options and their ranges: the `sensor:` section of an experiment (core/options.hpp).
std::span<const Option<BrfSensorOptions>> sensor_options();

// What the sensor traced for one geometry, views and options, kept from one compute_brf() to the next
// (a sweep's combinations): every view ray's hits and its final-gather rays' (sensors/radiance.hpp,
// RayTape). The next call on a scene of the same geometry, the same views and options, whose optics and
// solution make the same choices along the rays (which sides emit and transmit, which re-emit), traces
// nothing but the shadow rays toward the sun, and those only if the sun moved: the same bits as tracing
// them again. Otherwise it traces and records anew. It keeps at most `max_bytes` (64 bytes a hit); a
// sensor whose hits would take more is traced every time and keeps nothing.
class BrfSensorPaths {
 public:
  explicit BrfSensorPaths(std::size_t max_bytes = std::size_t(1) << 30);
  ~BrfSensorPaths();
  BrfSensorPaths(const BrfSensorPaths&) = delete;
  BrfSensorPaths& operator=(const BrfSensorPaths&) = delete;

  std::size_t bytes() const;         // held now
  std::size_t replays() const { return m_replays; }  // calls that traced no view ray

  struct State;  // defined where the rays are traced

 private:
  friend std::vector<BrfView> compute_brf(const RadiativeScene&, const RadiativeSolution&, std::span<const ViewDirection>,
                                          const BrfSensorOptions&, std::span<const RadiativeSolution>, BrfSensorPaths*);
  std::unique_ptr<State> m_state;
  std::size_t m_max_bytes, m_replays = 0;
};

// The BRF toward each view, from the radiance field of `solution` (any solver's). Shows progress (of
// this rank's rays). Collective over the active ranks.
// With `replicates` (independent solutions whose mean `solution` is), every band also carries each
// replicate's multiple scattering along the same rays (BrfBand::replicate_multiple). With `paths`, the
// rays traced for an earlier call are played back where they are the same (BrfSensorPaths).
std::vector<BrfView> compute_brf(const RadiativeScene& scene, const RadiativeSolution& solution,
                                 std::span<const ViewDirection> views, const BrfSensorOptions& options,
                                 std::span<const RadiativeSolution> replicates = {}, BrfSensorPaths* paths = nullptr);

}  // namespace sylva
