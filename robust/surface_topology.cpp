#include "robust/surface_topology.h"

#include <algorithm>
#include <set>

#include "kernel/face_key.h"
#include "kernel/predicates.h"
#include "kernel/union_find.h"

namespace hexgap {
namespace {

struct HalfEdge {
  Index lo, hi;  // sorted endpoints
  Index facet;
  int corner;    // local index of the edge start in the facet
  bool forward;  // true when the facet walks lo -> hi
  bool operator<(const HalfEdge& o) const {
    return std::tie(lo, hi, facet, corner) < std::tie(o.lo, o.hi, o.facet, o.corner);
  }
};

std::string edge_name(Index a, Index b) { return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")"; }

}  // namespace

SurfaceTopology analyse_surface_topology(const PolySurface& s, std::size_t max_problems) {
  SurfaceTopology r;
  auto note = [&](std::string msg) {
    if (r.problems.size() < max_problems) r.problems.push_back(std::move(msg));
  };
  const Index nf = static_cast<Index>(s.facets.size());
  r.facets = s.facets.size();

  // Corners: facet f, local corner k -> corner id = 4 f + k.
  std::vector<char> used(s.points.size(), 0);
  std::vector<HalfEdge> half;
  half.reserve(s.facets.size() * 4);
  std::set<FaceKey> seen_sets;
  std::set<Index> problem;          // facets named in r.problem_facets
  std::vector<Index> bad_vertices;  // non-manifold vertices
  for (Index f = 0; f < nf; ++f) {
    const Facet& F = s.facets[f];
    int n = F.size();
    bool repeated = false;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) repeated |= F.v[i] == F.v[j];
    for (int i = 0; i < n; ++i) used[F.v[i]] = 1;
    if (repeated) {
      problem.insert(f);
      ++r.repeated_vertex_facets;
      note("facet " + std::to_string(f) + " has a repeated vertex");
      continue;
    }
    if (!seen_sets.insert(make_key(F.v, n)).second) {
      problem.insert(f);
      ++r.duplicated_facets;
      note("facet " + std::to_string(f) + " duplicates an earlier facet on the same vertices");
    }
    bool degenerate = false;
    if (n == 3) {
      degenerate = collinear3d(s.points[F.v[0]], s.points[F.v[1]], s.points[F.v[2]]);
    } else {
      for (int k = 0; k < 4 && !degenerate; ++k)
        degenerate = collinear3d(s.points[F.v[k]], s.points[F.v[(k + 1) % 4]], s.points[F.v[(k + 2) % 4]]);
    }
    if (degenerate) {
      problem.insert(f);
      ++r.degenerate_facets;
      note("facet " + std::to_string(f) + " is degenerate (collinear corners)");
    }
    for (int k = 0; k < n; ++k) {
      Index a = F.v[k], b = F.v[(k + 1) % n];
      half.push_back({std::min(a, b), std::max(a, b), f, k, a < b});
    }
  }
  std::sort(half.begin(), half.end());

  UnionFind facet_sets(s.facets.size());
  UnionFind corner_sets(s.facets.size() * 4);
  auto corner_of = [&](Index f, Index vertex) {
    const Facet& F = s.facets[f];
    for (int k = 0; k < F.size(); ++k)
      if (F.v[k] == vertex) return 4 * f + k;
    return kNone;
  };
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    ++r.edges;
    const std::size_t count = j - i;
    const HalfEdge& e = half[i];
    const bool bad_edge = count != 2 || half[i].forward == half[i + 1].forward;
    if (bad_edge)
      for (std::size_t k = i; k < j; ++k) problem.insert(half[k].facet);
    if (count == 1) {
      ++r.border_edges;
      note(edge_name(e.lo, e.hi) + " of facet " + std::to_string(e.facet) +
           " is on a border: the surface is not closed");
    } else if (count > 2) {
      ++r.nonmanifold_edges;
      note(edge_name(e.lo, e.hi) + " is shared by " + std::to_string(count) + " facets (non-manifold)");
    } else {
      const HalfEdge& g = half[i + 1];
      if (e.forward == g.forward) {
        ++r.misoriented_edges;
        note("facets " + std::to_string(e.facet) + " and " + std::to_string(g.facet) + " use " + edge_name(e.lo, e.hi) +
             " in the same direction (inconsistent orientation)");
      }
      facet_sets.unite(e.facet, g.facet);
      for (Index v : {e.lo, e.hi}) corner_sets.unite(corner_of(e.facet, v), corner_of(g.facet, v));
    }
    if (count > 2)
      for (std::size_t k = i + 1; k < j; ++k) facet_sets.unite(half[i].facet, half[k].facet);
    i = j;
  }

  // A vertex is manifold when its corners form one fan (one union-find set).
  std::vector<Index> root_of_vertex(s.points.size(), kNone);
  std::vector<char> reported(s.points.size(), 0);
  for (Index f = 0; f < nf; ++f) {
    const Facet& F = s.facets[f];
    for (int k = 0; k < F.size(); ++k) {
      Index v = F.v[k], root = corner_sets.find(4 * f + k);
      if (root_of_vertex[v] == kNone)
        root_of_vertex[v] = root;
      else if (root_of_vertex[v] != root && !reported[v]) {
        reported[v] = 1;
        bad_vertices.push_back(v);
        ++r.nonmanifold_vertices;
        note("vertex " + std::to_string(v) + " is non-manifold (its facets form more than one fan)");
      }
    }
  }

  if (!bad_vertices.empty()) {
    std::vector<char> bad(s.points.size(), 0);
    for (Index v : bad_vertices) bad[v] = 1;
    for (Index f = 0; f < nf; ++f)
      for (int k = 0; k < s.facets[f].size(); ++k)
        if (bad[s.facets[f].v[k]]) problem.insert(f);
  }
  r.problem_facets.assign(problem.begin(), problem.end());

  std::set<Index> roots;
  for (Index f = 0; f < nf; ++f) roots.insert(facet_sets.find(f));
  r.components = roots.size();
  r.vertices_used = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  r.unreferenced_vertices = s.points.size() - r.vertices_used;
  r.euler_characteristic =
      static_cast<long>(r.vertices_used) - static_cast<long>(r.edges) + static_cast<long>(r.facets);
  return r;
}

std::size_t remove_unreferenced_vertices(PolySurface& s) {
  std::vector<Index> remap(s.points.size(), kNone);
  for (const Facet& f : s.facets)
    for (int k = 0; k < f.size(); ++k) remap[f.v[k]] = 0;
  std::vector<Vec3> kept;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (remap[i] != kNone) {
      remap[i] = static_cast<Index>(kept.size());
      kept.push_back(s.points[i]);
    }
  std::size_t removed = s.points.size() - kept.size();
  s.points = std::move(kept);
  for (Facet& f : s.facets)
    for (int k = 0; k < f.size(); ++k) f.v[k] = remap[f.v[k]];
  return removed;
}

}  // namespace hexgap
