#include "algorithms/pipeline/output_measures.h"

#include "kernel/quality.h"
#include "robust/cell_mesh_checks.h"

namespace hexgap {

double boundary_quad_area_share(const CellMesh& mesh) {
  ValidationOptions vo;
  vo.allow_hybrid = true;
  vo.check_self_intersection = false;
  return validate_cell_mesh(mesh, vo).boundary_quad_area_share();
}

double hex_volume_share(const CellMesh& mesh) {
  double hex = 0, total = 0;
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    const CellType t = static_cast<CellType>(ti);
    for (std::size_t i = 0; i < mesh.block(t).size(); ++i) {
      const double v = cell_volume(mesh, t, i);
      total += v;
      if (t == CellType::Hex) hex += v;
    }
  }
  return total > 0 ? hex / total : 0;
}

}  // namespace hexgap
