// Reference: CGAL::Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_distance
// on two closed triangle surfaces (benchmark oracle; quads split 0-2).
#pragma once
#include "kernel/surface.h"

namespace hexgap::reference {

// The symmetric Hausdorff distance within `error_bound`, as CGAL computes it.
double cgal_bounded_error_hausdorff(const PolySurface& a, const PolySurface& b, double error_bound);

}  // namespace hexgap::reference
