// Plain 3D points and vectors in double precision. Arithmetic here is a
// floating-point *construction*; no comparison of these values may decide
// topology: ask kernel/predicates.h instead.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>

namespace hexgap {

using Index = std::int32_t;  // vertex / element index; -1 means "none"
constexpr Index kNone = -1;

struct Vec3 {
  double x = 0, y = 0, z = 0;
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
// a / |a|, or zero for a zero vector (floating point, a construction).
inline Vec3 unit(Vec3 a) {
  const double n = norm(a);
  return n > 0 ? (1 / n) * a : Vec3{0, 0, 0};
}
inline bool is_finite(Vec3 a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }
// Bitwise-exact equality of coordinates (used to merge STL vertices); not a tolerance.
inline bool same_coordinates(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

struct BoundingBox {
  Vec3 min{HUGE_VAL, HUGE_VAL, HUGE_VAL};
  Vec3 max{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  void add(Vec3 p) {
    for (int i = 0; i < 3; ++i) {
      min[i] = std::fmin(min[i], p[i]);
      max[i] = std::fmax(max[i], p[i]);
    }
  }
  bool empty() const { return !(min.x <= max.x); }
  // hypot: no overflow or underflow for any finite box (units of 1e-300 or 1e300)
  double diagonal() const { return empty() ? 0.0 : std::hypot(max.x - min.x, max.y - min.y, max.z - min.z); }
};

}  // namespace hexgap
