#include "algorithms/parameterization/axis_aligned.h"

#include <cmath>

#include "kernel/check.h"

namespace hexgap {

Parameterization axis_aligned_parameterization(const TetMesh& mesh, double hex_edge) {
  HEXGAP_CHECK(hex_edge > 0 && std::isfinite(hex_edge));
  BoundingBox box;
  for (const Vec3& p : mesh.points) box.add(p);
  Parameterization out;
  out.corners.reserve(mesh.tets.size());
  for (const auto& t : mesh.tets) {
    std::array<UVW, 4> c;
    for (int k = 0; k < 4; ++k) {
      const Vec3 q = mesh.points[t[k]] - box.min;
      c[k] = {q.x / hex_edge, q.y / hex_edge, q.z / hex_edge};
    }
    out.corners.push_back(c);
    out.facet_valid.push_back({1, 1, 1, 1});
  }
  return out;
}

}  // namespace hexgap
