#include "algorithms/hexes/void_conflicts.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include "algorithms/hexes/hex_shape.h"
#include "algorithms/void/void_surface.h"
#include "kernel/check.h"
#include "kernel/progress.h"
#include "robust/self_intersection.h"
#include "robust/surface_topology.h"
#include "robust/versioned_intersections.h"

namespace hexgap {
namespace {

// `facets` of `s` grouped into classes of facets joined by shared vertices
// (union-find; combinatorial). Each class is sorted; classes in order of
// their first facet.
std::vector<std::vector<Index>> vertex_connected_clusters(const PolySurface& s, const std::vector<Index>& facets) {
  std::vector<std::size_t> parent(facets.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::unordered_map<Index, std::size_t> first_at;
  for (std::size_t i = 0; i < facets.size(); ++i) {
    const Facet& f = s.facets[facets[i]];
    for (int k = 0; k < f.size(); ++k) {
      auto [it, fresh] = first_at.emplace(f.v[k], i);
      if (!fresh) parent[find(i)] = find(it->second);
    }
  }
  std::map<std::size_t, std::vector<Index>> classes;
  for (std::size_t i = 0; i < facets.size(); ++i) classes[find(i)].push_back(facets[i]);
  std::vector<std::vector<Index>> out;
  for (auto& [root, members] : classes) {
    std::sort(members.begin(), members.end());
    out.push_back(std::move(members));
  }
  return out;
}

// worst_shape of the hexes of one round, each computed once.
class RoundShapes {
 public:
  RoundShapes(const std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& hexes)
      : points_(points), hexes_(hexes), shape_(hexes.size()), known_(hexes.size(), 0) {}
  double operator()(Index h) {
    if (!known_[h]) {
      shape_[h] = worst_shape(points_, hexes_[h]);
      known_[h] = 1;
    }
    return shape_[h];
  }

 private:
  const std::vector<Vec3>& points_;
  const std::vector<std::array<Index, 8>>& hexes_;
  std::vector<double> shape_;
  std::vector<char> known_;
};

}  // namespace

ConflictStats drop_conflicting_hexes(const PolySurface& boundary, const std::vector<Vec3>& points,
                                     const std::vector<Index>& boundary_vertex, const std::vector<char>& later_sheet,
                                     std::vector<std::array<Index, 8>>& kept) {
  ConflictStats st;
  st.round_bound = kept.size() + 1;
  ProgressTask progress("hex conflict rounds", 0);
  VersionedIntersections crossings;  // each round checks only the facets new since the last
  for (;;) {
    progress.advance_to(static_cast<double>(st.rounds));
    ++st.rounds;
    HEXGAP_CHECK_MSG(st.rounds <= st.round_bound, "hex conflict rounds exceeded their bound");
    const VoidSurface vs = combine_boundary_and_hexes(boundary, points, boundary_vertex, kept);
    RoundShapes shape_of(points, kept);
    const std::vector<Index> pinched = analyse_surface_topology(vs.surface, 0).problem_facets;
    std::vector<Index> problems;
    // Two crossing hex faces blame one hex (two sheets of one chart may
    // overlap: dropping both would lose the region): the one with more
    // corners on later sheets, then the worse-shaped. The other is checked
    // again in the next round.
    auto later_sheets = [&](Index h) {
      int n = 0;
      for (Index v : kept[h]) n += later_sheet[v];
      return n;
    };
    for (auto [a, b] : crossings.pairs(vs.surface)) {
      const Index ha = vs.hex_owner[a], hb = vs.hex_owner[b];
      if (ha != kNone && hb != kNone && ha != hb) {
        const int sa = later_sheets(ha), sb = later_sheets(hb);
        const bool blame_a = sa != sb ? sa > sb : shape_of(ha) >= shape_of(hb);
        problems.push_back(blame_a ? a : b);
        continue;
      }
      problems.push_back(a);
      problems.push_back(b);
    }
    // A boundary triangle on three corners of a hex face that stays in the
    // void: the two are (nearly) the same surface triangulated two ways, and
    // the void between them has no thickness (TetGen fills it with a flat
    // tet on the quad's four corners; measured on the built-in part once
    // demoted quads met anchored hexes). Combinatorial; blames the hex.
    for (auto [quad, triangle] : flat_hex_quad_triangles(vs)) problems.push_back(quad);
    if (problems.empty() && pinched.empty()) break;
    std::set<Index> blamed_hexes;
    for (Index f : problems)
      if (vs.hex_owner[f] != kNone) blamed_hexes.insert(vs.hex_owner[f]);
    // A topological problem (hexes meeting the void along an edge or at a
    // vertex only, ...) blames one hex of its facets, not all of them:
    // dropping every hex around a pinch made new pinches next to it, and the
    // rounds cascaded (the bunny at 1.59%: 219 hexes dropped for 11
    // non-manifold edges and 20 vertices). Per cluster of problem facets
    // sharing vertices, the hex with the most corners on later sheets, then
    // the fewest faces against other hexes, then the worse-shaped.
    const std::vector<int>& hex_neighbours = vs.hex_shared_faces;
    for (const std::vector<Index>& cluster : vertex_connected_clusters(vs.surface, pinched)) {
      Index pick = kNone;
      auto worse = [&](Index a, Index b) {  // a is a better culprit than b
        const int sa = later_sheets(a), sb = later_sheets(b);
        if (sa != sb) return sa > sb;
        if (hex_neighbours[a] != hex_neighbours[b]) return hex_neighbours[a] < hex_neighbours[b];
        return shape_of(a) > shape_of(b);
      };
      for (Index f : cluster) {
        const Index h = vs.hex_owner[f];
        if (h != kNone && (pick == kNone || worse(h, pick))) pick = h;
      }
      if (pick != kNone)
        blamed_hexes.insert(pick);
      else
        problems.insert(problems.end(), cluster.begin(), cluster.end());
    }
    if (blamed_hexes.empty()) {
      // Only boundary facets are involved (e.g. a boundary vertex in the
      // middle of a fully covered region pinched by hexes): drop the hexes
      // that use anchored vertices of those facets.
      std::set<Index> vertices;
      for (Index f : problems)
        for (int k = 0; k < vs.surface.facets[f].size(); ++k) vertices.insert(vs.surface.facets[f].v[k]);
      for (Index h = 0; h < static_cast<Index>(kept.size()); ++h)
        for (Index v : kept[h])
          if (vertices.count(vs.hex_point_id[v])) blamed_hexes.insert(h);
    }
    HEXGAP_CHECK_MSG(!blamed_hexes.empty(), "a conflict on the void boundary that no hex causes");
    {
      // Hexes on later sheets are blamed first: a conflict they share with
      // first-sheet hexes drops them alone (still at least one per round).
      std::set<Index> later;
      for (Index h : blamed_hexes)
        if (later_sheets(h) > 0) later.insert(h);
      if (!later.empty()) blamed_hexes.swap(later);
    }
    std::vector<std::array<Index, 8>> rest;
    for (Index h = 0; h < static_cast<Index>(kept.size()); ++h)
      if (!blamed_hexes.count(h)) rest.push_back(kept[h]);
    st.dropped += kept.size() - rest.size();
    kept.swap(rest);
  }

  return st;
}

}  // namespace hexgap
