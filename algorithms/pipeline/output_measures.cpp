#include "algorithms/pipeline/output_measures.h"

namespace hexgap {

OutputShares output_shares(const CellMeshValidation& v) {
  OutputShares s;
  const double hex = v.volume_by_type[static_cast<int>(CellType::Hex)];
  s.hex_volume = v.total_volume > 0 ? hex / v.total_volume : 0;
  s.boundary_quad_area = v.boundary_quad_area_share();
  return s;
}

}  // namespace hexgap
