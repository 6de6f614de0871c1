#include "algorithms/tetrahedralize/bridge_split.h"

#include <algorithm>
#include <set>

#include "kernel/check.h"
#include "kernel/predicates.h"

namespace hexgap {
namespace {

using Edge = std::array<Index, 2>;

Edge edge(Index a, Index b) { return {std::min(a, b), std::max(a, b)}; }

// Interior edges (on no boundary triangle) with both ends on the boundary, sorted.
std::vector<Edge> bridging_edges(const TetMesh& mesh) {
  std::vector<char> on_boundary(mesh.points.size(), 0);
  std::set<Edge> boundary_edges;
  for (const auto& t : tet_boundary_triangles(mesh))
    for (int i = 0; i < 3; ++i) {
      on_boundary[t[i]] = 1;
      boundary_edges.insert(edge(t[i], t[(i + 1) % 3]));
    }
  std::vector<Edge> out;
  for (const Edge& e : tet_mesh_edges(mesh))
    if (on_boundary[e[0]] && on_boundary[e[1]] && !boundary_edges.count(e)) out.push_back(e);
  return out;
}

// The tets of a vertex, appended to as tets are added (a tet listed for a
// vertex it no longer has is skipped by the reader).
class VertexStars {
 public:
  explicit VertexStars(const TetMesh& mesh) : stars_(mesh.points.size()) {
    for (Index t = 0; t < static_cast<Index>(mesh.tets.size()); ++t)
      for (Index v : mesh.tets[t]) stars_[v].push_back(t);
  }
  void add(Index v, Index t) {
    if (v >= static_cast<Index>(stars_.size())) stars_.resize(v + 1);
    stars_[v].push_back(t);
  }
  // The tets holding both a and b now.
  std::vector<Index> around(const TetMesh& mesh, Index a, Index b) const {
    std::vector<Index> out;
    for (Index t : stars_[a]) {
      const auto& c = mesh.tets[t];
      const bool has_a = std::find(c.begin(), c.end(), a) != c.end();
      const bool has_b = std::find(c.begin(), c.end(), b) != c.end();
      if (has_a && has_b) out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  std::vector<std::vector<Index>> stars_;
};

// Tet c with vertex `from` replaced by the point m.
bool positive_with(const TetMesh& mesh, const std::array<Index, 4>& c, Index from, const Vec3& m) {
  std::array<Vec3, 4> p;
  for (int i = 0; i < 4; ++i) p[i] = c[i] == from ? m : mesh.points[c[i]];
  return orient3d(p[0], p[1], p[2], p[3]) == Sign::Positive;
}

}  // namespace

// Exact (orient3d) on every new tet; the midpoint itself is a rounded
// construction.
BridgeSplitStats split_boundary_bridges(TetMesh& mesh) {
  BridgeSplitStats st;
  const std::vector<Edge> bridges = bridging_edges(mesh);
  if (bridges.empty()) return st;
  VertexStars stars(mesh);
  if (mesh.tet_refs.size() != mesh.tets.size()) mesh.tet_refs.resize(mesh.tets.size(), 0);
  for (const Edge& e : bridges) {
    const Index a = e[0], b = e[1];
    const std::vector<Index> ring = stars.around(mesh, a, b);
    HEXGAP_CHECK(!ring.empty());
    const Vec3 m = 0.5 * (mesh.points[a] + mesh.points[b]);
    const bool fits = std::all_of(ring.begin(), ring.end(), [&](Index t) {
      return positive_with(mesh, mesh.tets[t], a, m) && positive_with(mesh, mesh.tets[t], b, m);
    });
    if (!fits) {
      ++st.edges_kept;
      continue;
    }
    const Index mi = static_cast<Index>(mesh.points.size());
    mesh.points.push_back(m);
    for (Index t : ring) {
      std::array<Index, 4> half = mesh.tets[t];  // a -> m
      std::replace(half.begin(), half.end(), a, mi);
      std::replace(mesh.tets[t].begin(), mesh.tets[t].end(), b, mi);  // t keeps a, b -> m
      const Index fresh = static_cast<Index>(mesh.tets.size());
      mesh.tets.push_back(half);
      mesh.tet_refs.push_back(mesh.tet_refs[t]);
      for (Index v : half) stars.add(v, fresh);
      stars.add(mi, t);
      ++st.tets_added;
    }
    ++st.edges_split;
  }
  return st;
}

}  // namespace hexgap
