// Internal to robust/reference: a PolySurface as a CGAL::Surface_mesh (quads
// split along 0-2). Precondition: manifold and oriented (add_face must succeed).
#pragma once
#include <CGAL/Surface_mesh.h>

#include "kernel/kernel.h"
#include "kernel/surface.h"

namespace hexgap::reference {

using SurfaceMesh = CGAL::Surface_mesh<cgal::Point3>;

inline SurfaceMesh to_surface_mesh(const PolySurface& s) {
  SurfaceMesh m;
  std::vector<SurfaceMesh::Vertex_index> vh;
  vh.reserve(s.points.size());
  for (const Vec3& p : s.points) vh.push_back(m.add_vertex(cgal::to_cgal(p)));
  for (const Facet& f : s.facets) {
    m.add_face(vh[f.v[0]], vh[f.v[1]], vh[f.v[2]]);
    if (f.size() == 4) m.add_face(vh[f.v[0]], vh[f.v[2]], vh[f.v[3]]);
  }
  return m;
}

}  // namespace hexgap::reference
