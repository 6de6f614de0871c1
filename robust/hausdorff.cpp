#include "robust/hausdorff.h"

#include <CGAL/box_intersection_d.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>

#include "kernel/contact.h"
#include "kernel/exact_point.h"
#include "kernel/predicates.h"

#include "kernel/check.h"
#include "kernel/distance.h"

namespace hexgap {
namespace {

struct Tri {
  Vec3 p[3];
  Index facet;
  Index id[3];                     // vertex indices in the surface
  int diagonal;                    // -1: a triangle facet or a planar quad (choice-free);
                                   // 0 / 1: a triangle of that diagonal of a non-planar quad
  std::size_t first_of_other = 0;  // non-planar quads: index of the other diagonal's first triangle
};

// Triangles of every facet: a triangle once; a planar quad as one
// triangulation (both cover the same region); a non-planar quad as the four
// triangles of both diagonals (a later tetrahedralization may pick either).
std::vector<Tri> all_triangles(const PolySurface& s) {
  std::vector<Tri> out;
  for (Index f = 0; f < static_cast<Index>(s.facets.size()); ++f) {
    const Facet& F = s.facets[f];
    auto P = [&](int k) { return s.points[F.v[k]]; };
    auto add = [&](int i, int j, int k, int diagonal) {
      out.push_back({{P(i), P(j), P(k)}, f, {F.v[i], F.v[j], F.v[k]}, diagonal, 0});
    };
    if (F.size() == 3) {
      add(0, 1, 2, -1);
    } else if (orient3d(P(0), P(1), P(2), P(3)) == Sign::Zero) {
      add(0, 1, 2, -1);
      add(0, 2, 3, -1);
    } else {
      const std::size_t base = out.size();
      add(0, 1, 2, 0);
      add(0, 2, 3, 0);
      add(1, 2, 3, 1);
      add(1, 3, 0, 1);
      for (int k = 0; k < 4; ++k) out[base + k].first_of_other = base + (k < 2 ? 2 : 0);
    }
  }
  return out;
}

using BoxD = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

// Convex flat unions of triangles of the target surface: the distance to a
// convex set is convex, so a triangle whose corners are within eps of the
// union is within eps of it. Seams inside flat regions need them (no single
// triangle covers a facet that straddles a diagonal).
struct Patches {
  std::vector<std::vector<std::size_t>> members;      // patch -> triangles
  std::vector<std::vector<std::size_t>> of_triangle;  // triangle -> patches
};

// Outline of the union of facets around vertex v (each facet's corners after
// v up to the one before it, chained); empty when they are not one fan.
std::vector<Index> fan_outline(const PolySurface& s, Index v, const std::vector<Index>& facets) {
  std::map<Index, std::vector<Index>> chain;
  for (Index f : facets) {
    const Facet& F = s.facets[f];
    const int n = F.size();
    int k = 0;
    while (F.v[k] != v) ++k;
    std::vector<Index> path;
    for (int q = 1; q < n; ++q) path.push_back(F.v[(k + q) % n]);
    if (!chain.emplace(path.front(), path).second) return {};
  }
  std::vector<Index> loop;
  Index start = chain.begin()->first, x = start;
  std::size_t used = 0;
  do {
    auto it = chain.find(x);
    if (it == chain.end()) return {};
    loop.insert(loop.end(), it->second.begin(), it->second.end() - 1);
    x = it->second.back();
    ++used;
  } while (x != start && used <= facets.size());
  if (x != start || used != facets.size()) return {};
  return loop;
}

// Convex flat unions of choice-free facets of the target: two facets across
// an edge, and the facets around a vertex, when coplanar with a convex outline.
Patches convex_patches(const PolySurface& s, const std::vector<Tri>& t) {
  Patches out;
  out.of_triangle.resize(t.size());
  std::vector<std::vector<std::size_t>> tris_of_facet(s.facets.size());
  for (std::size_t j = 0; j < t.size(); ++j)
    if (t[j].diagonal < 0) tris_of_facet[t[j].facet].push_back(j);
  auto choice_free = [&](Index f) { return !tris_of_facet[f].empty(); };
  auto add = [&](const std::vector<Index>& facets) {
    std::vector<std::size_t> m;
    for (Index f : facets) m.insert(m.end(), tris_of_facet[f].begin(), tris_of_facet[f].end());
    std::size_t id = out.members.size();
    for (std::size_t j : m) out.of_triangle[j].push_back(id);
    out.members.push_back(std::move(m));
  };
  auto points_of = [&](const std::vector<Index>& ids) {
    std::vector<Vec3> p;
    for (Index i : ids) p.push_back(s.points[i]);
    return p;
  };
  std::vector<std::vector<Index>> star(s.points.size());
  std::map<std::pair<Index, Index>, std::vector<Index>> edge_facets;
  for (Index f = 0; f < static_cast<Index>(s.facets.size()); ++f) {
    if (!choice_free(f)) continue;
    const Facet& F = s.facets[f];
    for (int k = 0; k < F.size(); ++k) {
      star[F.v[k]].push_back(f);
      Index a = F.v[k], b = F.v[(k + 1) % F.size()];
      edge_facets[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  }
  for (const auto& [e, fs] : edge_facets) {
    if (fs.size() != 2) continue;
    // Outline of the two facets: f's corners from b round to a, then g's strictly between.
    const Facet &F = s.facets[fs[0]], &G = s.facets[fs[1]];
    std::vector<Index> loop;
    int kf = 0;
    while (!(std::min(F.v[kf], F.v[(kf + 1) % F.size()]) == e.first &&
             std::max(F.v[kf], F.v[(kf + 1) % F.size()]) == e.second))
      ++kf;
    for (int q = 1; q <= F.size(); ++q)
      loop.push_back(F.v[(kf + q) % F.size()]);  // starts after the edge start, ends at it
    Index a = F.v[kf], b = F.v[(kf + 1) % F.size()];
    int kg = 0;
    while (G.v[kg] != a) ++kg;  // in G the edge runs a -> b... or b -> a
    std::vector<Index> rest;
    if (G.v[(kg + 1) % G.size()] == b) continue;  // inconsistent orientation: no patch
    for (int q = 1; q < G.size() - 1; ++q) rest.push_back(G.v[(kg + q) % G.size()]);
    // loop = b ... a (F's path); append G's corners between a and b.
    loop.insert(loop.end(), rest.begin(), rest.end());
    if (convex_flat_polygon(points_of(loop))) add({fs[0], fs[1]});
  }
  for (Index v = 0; v < static_cast<Index>(s.points.size()); ++v) {
    if (star[v].size() < 3) continue;
    std::vector<Index> outline = fan_outline(s, v, star[v]);
    if (outline.empty()) continue;
    const std::vector<Vec3> pts = points_of(outline);
    if (convex_flat_polygon(pts)) {
      // v coplanar with the outline (exact): checked through the polygon plus v.
      bool coplanar = true;
      for (std::size_t k = 2; k < outline.size() && coplanar; ++k)
        coplanar = orient3d(pts[0], pts[1], pts[k], s.points[v]) == Sign::Zero || collinear3d(pts[0], pts[1], pts[k]);
      if (coplanar) add(star[v]);
    }
  }
  return out;
}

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
  const Patches& patches;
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
      if (!(within(c[0], to[j], e) && within(c[1], to[j], e) && within(c[2], to[j], e))) continue;
      if (to[j].diagonal < 0) return true;
      // A non-planar quad's triangle counts only together with one of the
      // other diagonal's: then the proof holds whichever diagonal is chosen.
      for (std::size_t o = to[j].first_of_other; o < to[j].first_of_other + 2; ++o)
        if (within(c[0], to[o], e) && within(c[1], to[o], e) && within(c[2], to[o], e)) return true;
    }
    // Convex flat unions containing a candidate.
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t pid : patches.of_triangle[cand[k]]) {
        const auto& m = patches.members[pid];
        bool all = true;
        for (int i = 0; i < 3 && all; ++i) {
          bool near = false;
          for (std::size_t j : m) near = near || within(c[i], to[j], e);
          all = near;
        }
        if (all) return true;
      }
    return false;
  }

  bool point_close(const Vec3& p, const std::size_t* cand, std::size_t n, double e) const {
    if (e < 0) return false;
    for (std::size_t k = 0; k < n; ++k) {
      const Tri& t = to[cand[k]];
      if (!within(p, t, e)) continue;
      if (t.diagonal < 0) return true;
      if (within(p, to[t.first_of_other], e) || within(p, to[t.first_of_other + 1], e)) return true;
    }
    return false;
  }

  // Child in barycentric coordinates (exact dyadics) of the parent triangle.
  // Exact mode (tiny eps, where the rounding margin would eat eps): the
  // child's corners are exact rational points.
  bool within_exact(const ExactPoint& x, const Tri& t, double e) const {
    ++local_tests;
    return exact_distance_at_most(x, t.p[0], t.p[1], t.p[2], e);
  }
  bool triangle_covers_exact(const ExactPoint X[3], std::size_t j, double e) const {
    const Tri& t = to[j];
    auto all = [&](const Tri& u) {
      return within_exact(X[0], u, e) && within_exact(X[1], u, e) && within_exact(X[2], u, e);
    };
    if (!all(t)) return false;
    if (t.diagonal < 0) return true;
    return all(to[t.first_of_other]) || all(to[t.first_of_other + 1]);
  }
  bool covered_exact(const ExactPoint X[3], const std::size_t* cand, std::size_t n) const {
    for (std::size_t k = 0; k < n; ++k)
      if (triangle_covers_exact(X, cand[k], eps)) return true;
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t pid : patches.of_triangle[cand[k]]) {
        bool all = true;
        for (int i = 0; i < 3 && all; ++i) {
          bool near = false;
          for (std::size_t j : patches.members[pid]) near = near || within_exact(X[i], to[j], eps);
          all = near;
        }
        if (all) return true;
      }
    // Small child: every point within eps/2 of corner 0, itself within eps/2.
    const double half = 0.5 * eps;  // exact (a power-of-two scaling)
    if (exact_points_within(X[0], X[1], half) && exact_points_within(X[0], X[2], half))
      for (std::size_t k = 0; k < n; ++k) {
        const Tri& t = to[cand[k]];
        if (!within_exact(X[0], t, half)) continue;
        if (t.diagonal < 0 || within_exact(X[0], to[t.first_of_other], half) ||
            within_exact(X[0], to[t.first_of_other + 1], half))
          return true;
      }
    return false;
  }

  // `cand` (n entries) may be reordered.
  bool certify(const Tri& parent, const double bary[3][3], int depth, std::size_t* cand, std::size_t n,
               double delta) const {
    Vec3 c[3];
    for (int i = 0; i < 3; ++i)
      c[i] = parent.p[0] + bary[i][1] * (parent.p[1] - parent.p[0]) + bary[i][2] * (parent.p[2] - parent.p[0]);
    if (depth == 0) {
      for (int i = 0; i < 3; ++i) c[i] = parent.p[i];  // exact input corners
    }
    const double d = depth == 0 ? 0.0 : delta;
    const bool exact_mode = depth > 0 && 2 * d >= eps;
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
        lo[k] = std::min({c[0][k], c[1][k], c[2][k]}) - eps - d;  // the exact child is within d of c
        hi[k] = std::max({c[0][k], c[1][k], c[2][k]}) + eps + d;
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
    if (exact_mode) {
      ExactPoint X[3];
      for (int i = 0; i < 3; ++i) X[i] = ExactPoint::barycentric(parent.p, bary[i]);
      if (covered_exact(X, near, nn)) return true;
    } else if (covered(c, near, nn, d)) {
      return true;
    }
    // Every exact child point is within diam_exact <= diam + 2 delta of the exact
    // corner, itself within delta of the constructed c[0].
    const double diam = diameter_upper(c);
    if (!exact_mode && diam + 3 * d <= eps && point_close(c[0], near, nn, eps - diam - 3 * d)) return true;
    if (depth >= max_depth) return false;
    // A corner proven farther than eps + 2 delta from every candidate (the
    // exact child corner is within delta of it, and every triangle within
    // eps of the child is a candidate) can never be covered: stop here
    // rather than subdividing to the depth limit (soundness does not depend
    // on this test, only the time does).
    {
      bool near_one = false;
      for (std::size_t k = 0; k < nn && !near_one; ++k) near_one = within(c[0], to[near[k]], eps + 2 * d);
      if (!near_one) return false;
    }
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
  // Pass 1 with single triangles only; pass 2, for what remains, with the
  // convex flat patches (built only when needed: they cost more than pass 1).
  auto run = [&](const Patches& patches, const std::vector<std::size_t>& todo) {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, todo.size(), 64), [&](const tbb::blocked_range<std::size_t>& r) {
          Certifier cert{b, bb, patches, eps, options.max_depth, tests};
          for (std::size_t q = r.begin(); q != r.end(); ++q) {
            const std::size_t i = todo[q];
            // Rounding of a constructed point p0 + s (p1-p0) + t (p2-p0) with dyadic s, t:
            // a few ulps of the largest magnitude involved, per coordinate.
            const double delta = 16.0 * std::ldexp(max_abs(a[i]), -52) * std::sqrt(3.0);
            const double whole[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
            ok[i] = cert.certify(a[i], whole, 0, cand.data() + offset[i], offset[i + 1] - offset[i], delta);
          }
        });
  };
  std::vector<std::size_t> todo(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) todo[i] = i;
  Patches none;
  none.of_triangle.resize(b.size());
  run(none, todo);
  todo.clear();
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!ok[i]) todo.push_back(i);
  if (!todo.empty()) run(convex_patches(to, b), todo);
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

HausdorffCertificate certify_hausdorff(const PolySurface& a, const PolySurface& b, double eps,
                                       const HausdorffOptions& options) {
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
