#include "robust/tet_mesh_checks.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

#include "kernel/cells.h"
#include "kernel/face_key.h"
#include "kernel/predicates.h"
#include "robust/self_intersection.h"
#include "robust/surface_topology.h"

namespace hexgap {

std::pair<Index, Index> find_duplicated_point(const std::vector<Vec3>& points, const std::vector<char>& used) {
  std::vector<Index> order;
  for (Index i = 0; i < static_cast<Index>(points.size()); ++i)
    if (used.empty() || used[i]) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](Index a, Index b) {
    int c = compare_lexicographic(points[a], points[b]);
    return c != 0 ? c < 0 : a < b;
  });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (compare_lexicographic(points[order[k - 1]], points[order[k]]) == 0) return {order[k - 1], order[k]};
  return {kNone, kNone};
}

std::size_t remove_unreferenced_vertices(TetMesh& mesh) {
  std::vector<Index> remap(mesh.points.size(), kNone);
  for (const auto& t : mesh.tets)
    for (Index v : t) remap[v] = 0;
  std::vector<Vec3> kept;
  for (std::size_t i = 0; i < remap.size(); ++i)
    if (remap[i] != kNone) {
      remap[i] = static_cast<Index>(kept.size());
      kept.push_back(mesh.points[i]);
    }
  const std::size_t removed = mesh.points.size() - kept.size();
  if (removed == 0) return 0;
  mesh.points = std::move(kept);
  for (auto& t : mesh.tets)
    for (Index& v : t) v = remap[v];
  // Tags on removed vertices are dropped with them.
  FeatureTags tags;
  for (std::size_t i = 0; i < mesh.tags.triangles.size(); ++i) {
    auto t = mesh.tags.triangles[i];
    if (remap[t[0]] == kNone || remap[t[1]] == kNone || remap[t[2]] == kNone) continue;
    tags.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
    tags.triangle_refs.push_back(mesh.tags.triangle_refs[i]);
  }
  for (std::size_t i = 0; i < mesh.tags.edges.size(); ++i) {
    auto e = mesh.tags.edges[i];
    if (remap[e[0]] == kNone || remap[e[1]] == kNone) continue;
    tags.edges.push_back({remap[e[0]], remap[e[1]]});
    tags.edge_refs.push_back(mesh.tags.edge_refs[i]);
  }
  for (std::size_t i = 0; i < mesh.tags.corners.size(); ++i) {
    if (remap[mesh.tags.corners[i]] == kNone) continue;
    tags.corners.push_back(remap[mesh.tags.corners[i]]);
    tags.corner_refs.push_back(mesh.tags.corner_refs[i]);
  }
  mesh.tags = std::move(tags);
  return removed;
}

Result<TetMeshCheckReport> check_and_normalise_tet_mesh(TetMesh& mesh, const std::string& source) {
  TetMeshCheckReport rep;
  auto fail = [&](const std::string& what) { return Error{source + ": " + what}; };
  if (mesh.tets.empty()) return fail("the mesh has no tetrahedra");
  if (mesh.tet_refs.size() != mesh.tets.size()) mesh.tet_refs.resize(mesh.tets.size(), 0);
  rep.tets = mesh.tets.size();
  // Before any predicate: indices in range and finite coordinates (the exact
  // predicates need finite input; a library caller may pass anything).
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    if (!is_finite(mesh.points[i]))
      return fail("vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (Index v : mesh.tets[t])
      if (v < 0 || static_cast<std::size_t>(v) >= mesh.points.size())
        return fail("tet " + std::to_string(t) + " refers to vertex " + std::to_string(v) + ", out of range (" +
                    std::to_string(mesh.points.size()) + " vertices)");

  std::size_t negative = 0;
  Index first_negative = kNone;
  for (Index t = 0; t < static_cast<Index>(mesh.tets.size()); ++t) {
    const auto& v = mesh.tets[t];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (v[i] == v[j]) return fail("tet " + std::to_string(t) + " has a repeated vertex " + std::to_string(v[i]));
    Sign s = orient3d(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]);
    if (s == Sign::Zero) return fail("tet " + std::to_string(t) + " is flat (zero volume, exact test)");
    if (s == Sign::Negative) {
      if (first_negative == kNone) first_negative = t;
      ++negative;
    }
  }
  if (negative == mesh.tets.size()) {
    for (auto& v : mesh.tets) std::swap(v[2], v[3]);
    rep.reoriented = true;
    rep.warnings.push_back("every tet was negatively oriented: all were flipped");
  } else if (negative > 0) {
    return fail("tet " + std::to_string(first_negative) + " is inverted (" + std::to_string(negative) + " of " +
                std::to_string(mesh.tets.size()) + " tets are negatively oriented)");
  }

  rep.unreferenced_vertices_removed = remove_unreferenced_vertices(mesh);
  if (rep.unreferenced_vertices_removed > 0)
    rep.warnings.push_back(std::to_string(rep.unreferenced_vertices_removed) + " unreferenced vertices were removed");
  auto [d0, d1] = find_duplicated_point(mesh.points, {});
  if (d0 != kNone)
    return fail("vertices " + std::to_string(d0) + " and " + std::to_string(d1) +
                " have identical coordinates (duplicated vertices: the mesh has a crack)");

  // Faces in more than two tets (checked before tet_face_neighbors relies on it).
  {
    const auto& topo = topology(CellType::Tet);
    std::unordered_map<FaceKey, int, FaceKeyHash> count;
    count.reserve(mesh.tets.size() * 2);
    for (Index t = 0; t < static_cast<Index>(mesh.tets.size()); ++t)
      for (int f = 0; f < 4; ++f) {
        std::array<Index, 3> ids{};
        for (int i = 0; i < 3; ++i) ids[i] = mesh.tets[t][topo.faces[f].v[i]];
        if (++count[make_key(ids)] > 2)
          return fail("face (" + std::to_string(ids[0]) + ", " + std::to_string(ids[1]) + ", " +
                      std::to_string(ids[2]) + ") of tet " + std::to_string(t) + " is shared by more than two tets");
      }
  }

  PolySurface boundary;
  boundary.points = mesh.points;
  for (const auto& t : tet_boundary_triangles(mesh)) boundary.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
  rep.boundary_triangles = boundary.facets.size();
  SurfaceTopology topo = analyse_surface_topology(boundary, 1);
  if (!topo.is_solid_boundary())
    return fail("the boundary is not a closed 2-manifold: " +
                (topo.problems.empty() ? std::string("?") : topo.problems[0]));
  auto pairs = intersecting_facet_pairs(boundary);
  if (!pairs.empty())
    return fail("the boundary intersects itself: " + std::to_string(pairs.size()) +
                " pairs of boundary triangles, e.g. (" + std::to_string(pairs[0].first) + ", " +
                std::to_string(pairs[0].second) + ")");
  return rep;
}

}  // namespace hexgap
