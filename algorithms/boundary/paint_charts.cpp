#include "algorithms/boundary/paint_charts.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "kernel/quality.h"
#include "kernel/union_find.h"

namespace hexgap {
namespace {

using UV = std::array<double, 2>;

bool is_integer(double x) { return std::isfinite(x) && x == std::round(x); }

struct HalfEdge {
  FacetId facet;
  int k;  // corner index of the edge's start in the facet
};

class Painter {
 public:
  Painter(const MeshStore& s, const std::vector<BoundaryParam>& p, const std::vector<std::vector<UV>>& uv,
          const QuadFilter& filter, const BoundarySeams* seams)
      : s_(s), p_(p), uv_(uv), filter_(filter), seams_(seams) {
    for (FacetId g : s_.alive_facets()) {
      alive_.push_back(g);
      const auto& c = s_.facet(g).corners;
      for (int k = 0; k < static_cast<int>(c.size()); ++k) half_[key(c[k], c[(k + 1) % c.size()])] = {g, k};
    }
  }

  ChartPainting run() {
    ChartPainting out;
    const std::size_t nf = s_.facets().size();
    out.chart_of.assign(nf, kNone);
    out.quad_corner.assign(s_.vertices().size(), 0);
    // Groups of valid facets not separated by an isovalue edge.
    UnionFind groups(nf);
    for (FacetId g : alive_)
      for_each_edge(g, [&](VertexId a, VertexId b, int k, FacetId h, int kh) {
        if (g < h && glued(g, k, h, kh) && !separated(g, k) && !separated(h, kh)) groups.unite(g, h);
        (void)a;
        (void)b;
      });
    std::map<Index, std::vector<FacetId>> members;
    for (FacetId g : alive_)
      if (has_uv(g)) members[groups.find(g)].push_back(g);
    std::vector<char> in_quad(nf, 0);
    for (auto& [root, facets] : members) {
      ++out.valid_groups;
      QuadChart q;
      if (!as_quad(facets, groups, root, q)) continue;
      if (!passes_filter(q)) {
        ++out.filtered_quads;
        continue;
      }
      const Index id = static_cast<Index>(out.quads.size());
      for (FacetId g : facets) {
        out.chart_of[g] = id;
        in_quad[g] = 1;
      }
      for (VertexId v : q.corners) out.quad_corner[v] = 1;
      out.quads.push_back(std::move(q));
    }
    // Triangle charts: by input triangle, then relaxed next to the quads.
    std::vector<char> on_quad(s_.vertices().size(), 0);
    for (FacetId g : alive_)
      if (in_quad[g])
        for (VertexId v : s_.facet(g).corners) on_quad[v] = 1;
    UnionFind tri(nf);
    for (FacetId g : alive_)
      for_each_edge(g, [&](VertexId, VertexId, int, FacetId h, int) {
        if (!in_quad[g] && !in_quad[h] && s_.facet(g).provenance.input_facet == s_.facet(h).provenance.input_facet)
          tri.unite(g, h);
      });
    for (FacetId g : alive_)
      for_each_edge(g, [&](VertexId a, VertexId b, int k, FacetId h, int kh) {
        if (in_quad[g] || in_quad[h] || separated(g, k) || separated(h, kh)) return;
        if (on_quad[a] || on_quad[b]) tri.unite(g, h);
      });
    std::map<Index, Index> tri_id;
    Index next = static_cast<Index>(out.quads.size());
    for (FacetId g : alive_) {
      if (in_quad[g]) continue;
      auto it = tri_id.emplace(tri.find(g), next);
      if (it.second) ++next;
      out.chart_of[g] = it.first->second;
    }
    out.chart_count = static_cast<std::size_t>(next);
    return out;
  }

 private:
  static std::uint64_t key(VertexId a, VertexId b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  }
  bool has_uv(FacetId g) const { return g < static_cast<FacetId>(uv_.size()) && !uv_[g].empty(); }
  const BoundaryParam& param_of(FacetId g) const { return p_.at(s_.facet(g).provenance.input_facet); }

  // f(a, b, k, h, kh) for each edge a -> b (corner k of g) whose twin b -> a is corner kh of h.
  template <class F>
  void for_each_edge(FacetId g, F&& f) const {
    const auto& c = s_.facet(g).corners;
    const int n = static_cast<int>(c.size());
    for (int k = 0; k < n; ++k) {
      const VertexId a = c[k], b = c[(k + 1) % n];
      auto it = half_.find(key(b, a));
      if (it != half_.end()) f(a, b, k, it->second.facet, it->second.k);
    }
  }

  UV uv_at(FacetId g, int k) const { return uv_[g][static_cast<std::size_t>(k) % uv_[g].size()]; }

  // Edge k of g is an isovalue edge of g's (u,v).
  bool separated(FacetId g, int k) const { return has_uv(g) && isovalue_edge(uv_at(g, k), uv_at(g, k + 1)); }

  Index input_of(FacetId g) const { return s_.facet(g).provenance.input_facet; }

  // The grid map from h's frame (its input facet's tet) to g's; without
  // seams every frame is taken to be one (a seamless map).
  bool frame_map(FacetId h, FacetId g, GridMap& m) const {
    if (!seams_) {
      m = GridMap{};
      return true;
    }
    return seams_->map(input_of(h), input_of(g), m);
  }

  // The (u,v,w) of corner k of g in its own frame.
  UVW lifted(FacetId g, int k) const { return lift(param_of(g), uv_at(g, k)); }

  static bool close(const UVW& x, const UVW& y) {
    for (int a = 0; a < 3; ++a)
      if (!(std::fabs(x[a] - y[a]) <= kChartGlue)) return false;
    return true;
  }

  // The two sides of an edge share one 2D chart of the parameterization:
  // h's values, mapped into g's frame, lie on g's plane and meet g's at the
  // edge's ends.
  bool glued(FacetId g, int k, FacetId h, int kh) const {
    if (!has_uv(g) || !has_uv(h)) return false;
    GridMap m;
    if (!frame_map(h, g, m)) return false;
    if (m.image_of_axis(param_of(h).axis) != param_of(g).axis) return false;
    // g: a = k, b = k+1; h: b = kh, a = kh+1.
    return close(lifted(g, k), m.apply(lifted(h, kh + 1))) && close(lifted(g, k + 1), m.apply(lifted(h, kh)));
  }

  // Each facet's corners in the frame of the group's first facet, by a walk
  // across glued edges; false when two paths disagree (a cone point of the
  // parameterization inside the group) or a facet lies off the root's plane.
  bool chart_frame(const std::vector<FacetId>& facets, UnionFind& groups, Index root,
                   std::unordered_map<FacetId, std::vector<UV>>& out) const {
    const FacetId first = facets.front();
    const int axis = param_of(first).axis;
    std::unordered_map<FacetId, GridMap> to_root{{first, GridMap{}}};
    std::vector<FacetId> queue{first};
    for (std::size_t i = 0; i < queue.size(); ++i) {
      const FacetId g = queue[i];
      for_each_edge(g, [&](VertexId, VertexId, int k, FacetId h, int kh) {
        if (to_root.count(h) || groups.find(h) != root || !glued(g, k, h, kh)) return;
        GridMap m;
        frame_map(h, g, m);
        to_root[h] = compose(to_root[g], m);
        queue.push_back(h);
      });
    }
    if (queue.size() != facets.size()) return false;
    std::unordered_map<FacetId, std::vector<UVW>> xyz;
    for (FacetId g : facets) {
      const GridMap& m = to_root[g];
      if (m.image_of_axis(param_of(g).axis) != axis) return false;
      auto& pts = xyz[g];
      auto& uv = out[g];
      for (int k = 0; k < static_cast<int>(s_.facet(g).corners.size()); ++k) {
        pts.push_back(m.apply(lifted(g, k)));
        uv.push_back(drop_axis(pts.back(), axis));
      }
    }
    for (FacetId g : facets) {
      bool agree = true;
      for_each_edge(g, [&](VertexId, VertexId, int k, FacetId h, int kh) {
        if (groups.find(h) != root) return;
        const int n = static_cast<int>(xyz[g].size()), nh = static_cast<int>(xyz[h].size());
        agree = agree && close(xyz[g][k], xyz[h][(kh + 1) % nh]) && close(xyz[g][(k + 1) % n], xyz[h][kh]);
      });
      if (!agree) return false;
    }
    return true;
  }

  bool as_quad(const std::vector<FacetId>& facets, UnionFind& groups, Index root, QuadChart& q) {
    struct BoundaryEdge {
      VertexId a, b;
      FacetId g;
      int k, axis;
    };
    std::unordered_map<FacetId, std::vector<UV>> root_uv;  // corners in the chart's frame
    if (!chart_frame(facets, groups, root, root_uv)) {
      ++inconsistent_charts_;
      return false;
    }
    auto ruv = [&](FacetId g, int k) { return root_uv[g][static_cast<std::size_t>(k) % root_uv[g].size()]; };
    std::map<VertexId, BoundaryEdge> from;
    std::set<VertexId> verts;
    std::set<std::pair<VertexId, VertexId>> edges;
    std::size_t boundary_edges = 0;
    for (FacetId g : facets) {
      const auto& c = s_.facet(g).corners;
      const int n = static_cast<int>(c.size());
      for (int k = 0; k < n; ++k) {
        const VertexId a = c[k], b = c[(k + 1) % n];
        verts.insert(a);
        edges.insert({std::min(a, b), std::max(a, b)});
        auto it = half_.find(key(b, a));
        if (it != half_.end() && groups.find(it->second.facet) == root) continue;
        int axis = -1;
        if (!isovalue_edge(ruv(g, k), ruv(g, k + 1), &axis)) return false;
        if (!from.emplace(a, BoundaryEdge{a, b, g, k, axis}).second) return false;  // boundary not one simple loop
        ++boundary_edges;
      }
    }
    // A disk: V - E + F = 1, with one boundary loop.
    if (static_cast<long>(verts.size()) - static_cast<long>(edges.size()) + static_cast<long>(facets.size()) != 1)
      return false;
    std::vector<BoundaryEdge> loop;
    for (BoundaryEdge e = from.begin()->second; loop.size() <= boundary_edges;) {
      loop.push_back(e);
      auto it = from.find(e.b);
      if (it == from.end()) return false;
      e = it->second;
      if (e.a == loop.front().a) break;
    }
    if (loop.size() != boundary_edges) return false;
    int found = 0;
    std::array<UV, 4> square{};  // the corners in the chart's frame
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const BoundaryEdge& in = loop[(i + loop.size() - 1) % loop.size()];
      const BoundaryEdge& out = loop[i];
      if (in.axis == out.axis) continue;
      if (found == 4) return false;
      const UV c = uv_at(out.g, out.k), r = ruv(out.g, out.k);
      if (!is_integer(c[0]) || !is_integer(c[1]) || !is_integer(r[0]) || !is_integer(r[1])) return false;
      if (seams_ && out.a < static_cast<VertexId>(seams_->singular_vertex.size()) && seams_->singular_vertex[out.a]) {
        ++singular_corner_charts_;
        return false;
      }
      q.corners[found] = out.a;
      const BoundaryParam& p = param_of(out.g);
      std::array<long, 3> g{};
      int m = 0;
      for (int a = 0; a < 3; ++a) g[a] = a == p.axis ? static_cast<long>(p.level) : static_cast<long>(c[m++]);
      q.grid[found] = g;  // in the frame of the corner's own tet (the anchor's)
      q.corner_tet[found] = p.tet;
      square[found] = r;
      ++found;
    }
    if (found != 4) return false;
    // The four corners are those of one unit square, in loop order.
    for (int k = 0; k < 4; ++k) {
      const UV &x = square[k], &y = square[(k + 1) % 4];
      if (std::fabs(x[0] - y[0]) + std::fabs(x[1] - y[1]) != 1) return false;
    }
    if (square[0] == square[2]) return false;
    q.facets = facets;
    return true;
  }

  bool passes_filter(const QuadChart& q) const {
    if (filter_.max_fold_degrees >= 180 && filter_.min_corner_degrees <= 0) return true;
    const auto& v = s_.vertices();
    const QuadShape shape = quad_shape(v[q.corners[0]].position, v[q.corners[1]].position, v[q.corners[2]].position,
                                       v[q.corners[3]].position);
    return !shape.degenerate && shape.fold <= filter_.max_fold_degrees &&
           shape.min_corner >= filter_.min_corner_degrees && shape.max_corner <= 180 - filter_.min_corner_degrees;
  }

  const MeshStore& s_;
  const std::vector<BoundaryParam>& p_;
  const std::vector<std::vector<UV>>& uv_;
  std::vector<FacetId> alive_;
  std::unordered_map<std::uint64_t, HalfEdge> half_;
  QuadFilter filter_;
  const BoundarySeams* seams_;
  std::size_t inconsistent_charts_ = 0, singular_corner_charts_ = 0;

 public:
  std::size_t inconsistent_charts() const { return inconsistent_charts_; }
  std::size_t singular_corner_charts() const { return singular_corner_charts_; }
};

// The angle between a and b; `degenerate` set when either is zero.
double angle_or_flag(Vec3 a, Vec3 b, bool& degenerate) {
  double degrees;
  if (!angle_degrees(a, b, degrees)) degenerate = true;
  return degrees;
}

}  // namespace

bool isovalue_edge(const std::array<double, 2>& a, const std::array<double, 2>& b, int* axis) {
  int found = -1, count = 0;
  for (int c = 0; c < 2; ++c)
    if (a[c] == b[c] && is_integer(a[c])) {
      found = c;
      ++count;
    }
  if (axis) *axis = found;
  return count == 1;
}

QuadShape quad_shape(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  QuadShape s;
  const std::array<Vec3, 4> p{a, b, c, d};
  s.fold = std::max(angle_or_flag(cross(b - a, c - a), cross(c - a, d - a), s.degenerate),
                    angle_or_flag(cross(b - a, d - a), cross(c - b, d - b), s.degenerate));
  s.min_corner = 180;
  for (int k = 0; k < 4; ++k) {
    const double corner = angle_or_flag(p[(k + 3) % 4] - p[k], p[(k + 1) % 4] - p[k], s.degenerate);
    s.min_corner = std::min(s.min_corner, corner);
    s.max_corner = std::max(s.max_corner, corner);
  }
  return s;
}

ChartPainting paint_charts(const MeshStore& store, const std::vector<BoundaryParam>& param,
                           const std::vector<std::vector<std::array<double, 2>>>& facet_uv, const QuadFilter& filter,
                           const BoundarySeams* seams) {
  Painter painter(store, param, facet_uv, filter, seams);
  ChartPainting out = painter.run();
  out.inconsistent_charts = painter.inconsistent_charts();
  out.singular_corner_charts = painter.singular_corner_charts();
  return out;
}

}  // namespace hexgap
