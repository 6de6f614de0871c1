#include "kernel/exact_point.h"

#include "kernel/check.h"
#include "kernel/kernel.h"
#include "kernel/predicates.h"

namespace hexgap {

struct ExactPoint::Impl {
  cgal::Epeck::Point_3 p;
};

ExactPoint ExactPoint::barycentric(const Vec3 p[3], const double w[3]) {
  using FT = cgal::Epeck::FT;
  FT x(0), y(0), z(0);
  for (int i = 0; i < 3; ++i) {
    HEXGAP_CHECK(is_finite(p[i]) && std::isfinite(w[i]));
    x += FT(w[i]) * FT(p[i].x);
    y += FT(w[i]) * FT(p[i].y);
    z += FT(w[i]) * FT(p[i].z);
  }
  ExactPoint out;
  out.impl_ = std::make_shared<const Impl>(Impl{cgal::Epeck::Point_3(x, y, z)});
  return out;
}

bool exact_distance_at_most(const ExactPoint& x, Vec3 a, Vec3 b, Vec3 c, double eps) {
  using K = cgal::Epeck;
  HEXGAP_CHECK(x.valid() && std::isfinite(eps) && eps >= 0);
  const K::FT e2 = K::FT(eps) * K::FT(eps);
  const K::Point_3 A = cgal::to_exact(a), B = cgal::to_exact(b), C = cgal::to_exact(c);
  const auto cmp = K().compare_squared_distance_3_object();
  if (!collinear3d(a, b, c)) return cmp(x.impl().p, K::Triangle_3(A, B, C), e2) != CGAL::LARGER;
  for (const auto& s : {K::Segment_3(A, B), K::Segment_3(B, C), K::Segment_3(C, A)})
    if ((s.is_degenerate() ? cmp(x.impl().p, s.source(), e2) : cmp(x.impl().p, s, e2)) != CGAL::LARGER) return true;
  return false;
}

bool exact_points_within(const ExactPoint& x, const ExactPoint& y, double eps) {
  using K = cgal::Epeck;
  HEXGAP_CHECK(x.valid() && y.valid() && std::isfinite(eps) && eps >= 0);
  return CGAL::compare_squared_distance(x.impl().p, y.impl().p, K::FT(eps) * K::FT(eps)) != CGAL::LARGER;
}

}  // namespace hexgap
