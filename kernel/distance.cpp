#include "kernel/distance.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <array>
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
  CGAL::Gmpq dx = CGAL::Gmpq(p.x) - CGAL::Gmpq(q.x), dy = CGAL::Gmpq(p.y) - CGAL::Gmpq(q.y),
             dz = CGAL::Gmpq(p.z) - CGAL::Gmpq(q.z);
  return dx * dx + dy * dy + dz * dz <= CGAL::Gmpq(bound);
}

std::array<double, 2> nearest_weights(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {0, 0};
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {d1 - d3 != 0 ? d1 / (d1 - d3) : 0, 0};
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {0, d2 - d6 != 0 ? d2 / (d2 - d6) : 0};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) + (d5 - d6) != 0 ? (d4 - d3) / ((d4 - d3) + (d5 - d6)) : 0;
    return {1 - w, w};
  }
  const double sum = va + vb + vc;
  if (!(sum != 0)) return {0, 0};
  return {vb / sum, vc / sum};
}

double point_triangle_distance(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const auto [v, w] = nearest_weights(p, a, b, c);
  return norm(p - (a + v * (b - a) + w * (c - a)));
}

namespace {

// True when some point of the closed triangle is proven within sqrt(bound)
// of p: the weights' point, a + v (b - a) + w (c - a) with v, w >= 0 and
// v + w <= 1 (checked in interval arithmetic), is enclosed by intervals and
// so is its squared distance to p. Never true by a rounding accident; false
// says nothing (the exact comparison decides).
bool surely_within(Vec3 p, Vec3 a, Vec3 b, Vec3 c, double bound) {
  auto [v, w] = nearest_weights(p, a, b, c);
  if (!(v >= 0) || !(w >= 0) || !std::isfinite(v) || !std::isfinite(w)) return false;
  CGAL::Interval_nt<false>::Protector protect;
  using I = CGAL::Interval_nt<false>;
  if (!((I(v) + I(w)).sup() <= 1)) {
    // Rounded weights just past the edge b-c: pull w back inside.
    w = std::nextafter(1 - v, 0.0);
    if (!(w >= 0) || !((I(v) + I(w)).sup() <= 1)) return false;
  }
  I d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const I x = I(a[k]) + I(v) * (I(b[k]) - I(a[k])) + I(w) * (I(c[k]) - I(a[k]));
    const I d = I(p[k]) - x;
    d2 += d * d;
  }
  return d2.sup() <= bound;
}

// True when every point of the closed triangle is proven farther than
// sqrt(bound) from p: p is that far from the triangle's bounding box, or
// from its plane (intervals, no division). False says nothing.
bool surely_beyond(Vec3 p, Vec3 a, Vec3 b, Vec3 c, double bound) {
  CGAL::Interval_nt<false>::Protector protect;
  using I = CGAL::Interval_nt<false>;
  I box2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min({a[k], b[k], c[k]}), hi = std::max({a[k], b[k], c[k]});
    if (p[k] < lo)
      box2 += CGAL::square(I(lo) - I(p[k]));
    else if (p[k] > hi)
      box2 += CGAL::square(I(p[k]) - I(hi));
  }
  if (box2.inf() > bound) return true;
  const I abx = I(b.x) - I(a.x), aby = I(b.y) - I(a.y), abz = I(b.z) - I(a.z);
  const I acx = I(c.x) - I(a.x), acy = I(c.y) - I(a.y), acz = I(c.z) - I(a.z);
  const I nx = aby * acz - abz * acy, ny = abz * acx - abx * acz, nz = abx * acy - aby * acx;
  const I h = nx * (I(p.x) - I(a.x)) + ny * (I(p.y) - I(a.y)) + nz * (I(p.z) - I(a.z));
  const I n2 = nx * nx + ny * ny + nz * nz;
  return (CGAL::square(h) - I(bound) * n2).inf() > 0;
}

}  // namespace

bool distance_at_most(Vec3 p, Vec3 a, Vec3 b, Vec3 c, double eps) {
  HEXGAP_CHECK(is_finite(p) && is_finite(a) && is_finite(b) && is_finite(c) && std::isfinite(eps) && eps >= 0);
  const double bound = square_rounded_down(eps);
  // A certified shortcut for the common "well within" case (points on or
  // next to the triangle, where CGAL's own filter often falls back to
  // rationals); every other answer is CGAL's exact one.
  if (surely_within(p, a, b, c, bound)) return true;
  if (surely_beyond(p, a, b, c, bound)) return false;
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
