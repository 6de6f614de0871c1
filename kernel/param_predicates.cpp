#include "kernel/param_predicates.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>

#include "kernel/check.h"
#include "kernel/predicates.h"

namespace hexgap {
namespace {

template <class NT>
NT det_diff(const Vec3& u0, const Vec3& u1, const Vec3& v0, const Vec3& v1, const Vec3& w0, const Vec3& w1) {
  NT ux = NT(u1.x) - NT(u0.x), uy = NT(u1.y) - NT(u0.y), uz = NT(u1.z) - NT(u0.z);
  NT vx = NT(v1.x) - NT(v0.x), vy = NT(v1.y) - NT(v0.y), vz = NT(v1.z) - NT(v0.z);
  NT wx = NT(w1.x) - NT(w0.x), wy = NT(w1.y) - NT(w0.y), wz = NT(w1.z) - NT(w0.z);
  return ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
}

// Signs of orient3d for p against each face of t, made relative to t's own
// orientation (so "positive" always means "on the inner side").
bool inside(Vec3 p, const ParamTet& t, bool strict) {
  Sign s = orient3d(t[0], t[1], t[2], t[3]);
  if (s == Sign::Zero) return false;
  const int want = static_cast<int>(s);
  const Sign faces[4] = {orient3d(p, t[1], t[2], t[3]), orient3d(t[0], p, t[2], t[3]), orient3d(t[0], t[1], p, t[3]),
                         orient3d(t[0], t[1], t[2], p)};
  for (Sign f : faces) {
    int v = static_cast<int>(f) * want;
    if (strict ? v <= 0 : v < 0) return false;
  }
  return true;
}

// True when the plane through `o` spanned by directions d1, d2 (given as
// point differences) weakly separates a and b: all of a on one side (<= 0) and
// all of b on the other (>= 0), or the reverse. Degenerate planes never separate.
bool separates(Vec3 o, Vec3 d1a, Vec3 d1b, Vec3 d2a, Vec3 d2b, const ParamTet& a, const ParamTet& b) {
  int sa[4], sb[4];
  bool any_nonzero = false;
  for (int k = 0; k < 4; ++k) {
    sa[k] = static_cast<int>(sign_det3_of_differences(d1a, d1b, d2a, d2b, o, a[k]));
    sb[k] = static_cast<int>(sign_det3_of_differences(d1a, d1b, d2a, d2b, o, b[k]));
    any_nonzero = any_nonzero || sa[k] != 0 || sb[k] != 0;
  }
  if (!any_nonzero) return false;  // degenerate plane (parallel edges) or everything on it
  bool a_le = true, a_ge = true, b_le = true, b_ge = true;
  for (int k = 0; k < 4; ++k) {
    a_le = a_le && sa[k] <= 0;
    a_ge = a_ge && sa[k] >= 0;
    b_le = b_le && sb[k] <= 0;
    b_ge = b_ge && sb[k] >= 0;
  }
  // A separating plane must leave each tet's interior strictly on one side:
  // a non-flat tet has at least one vertex off the plane, which holds here.
  return (a_le && b_ge) || (a_ge && b_le);
}

const int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
const int kFaces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

}  // namespace

Sign sign_det3_of_differences(Vec3 u0, Vec3 u1, Vec3 v0, Vec3 v1, Vec3 w0, Vec3 w1) {
  for (const Vec3& q : {u0, u1, v0, v1, w0, w1}) HEXGAP_CHECK(is_finite(q));
  {
    CGAL::Interval_nt<false>::Protector protect;
    CGAL::Interval_nt<false> d = det_diff<CGAL::Interval_nt<false>>(u0, u1, v0, v1, w0, w1);
    if (d.inf() > 0) return Sign::Positive;
    if (d.sup() < 0) return Sign::Negative;
  }
  note_filter_failure(FilterSite::Det3);
  int s = CGAL::sign(det_diff<CGAL::Gmpq>(u0, u1, v0, v1, w0, w1));
  return s > 0 ? Sign::Positive : (s < 0 ? Sign::Negative : Sign::Zero);
}

bool point_in_tet_strict(Vec3 p, const ParamTet& t) { return inside(p, t, true); }
bool point_in_tet_closed(Vec3 p, const ParamTet& t) { return inside(p, t, false); }

bool tets_overlap(const ParamTet& a, const ParamTet& b) {
  if (orient3d(a[0], a[1], a[2], a[3]) == Sign::Zero || orient3d(b[0], b[1], b[2], b[3]) == Sign::Zero) return false;
  // Face planes of a and b: spanned by two edges of the face, through its first vertex.
  for (const ParamTet* t : {&a, &b})
    for (const auto& f : kFaces) {
      const ParamTet& T = *t;
      if (separates(T[f[0]], T[f[0]], T[f[1]], T[f[0]], T[f[2]], a, b)) return false;
    }
  // Planes through an edge of a parallel to an edge of b.
  for (const auto& ea : kEdges)
    for (const auto& eb : kEdges)
      if (separates(a[ea[0]], a[ea[0]], a[ea[1]], b[eb[0]], b[eb[1]], a, b)) return false;
  return true;
}

}  // namespace hexgap
