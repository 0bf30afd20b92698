#include <sylva/scene/lad.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>

namespace sylva {
namespace {
constexpr int table_size = 4096;
constexpr double half_pi = pi / 2;
}  // namespace

LeafAngleDistribution::LeafAngleDistribution(Kind kind, std::vector<double> params) : m_kind(kind), m_params(std::move(params)) {
  tabulate();
}

LeafAngleDistribution LeafAngleDistribution::de_wit(Kind kind) {
  if (kind == Kind::ellipsoidal || kind == Kind::beta || kind == Kind::histogram)
    throw InternalError("de_wit() takes one of the six de Wit kinds");
  return LeafAngleDistribution(kind, {});
}

LeafAngleDistribution LeafAngleDistribution::ellipsoidal_chi(double chi) {
  if (!(chi > 0) || !std::isfinite(chi)) throw InputError(fmt::format("ellipsoidal LAD parameter chi = {} is not positive", chi));
  return LeafAngleDistribution(Kind::ellipsoidal, {chi});
}

LeafAngleDistribution LeafAngleDistribution::ellipsoidal_mean(double ala) {
  if (!(ala > 0 && ala < 90)) throw InputError(fmt::format("mean leaf angle {} degrees is outside (0, 90)", ala));
  // Campbell 1990: mean leaf angle ALA = 9.65 (3 + chi)^-1.65 with ALA in radians, inverted.
  const double chi = -3 + std::pow(radians(ala) / 9.65, -0.6061);
  if (!(chi > 0)) throw InputError(fmt::format("mean leaf angle {} degrees is beyond the ellipsoidal family (chi = {:.3g})", ala, chi));
  return ellipsoidal_chi(chi);
}

LeafAngleDistribution LeafAngleDistribution::beta(double mu, double nu) {
  if (!(mu > 0) || !(nu > 0)) throw InputError(fmt::format("beta LAD parameters ({}, {}) must be positive", mu, nu));
  return LeafAngleDistribution(Kind::beta, {mu, nu});
}

LeafAngleDistribution LeafAngleDistribution::histogram(std::vector<double> w) {
  if (w.empty()) throw InputError("an LAD histogram has no bins");
  double sum = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!(w[i] >= 0) || !std::isfinite(w[i])) throw InputError(fmt::format("LAD histogram bin {} = {} is negative", i, w[i]));
    sum += w[i];
  }
  if (!(sum > 0)) throw InputError("an LAD histogram sums to zero");
  for (double& x : w) x /= sum;
  return LeafAngleDistribution(Kind::histogram, std::move(w));
}

LeafAngleDistribution LeafAngleDistribution::named(const std::string& n) {
  if (n == "planophile") return de_wit(Kind::planophile);
  if (n == "erectophile") return de_wit(Kind::erectophile);
  if (n == "plagiophile") return de_wit(Kind::plagiophile);
  if (n == "extremophile") return de_wit(Kind::extremophile);
  if (n == "uniform") return de_wit(Kind::uniform);
  if (n == "spherical") return de_wit(Kind::spherical);
  throw InputError(fmt::format("'{}' is not a leaf angle distribution (planophile, erectophile, plagiophile, "
                               "extremophile, uniform, spherical; or ellipsoidal, beta, histogram with parameters)", n));
}

std::string LeafAngleDistribution::describe() const {
  switch (m_kind) {
    case Kind::planophile: return "planophile";
    case Kind::erectophile: return "erectophile";
    case Kind::plagiophile: return "plagiophile";
    case Kind::extremophile: return "extremophile";
    case Kind::uniform: return "uniform";
    case Kind::spherical: return "spherical";
    case Kind::ellipsoidal: return fmt::format("ellipsoidal (chi {:.4g})", m_params[0]);
    case Kind::beta: return fmt::format("beta ({:.4g}, {:.4g})", m_params[0], m_params[1]);
    case Kind::histogram: return fmt::format("histogram of {} bins", m_params.size());
  }
  return "?";
}

double LeafAngleDistribution::density(double t) const {
  if (t < 0 || t > half_pi) return 0.0;
  switch (m_kind) {
    case Kind::planophile: return 2 / pi * (1 + std::cos(2 * t));
    case Kind::erectophile: return 2 / pi * (1 - std::cos(2 * t));
    case Kind::plagiophile: return 2 / pi * (1 - std::cos(4 * t));
    case Kind::extremophile: return 2 / pi * (1 + std::cos(4 * t));
    case Kind::uniform: return 2 / pi;
    case Kind::spherical: return std::sin(t);
    case Kind::ellipsoidal: {
      // Unnormalised; tabulate() normalises the table and density() by m_params[1].
      const double chi = m_params[0], c = std::cos(t), s = std::sin(t);
      const double d = c * c + chi * chi * s * s;
      return (m_params.size() > 1 ? m_params[1] : 1.0) * 2 * chi * chi * chi * s / (d * d);
    }
    case Kind::beta: {
      const double mu = m_params[0], nu = m_params[1], x = t / half_pi;
      const double lb = std::lgamma(mu) + std::lgamma(nu) - std::lgamma(mu + nu);
      if (x <= 0 || x >= 1) return 0.0;
      return std::exp((mu - 1) * std::log(x) + (nu - 1) * std::log(1 - x) - lb) / half_pi;
    }
    case Kind::histogram: {
      const std::size_t n = m_params.size();
      const auto i = std::min(n - 1, std::size_t(t / half_pi * n));
      return m_params[i] * n / half_pi;
    }
  }
  return 0.0;
}

void LeafAngleDistribution::tabulate() {
  // Cumulative integral by the midpoint rule on a fine grid (integrable endpoint singularities of the beta
  // family are handled by the midpoints).
  m_cdf.assign(table_size + 1, 0.0);
  const double h = half_pi / table_size;
  for (int i = 0; i < table_size; ++i) m_cdf[i + 1] = m_cdf[i] + density((i + 0.5) * h) * h;
  const double total = m_cdf.back();
  if (!(total > 0)) throw InputError("the leaf angle distribution has no mass");
  for (double& c : m_cdf) c /= total;
  if (m_kind == Kind::ellipsoidal) m_params.resize(1), m_params.push_back(1.0 / total);
}

double LeafAngleDistribution::cdf(double t) const {
  if (t <= 0) return 0;
  if (t >= half_pi) return 1;
  const double x = t / half_pi * table_size;
  const int i = std::min(table_size - 1, int(x));
  return m_cdf[i] + (x - i) * (m_cdf[i + 1] - m_cdf[i]);
}

double LeafAngleDistribution::inverse_cdf(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  const auto it = std::upper_bound(m_cdf.begin(), m_cdf.end(), u);
  const int i = std::clamp(int(it - m_cdf.begin()) - 1, 0, table_size - 1);
  const double span = m_cdf[i + 1] - m_cdf[i];
  const double f = span > 0 ? (u - m_cdf[i]) / span : 0.5;
  return (i + f) * half_pi / table_size;
}

double LeafAngleDistribution::mean_angle_deg() const {
  double m = 0;
  const double h = half_pi / table_size;
  for (int i = 0; i < table_size; ++i) m += (i + 0.5) * h * (m_cdf[i + 1] - m_cdf[i]);
  return degrees(m);
}

double projection_mean_over_azimuth(double tl, double tv) {
  const double c = std::cos(tl) * std::cos(tv);
  if (tl + tv <= half_pi + 1e-15) return c;
  // Ross 1981: psi = cos tv cos tl [1 + (2/pi)(tan phi - phi)], phi = arccos(cot tv cot tl), written with
  // cos tv cos tl tan phi = sin tv sin tl sin phi so that it stays exact as tv or tl reaches 90 degrees.
  const double x = std::clamp(1.0 / (std::tan(tv) * std::tan(tl)), -1.0, 1.0);
  const double phi = std::acos(x);
  return c * (1 - 2 / pi * phi) + 2 / pi * std::sin(tv) * std::sin(tl) * std::sin(phi);
}

double LeafAngleDistribution::g_function(double tv) const {
  double g = 0;
  const double h = half_pi / table_size;
  for (int i = 0; i < table_size; ++i) g += (m_cdf[i + 1] - m_cdf[i]) * projection_mean_over_azimuth((i + 0.5) * h, tv);
  return g;
}

Vec3 leaf_normal(double theta, double phi) {
  return {std::sin(theta) * std::sin(phi), std::sin(theta) * std::cos(phi), std::cos(theta)};
}

}  // namespace sylva
