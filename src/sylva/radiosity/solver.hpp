#pragma once
// The radiosity solution of a scene's radiation regime (docs/physics.md, "Radiosity").
//
// Every patch has two sides. With H the irradiance on a side and B its exitance (W/m^2), per band:
//   B_front = rho_front H_front + tau_back H_back,   B_back = rho_back H_back + tau_front H_front
// (reflection returns light to the side it arrived on, transmission passes it to the other side; the
// paper's eq. 2 chooses rho or tau by the relative orientation of the sides). The irradiance is
//   H_j = E_dir,j + E_sky V_j + sum_i F(j <- i) B_i,
// E_dir from the sun on the patch's sunlit part, V_j the side's sky view, F from Monte Carlo hit lists
// (radiosity/form_factors.hpp). The series is summed order by order (Jacobi on the increments), each band
// until its relative change of the total exitance is below the tolerance; the orders after that carry only
// the bands still active.
// A ray that the caster returns to the side it left (HitKind::returned: a porous crown facet's emission)
// is no interaction: that side emits the light again, a share f of every emission, so its exitance is
// what it scatters divided by 1 - f (the returns' geometric series), and only rays that leave carry it.
// Every ray carries an equal share of its side's flux, so the discrete model conserves energy exactly:
// absorbed + reflected + lost + unconverged = incident, to round-off.

#include <cstdint>
#include <memory>
#include <span>

#include <sylva/core/options.hpp>

#include <sylva/radiative/solver.hpp>
#include <sylva/radiosity/form_factors.hpp>

namespace sylva {

namespace radiosity_detail {
class GeometryCache;
}

struct RadiosityOptions {
  FormFactorOptions form_factors;  // rays per side and seed
  int sun_samples = 64;            // shadow rays per patch, stratified
  std::uint64_t sun_seed = 0;      // the shadow rays' streams; 0 takes the form factors' seed
  double tolerance = 1e-6;         // relative change of total exitance that ends each band's iteration
  int max_iterations = 10000;
  // Whether each band's series takes Chebyshev steps once the plain orders have shown its spectral radius:
  // the same fixed point in about half the orders (docs/physics.md, "Radiosity"). Off: the plain series,
  // order by order.
  bool accelerate = true;
  // Whether the hit lists are kept for the next solve of the same geometry (a sweep over optics or sources
  // pays for them once), or released as soon as the iteration is done (a run that solves once, so that
  // replicates do not hold theirs side by side).
  bool keep_form_factors = true;

  bool operator==(const RadiosityOptions&) const = default;
  // Throws InputError naming the value when one is out of range (radiosity_options()).
  void validate() const;
};

// The user-settable options and their ranges: the `radiosity:` section of an experiment (core/options.hpp).
std::span<const Option<RadiosityOptions>> radiosity_options();

// Hit-list radiosity: the form factors as per-receiver lists of the rays that reached each side.
class RadiositySolver final : public Solver {
 public:
  explicit RadiositySolver(RadiosityOptions options);  // throws InputError for invalid options
  ~RadiositySolver() override;

  const char* name() const override { return "radiosity"; }
  // Throws InputError if the scene has no patches or no bands.
  RadiativeSolution solve(const RadiativeScene& scene, std::span<const ViewDirection> views = {}) override;

  // The form factors of the last solve (null before it, and after it without keep_form_factors).
  const FormFactors* form_factors() const { return m_ff.get(); }
  // Drops the form factors; the next solve builds them again.
  void release_form_factors();
  // Fills `solution.direct_irradiance` and `solution.first_exitance` for the scene's sun from the sunlit
  // fractions this solver keeps (computed again only for another geometry or sun): the same doubles its
  // solve gave, for a caller that dropped them to hold less (ReplicatedRadiositySolver).
  void add_direct_terms(const RadiativeScene& scene, RadiativeSolution& solution);
  const RadiosityOptions& options() const { return m_options; }

 private:
  RadiosityOptions m_options;
  std::unique_ptr<radiosity_detail::GeometryCache> m_cache;
  std::unique_ptr<FormFactors> m_ff;
  double m_seconds_ff = 0;
  int m_ff_parts = 0;  // the ranks the form factors were built over
};

}  // namespace sylva
