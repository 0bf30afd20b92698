#include <sylva/radiative/replicates.hpp>

#include <sylva/core/error.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/core/statistics.hpp>

namespace sylva {
namespace {

void add_scaled(std::vector<double>& to, const std::vector<double>& v, double w) {
  if (to.size() < v.size()) to.resize(v.size(), 0.0);
  for (std::size_t i = 0; i < v.size(); ++i) to[i] += w * v[i];
}

EnergyBudget mean_energy(const std::vector<RadiativeSolution>& reps) {
  const double w = 1.0 / double(reps.size());
  EnergyBudget e;
  e.components = reps.front().energy.components;
  e.absorbed.resize(reps.front().energy.absorbed.size());
  for (const RadiativeSolution& r : reps) {
    add_scaled(e.nominal_incident, r.energy.nominal_incident, w);
    add_scaled(e.incident, r.energy.incident, w);
    add_scaled(e.reflected, r.energy.reflected, w);
    add_scaled(e.lost, r.energy.lost, w);
    add_scaled(e.unconverged, r.energy.unconverged, w);
    for (std::size_t c = 0; c < e.absorbed.size(); ++c) add_scaled(e.absorbed[c], r.energy.absorbed[c], w);
  }
  return e;
}

}  // namespace

std::uint64_t replicate_seed(std::uint64_t seed, int replicate) {
  return replicate == 0 ? seed : mix64(seed ^ mix64(0x7265706c6963ULL + std::uint64_t(replicate)));
}

RadiativeSolution mean_solution(const std::vector<RadiativeSolution>& reps) {
  SYLVA_CHECK(!reps.empty(), "no replicates to average");
  if (reps.size() == 1) return reps.front();
  const double w = 1.0 / double(reps.size());
  RadiativeSolution m = reps.front();
  for (std::vector<double>* v : {&m.irradiance, &m.direct_irradiance, &m.exitance, &m.first_exitance}) v->assign(v->size(), 0.0);
  std::vector<double> sunlit(m.sunlit.size(), 0.0);
  for (const RadiativeSolution& r : reps) {
    add_scaled(m.irradiance, r.irradiance, w);
    add_scaled(m.direct_irradiance, r.direct_irradiance, w);
    add_scaled(m.exitance, r.exitance, w);
    add_scaled(m.first_exitance, r.first_exitance, w);
    for (std::size_t p = 0; p < sunlit.size(); ++p) sunlit[p] += w * r.sunlit[p];
  }
  for (std::size_t p = 0; p < sunlit.size(); ++p) m.sunlit[p] = float(sunlit[p]);
  m.energy = mean_energy(reps);
  return m;
}

std::vector<BrfView> combine_brf(const std::vector<std::vector<BrfView>>& reps) {
  SYLVA_CHECK(!reps.empty(), "no replicates to combine");
  if (reps.size() == 1) return reps.front();
  const std::size_t n = reps.size();
  std::vector<BrfView> out = reps.front();
  for (std::size_t v = 0; v < out.size(); ++v) {
    const auto mean = [&](auto&& get) {
      double s = 0;
      for (const auto& r : reps) s += get(r[v]);
      return s / double(n);
    };
    for (std::size_t b = 0; b < out[v].bands.size(); ++b) {
      BrfBand& o = out[v].bands[b];
      const MeanError brf = batch_mean(n, [&](std::size_t i) { return reps[i][v].bands[b].brf; });
      o.brf = brf.mean;
      o.standard_error = brf.standard_error;
      o.single_canopy = mean([&](const BrfView& x) { return x.bands[b].single_canopy; });
      o.single_ground = mean([&](const BrfView& x) { return x.bands[b].single_ground; });
      o.multiple_and_sky = mean([&](const BrfView& x) { return x.bands[b].multiple_and_sky; });
    }
    ViewFractions& f = out[v].fractions;
    f.sunlit_leaf = mean([](const BrfView& x) { return x.fractions.sunlit_leaf; });
    f.shaded_leaf = mean([](const BrfView& x) { return x.fractions.shaded_leaf; });
    f.sunlit_soil = mean([](const BrfView& x) { return x.fractions.sunlit_soil; });
    f.shaded_soil = mean([](const BrfView& x) { return x.fractions.shaded_soil; });
    f.other = mean([](const BrfView& x) { return x.fractions.other; });
  }
  return out;
}

}  // namespace sylva
