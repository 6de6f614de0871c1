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

  bool within(const Vec3& p, const Tri& t, double e) const {
    tests.fetch_add(1, std::memory_order_relaxed);
    return e >= 0 && distance_at_most(p, t.p[0], t.p[1], t.p[2], e);
  }

  // Corners c (constructed within delta of the exact child) are all within eps - delta of one candidate.
  bool covered(const Vec3 c[3], const std::vector<std::size_t>& cand, double delta) const {
    const double e = eps - delta;
    if (e < 0) return false;
    for (std::size_t j : cand)
      if (within(c[0], to[j], e) && within(c[1], to[j], e) && within(c[2], to[j], e)) return true;
    return false;
  }

  bool point_close(const Vec3& p, const std::vector<std::size_t>& cand, double e) const {
    if (e < 0) return false;
    for (std::size_t j : cand)
      if (within(p, to[j], e)) return true;
    return false;
  }

  // Child in barycentric coordinates (exact dyadics) of the parent triangle.
  bool certify(const Tri& parent, const double bary[3][3], int depth, const std::vector<std::size_t>& cand, double delta) const {
    Vec3 c[3];
    for (int i = 0; i < 3; ++i)
      c[i] = parent.p[0] + bary[i][1] * (parent.p[1] - parent.p[0]) + bary[i][2] * (parent.p[2] - parent.p[0]);
    if (depth == 0) {
      for (int i = 0; i < 3; ++i) c[i] = parent.p[i];  // exact input corners
    }
    const double d = depth == 0 ? 0.0 : delta;
    // Keep the candidates whose box is within eps of this child's box (a
    // conservative filter: dropping one can only make a proof fail), nearest first.
    std::vector<std::size_t> near;
    near.reserve(cand.size());
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min({c[0][k], c[1][k], c[2][k]}) - eps;
      hi[k] = std::max({c[0][k], c[1][k], c[2][k]}) + eps;
    }
    for (std::size_t j : cand) {
      const BoxD& b = to_boxes[j];
      bool overlap = true;
      for (int k = 0; k < 3; ++k) overlap = overlap && b.min_coord(k) <= hi[k] && lo[k] <= b.max_coord(k);
      if (overlap) near.push_back(j);
    }
    if (near.empty()) return false;
    const Vec3 g = (1.0 / 3.0) * (c[0] + c[1] + c[2]);
    auto key = [&](std::size_t j) {
      Vec3 h = (1.0 / 3.0) * (to[j].p[0] + to[j].p[1] + to[j].p[2]);
      return dot(g - h, g - h);
    };
    std::sort(near.begin(), near.end(), [&](std::size_t x, std::size_t y) { return key(x) < key(y); });
    if (covered(c, near, d)) return true;
    // Every exact child point is within diam_exact <= diam + 2 delta of the exact
    // corner, itself within delta of the constructed c[0].
    const double diam = diameter_upper(c);
    if (diam + 3 * d <= eps && point_close(c[0], near, eps - diam - 3 * d)) return true;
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
      if (!certify(parent, child, depth + 1, near, delta)) return false;
    return true;
  }
};

}  // namespace

std::vector<Index> facets_not_within(const PolySurface& from, const PolySurface& to, double eps,
                                     const HausdorffOptions& options, std::size_t* tests_out) {
  HEXGAP_CHECK(std::isfinite(eps) && eps >= 0);
  const std::vector<Tri> a = all_triangles(from), b = all_triangles(to);
  // Candidates: triangles of `to` whose box meets the box of a triangle of `from` grown by eps.
  std::vector<BoxD> ba, bb;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ba.push_back(box_of(a[i], eps));
    ba.back() = BoxD(ba.back().bbox(), i);
  }
  for (std::size_t j = 0; j < b.size(); ++j) bb.push_back(BoxD(box_of(b[j], 0).bbox(), j));
  std::vector<std::vector<std::size_t>> cand(a.size());
  std::vector<BoxD> bb_sorted = bb;  // box_intersection_d reorders its input; bb stays indexed by j
  CGAL::box_intersection_d(ba.begin(), ba.end(), bb_sorted.begin(), bb_sorted.end(),
                           [&](const BoxD& x, const BoxD& y) { cand[x.info()].push_back(y.info()); });
  std::atomic<std::size_t> tests{0};
  std::vector<char> ok(a.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, a.size(), 64), [&](const tbb::blocked_range<std::size_t>& r) {
    Certifier cert{b, bb, eps, options.max_depth, tests};
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const auto& c = cand[i];
      // Rounding of a constructed point p0 + s (p1-p0) + t (p2-p0) with dyadic s, t:
      // a few ulps of the largest magnitude involved, per coordinate.
      const double delta = 16.0 * std::ldexp(max_abs(a[i]), -52) * std::sqrt(3.0);
      const double whole[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      ok[i] = cert.certify(a[i], whole, 0, c, delta);
    }
  });
  std::vector<Index> far;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!ok[i]) far.push_back(a[i].facet);
  std::sort(far.begin(), far.end());
  far.erase(std::unique(far.begin(), far.end()), far.end());
  if (tests_out) *tests_out += tests.load();
  return far;
}

HausdorffCertificate certify_hausdorff(const PolySurface& a, const PolySurface& b, double eps, const HausdorffOptions& options) {
  HausdorffCertificate c;
  c.eps = eps;
  c.far_facets_a = facets_not_within(a, b, eps, options, &c.tests);
  c.far_facets_b = facets_not_within(b, a, eps, options, &c.tests);
  c.certified = c.far_facets_a.empty() && c.far_facets_b.empty();
  return c;
}

}  // namespace hexgap
