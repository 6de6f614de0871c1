#include "algorithms/boundary/restrict.h"

#include <algorithm>
#include <cmath>

#include "kernel/cells.h"

namespace hexgap {
namespace {

double snapped(double x) {
  const double r = std::round(x);
  return std::fabs(x - r) <= kSnapToInteger ? r : x;
}

}  // namespace

std::vector<BoundaryParam> restrict_to_boundary(const TetMesh& mesh, const Parameterization& param) {
  const auto nb = tet_face_neighbors(mesh);
  const auto& topo = topology(CellType::Tet);
  std::vector<BoundaryParam> out;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      if (nb[t][f] != kNone) continue;
      BoundaryParam b;
      std::array<int, 3> corner{};
      for (int i = 0; i < 3; ++i) {
        corner[i] = topo.faces[f].v[i];
        b.triangle[i] = mesh.tets[t][corner[i]];
      }
      b.tet = static_cast<Index>(t);
      out.push_back(b);
      BoundaryParam& r = out.back();
      if (t >= param.size() || !param.facet_valid[t][f]) continue;
      std::array<std::array<double, 3>, 3> q{};
      bool finite = true;
      for (int i = 0; i < 3; ++i)
        for (int a = 0; a < 3; ++a) {
          q[i][a] = snapped(param.corners[t][corner[i]][a]);
          finite = finite && std::isfinite(q[i][a]);
        }
      if (!finite) continue;
      int constant_axes = 0, axis = -1;
      for (int a = 0; a < 3; ++a)
        if (q[0][a] == q[1][a] && q[1][a] == q[2][a] && q[0][a] == std::round(q[0][a])) {
          ++constant_axes;
          axis = a;
        }
      if (constant_axes != 1) continue;
      bool bounded = true;
      for (int a = 0; a < 3; ++a) {
        const double lo = std::min({q[0][a], q[1][a], q[2][a]}), hi = std::max({q[0][a], q[1][a], q[2][a]});
        bounded = bounded && hi - lo <= kMaxCellsAcross;
      }
      if (!bounded) continue;
      r.valid = true;
      r.axis = axis;
      r.level = q[0][axis];
      for (int i = 0; i < 3; ++i) r.uv[i] = drop_axis(q[i], axis);
    }
  return out;
}

bool BoundarySeams::map(Index from, Index to, GridMap& out) const {
  if (from == to) {
    out = GridMap{};
    return true;
  }
  if (to < 0 || to >= static_cast<Index>(edges.size())) return false;
  for (const BoundaryEdgeTransition& e : edges[to])
    if (e.neighbor == from && e.related) {
      out = e.map;
      return true;
    }
  return false;
}

BoundarySeams boundary_seams(const TetMesh& mesh, const Transitions& transitions,
                             const std::vector<BoundaryParam>& param) {
  std::vector<std::array<Index, 3>> triangles;
  std::vector<Index> tets;
  for (const BoundaryParam& b : param) {
    triangles.push_back(b.triangle);
    tets.push_back(b.tet);
  }
  BoundarySeams s;
  s.edges = boundary_edge_transitions(mesh, transitions, triangles, tets);
  s.singular_vertex = transitions.on_singular_edge;
  return s;
}

std::array<double, 2> drop_axis(const UVW& x, int axis) {
  std::array<double, 2> uv{};
  int k = 0;
  for (int a = 0; a < 3; ++a)
    if (a != axis) uv[k++] = x[a];
  return uv;
}

UVW lift(const BoundaryParam& p, const std::array<double, 2>& uv) {
  UVW x{};
  int k = 0;
  for (int a = 0; a < 3; ++a) x[a] = a == p.axis ? p.level : uv[k++];
  return x;
}

}  // namespace hexgap
