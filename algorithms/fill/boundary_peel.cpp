#include "algorithms/fill/boundary_peel.h"

#include <algorithm>
#include <map>
#include <set>

#include "kernel/cells.h"
#include "kernel/exact_volume.h"
#include "kernel/face_key.h"
#include "kernel/quality.h"
#include "robust/hausdorff.h"
#include "robust/quality_checks.h"
#include "robust/tet_store.h"

namespace hexgap {

namespace {

using Triangle = std::array<Index, 3>;

FaceKey key_of(const Triangle& t) { return make_key(t); }

FaceKey edge_key(Index a, Index b) { return make_key(std::array<Index, 2>{a, b}); }

// The mesh's incidences the conditions read: how many cells use each vertex
// and each edge (every cell type), and the output boundary's facets.
struct Incidence {
  std::vector<int> cells_at_vertex;
  std::map<FaceKey, int> cells_at_edge;
  std::map<FaceKey, int> boundary_facets_at_edge;
  std::vector<int> boundary_facets_at_vertex;
  std::map<FaceKey, int> tets_at_face;
  std::map<FaceKey, int> boundary_triangles;  // -> its tag
};

Incidence incidence(const CellMesh& m) {
  Incidence in;
  in.cells_at_vertex.assign(m.points.size(), 0);
  in.boundary_facets_at_vertex.assign(m.points.size(), 0);
  for (int type = 0; type < kCellTypeCount; ++type) {
    const CellType ct = static_cast<CellType>(type);
    const CellTopology& topo = topology(ct);
    for (std::size_t i = 0; i < m.block(ct).size(); ++i) {
      const Index* c = m.cell(ct, i);
      for (int k = 0; k < vertex_count(ct); ++k) ++in.cells_at_vertex[c[k]];
      std::set<FaceKey> edges;
      for (int f = 0; f < topo.face_count; ++f)
        for (int k = 0; k < topo.faces[f].size; ++k)
          edges.insert(edge_key(c[topo.faces[f].v[k]], c[topo.faces[f].v[(k + 1) % topo.faces[f].size]]));
      for (const FaceKey& e : edges) ++in.cells_at_edge[e];
      if (ct == CellType::Tet)
        for (int k = 0; k < 4; ++k) ++in.tets_at_face[key_of({c[(k + 1) % 4], c[(k + 2) % 4], c[(k + 3) % 4]})];
    }
  }
  // The fill lists boundary triangles only (its hybrid interface is quads).
  // Every quad counts as a boundary facet here, the interface's too: that
  // only refuses more.
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Triangle& tr = m.triangles[t];
    in.boundary_triangles[key_of(tr)] = t < m.triangle_refs.size() ? m.triangle_refs[t] : 0;
    for (int k = 0; k < 3; ++k) {
      ++in.boundary_facets_at_vertex[tr[k]];
      ++in.boundary_facets_at_edge[edge_key(tr[k], tr[(k + 1) % 3])];
    }
  }
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    for (int k = 0; k < 4; ++k) {
      ++in.boundary_facets_at_vertex[m.quads[q][k]];
      ++in.boundary_facets_at_edge[edge_key(m.quads[q][k], m.quads[q][(k + 1) % 4])];
    }
  }
  return in;
}

// The peel of one tet: its boundary faces go, its other faces (reversed:
// they now face out of the mesh) come, when every condition of the header
// holds.
// `tag`: the first boundary face's, which the new faces take.
bool peel(const CellMesh& m, const Tet& t, const Incidence& in, double slack, std::vector<Triangle>& gone,
          std::vector<Triangle>& come, int& tag) {
  std::vector<int> on_boundary, inside;
  for (int k = 0; k < 4; ++k) {
    const Triangle f{t[kTetOutwardFace[k][0]], t[kTetOutwardFace[k][1]], t[kTetOutwardFace[k][2]]};
    const FaceKey key = key_of(f);
    if (const auto b = in.boundary_triangles.find(key); b != in.boundary_triangles.end()) {
      if (gone.empty()) tag = b->second;
      on_boundary.push_back(k);
      gone.push_back(f);
    } else {
      auto it = in.tets_at_face.find(key);
      if (it == in.tets_at_face.end() || it->second != 2) return false;  // against a hex, pyramid or prism
      inside.push_back(k);
      come.push_back({f[0], f[2], f[1]});
    }
  }
  if (on_boundary.size() == 2) {
    // The boundary faces share the edge of the two corners they both hold;
    // the new faces share the edge of the two they are opposite.
    const Index a = t[on_boundary[0]], b = t[on_boundary[1]];
    Index c = kNone, d = kNone;
    for (Index v : t)
      if (v != a && v != b) (c == kNone ? c : d) = v;
    if (in.cells_at_edge.at(edge_key(c, d)) != 1) return false;
    if (in.boundary_facets_at_edge.count(edge_key(a, b))) return false;
  } else if (on_boundary.size() == 1) {
    // The corner off the boundary joins it, its three faces around it.
    if (in.boundary_facets_at_vertex[t[on_boundary[0]]] != 0) return false;
  } else if (on_boundary.size() == 3) {
    const Index apex = t[inside[0]];
    if (in.cells_at_vertex[apex] != 1 || in.boundary_facets_at_vertex[apex] != 3) return false;
  } else {
    return false;
  }
  PolySurface before, after;
  before.points = after.points = m.points;
  for (const Triangle& f : gone) before.facets.push_back(Facet::triangle(f[0], f[1], f[2]));
  for (const Triangle& f : come) after.facets.push_back(Facet::triangle(f[0], f[1], f[2]));
  // The old and new faces cross along lines where a face's subdivision
  // must get below `slack` to be proven: deeper than the default.
  HausdorffOptions deep;
  deep.max_depth = 16;
  return certify_hausdorff(before, after, slack, deep).certified;
}

}  // namespace

PeelStats peel_flat_boundary_tets(CellMesh& m, double slack) {
  PeelStats stats;
  if (!(slack > 0)) return stats;
  CellBlock& block = m.block(CellType::Tet);
  std::vector<std::size_t> flat;
  for (std::size_t t = 0; t < block.size(); ++t)
    if (scaled_jacobian(m, CellType::Tet, t) < kFlatTetJacobian) flat.push_back(t);
  if (flat.empty()) return stats;
  const Incidence in = incidence(m);
  std::vector<char> used(m.points.size(), 0), peeled(block.size(), 0);
  std::set<FaceKey> gone_keys;
  std::vector<std::pair<Triangle, int>> added;
  for (std::size_t t : flat) {
    const Index* q = m.cell(CellType::Tet, t);
    const Tet tet{q[0], q[1], q[2], q[3]};
    if (std::any_of(tet.begin(), tet.end(), [&](Index v) { return used[v] != 0; })) continue;
    std::vector<Triangle> gone, come;
    int tag = 0;
    if (!peel(m, tet, in, slack, gone, come, tag)) continue;
    for (Index v : tet) used[v] = 1;
    for (const Triangle& f : gone) gone_keys.insert(key_of(f));
    for (const Triangle& f : come) added.push_back({f, tag});
    peeled[t] = 1;
    ++stats.peeled;
    stats.volume += tet_volume(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]);
  }
  if (stats.peeled == 0) return stats;
  CellBlock kept;
  for (std::size_t t = 0; t < block.size(); ++t) {
    if (peeled[t]) continue;
    const Index* q = m.cell(CellType::Tet, t);
    kept.vertices.insert(kept.vertices.end(), q, q + 4);
    kept.refs.push_back(block.refs[t]);
  }
  block = std::move(kept);
  std::vector<Triangle> triangles;
  std::vector<int> refs;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    if (gone_keys.count(key_of(m.triangles[i]))) continue;
    triangles.push_back(m.triangles[i]);
    refs.push_back(i < m.triangle_refs.size() ? m.triangle_refs[i] : 0);
  }
  for (const auto& [f, tag] : added) {
    triangles.push_back(f);
    refs.push_back(tag);
  }
  m.triangles = std::move(triangles);
  m.triangle_refs = std::move(refs);
  return stats;
}

}  // namespace hexgap
