#pragma once
// Small fixed-size vector math and orthonormal frames.
// Frame of the scene (docs/physics.md): right-handed, x east, y north, z up, metres.

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace sylva {

template <typename T>
struct Vec3T {
  T x{0}, y{0}, z{0};

  constexpr Vec3T() = default;
  constexpr Vec3T(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
  template <typename U>
  constexpr explicit Vec3T(const Vec3T<U>& o) : x(T(o.x)), y(T(o.y)), z(T(o.z)) {}

  constexpr T operator[](std::size_t i) const { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr T& operator[](std::size_t i) { return i == 0 ? x : (i == 1 ? y : z); }

  constexpr Vec3T operator-() const { return {-x, -y, -z}; }
  constexpr Vec3T& operator+=(const Vec3T& o) { x += o.x; y += o.y; z += o.z; return *this; }
  constexpr Vec3T& operator-=(const Vec3T& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  constexpr Vec3T& operator*=(T s) { x *= s; y *= s; z *= s; return *this; }
  constexpr Vec3T& operator/=(T s) { x /= s; y /= s; z /= s; return *this; }
  friend constexpr Vec3T operator+(Vec3T a, const Vec3T& b) { return a += b; }
  friend constexpr Vec3T operator-(Vec3T a, const Vec3T& b) { return a -= b; }
  friend constexpr Vec3T operator*(Vec3T a, T s) { return a *= s; }
  friend constexpr Vec3T operator*(T s, Vec3T a) { return a *= s; }
  friend constexpr Vec3T operator/(Vec3T a, T s) { return a /= s; }
  friend constexpr bool operator==(const Vec3T& a, const Vec3T& b) = default;
};

using Vec3 = Vec3T<double>;
using Vec3f = Vec3T<float>;

template <typename T> constexpr T dot(const Vec3T<T>& a, const Vec3T<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename T> constexpr Vec3T<T> cross(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <typename T> inline T length(const Vec3T<T>& a) { return std::sqrt(dot(a, a)); }
template <typename T> constexpr T length_squared(const Vec3T<T>& a) { return dot(a, a); }
template <typename T> inline Vec3T<T> normalize(const Vec3T<T>& a) { return a / length(a); }
template <typename T> constexpr Vec3T<T> min(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
template <typename T> constexpr Vec3T<T> max(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
// x rounded to single precision. The empty asm keeps the float materialised: GCC 12.2's SLP vectoriser
// at -O2/-O3 drops paired double->float->double round trips as if they were no-ops.
inline double round_to_float(double x) {
  float f = static_cast<float>(x);
#if defined(__GNUC__)
  asm("" : "+x"(f));
#endif
  return f;
}
// v with each coordinate rounded to single precision (what float storage keeps).
inline Vec3 round_to_float(const Vec3& v) { return {round_to_float(v.x), round_to_float(v.y), round_to_float(v.z)}; }

template <typename T> inline bool is_finite(const Vec3T<T>& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// An orthonormal right-handed frame (s, t, n) with s x t = n.
struct Frame {
  Vec3 s{1, 0, 0}, t{0, 1, 0}, n{0, 0, 1};

  // A frame whose n is the given unit vector; s and t are continuous in n except at n.z = -1/0
  // (Duff et al. 2017, "Building an orthonormal basis, revisited", JCGT 6(1)).
  static Frame from_normal(const Vec3& n) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double b = n.x * n.y * a;
    Frame f;
    f.s = {1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
    f.t = {b, sign + n.y * n.y * a, -n.y};
    f.n = n;
    return f;
  }
  Vec3 to_local(const Vec3& v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
  Vec3 to_world(const Vec3& v) const { return s * v.x + t * v.y + n * v.z; }
};

// A 3x3 matrix, row-major; used for rotations.
struct Mat3 {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 operator*(const Vec3& v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  // Rotation by `angle` radians about the unit `axis` (right-hand rule; Rodrigues' formula).
  static Mat3 rotation(const Vec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
    const double x = axis.x, y = axis.y, z = axis.z;
    Mat3 r;
    r.m[0][0] = t * x * x + c;     r.m[0][1] = t * x * y - s * z; r.m[0][2] = t * x * z + s * y;
    r.m[1][0] = t * x * y + s * z; r.m[1][1] = t * y * y + c;     r.m[1][2] = t * y * z - s * x;
    r.m[2][0] = t * x * z - s * y; r.m[2][1] = t * y * z + s * x; r.m[2][2] = t * z * z + c;
    return r;
  }
  // The smallest rotation taking unit vector a onto unit vector b.
  static Mat3 rotation_between(const Vec3& a, const Vec3& b) {
    const Vec3 axis = cross(a, b);
    const double s = length(axis), c = dot(a, b);
    if (s < 1e-12) {
      if (c > 0) return Mat3{};
      // Opposite: half a turn about any axis perpendicular to a.
      return rotation(Frame::from_normal(a).s, 3.14159265358979323846);
    }
    return rotation(axis / s, std::atan2(s, c));
  }
};

}  // namespace sylva
