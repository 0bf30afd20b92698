#include <sylva/radiative/replicates.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include <sylva/core/error.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/statistics.hpp>

namespace sylva {
namespace {

void add_scaled(std::vector<double>& to, const std::vector<double>& v, double w) {
  if (to.size() < v.size()) to.resize(v.size(), 0.0);
  for (std::size_t i = 0; i < v.size(); ++i) to[i] += w * v[i];
}

// The budget's flux terms (not its standard errors: a radiosity budget has none).
template <class F>
void for_each_flux(EnergyBudget& e, const EnergyBudget* other, F&& f) {
  f(e.nominal_incident, other ? &other->nominal_incident : nullptr);
  f(e.incident, other ? &other->incident : nullptr);
  f(e.reflected, other ? &other->reflected : nullptr);
  f(e.lost, other ? &other->lost : nullptr);
  f(e.unconverged, other ? &other->unconverged : nullptr);
  for (std::size_t c = 0; c < e.absorbed.size(); ++c) f(e.absorbed[c], other ? &other->absorbed[c] : nullptr);
}

void add_energy(EnergyBudget& sum, const EnergyBudget& e) {
  SYLVA_CHECK(sum.absorbed.size() == e.absorbed.size(), "replicates with other components");
  for_each_flux(sum, &e, [](std::vector<double>& to, const std::vector<double>* v) { add_scaled(to, *v, 1.0); });
}

void scale_energy(EnergyBudget& e, double w) {
  for_each_flux(e, nullptr, [w](std::vector<double>& v, const std::vector<double>*) {
    for (double& x : v) x *= w;
  });
}

// The direct sun's terms, E_dir and B1.
void add_direct_fields(RadiativeSolution& sum, const RadiativeSolution& r) {
  add_scaled(sum.direct_irradiance, r.direct_irradiance, 1.0);
  add_scaled(sum.first_exitance, r.first_exitance, 1.0);
}

void add_report(RadiosityReport& sum, const RadiosityReport& r) {
  sum.rays_per_side += r.rays_per_side;
  sum.iterations = std::max(sum.iterations, r.iterations);
  sum.chebyshev_rho = std::max(sum.chebyshev_rho, r.chebyshev_rho);
  sum.converged = sum.converged && r.converged;
  for (std::size_t b = 0; b < sum.residual.size() && b < r.residual.size(); ++b)
    sum.residual[b] = std::max(sum.residual[b], r.residual[b]);
  sum.form_factor_rays += r.form_factor_rays;
  sum.buried_rays += r.buried_rays;
  sum.sun_rays += r.sun_rays;
  sum.form_factor_bytes = std::max(sum.form_factor_bytes, r.form_factor_bytes);
  sum.seconds_form_factors += r.seconds_form_factors;
  sum.seconds_inversion += r.seconds_inversion;
  sum.seconds_sun += r.seconds_sun;
  sum.seconds_iteration += r.seconds_iteration;
}

}  // namespace

std::uint64_t replicate_seed(std::uint64_t seed, int replicate) {
  return replicate == 0 ? seed : mix64(seed ^ mix64(0x7265706c6963ULL + std::uint64_t(replicate)));
}

void SolutionAverage::add(RadiativeSolution&& r) {
  if (m_sum) return add(static_cast<const RadiativeSolution&>(r));
  ++m_count;
  m_sum = std::move(r);
}

void SolutionAverage::add(const RadiativeSolution& r) {
  ++m_count;
  if (!m_sum) {
    m_sum = r;
    return;
  }
  RadiativeSolution& m = *m_sum;
  SYLVA_CHECK(m.exitance.size() == r.exitance.size() && m.sunlit.size() == r.sunlit.size(),
              "replicates of different scenes");
  add_scaled(m.irradiance, r.irradiance, 1.0);
  add_scaled(m.exitance, r.exitance, 1.0);
  add_direct_fields(m, r);
  for (std::size_t p = 0; p < m.sunlit.size(); ++p) m.sunlit[p] += r.sunlit[p];
  add_energy(m.energy, r.energy);
  if (m.radiosity && r.radiosity) add_report(*m.radiosity, *r.radiosity);
}

void SolutionAverage::add_direct_terms(const RadiativeSolution& terms) {
  SYLVA_CHECK(m_sum.has_value() && m_direct_terms < m_count, "direct terms of {} solutions for {} added", m_direct_terms + 1,
              m_count);
  ++m_direct_terms;
  add_direct_fields(*m_sum, terms);
}

void SolutionAverage::add_exitance(const std::vector<double>& exitance) {
  SYLVA_CHECK(m_sum.has_value() && m_exitances < m_count, "exitances of {} solutions for {} added", m_exitances + 1, m_count);
  ++m_exitances;
  add_scaled(m_sum->exitance, exitance, 1.0);
}

RadiativeSolution SolutionAverage::take_mean() {
  SYLVA_CHECK(m_sum.has_value(), "no replicates to average");
  RadiativeSolution m = std::move(*m_sum);
  m_sum.reset();
  const std::size_t count = std::exchange(m_count, 0), direct_terms = std::exchange(m_direct_terms, 0),
                    exitances = std::exchange(m_exitances, 0);
  SYLVA_CHECK(direct_terms == 0 || direct_terms == count, "direct terms of {} solutions of {}", direct_terms, count);
  SYLVA_CHECK(exitances == 0 || exitances == count, "exitances of {} solutions of {}", exitances, count);
  if (count == 1) return m;
  const double w = 1.0 / double(count);
  for (std::vector<double>* v : {&m.irradiance, &m.direct_irradiance, &m.exitance, &m.first_exitance})
    for (double& e : *v) e *= w;
  for (float& e : m.sunlit) e = float(e * w);
  scale_energy(m.energy, w);
  return m;
}

void add_solution_noise(std::vector<BrfView>& brf) {
  if (brf.empty() || brf.front().bands.empty() || brf.front().bands.front().replicate_multiple.size() < 2) return;
  for (std::size_t b = 0; b < brf.front().bands.size(); ++b) {
    double variance = 0, multiple2 = 0;
    for (const BrfView& v : brf) {
      const BrfBand& x = v.bands[b];
      SYLVA_CHECK(x.replicate_multiple.size() >= 2, "a view without its replicates' multiple scattering");
      const MeanError m = batch_mean(x.replicate_multiple.size(), [&](std::size_t r) { return x.replicate_multiple[r]; });
      variance += m.standard_error * m.standard_error;
      multiple2 += x.multiple_and_sky * x.multiple_and_sky;
    }
    const double phi = multiple2 > 0 ? variance / multiple2 : 0.0;
    for (BrfView& v : brf) {
      BrfBand& x = v.bands[b];
      x.standard_error = std::sqrt(x.standard_error * x.standard_error + phi * x.multiple_and_sky * x.multiple_and_sky);
      x.multiple_stderr = std::sqrt(x.multiple_stderr * x.multiple_stderr + phi * x.multiple_and_sky * x.multiple_and_sky);
    }
  }
}

}  // namespace sylva
