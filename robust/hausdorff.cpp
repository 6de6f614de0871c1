#include "robust/hausdorff.h"

#include <CGAL/box_intersection_d.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "kernel/check.h"
#include "kernel/distance.h"

namespace hexgap {
namespace {

struct Tri {
  Vec3 p[3];
  Index facet;
};

// Triangles of both diagonals of every quad (a triangle once).
std::vector<Tri> all_triangles(const PolySurface& s) {
  std::vector<Tri> out;
  for (Index f = 0; f < static_cast<Index>(s.facets.size()); ++f) {
    const Facet& F = s.facets[f];
    auto P = [&](int k) { return s.points[F.v[k]]; };
    if (F.size() == 3) {
      out.push_back({{P(0), P(1), P(2)}, f});
    } else {
      out.push_back({{P(0), P(1), P(2)}, f});
      out.push_back({{P(0), P(2), P(3)}, f});
      out.push_back({{P(1), P(2), P(3)}, f});
      out.push_back({{P(1), P(3), P(0)}, f});
    }
  }
  return out;
}

using BoxD = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

BoxD box_of(const Tri& t, double grow) {
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c) {
    lo[c] = std::min({t.p[0][c], t.p[1][c], t.p[2][c]});
    hi[c] = std::max({t.p[0][c], t.p[1][c], t.p[2][c]});
    if (grow > 0) {  // conservative: round outwards
      lo[c] = std::nextafter(lo[c] - grow, -HUGE_VAL);
      hi[c] = std::nextafter(hi[c] + grow, HUGE_VAL);
    }
  }
  return BoxD(lo, hi, 0);
}

double max_abs(const Tri& t) {
  double m = 0;
  for (const Vec3& p : t.p) m = std::max({m, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  return m;
}

double diameter_upper(const Vec3 p[3]) {
  double d = 0;
  for (int i = 0; i < 3; ++i) d = std::max(d, norm(p[i] - p[(i + 1) % 3]));
  return d * (1 + 1e-12);  // floating construction; the margin covers its rounding
}

struct Certifier {
  const std::vector<Tri>& to;
  const std::vector<BoxD>& to_boxes;
  double eps;
  int max_depth;
  std::atomic<std::size_t>& tests;
  mutable std::size_t local_tests = 0;
  ~Certifier() { tests.fetch_add(local_tests, std::memory_order_relaxed); }

  // Certified: a corner of t within e is enough (cheap); else the full test.
  bool within(const Vec3& p, const Tri& t, double e) const {
    if (e < 0) return false;
    for (const Vec3& w : t.p)
      if (points_within(p, w, e)) return true;
    ++local_tests;
    return distance_at_most(p, t.p[0], t.p[1], t.p[2], e);
  }

  // Corners c (constructed within delta of the exact child) are all within eps - delta of one candidate.
  bool covered(const Vec3 c[3], const std::size_t* cand, std::size_t n, double delta) const {
    const double e = eps - delta;
    if (e < 0) return false;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t j = cand[k];
      if (within(c[0], to[j], e) && within(c[1], to[j], e) && within(c[2], to[j], e)) return true;
    }
    return false;
  }

  bool point_close(const Vec3& p, const std::size_t* cand, std::size_t n, double e) const {
    if (e < 0) return false;
    for (std::size_t k = 0; k < n; ++k)
      if (within(p, to[cand[k]], e)) return true;
    return false;
  }

  // Child in barycentric coordinates (exact dyadics) of the parent triangle.
  // `cand` (n entries) may be reordered.
  bool certify(const Tri& parent, const double bary[3][3], int depth, std::size_t* cand, std::size_t n, double delta) const {
    Vec3 c[3];
    for (int i = 0; i < 3; ++i)
      c[i] = parent.p[0] + bary[i][1] * (parent.p[1] - parent.p[0]) + bary[i][2] * (parent.p[2] - parent.p[0]);
    if (depth == 0) {
      for (int i = 0; i < 3; ++i) c[i] = parent.p[i];  // exact input corners
    }
    const double d = depth == 0 ? 0.0 : delta;
    // Keep the candidates whose box is within eps of this child's box (a
    // conservative filter: dropping one can only make a proof fail), and try
    // the one nearest to the child first (a floating heuristic: order only).
    std::vector<std::size_t> filtered;
    std::size_t* near = cand;  // at depth 0, already filtered by the grown boxes
    std::size_t nn = n;
    if (depth > 0) {
      filtered.reserve(n);
      double lo[3], hi[3];
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min({c[0][k], c[1][k], c[2][k]}) - eps;
        hi[k] = std::max({c[0][k], c[1][k], c[2][k]}) + eps;
      }
      for (std::size_t q = 0; q < n; ++q) {
        const BoxD& b = to_boxes[cand[q]];
        bool overlap = true;
        for (int k = 0; k < 3; ++k) overlap = overlap && b.min_coord(k) <= hi[k] && lo[k] <= b.max_coord(k);
        if (overlap) filtered.push_back(cand[q]);
      }
      near = filtered.data();
      nn = filtered.size();
    }
    if (nn == 0) return false;
    const Vec3 g = (1.0 / 3.0) * (c[0] + c[1] + c[2]);
    auto key = [&](std::size_t j) {
      Vec3 h = (1.0 / 3.0) * (to[j].p[0] + to[j].p[1] + to[j].p[2]);
      return dot(g - h, g - h);
    };
    std::size_t best = 0;
    double best_key = key(near[0]);
    for (std::size_t k = 1; k < nn; ++k) {
      double kk = key(near[k]);
      if (kk < best_key) {
        best_key = kk;
        best = k;
      }
    }
    std::swap(near[0], near[best]);
    if (covered(c, near, nn, d)) return true;
    // Every exact child point is within diam_exact <= diam + 2 delta of the exact
    // corner, itself within delta of the constructed c[0].
    const double diam = diameter_upper(c);
    if (diam + 3 * d <= eps && point_close(c[0], near, nn, eps - diam - 3 * d)) return true;
    if (depth >= max_depth) return false;
    double m[3][3];
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) m[i][k] = 0.5 * (bary[i][k] + bary[(i + 1) % 3][k]);  // midpoints of edges i,i+1
    const double children[4][3][3] = {
        {{bary[0][0], bary[0][1], bary[0][2]}, {m[0][0], m[0][1], m[0][2]}, {m[2][0], m[2][1], m[2][2]}},
        {{m[0][0], m[0][1], m[0][2]}, {bary[1][0], bary[1][1], bary[1][2]}, {m[1][0], m[1][1], m[1][2]}},
        {{m[2][0], m[2][1], m[2][2]}, {m[1][0], m[1][1], m[1][2]}, {bary[2][0], bary[2][1], bary[2][2]}},
        {{m[0][0], m[0][1], m[0][2]}, {m[1][0], m[1][1], m[1][2]}, {m[2][0], m[2][1], m[2][2]}}};
    for (const auto& child : children)
      if (!certify(parent, child, depth + 1, near, nn, delta)) return false;
    return true;
  }
};

}  // namespace

OneSidedResult facets_not_within(const PolySurface& from, const PolySurface& to, double eps,
                                 const HausdorffOptions& options) {
  HEXGAP_CHECK(std::isfinite(eps) && eps >= 0);
  const std::vector<Tri> a = all_triangles(from), b = all_triangles(to);
  // Candidates: triangles of `to` whose box meets the box of a triangle of `from` grown by eps.
  std::vector<BoxD> ba, bb;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ba.push_back(box_of(a[i], eps));
    ba.back() = BoxD(ba.back().bbox(), i);
  }
  for (std::size_t j = 0; j < b.size(); ++j) bb.push_back(BoxD(box_of(b[j], 0).bbox(), j));
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::vector<BoxD> bb_sorted = bb;  // box_intersection_d reorders its input; bb stays indexed by j
  CGAL::box_intersection_d(ba.begin(), ba.end(), bb_sorted.begin(), bb_sorted.end(),
                           [&](const BoxD& x, const BoxD& y) { pairs.emplace_back(x.info(), y.info()); });
  // Candidates of triangle i: cand[offset[i] .. offset[i+1]) (counting sort by i).
  std::vector<std::size_t> offset(a.size() + 1, 0), cand(pairs.size());
  for (const auto& pr : pairs) ++offset[pr.first + 1];
  for (std::size_t i = 0; i < a.size(); ++i) offset[i + 1] += offset[i];
  {
    std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
    for (const auto& pr : pairs) cand[fill[pr.first]++] = pr.second;
  }
  pairs = {};
  std::atomic<std::size_t> tests{0};
  std::vector<char> ok(a.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, a.size(), 64), [&](const tbb::blocked_range<std::size_t>& r) {
    Certifier cert{b, bb, eps, options.max_depth, tests};
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      // Rounding of a constructed point p0 + s (p1-p0) + t (p2-p0) with dyadic s, t:
      // a few ulps of the largest magnitude involved, per coordinate.
      const double delta = 16.0 * std::ldexp(max_abs(a[i]), -52) * std::sqrt(3.0);
      const double whole[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      ok[i] = cert.certify(a[i], whole, 0, cand.data() + offset[i], offset[i + 1] - offset[i], delta);
    }
  });
  OneSidedResult out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (ok[i]) continue;
    out.far_facets.push_back(a[i].facet);
    // A corner (an exact input point) farther than eps from every candidate is
    // farther than eps from all of `to`: the candidates hold every triangle
    // whose box comes within eps of this triangle's box.
    for (int k = 0; k < 3 && !out.violation_proven; ++k) {
      bool near_any = false;
      for (std::size_t q = offset[i]; q < offset[i + 1] && !near_any; ++q) {
        const std::size_t j = cand[q];
        near_any = distance_at_most(a[i].p[k], b[j].p[0], b[j].p[1], b[j].p[2], eps);
      }
      if (!near_any) {
        out.violation_proven = true;
        out.violation_point = a[i].p[k];
      }
    }
  }
  std::sort(out.far_facets.begin(), out.far_facets.end());
  out.far_facets.erase(std::unique(out.far_facets.begin(), out.far_facets.end()), out.far_facets.end());
  out.tests = tests.load();
  return out;
}

HausdorffCertificate certify_hausdorff(const PolySurface& a, const PolySurface& b, double eps, const HausdorffOptions& options) {
  HausdorffCertificate c;
  c.eps = eps;
  OneSidedResult ab = facets_not_within(a, b, eps, options), ba = facets_not_within(b, a, eps, options);
  c.far_facets_a = std::move(ab.far_facets);
  c.far_facets_b = std::move(ba.far_facets);
  c.tests = ab.tests + ba.tests;
  c.certified = c.far_facets_a.empty() && c.far_facets_b.empty();
  c.violation_proven = ab.violation_proven || ba.violation_proven;
  c.violation_point = ab.violation_proven ? ab.violation_point : ba.violation_point;
  return c;
}

}  // namespace hexgap
