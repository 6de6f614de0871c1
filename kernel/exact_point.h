// Exact points (rational coordinates) for certificates that subdivide a
// triangle: a dyadic barycentric combination of double corners is not a
// double, so its distance is decided on the exact point itself (CGAL Epeck).
// The representation is opaque: only kernel/ sees CGAL's kernels.
#pragma once
#include <memory>

#include "kernel/vec3.h"

namespace hexgap {

class ExactPoint {
 public:
  ExactPoint() = default;
  // w0 p0 + w1 p1 + w2 p2, computed exactly (weights: finite doubles).
  static ExactPoint barycentric(const Vec3 p[3], const double w[3]);
  bool valid() const { return impl_ != nullptr; }
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

// Exact: the distance from x to the closed triangle (a,b,c) is <= eps.
bool exact_distance_at_most(const ExactPoint& x, Vec3 a, Vec3 b, Vec3 c, double eps);
// Exact: |x - y| <= eps.
bool exact_points_within(const ExactPoint& x, const ExactPoint& y, double eps);

}  // namespace hexgap
