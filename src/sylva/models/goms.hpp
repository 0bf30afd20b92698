#pragma once
// GOMS, the geometric-optical mutual shadowing model of Li & Strahler (1992), "Geometric-optical
// bidirectional reflectance modeling of the discrete crown vegetation canopy: effect of crown shape and
// mutual shadowing", IEEE TGRS 30(2), 276-292 (LS92 below).
//
// A stand of opaque spheroidal crowns (horizontal radius R, vertical half-axis b) whose centres form a
// Poisson process of lambda crowns per unit ground area, at heights uniform in [h1, h2], over a flat
// background. Seen from one view direction under a direct sun, the scene is a mixture of four components:
// sunlit crown (Kc), shaded crown (Kt), sunlit background (Kg) and shaded background (Kz), and
//   BRF = Kc C + Kt T + Kg G + Kz Z
// with C, T, G, Z the reflectance factors of the components. The proportions depend on the stand only
// through lambda R^2, b/R, h/b and dh/b: the model is dimensionless.
//
// docs/goms.md derives every step, lists its sources and equation numbers, and states every approximation.
// Equation numbers ("LS92 eq. n") are LS92's as the GORT implementation cites them (docs/goms.md, Sources);
// the paper's own text was not at hand to confirm them.
//
// Directions follow docs/physics.md: unit vectors pointing away from the scene toward the sun or the
// sensor, frame x east, y north, z up; relative azimuth 0 is backscatter (the hotspot side).

#include <span>
#include <vector>

#include <sylva/core/vec.hpp>

namespace sylva {

// The stand, in LS92's dimensionless parameters. The defaults are the paper's Table 3 as docs/goms.md
// reads it.
struct GomsParameters {
  double lambda_r2 = 0.08;  // lambda R^2: crowns per m^2 of ground times R^2 (m^2); >= 0
  double b_over_r = 3.0;    // b / R: vertical half-axis over horizontal radius; > 0 (> 1 a prolate crown)
  double h_over_b = 2.6;    // h / b: mean crown-centre height over b
  double dh_over_b = 0.01;  // (h2 - h1) / b: spread of the centre heights, uniform in [h - dh/2, h + dh/2]
  // LS92's mutual shadowing between crowns (Kc, Kt only); false gives Kc = F (1 - Kg), eq. 12 alone.
  bool mutual_shadowing = true;
};

// Throws InputError naming the parameter and its value: a non-finite or negative lambda R^2, b/R not
// positive, dh/b negative, or crowns reaching into the ground (h1 = h - dh/2 below b).
void validate(const GomsParameters& p);

// Reflectance factors of the four components (LS92's C, T, G, Z), dimensionless.
struct GomsSignatures {
  double c = 0;  // sunlit crown
  double t = 0;  // shaded crown
  double g = 0;  // sunlit background
  double z = 0;  // shaded background
};

// Area proportions of the four components in the view, each in [0, 1], summing to 1.
struct GomsProportions {
  double kc = 0;  // sunlit crown
  double kt = 0;  // shaded crown
  double kg = 0;  // sunlit background
  double kz = 0;  // shaded background
};

// BRF = Kc C + Kt T + Kg G + Kz Z.
double goms_brf(const GomsProportions& k, const GomsSignatures& s);

// Every intermediate quantity of the model for one (sun, view) pair, for tests and for docs/goms.md.
// Areas Gamma are per R^2 (multiply by R^2 for m^2); primes are the equivalent-sphere angles.
struct GomsTerms {
  double theta_i = 0, theta_v = 0;  // theta' of the sun and of the view, radians (LS92's equivalent sphere)
  double cos_phi = 1;               // cosine of the relative azimuth (1 if either direction is vertical)
  double cos_xi = 1;                // cos xi', the phase angle between the equivalent-sphere directions
  double overlap = 0;               // O: overlap of a crown's sun and view shadows, per pi R^2
  double gamma = 0;                 // Gamma = pi (sec theta_i' + sec theta_v' - O)
  double gamma_i = 0, gamma_v = 0;  // pi sec theta_i', pi sec theta_v'
  double gamma_c = 0;               // sunlit part of one crown's view projection: (1 + cos xi')/2 Gamma_v
  double f_big = 0;                 // F = Gamma_c / Gamma
  double m = 0, m_i = 0, m_v = 0;   // M, M_i, M_v: overlapped shares of the shadows
  double pv_mv = 0, pi_mi = 0;      // P_v M_v, P_i M_i: sunlit share hidden, visible share shadowed
  double beta = 1;                  // height-spread weight of the mutual-shadowing correction
  GomsProportions k;
};

// The model for one sun and one view direction (unit vectors toward sun and sensor, both above the
// horizon). Throws InputError for invalid parameters or directions.
GomsTerms goms_terms(const GomsParameters& p, const Vec3& to_sun, const Vec3& to_view);
GomsProportions goms_proportions(const GomsParameters& p, const Vec3& to_sun, const Vec3& to_view);

// One sun, many view directions: out[i] for to_view[i] (sizes must match). The sun's terms are computed
// once.
void goms_proportions(const GomsParameters& p, const Vec3& to_sun, std::span<const Vec3> to_view,
                      std::span<GomsProportions> out);
std::vector<GomsProportions> goms_proportions(const GomsParameters& p, const Vec3& to_sun,
                                              std::span<const Vec3> to_view);

}  // namespace sylva
