#include "kernel/exact_volume.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>

#include "kernel/check.h"
#include "kernel/predicates.h"

namespace hexgap {

namespace {
template <class NT>
NT det3(const NT& ax, const NT& ay, const NT& az, const NT& bx, const NT& by, const NT& bz, const NT& cx, const NT& cy,
        const NT& cz) {
  return ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
}

template <class NT>
NT volume_sum(const std::vector<Vec3>& p, const std::vector<std::array<Index, 3>>& tris) {
  NT sum(0);
  for (const auto& t : tris) {
    const Vec3 &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    sum += det3<NT>(NT(a.x), NT(a.y), NT(a.z), NT(b.x), NT(b.y), NT(b.z), NT(c.x), NT(c.y), NT(c.z));
  }
  return sum;
}
}  // namespace

Sign enclosed_volume_sign(const std::vector<Vec3>& points, const std::vector<std::array<Index, 3>>& triangles) {
  for (const Vec3& q : points) HEXGAP_CHECK(is_finite(q));
  {
    CGAL::Interval_nt<false>::Protector protect;
    CGAL::Interval_nt<false> s = volume_sum<CGAL::Interval_nt<false>>(points, triangles);
    if (s.inf() > 0) return Sign::Positive;
    if (s.sup() < 0) return Sign::Negative;
  }
  note_filter_failure(FilterSite::VolumeSign);
  CGAL::Gmpq s = volume_sum<CGAL::Gmpq>(points, triangles);
  int sg = CGAL::sign(s);
  return sg > 0 ? Sign::Positive : (sg < 0 ? Sign::Negative : Sign::Zero);
}

double enclosed_volume(const std::vector<Vec3>& points, const std::vector<std::array<Index, 3>>& triangles) {
  // Centre on the first point to limit cancellation; the value is reported only.
  if (triangles.empty()) return 0.0;
  Vec3 o = points[triangles[0][0]];
  double sum = 0;
  for (const auto& t : triangles) {
    Vec3 a = points[t[0]] - o, b = points[t[1]] - o, c = points[t[2]] - o;
    sum += dot(a, cross(b, c));
  }
  return sum / 6.0;
}

double tet_volume(Vec3 a, Vec3 b, Vec3 c, Vec3 d) { return dot(b - a, cross(c - a, d - a)) / 6.0; }

}  // namespace hexgap
