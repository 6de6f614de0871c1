#include "kernel/quality.h"

#include <algorithm>
#include <cmath>

namespace hexgap {

double scaled_jacobian(const CellMesh& mesh, CellType t, std::size_t i) {
  const Index* v = mesh.cell(t, i);
  const CellTopology& topo = topology(t);
  double worst = 1.0;
  for (int c = 0; c < topo.corner_tet_count; ++c) {
    const auto& ct = topo.corner_tets[c];
    Vec3 o = mesh.points[v[ct[0]]];
    Vec3 e1 = mesh.points[v[ct[1]]] - o, e2 = mesh.points[v[ct[2]]] - o, e3 = mesh.points[v[ct[3]]] - o;
    double l = norm(e1) * norm(e2) * norm(e3);
    double sj = l > 0 ? dot(e1, cross(e2, e3)) / l : 0.0;
    if (t == CellType::Tet) sj *= std::sqrt(2.0);
    worst = std::min(worst, sj);
  }
  return std::clamp(worst, -1.0, 1.0);
}

}  // namespace hexgap
