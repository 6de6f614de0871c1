#include "robust/reference/cgal_hausdorff.h"

// CGAL 5.5's distance.h needs the kernel's global functions declared first.
#include "kernel/kernel.h"

#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Surface_mesh.h>

namespace hexgap::reference {
namespace {
using Mesh = CGAL::Surface_mesh<cgal::Point3>;
Mesh to_mesh(const PolySurface& s) {
  Mesh m;
  std::vector<Mesh::Vertex_index> vh;
  for (const Vec3& p : s.points) vh.push_back(m.add_vertex(cgal::to_cgal(p)));
  for (const Facet& f : s.facets) {
    m.add_face(vh[f.v[0]], vh[f.v[1]], vh[f.v[2]]);
    if (f.size() == 4) m.add_face(vh[f.v[0]], vh[f.v[2]], vh[f.v[3]]);
  }
  return m;
}
}  // namespace

double cgal_bounded_error_hausdorff(const PolySurface& a, const PolySurface& b, double error_bound) {
  Mesh ma = to_mesh(a), mb = to_mesh(b);
  return CGAL::Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_distance<CGAL::Parallel_if_available_tag>(
      ma, mb, error_bound);
}

}  // namespace hexgap::reference
