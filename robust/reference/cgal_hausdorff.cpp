#include "robust/reference/cgal_hausdorff.h"

// CGAL 5.5's distance.h needs the kernel's global functions declared first.
#include "kernel/kernel.h"

#include <CGAL/Polygon_mesh_processing/distance.h>
#include "robust/reference/cgal_surface_mesh.h"

namespace hexgap::reference {

double cgal_bounded_error_hausdorff(const PolySurface& a, const PolySurface& b, double error_bound) {
  SurfaceMesh ma = to_surface_mesh(a), mb = to_surface_mesh(b);
  return CGAL::Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_distance<CGAL::Parallel_if_available_tag>(
      ma, mb, error_bound);
}

}  // namespace hexgap::reference
