#include <gtest/gtest.h>

#include <cmath>

#include <sylva/core/angles.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/rng.hpp>
#include <sylva/crowns/ellipsoid.hpp>

using namespace sylva;

namespace {
Ellipsoid make(int rings, int segments, double a = 1.4, double c = 2.25) {
  EllipsoidShape s;
  s.centre = {0.3, -0.2, 6.95};
  s.horizontal = a;
  s.vertical = c;
  s.rings = rings;
  s.segments = segments;
  return Ellipsoid(s);
}
}  // namespace

TEST(Ellipsoid, FacetCountAndOutwardNormals) {
  const Ellipsoid e = make(8, 16);
  EXPECT_EQ(e.facet_count(), 128u);
  for (const EllipsoidFacet& f : e.facets()) {
    Vec3 n{0, 0, 0}, c{0, 0, 0};
    for (int i = 0; i < f.count; ++i) {
      n += cross(f.v[i], f.v[(i + 1) % f.count]);
      c += f.v[i];
    }
    c = c / double(f.count);
    EXPECT_GT(dot(n, c - e.shape().centre), 0);  // counter-clockwise seen from outside
  }
}

TEST(Ellipsoid, AreaAndVolumeConvergeToTheSpheroid) {
  double last_dv = 1, last_da = 1;
  for (int k : {4, 8, 16, 32, 64}) {
    const Ellipsoid e = make(k, 2 * k);
    const double dv = std::abs(e.volume() / e.analytic_volume() - 1);
    const double da = std::abs(e.area() / e.analytic_area() - 1);
    EXPECT_LT(e.volume(), e.analytic_volume());  // inscribed
    EXPECT_LT(dv, last_dv);
    EXPECT_LT(da, last_da);
    last_dv = dv;
    last_da = da;
  }
  EXPECT_LT(last_dv, 2e-3);
  EXPECT_LT(last_da, 2e-3);
}

TEST(Ellipsoid, AnalyticAreaOfSphereOblateAndProlate) {
  EXPECT_NEAR(make(4, 4, 1, 1).analytic_area(), 4 * pi, 1e-12);
  // Prolate and oblate spheroids against a fine facet sum.
  for (auto [a, c] : {std::pair{1.4, 2.25}, std::pair{2.0, 0.5}}) {
    const Ellipsoid e = make(400, 800, a, c);
    EXPECT_NEAR(e.area() / e.analytic_area(), 1.0, 1e-4) << a << " " << c;
  }
}

TEST(Ellipsoid, ChordsThroughTheCentre) {
  const Ellipsoid e = make(8, 16);
  const Vec3 o = e.shape().centre;
  // Poles are vertices; rings 4 is the equator, and segment 0 lies on the x axis.
  EXPECT_NEAR(e.chord(o, {0, 0, 1}), 2 * 2.25, 1e-12);
  EXPECT_NEAR(e.chord(o, {1, 0, 0}), 2 * 1.4, 1e-12);
  EXPECT_NEAR(e.exit_distance(o, {0, 0, -1}), 2.25, 1e-12);
  EXPECT_NEAR(e.chord(o + Vec3{5, 0, 0}, {1, 0, 0}), 2.8, 1e-12);  // from outside, the whole line
  EXPECT_EQ(e.chord(o + Vec3{5, 0, 0}, {0, 0, 1}), 0.0);          // a line that misses
}

TEST(Ellipsoid, ChordsConvergeToTheSmoothEllipsoid) {
  const Ellipsoid e = make(128, 256);
  const Vec3 o = e.shape().centre;
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const double th = std::acos(2 * rng.uniform() - 1), ph = 2 * pi * rng.uniform();
    const Vec3 d = direction_from_angles(th, ph);
    const Vec3 p = o + Vec3{0.5 * (rng.uniform() - 0.5), 0.5 * (rng.uniform() - 0.5), rng.uniform() - 0.5};
    // The smooth chord: solve |S^-1 (p + t d - o)| = 1, S = diag(a, a, c).
    const Vec3 q{(p.x - o.x) / 1.4, (p.y - o.y) / 1.4, (p.z - o.z) / 2.25};
    const Vec3 v{d.x / 1.4, d.y / 1.4, d.z / 2.25};
    const double A = dot(v, v), B = 2 * dot(q, v), C = dot(q, q) - 1;
    const double exact = std::sqrt(B * B - 4 * A * C) / A;
    EXPECT_NEAR(e.chord(p, d), exact, 2e-3 * exact + 1e-4);
    // From a point inside, the exit distances both ways add up to the chord.
    EXPECT_NEAR(e.exit_distance(p, d) + e.exit_distance(p, -d), e.chord(p, d), 1e-9);
    EXPECT_TRUE(e.contains(p));
  }
}

TEST(Ellipsoid, RefusesBadShapes) {
  EXPECT_THROW(make(8, 16, -1.4, 2.25), InputError);
  EXPECT_THROW(make(8, 16, 1.4, 0), InputError);
  EXPECT_THROW(make(1, 16), InputError);
  EXPECT_THROW(make(8, 2), InputError);
}
