#include "algorithms/pipeline/mesh_options.h"

#include <algorithm>
#include <cmath>

namespace hexgap {

double default_hex_size(double volume, double diagonal) {
  const double h = std::cbrt(std::fabs(volume) / kDefaultCells);
  return std::isfinite(h) ? std::max(h, kMinDefaultHexSize * diagonal) : kMinDefaultHexSize * diagonal;
}

double default_hausdorff(double hex_size, double diagonal) {
  return std::max(kDefaultHausdorff * diagonal, kDefaultHausdorffCells * std::max(hex_size, 0.0));
}

// Measured, bunny at --size 1.2%: 85.1% of the volume in hexes with 4% tets,
// 91.1% with 1.6%, 91.2% with 1.2%.
TetgenOptions tetgen_options(const MeshOptions& options, const std::vector<Vec3>& points) {
  BoundingBox box;
  for (const Vec3& p : points) box.add(p);
  TetgenOptions to;
  // (Within 0.1% of the 4% the default stays exactly diagonal / 25, so that
  // --size 3% and the default give one TetGen call.)
  const double coarse = box.diagonal() / 25.0, follow = 4.0 / 3.0 * options.hex_size;
  to.max_edge =
      options.tet_size > 0 ? options.tet_size : (options.hex_size > 0 && follow < 0.999 * coarse ? follow : coarse);
  to.radius_edge = options.radius_edge;
  to.limits = options.limits;
  return to;
}

}  // namespace hexgap
