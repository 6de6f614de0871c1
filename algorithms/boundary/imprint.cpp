#include "algorithms/boundary/imprint.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "kernel/check.h"
#include "kernel/predicates.h"
#include "kernel/progress.h"
#include "robust/self_intersection.h"

namespace hexgap {
namespace {

using UV = std::array<double, 2>;

double snap(double x) {
  const double r = std::round(x);
  return std::fabs(x - r) <= kSnapToInteger ? r : x;
}

// The integers strictly between lo and hi, none when there would be more than
// kMaxIsolines (a distorted or huge parameterization: the edge is left
// uncut, and a facet it leaves untriangulable is flagged by the loop) or
// when either bound is not finite. A counted loop: no `i += 1` on doubles
// that stops moving at 2^53.
constexpr double kMaxIsolines = 4096;
std::vector<double> integers_between(double lo, double hi) {
  std::vector<double> out;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi - lo <= kMaxIsolines)) return out;
  const double first = std::floor(lo) + 1;
  for (int m = 0; m <= static_cast<int>(kMaxIsolines) && first + m < hi; ++m) out.push_back(first + m);
  return out;
}

// Where a store vertex comes from: an input corner, a point at parameter t
// on input edge (a, b), or a point inside input facet F with known (u,v).
struct Origin {
  enum Kind { Corner, OnEdge, Inside } kind = Corner;
  Index a = kNone, b = kNone;
  double t = 0;
  Index owner = kNone;  // OnEdge: the input facet whose frame chose t
  Index facet = kNone;
  UV uv{};
};

class Imprinter {
 public:
  Imprinter(MeshStore& store, const std::vector<BoundaryParam>& param, const std::vector<char>& flagged,
            const BoundarySeams* seams)
      : s_(store), p_(param), flagged_(flagged), seams_(seams) {
    for (std::size_t f = 0; f < p_.size(); ++f) corners_.push_back(s_.facet(static_cast<Index>(f)).corners);
  }

  void run() {
    split_edges();
    for (Index f = 0; f < static_cast<Index>(p_.size()); ++f)
      if (usable(f)) cut_facet(f);
    triangulate_all();
  }

  const std::map<std::pair<Index, Index>, Index>& edge_owner() const { return edge_owner_; }
  std::size_t added() const { return added_; }

  // (u,v) of every alive facet's corners in its input facet's frame (empty
  // for facets whose input facet has no usable parameterization).
  std::vector<std::vector<std::array<double, 2>>> facet_uv() const {
    std::vector<std::vector<std::array<double, 2>>> out(s_.facets().size());
    for (Index g : s_.alive_facets()) {
      const Index f = s_.facet(g).provenance.input_facet;
      if (f == kNone || f >= static_cast<Index>(p_.size()) || !usable(f)) continue;
      for (VertexId v : s_.facet(g).corners) out[g].push_back(frame_of(f, v));
    }
    return out;
  }

  bool usable(Index f) const {
    if (!p_[f].valid || flagged_[f]) return false;
    const auto& q = p_[f].uv;
    return orient2d(q[0][0], q[0][1], q[1][0], q[1][1], q[2][0], q[2][1]) != Sign::Zero;
  }

  // The frame of input facet f: its (u,v) when usable, else barycentric coordinates.
  UV corner_frame(Index f, int k) const {
    if (usable(f)) return {p_[f].uv[k][0], p_[f].uv[k][1]};
    return k == 0 ? UV{0, 0} : (k == 1 ? UV{1, 0} : UV{0, 1});
  }
  int corner_index(Index f, Index v) const {
    for (int k = 0; k < 3; ++k)
      if (corners_[f][k] == v) return k;
    return -1;
  }
  UV frame_of(Index f, Index v) const {
    auto it = origin_.find(v);
    if (it == origin_.end()) {
      int k = corner_index(f, v);
      HEXGAP_CHECK(k >= 0);
      return corner_frame(f, k);
    }
    const Origin& o = it->second;
    if (o.kind == Origin::Inside) {
      HEXGAP_CHECK(o.facet == f);
      return o.uv;
    }
    GridMap m;
    if (seams_ && o.owner != f && usable(f) && usable(o.owner) && seams_->map(o.owner, f, m)) {
      // Across a seam: the owner's point mapped into f's frame, so that both
      // sides put the isoline crossings at the same values.
      const UV r = drop_axis(m.apply(lift(p_[o.owner], on_edge(o.owner, o))), p_[f].axis);
      return {snap(r[0]), snap(r[1])};
    }
    UV r = on_edge(f, o);
    if (usable(f)) r = {snap(r[0]), snap(r[1])};
    return r;
  }

  // The (u,v) in f's frame of the point at o.t on the input edge (o.a, o.b) of f.
  UV on_edge(Index f, const Origin& o) const {
    const UV a = corner_frame(f, corner_index(f, o.a)), b = corner_frame(f, corner_index(f, o.b));
    UV r{a[0] + o.t * (b[0] - a[0]), a[1] + o.t * (b[1] - a[1])};
    if (usable(f)) r = {snap(r[0]), snap(r[1])};
    return r;
  }

  Vec3 position(Index f, const UV& q) const {
    // The affine map (u,v) -> 3D of input facet f (a floating construction).
    const auto& c = corners_[f];
    const UV u0 = corner_frame(f, 0), u1 = corner_frame(f, 1), u2 = corner_frame(f, 2);
    const double det = (u1[0] - u0[0]) * (u2[1] - u0[1]) - (u2[0] - u0[0]) * (u1[1] - u0[1]);
    const double l1 = ((q[0] - u0[0]) * (u2[1] - u0[1]) - (u2[0] - u0[0]) * (q[1] - u0[1])) / det;
    const double l2 = ((u1[0] - u0[0]) * (q[1] - u0[1]) - (q[0] - u0[0]) * (u1[1] - u0[1])) / det;
    const auto& P = s_.vertices();
    // Origin plus edge vectors: on a facet in an axis-aligned plane the edge
    // vectors' normal coordinate is exactly 0, so the point is exactly in the
    // plane (the barycentric sum is not; its ulp-off points made a flat face
    // fold and TetGen fill the folds with slivers, measured on the built-in part).
    const Vec3 o = P[c[0]].position;
    return o + l1 * (P[c[1]].position - o) + l2 * (P[c[2]].position - o);
  }

  void split_edges() {
    ProgressTask progress("imprint (cutting the facets)", static_cast<double>(p_.size()));
    for (Index f = 0; f < static_cast<Index>(p_.size()); ++f) {
      progress.advance_to(static_cast<double>(f));
      if (!usable(f)) continue;
      for (int k = 0; k < 3; ++k) {
        const Index a = corners_[f][k], b = corners_[f][(k + 1) % 3];
        const auto key = std::make_pair(std::min(a, b), std::max(a, b));
        if (edge_owner_.count(key)) continue;
        edge_owner_[key] = f;
        const UV ua = corner_frame(f, k), ub = corner_frame(f, (k + 1) % 3);
        std::vector<double> ts;
        for (int c = 0; c < 2; ++c) {
          const double lo = std::min(ua[c], ub[c]), hi = std::max(ua[c], ub[c]);
          for (double i : integers_between(lo, hi)) {
            const double t = (i - ua[c]) / (ub[c] - ua[c]);
            if (t > 0 && t < 1) ts.push_back(t);
          }
        }
        std::sort(ts.begin(), ts.end());
        ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
        const Vec3 A = s_.vertices()[a].position, B = s_.vertices()[b].position;
        Index cur = a;
        for (double t : ts) {
          const Vec3 x = A + t * (B - A);
          VertexId v = kNone;
          if (s_.split_edge(cur, b, x, &v) != OpRefusal::None) break;
          Origin o;
          o.kind = Origin::OnEdge;
          o.a = a;
          o.b = b;
          o.t = t;
          o.owner = f;
          origin_[v] = o;
          ++added_;
          cur = v;
        }
      }
    }
  }

  // Store facets descending from input facet f that are alive.
  std::vector<Index> pieces(Index f) const {
    std::vector<Index> out;
    for (Index g : s_.alive_facets())
      if (s_.facet(g).provenance.input_facet == f) out.push_back(g);
    return out;
  }

  void cut_facet(Index f) {
    std::vector<Index> work{f};
    for (int guard = 0; !work.empty() && guard < 10000; ++guard) {
      const Index g = work.back();
      work.pop_back();
      const auto c = s_.facet(g).corners;
      const int n = static_cast<int>(c.size());
      std::vector<UV> q(n);
      for (int k = 0; k < n; ++k) q[k] = frame_of(f, c[k]);
      int ci = -1, cj = -1, axis = -1;
      for (int ax = 0; ax < 2 && ci < 0; ++ax)
        for (int i = 0; i < n && ci < 0; ++i)
          for (int j = i + 2; j < n && ci < 0; ++j) {
            if (i == 0 && j == n - 1) continue;
            const double L = q[i][ax];
            if (q[j][ax] != L || L != std::round(L)) continue;
            int s1 = 0, s2 = 0;
            bool ok = true;
            for (int k = i + 1; k < j && ok; ++k) {
              int s = q[k][ax] > L ? 1 : (q[k][ax] < L ? -1 : 0);
              ok = s != 0 && (s1 == 0 || s == s1);
              s1 = s;
            }
            for (int k = (j + 1) % n; k != i && ok; k = (k + 1) % n) {
              int s = q[k][ax] > L ? 1 : (q[k][ax] < L ? -1 : 0);
              ok = s != 0 && (s2 == 0 || s == s2);
              s2 = s;
            }
            if (ok && s1 == -s2) {
              ci = i;
              cj = j;
              axis = ax;
            }
          }
      if (ci < 0) continue;
      FacetId p1 = kNone, p2 = kNone;
      if (s_.split_facet(g, ci, cj, &p1, &p2) != OpRefusal::None) continue;
      // Crossings of the other coordinate's integers along the cut.
      const int other = 1 - axis;
      const UV qa = q[ci], qb = q[cj];
      std::vector<double> ts;
      const double lo = std::min(qa[other], qb[other]), hi = std::max(qa[other], qb[other]);
      for (double i : integers_between(lo, hi)) ts.push_back((i - qa[other]) / (qb[other] - qa[other]));
      std::sort(ts.begin(), ts.end());
      Index cur = c[ci];
      for (double t : ts) {
        UV uv{qa[0] + t * (qb[0] - qa[0]), qa[1] + t * (qb[1] - qa[1])};
        uv = {snap(uv[0]), snap(uv[1])};
        const Vec3 x = position(f, uv);
        if (!is_finite(x)) break;
        VertexId v = kNone;
        if (s_.split_edge(cur, c[cj], x, &v) != OpRefusal::None) break;
        Origin o;
        o.kind = Origin::Inside;
        o.facet = f;
        o.uv = uv;
        origin_[v] = o;
        ++added_;
        cur = v;
      }
      work.push_back(p1);
      work.push_back(p2);
    }
  }

  // Triangles of a convex polygon (collinear corners allowed) in its frame,
  // none degenerate (exact orient2d): strictly convex ears, smallest first
  // (they eat the collinear chains before the corners they need); else a fan
  // from a corner that makes no flat triangle; else any fan (then the
  // intersection check blames the facet and the loop flags it). `flat(a, b,
  // d)` names triangles that are flat whatever the frame says (on_one_input_edge).
  template <class Flat>
  static std::vector<std::array<int, 3>> clip_ears(const std::vector<UV>& q, Sign orientation, Flat flat) {
    const int n = static_cast<int>(q.size());
    auto convex = [&](int a, int b, int d) {
      return orient2d(q[a][0], q[a][1], q[b][0], q[b][1], q[d][0], q[d][1]) == orientation && !flat(a, b, d);
    };
    auto area = [&](int a, int b, int d) {
      return std::fabs((q[b][0] - q[a][0]) * (q[d][1] - q[a][1]) - (q[d][0] - q[a][0]) * (q[b][1] - q[a][1]));
    };
    std::vector<int> ring(n);
    for (int k = 0; k < n; ++k) ring[k] = k;
    std::vector<std::array<int, 3>> tris;
    while (ring.size() > 3) {
      int best = -1;
      double best_area = HUGE_VAL;
      for (std::size_t r = 0; r < ring.size(); ++r) {
        const int a = ring[(r + ring.size() - 1) % ring.size()], b = ring[r], d = ring[(r + 1) % ring.size()];
        if (convex(a, b, d) && area(a, b, d) < best_area) {
          best = static_cast<int>(r);
          best_area = area(a, b, d);
        }
      }
      if (best < 0) break;
      const std::size_t r = static_cast<std::size_t>(best);
      tris.push_back({ring[(r + ring.size() - 1) % ring.size()], ring[r], ring[(r + 1) % ring.size()]});
      ring.erase(ring.begin() + best);
    }
    if (ring.size() == 3 && convex(ring[0], ring[1], ring[2])) {
      tris.push_back({ring[0], ring[1], ring[2]});
      return tris;
    }
    for (int v = 0; v < n; ++v) {  // a fan from v without a flat triangle
      std::vector<std::array<int, 3>> fan;
      bool ok = true;
      for (int k = 1; k + 1 < n && ok; ++k) {
        const int a = v, b = (v + k) % n, d = (v + k + 1) % n;
        ok = convex(a, b, d);
        fan.push_back({a, b, d});
      }
      if (ok) return fan;
    }
    std::vector<std::array<int, 3>> fan;
    for (int k = 1; k + 1 < n; ++k) fan.push_back({0, k, k + 1});
    return fan;
  }

  void triangulate_all() {
    for (Index g : s_.alive_facets()) {
      const auto c = s_.facet(g).corners;
      const int n = static_cast<int>(c.size());
      if (n == 3) continue;
      const Index f = s_.facet(g).provenance.input_facet;
      const UV u0 = corner_frame(f, 0), u1 = corner_frame(f, 1), u2 = corner_frame(f, 2);
      const Sign orientation = orient2d(u0[0], u0[1], u1[0], u1[1], u2[0], u2[1]);
      std::vector<UV> q(n);
      for (int k = 0; k < n; ++k) q[k] = frame_of(f, c[k]);
      auto flat = [&](int a, int b, int d) { return on_one_input_edge(c[a], c[b], c[d]); };
      std::vector<std::array<int, 3>> tris = clip_ears(q, orientation, flat);
      if (s_.triangulate_facet(g, tris) == OpRefusal::None) continue;
      // Refused (an edge it would create exists elsewhere): try every fan,
      // those without a triangle flat by construction first; a polygon left
      // untriangulated is blamed by the check and its facet flagged.
      bool done = false;
      for (int pass = 0; pass < 2 && !done; ++pass)
        for (int v = 0; v < n && !done; ++v) {
          std::vector<std::array<int, 3>> fan;
          bool has_flat = false;
          for (int k = 1; k + 1 < n; ++k) {
            fan.push_back({v, (v + k) % n, (v + k + 1) % n});
            has_flat = has_flat || flat(fan.back()[0], fan.back()[1], fan.back()[2]);
          }
          if (pass == 0 && has_flat) continue;
          done = s_.triangulate_facet(g, fan) == OpRefusal::None;
        }
    }
  }

  // Combinatorial, exact: x, y and z lie on one edge of the input (each its
  // end or a point cut on it), so their triangle is flat, however its
  // rounded corners or a flagged facet's frame place them (the bunny's
  // output had such a triangle, 6e-16 of its longest edge high, and a flat
  // tet on it).
  bool on_one_input_edge(VertexId x, VertexId y, VertexId z) const {
    for (VertexId w : {x, y, z}) {
      auto it = origin_.find(w);
      if (it == origin_.end() || it->second.kind != Origin::OnEdge) continue;
      const Index a = it->second.a, b = it->second.b;
      auto on = [&](VertexId v) {
        if (v == a || v == b) return true;
        auto o = origin_.find(v);
        return o != origin_.end() && o->second.kind == Origin::OnEdge &&
               std::minmax(o->second.a, o->second.b) == std::minmax(a, b);
      };
      return on(x) && on(y) && on(z);
    }
    return false;
  }

  MeshStore& s_;
  const std::vector<BoundaryParam>& p_;
  const std::vector<char>& flagged_;
  const BoundarySeams* seams_;
  std::vector<std::vector<VertexId>> corners_;
  std::map<VertexId, Origin> origin_;
  std::map<std::pair<Index, Index>, Index> edge_owner_;
  std::size_t added_ = 0;
};

}  // namespace

ImprintResult imprint_isolines(MeshStore& store, const std::vector<BoundaryParam>& param, const BoundarySeams* seams) {
  ImprintResult result;
  HEXGAP_CHECK(store.facets().size() >= param.size());
  std::vector<char> flagged(param.size(), 0);
  std::map<std::pair<Index, Index>, Index> owners;
  RestartLoop loop;
  loop.lockable_items = param.size();
  loop.is_locked = [&](Index f) { return flagged[f] != 0; };
  loop.lock = [&](Index f) { flagged[f] = 1; };
  loop.step = [&](MeshStore& s) {
    Imprinter imp(s, param, flagged, seams);
    imp.run();
    owners = imp.edge_owner();
    result.vertices_added = imp.added();
    result.facet_uv = imp.facet_uv();
  };
  loop.blame = [&](const MeshStore& s) {
    std::set<Index> blamed;
    for (FacetId g : s.alive_facets())
      if (s.facet(g).corners.size() > 4) blamed.insert(s.facet(g).provenance.input_facet);  // left untriangulated
    if (blamed.empty()) {
      std::vector<FacetId> ids;
      PolySurface t = s.triangle_quad_surface(&ids);
      for (auto [a, b] : intersecting_facet_pairs(t))
        for (Index f : {a, b}) blamed.insert(s.facet(ids[f]).provenance.input_facet);
    }
    std::vector<Index> out(blamed.begin(), blamed.end());
    // A flagged facet is not cut any more: the vertices on its edges come from
    // the neighbours that own those edges, so blame them too (progress).
    for (Index f : blamed) {
      if (!flagged[f]) continue;
      const auto& corners = s.facet(f).corners;  // the input facet's record, with edge vertices inserted
      auto has = [&](Index v) { return std::find(corners.begin(), corners.end(), v) != corners.end(); };
      for (const auto& [edge, owner] : owners)
        if (has(edge.first) && has(edge.second) && !flagged[owner]) out.push_back(owner);
    }
    return out;
  };
  result.restarts = run_restart_loop(store, loop);
  result.flagged_invalid = static_cast<std::size_t>(std::count(flagged.begin(), flagged.end(), 1));
  return result;
}

}  // namespace hexgap
