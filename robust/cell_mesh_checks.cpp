#include "robust/cell_mesh_checks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "kernel/contact.h"
#include "kernel/face_key.h"
#include "kernel/hex_jacobian.h"
#include "kernel/predicates.h"
#include "robust/self_intersection.h"
#include "robust/surface_topology.h"

namespace hexgap {

bool CellMeshValidation::valid() const {
  return std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.passed; });
}

const CheckResult* CellMeshValidation::find(const std::string& id) const {
  for (const auto& c : checks)
    if (c.id == id) return &c;
  return nullptr;
}

namespace {

std::string cell_name(CellType t, std::size_t i) { return std::string(cell_type_name(t)) + " " + std::to_string(i); }

struct OrientedFace {
  std::array<Index, 4> v;  // as seen from the owning cell (outward)
  int size;
  CellType type;
  std::size_t cell;
};

// True when the two face loops are the same cycle traversed in opposite directions.
bool opposite(const OrientedFace& a, const OrientedFace& b) {
  int n = a.size;
  for (int s = 0; s < n; ++s) {
    bool ok = true;
    for (int k = 0; k < n && ok; ++k) ok = a.v[k] == b.v[(s - k + n) % n];
    if (ok) return true;
  }
  return false;
}

}  // namespace

namespace {
// Every vertex coordinate finite; the failing check names the first ones.
// The exact predicates are defined on finite values only, so a mesh that
// fails it is judged by this check alone.
CheckResult finite_vertices(const CellMesh& mesh, std::size_t max_examples) {
  CheckResult finite("vertices.finite", "every vertex coordinate is a finite number");
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const Vec3& p = mesh.points[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) continue;
    ++finite.count;
    finite.passed = false;
    if (finite.examples.size() < max_examples)
      finite.examples.push_back("vertex " + std::to_string(i) + " (" + std::to_string(p.x) + ", " +
                                std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
  }
  return finite;
}
}  // namespace

CellMeshValidation validate_cell_mesh(const CellMesh& mesh, const ValidationOptions& opt) {
  CellMeshValidation out;
  out.checks.push_back(finite_vertices(mesh, opt.max_examples));
  if (!out.checks.back().passed) {
    out.finite_vertices = false;
    for (int ti = 0; ti < kCellTypeCount; ++ti) out.cells_by_type[ti] = mesh.block(static_cast<CellType>(ti)).size();
    return out;
  }
  auto add_example = [&](CheckResult& c, std::string what) {
    ++c.count;
    c.passed = false;
    if (c.examples.size() < opt.max_examples) c.examples.push_back(std::move(what));
  };
  const Index np = static_cast<Index>(mesh.points.size());

  CheckResult indices("cells.indices", "every vertex index refers to an existing vertex");
  CheckResult degenerate("cells.degenerate", "no cell has a repeated vertex");
  CheckResult positive("cells.positive", "every corner tet of every cell is strictly positive (exact orient3d)");
  CheckResult jacobian("cells.hex_jacobian",
                       "every hex's trilinear Jacobian is proven positive everywhere (exact Bernstein bound)");
  CheckResult duplicated("cells.duplicated", "no two cells on the same vertex set");
  std::set<std::vector<Index>> cell_keys;
  std::vector<char> used(mesh.points.size(), 0);
  std::vector<OrientedFace> faces;
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    CellType t = static_cast<CellType>(ti);
    const int nv = vertex_count(t);
    const CellTopology& topo = topology(t);
    for (std::size_t i = 0; i < mesh.block(t).size(); ++i) {
      const Index* v = mesh.cell(t, i);
      bool in_range = std::all_of(v, v + nv, [&](Index x) { return x >= 0 && x < np; });
      if (!in_range) {
        add_example(indices, cell_name(t, i));
        continue;
      }
      ++out.cells_by_type[ti];
      for (int k = 0; k < nv; ++k) used[v[k]] = 1;
      bool repeated = false;
      for (int a = 0; a < nv; ++a)
        for (int b = a + 1; b < nv; ++b) repeated |= v[a] == v[b];
      if (repeated) {
        add_example(degenerate, cell_name(t, i));
        continue;
      }
      {
        std::vector<Index> sorted(v, v + nv);
        std::sort(sorted.begin(), sorted.end());
        sorted.push_back(-1 - ti);  // the type is part of the key
        if (!cell_keys.insert(std::move(sorted)).second)
          add_example(duplicated, cell_name(t, i) + " repeats an earlier cell");
      }
      bool corners_ok = true;
      for (int c = 0; c < topo.corner_tet_count; ++c) {
        const auto& ct = topo.corner_tets[c];
        if (orient3d(mesh.points[v[ct[0]]], mesh.points[v[ct[1]]], mesh.points[v[ct[2]]], mesh.points[v[ct[3]]]) !=
            Sign::Positive) {
          add_example(positive, cell_name(t, i) + " (corner " + std::to_string(ct[0]) + ")");
          corners_ok = false;
          break;
        }
      }
      if (t == CellType::Hex && corners_ok) {
        std::array<Vec3, 8> P;
        for (int k = 0; k < 8; ++k) P[k] = mesh.points[v[k]];
        JacobianVerdict jv = hex_jacobian_verdict(P, 5);
        if (jv == JacobianVerdict::NotPositive)
          add_example(jacobian, cell_name(t, i) + " (Jacobian <= 0 inside, although its corner tets are positive)");
        else if (jv == JacobianVerdict::Unknown)
          add_example(jacobian, cell_name(t, i) + " (positivity not proven within 5 subdivisions)");
      }
      double vol = cell_volume(mesh, t, i);
      out.volume_by_type[ti] += vol;
      out.total_volume += vol;
      for (int f = 0; f < topo.face_count; ++f) {
        OrientedFace of{{kNone, kNone, kNone, kNone}, topo.faces[f].size, t, i};
        for (int k = 0; k < of.size; ++k) of.v[k] = v[topo.faces[f].v[k]];
        faces.push_back(of);
      }
    }
  }
  out.unreferenced_vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
  CheckResult dup_vertices("vertices.duplicated", "no two used vertices at identical coordinates (a crack)");
  {
    std::vector<Index> order;
    for (Index i = 0; i < np; ++i)
      if (used[i]) order.push_back(i);
    std::sort(order.begin(), order.end(), [&](Index a, Index b) {
      int c = compare_lexicographic(mesh.points[a], mesh.points[b]);
      return c != 0 ? c < 0 : a < b;
    });
    for (std::size_t k = 1; k < order.size(); ++k)
      if (compare_lexicographic(mesh.points[order[k - 1]], mesh.points[order[k]]) == 0)
        add_example(dup_vertices, "vertices " + std::to_string(order[k - 1]) + " and " + std::to_string(order[k]));
  }

  CheckResult matching("faces.matching", "each face is shared by at most two cells, with opposite orientations");
  std::unordered_map<FaceKey, std::vector<std::size_t>, FaceKeyHash> by_key;
  by_key.reserve(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) by_key[make_key(faces[f].v, faces[f].size)].push_back(f);
  std::vector<std::size_t> boundary;
  for (auto& [key, list] : by_key) {
    if (list.size() == 1) {
      boundary.push_back(list[0]);
    } else if (list.size() > 2) {
      add_example(matching, "face of " + cell_name(faces[list[0]].type, faces[list[0]].cell) + " is shared by " +
                                std::to_string(list.size()) + " cells");
    } else if (!opposite(faces[list[0]], faces[list[1]])) {
      add_example(matching, "face between " + cell_name(faces[list[0]].type, faces[list[0]].cell) + " and " +
                                cell_name(faces[list[1]].type, faces[list[1]].cell) +
                                " has the same orientation on both sides");
    }
  }
  std::sort(boundary.begin(), boundary.end());

  // Hybrid interfaces: a boundary quad whose two triangles (either diagonal)
  // are boundary triangles of other cells, oriented oppositely.
  CheckResult hybrid("faces.hybrid", "no quad face is matched by two triangles (allowed with --allow-hybrid)");
  std::map<std::array<Index, 3>, std::size_t> tri_by_cycle;  // canonical rotation -> face
  auto canonical = [](Index a, Index b, Index c) {
    std::array<Index, 3> t{a, b, c};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  for (std::size_t f : boundary)
    if (faces[f].size == 3) tri_by_cycle[canonical(faces[f].v[0], faces[f].v[1], faces[f].v[2])] = f;
  std::vector<char> absorbed(faces.size(), 0);
  for (std::size_t f : boundary) {
    if (faces[f].size != 4) continue;
    const auto& q = faces[f].v;
    for (int d = 0; d < 2; ++d) {
      // Triangles of quad (q0..q3) along diagonal q_d - q_{d+2}, reversed orientation.
      Index a = q[d], b = q[(d + 1) % 4], c = q[(d + 2) % 4], e = q[(d + 3) % 4];
      auto t1 = tri_by_cycle.find(canonical(a, c, b));
      auto t2 = tri_by_cycle.find(canonical(a, e, c));
      if (t1 != tri_by_cycle.end() && t2 != tri_by_cycle.end() && !absorbed[t1->second] && !absorbed[t2->second]) {
        absorbed[f] = absorbed[t1->second] = absorbed[t2->second] = 1;
        ++out.hybrid_interfaces;
        if (!opt.allow_hybrid)
          add_example(hybrid, "quad face of " + cell_name(faces[f].type, faces[f].cell) + " against two triangles");
        break;
      }
    }
  }

  PolySurface surf;
  surf.points = mesh.points;
  std::set<std::size_t> hexes_on_boundary;
  for (std::size_t f : boundary) {
    if (absorbed[f]) continue;
    const auto& v = faces[f].v;
    surf.facets.push_back(faces[f].size == 3 ? Facet::triangle(v[0], v[1], v[2]) : Facet::quad(v[0], v[1], v[2], v[3]));
    const bool in_range = std::all_of(v.begin(), v.begin() + faces[f].size, [&](Index i) { return i >= 0 && i < np; });
    if (!in_range) continue;
    // Area of the face (a quad as its two triangles from corner 0; floating, a measure).
    double area = 0;
    for (int k = 1; k + 1 < faces[f].size; ++k)
      area += 0.5 * norm(cross(mesh.points[v[k]] - mesh.points[v[0]], mesh.points[v[k + 1]] - mesh.points[v[0]]));
    if (!std::isfinite(area)) continue;
    out.boundary_area += area;
    if (faces[f].size == 4) out.boundary_quad_area += area;
    if (faces[f].type == CellType::Hex) hexes_on_boundary.insert(faces[f].cell);
  }
  out.hexes_on_boundary = hexes_on_boundary.size();
  out.boundary_triangles = surf.triangle_count();
  out.boundary_quads = surf.quad_count();
  CheckResult manifold("boundary.manifold", "the boundary is a closed, oriented 2-manifold");
  SurfaceTopology topo = analyse_surface_topology(surf, opt.max_examples);
  out.components = topo.components;
  out.boundary_euler_characteristic = topo.euler_characteristic;
  if (surf.facets.empty()) add_example(manifold, "the mesh has no boundary faces (no cells)");
  if (!topo.is_solid_boundary()) {
    std::size_t n = topo.border_edges + topo.nonmanifold_edges + topo.nonmanifold_vertices + topo.misoriented_edges +
                    topo.repeated_vertex_facets + topo.degenerate_facets + topo.duplicated_facets;
    manifold.passed = false;
    manifold.count = n;
    manifold.examples = topo.problems;
  }
  CheckResult selfx("boundary.self_intersection", "no two boundary faces intersect (exact, both quad diagonals)");
  CheckResult hanging("faces.hanging",
                      "no vertex lies on a boundary face or edge that does not use it (hanging vertex)");
  if (opt.check_self_intersection && !surf.facets.empty()) {
    std::set<Index> hanging_vertices;
    for (auto [a, b] : intersecting_facet_pairs(surf)) {
      add_example(selfx, a == b ? "boundary face " + std::to_string(a) + " is degenerate"
                                : "boundary faces " + std::to_string(a) + " and " + std::to_string(b));
      for (auto [f, g] : {std::make_pair(a, b), std::make_pair(b, a)}) {
        if (f == g) continue;
        const Facet& F = surf.facets[f];
        const Facet& G = surf.facets[g];
        for (int k = 0; k < F.size(); ++k) {
          Index x = F.v[k];
          if (std::find(G.v.begin(), G.v.begin() + G.size(), x) != G.v.begin() + G.size()) continue;
          for (int d = 0; d + 2 < G.size() + (G.size() == 4 ? 1 : 0); ++d) {
            // triangles of G: (0,1,2),(0,2,3) and, for quads, (1,2,3)
            int i0 = d == 2 ? 1 : 0, i1 = d == 2 ? 2 : d + 1, i2 = d == 2 ? 3 : d + 2;
            if (point_on_triangle(surf.points[x], surf.points[G.v[i0]], surf.points[G.v[i1]], surf.points[G.v[i2]]) &&
                hanging_vertices.insert(x).second)
              add_example(hanging, "vertex " + std::to_string(x) + " lies on boundary face " + std::to_string(g));
          }
        }
      }
    }
  }
  for (CheckResult* c : {&indices, &degenerate, &duplicated, &positive, &jacobian, &dup_vertices, &matching, &hybrid,
                         &hanging, &manifold, &selfx})
    out.checks.push_back(std::move(*c));
  out.boundary = std::move(surf);
  return out;
}

}  // namespace hexgap
