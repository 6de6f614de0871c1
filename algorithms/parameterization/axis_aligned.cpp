#include "algorithms/parameterization/axis_aligned.h"

#include <algorithm>
#include <cmath>

#include "kernel/check.h"

namespace hexgap {

Parameterization axis_aligned_parameterization(const TetMesh& mesh, double hex_edge) {
  HEXGAP_CHECK(hex_edge > 0 && std::isfinite(hex_edge));
  BoundingBox box;
  for (const Vec3& p : mesh.points) box.add(p);
  // Per axis, a whole number of cells across the bounding box (the edge
  // closest to hex_edge), so the box's faces lie on integer isovalues.
  double step[3];
  for (int a = 0; a < 3; ++a) {
    const double extent = box.max[a] - box.min[a];
    const double cells = std::max(1.0, std::round(extent / hex_edge));
    step[a] = extent > 0 ? extent / cells : hex_edge;
  }
  Parameterization out;
  out.corners.reserve(mesh.tets.size());
  for (const auto& t : mesh.tets) {
    std::array<UVW, 4> c;
    for (int k = 0; k < 4; ++k) {
      const Vec3 q = mesh.points[t[k]] - box.min;
      c[k] = {q.x / step[0], q.y / step[1], q.z / step[2]};
    }
    out.corners.push_back(c);
    out.facet_valid.push_back({1, 1, 1, 1});
  }
  return out;
}

}  // namespace hexgap
