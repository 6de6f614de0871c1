#include "kernel/hex_jacobian.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>

#include "kernel/check.h"
#include "kernel/predicates.h"

namespace hexgap {
namespace {

// Corner of the hex at parameter (a, b, c) in {0,1}^3 (cells.h order).
int corner(int a, int b, int c) { return 4 * c + (b ? (a ? 2 : 3) : (a ? 1 : 0)); }

template <class NT>
struct V3 {
  NT x, y, z;
};

template <class NT>
V3<NT> diff(const Vec3& p, const Vec3& q) {
  return {NT(p.x) - NT(q.x), NT(p.y) - NT(q.y), NT(p.z) - NT(q.z)};
}

template <class NT>
NT det(const V3<NT>& a, const V3<NT>& b, const V3<NT>& c) {
  return a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
}

// 8 x the Bernstein coefficients of det J, index [i][j][k] in {0,1,2}^3.
// Xu = sum du[b][c] B_b(v) B_c(w), Xv = sum dv[a][c] B_a(u) B_c(w),
// Xw = sum dw[a][b] B_a(u) B_b(v); products of degree-1 Bernstein
// polynomials: B_x B_y = (x == y ? 1 : 1/2) B^2_{x+y}.
template <class NT>
std::array<NT, 27> bernstein(const std::array<Vec3, 8>& P) {
  V3<NT> du[2][2], dv[2][2], dw[2][2];
  for (int s = 0; s < 2; ++s)
    for (int t = 0; t < 2; ++t) {
      du[s][t] = diff<NT>(P[corner(1, s, t)], P[corner(0, s, t)]);
      dv[s][t] = diff<NT>(P[corner(s, 1, t)], P[corner(s, 0, t)]);
      dw[s][t] = diff<NT>(P[corner(s, t, 1)], P[corner(s, t, 0)]);
    }
  std::array<NT, 27> out;
  for (auto& x : out) x = NT(0);
  for (int a1 = 0; a1 < 2; ++a1)
    for (int a2 = 0; a2 < 2; ++a2)
      for (int b1 = 0; b1 < 2; ++b1)
        for (int b2 = 0; b2 < 2; ++b2)
          for (int c1 = 0; c1 < 2; ++c1)
            for (int c2 = 0; c2 < 2; ++c2) {
              // weight 8 * (1/2)^(number of unequal pairs)
              int w = (a1 == a2 ? 2 : 1) * (b1 == b2 ? 2 : 1) * (c1 == c2 ? 2 : 1);
              NT term = det(du[b1][c1], dv[a1][c2], dw[a2][b2]);
              out[9 * (a1 + a2) + 3 * (b1 + b2) + (c1 + c2)] += NT(w) * term;
            }
  return out;
}

using Q = CGAL::Gmpq;

// Splits along axis `axis` at 1/2 (de Casteljau); exact.
void split(const std::array<Q, 27>& c, int axis, std::array<Q, 27>& lo, std::array<Q, 27>& hi) {
  const int stride = axis == 0 ? 9 : (axis == 1 ? 3 : 1);
  for (int i = 0; i < 27; ++i) {
    int pos = (i / stride) % 3;
    if (pos != 0) continue;
    const Q &c0 = c[i], &c1 = c[i + stride], &c2 = c[i + 2 * stride];
    Q m01 = (c0 + c1) / 2, m12 = (c1 + c2) / 2, mid = (m01 + m12) / 2;
    lo[i] = c0;
    lo[i + stride] = m01;
    lo[i + 2 * stride] = mid;
    hi[i] = mid;
    hi[i + stride] = m12;
    hi[i + 2 * stride] = c2;
  }
}

const int kCornerIndex[8] = {0, 2, 6, 8, 18, 20, 24, 26};

JacobianVerdict exact_verdict(const std::array<Q, 27>& c, int depth) {
  for (int k : kCornerIndex)
    if (CGAL::sign(c[k]) <= 0) return JacobianVerdict::NotPositive;  // the value at a point of the cell
  bool all_positive = true;
  for (const Q& x : c) all_positive = all_positive && CGAL::sign(x) > 0;
  if (all_positive) return JacobianVerdict::Positive;
  if (depth == 0) return JacobianVerdict::Unknown;
  // Split along all three axes: 8 children.
  std::array<Q, 27> a, b;
  std::array<std::array<Q, 27>, 8> kids;
  split(c, 0, a, b);
  std::array<Q, 27> parts[2] = {a, b};
  int n = 0;
  for (const auto& p : parts) {
    std::array<Q, 27> p0, p1;
    split(p, 1, p0, p1);
    for (const auto& q : {p0, p1}) {
      std::array<Q, 27> q0, q1;
      split(q, 2, q0, q1);
      kids[n++] = q0;
      kids[n++] = q1;
    }
  }
  bool unknown = false;
  for (const auto& k : kids) {
    JacobianVerdict v = exact_verdict(k, depth - 1);
    if (v == JacobianVerdict::NotPositive) return v;
    unknown = unknown || v == JacobianVerdict::Unknown;
  }
  return unknown ? JacobianVerdict::Unknown : JacobianVerdict::Positive;
}

}  // namespace

JacobianVerdict hex_jacobian_verdict(const std::array<Vec3, 8>& corners, int max_depth) {
  for (const Vec3& p : corners) HEXGAP_CHECK(is_finite(p));
  {
    CGAL::Interval_nt<false>::Protector protect;
    auto c = bernstein<CGAL::Interval_nt<false>>(corners);
    bool positive = true;
    for (const auto& x : c) positive = positive && x.inf() > 0;
    if (positive) return JacobianVerdict::Positive;
  }
  note_filter_failure(FilterSite::HexJacobian);
  return exact_verdict(bernstein<Q>(corners), max_depth);
}

}  // namespace hexgap
