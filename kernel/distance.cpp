#include "kernel/distance.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/squared_distance_3.h>

#include <cmath>

#include "kernel/check.h"
#include "kernel/kernel.h"
#include "kernel/predicates.h"

namespace hexgap {

double square_rounded_down(double x) {
  double sq = x * x;
  // fma gives the exact residual x*x - sq; when sq rounded up, step down once.
  if (std::fma(x, x, -sq) < 0) sq = std::nextafter(sq, 0.0);
  return sq;
}

bool points_within(Vec3 p, Vec3 q, double eps) {
  HEXGAP_CHECK(is_finite(p) && is_finite(q) && std::isfinite(eps) && eps >= 0);
  const double bound = square_rounded_down(eps);
  {
    CGAL::Interval_nt<false>::Protector protect;
    using I = CGAL::Interval_nt<false>;
    I dx = I(p.x) - I(q.x), dy = I(p.y) - I(q.y), dz = I(p.z) - I(q.z);
    I d2 = dx * dx + dy * dy + dz * dz;
    if (d2.sup() <= bound) return true;
    if (d2.inf() > bound) return false;
  }
  note_filter_failure(FilterSite::PointsWithin);
  CGAL::Gmpq dx = CGAL::Gmpq(p.x) - CGAL::Gmpq(q.x), dy = CGAL::Gmpq(p.y) - CGAL::Gmpq(q.y), dz = CGAL::Gmpq(p.z) - CGAL::Gmpq(q.z);
  return dx * dx + dy * dy + dz * dz <= CGAL::Gmpq(bound);
}

bool distance_at_most(Vec3 p, Vec3 a, Vec3 b, Vec3 c, double eps) {
  HEXGAP_CHECK(is_finite(p) && is_finite(a) && is_finite(b) && is_finite(c) && std::isfinite(eps) && eps >= 0);
  const double bound = square_rounded_down(eps);
  using K = cgal::Epick;
  const auto compare = K().compare_squared_distance_3_object();  // filtered: exact
  const K::Point_3 P = cgal::to_cgal(p), A = cgal::to_cgal(a), B = cgal::to_cgal(b), C = cgal::to_cgal(c);
  if (!collinear3d(a, b, c)) return compare(P, K::Triangle_3(A, B, C), bound) != CGAL::LARGER;
  // Degenerate: the union of its three edges (segments; a point is a zero-length segment).
  for (const auto& s : {K::Segment_3(A, B), K::Segment_3(B, C), K::Segment_3(C, A)}) {
    if (s.is_degenerate()) {
      if (compare(P, s.source(), bound) != CGAL::LARGER) return true;
    } else if (compare(P, s, bound) != CGAL::LARGER) {
      return true;
    }
  }
  return false;
}

}  // namespace hexgap
