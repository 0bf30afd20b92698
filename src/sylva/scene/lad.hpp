#pragma once
// Leaf angle distributions (LAD): the distribution of leaf inclination theta_L (the angle between the leaf
// normal and the zenith, 0 = horizontal leaf) in [0, 90] degrees, area-weighted; leaf azimuth uniform.
//
// Kinds: de Wit's types (de Wit 1965, "Photosynthesis of leaf canopies", Agric. Res. Rep. 663), with
// densities over theta_L in radians on [0, pi/2]:
//   planophile   (2/pi)(1 + cos 2 theta)      erectophile  (2/pi)(1 - cos 2 theta)
//   plagiophile  (2/pi)(1 - cos 4 theta)      extremophile (2/pi)(1 + cos 4 theta)
//   uniform      2/pi                         spherical    sin theta
// Campbell's ellipsoidal distribution with parameter chi (Campbell 1990, Agric. For. Meteorol. 49:173-176),
//   f = 2 chi^3 sin theta / (Lambda (cos^2 theta + chi^2 sin^2 theta)^2), normalised numerically here,
// set from a mean leaf angle by inverting ALA = 9.65 (3 + chi)^-1.65 (ALA in radians, Campbell 1990), an
// approximation good to a degree or two;
// the two-parameter beta distribution of t = 2 theta / pi (Goel & Strebel 1984, Agron. J. 76:800-802);
// or a measured histogram (equal-width bins over [0, 90] degrees).

#include <string>
#include <vector>

#include <sylva/core/rng.hpp>
#include <sylva/core/vec.hpp>

namespace sylva {

class LeafAngleDistribution {
 public:
  enum class Kind { planophile, erectophile, plagiophile, extremophile, uniform, spherical, ellipsoidal, beta, histogram };

  static LeafAngleDistribution de_wit(Kind kind);             // one of the six de Wit types
  static LeafAngleDistribution ellipsoidal_chi(double chi);   // chi > 0 (1 = spherical)
  static LeafAngleDistribution ellipsoidal_mean(double mean_angle_deg);  // (0, 90)
  static LeafAngleDistribution beta(double mu, double nu);    // both > 0
  static LeafAngleDistribution histogram(std::vector<double> weights);   // bins over [0, 90] degrees
  // By name: planophile, erectophile, plagiophile, extremophile, uniform, spherical. InputError otherwise.
  static LeafAngleDistribution named(const std::string& name);

  Kind kind() const { return m_kind; }
  std::string describe() const;
  double density(double theta_rad) const;  // per radian on [0, pi/2], integrates to 1
  double cdf(double theta_rad) const;
  double inverse_cdf(double u) const;      // radians
  double mean_angle_deg() const;
  // Ross's G-function for a view zenith (radians), leaf azimuth uniform: the mean projection of unit leaf
  // area onto the plane normal to the view. G = 1/2 for every view under the spherical distribution.
  double g_function(double view_zenith_rad) const;

 private:
  LeafAngleDistribution(Kind kind, std::vector<double> params);
  void tabulate();

  Kind m_kind;
  std::vector<double> m_params;
  std::vector<double> m_cdf;  // tabulated on a uniform grid of theta, for sampling
};

// Ross's psi: the mean over leaf azimuth of |n . v| for leaf inclination theta_l and view zenith theta_v.
double projection_mean_over_azimuth(double theta_l, double theta_v);

// A unit leaf normal with inclination theta (radians) and azimuth phi (radians), pointing up (z >= 0).
Vec3 leaf_normal(double theta, double phi);

}  // namespace sylva
