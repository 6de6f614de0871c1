#include "robust/reference/cgal_self_intersections.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include "robust/reference/cgal_surface_mesh.h"

#include <algorithm>

#include "kernel/check.h"
#include "kernel/kernel.h"

namespace hexgap::reference {
namespace {

using Mesh = CGAL::Surface_mesh<cgal::Point3>;
using Face = Mesh::Face_index;

// Runs CGAL on one triangulation of `s` (quads split along diagonal 0-2 or 1-3)
// and appends the facet pairs found.
void collect(const PolySurface& s, int diagonal, std::vector<std::pair<Index, Index>>& out) {
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vh;
  vh.reserve(s.points.size());
  for (const Vec3& p : s.points) vh.push_back(mesh.add_vertex(cgal::to_cgal(p)));
  std::vector<Index> facet_of;
  facet_of.reserve(s.facets.size() * 2);
  auto add = [&](Index a, Index b, Index c, Index f) {
    Face fh = mesh.add_face(vh[a], vh[b], vh[c]);
    HEXGAP_CHECK_MSG(fh != Mesh::null_face(), "surface not manifold: precondition of intersecting_facet_pairs");
    HEXGAP_CHECK(static_cast<std::size_t>(fh.idx()) == facet_of.size());
    facet_of.push_back(f);
  };
  for (Index f = 0; f < static_cast<Index>(s.facets.size()); ++f) {
    const auto& v = s.facets[f].v;
    if (s.facets[f].size() == 3) {
      add(v[0], v[1], v[2], f);
    } else if (diagonal == 0) {
      add(v[0], v[1], v[2], f);
      add(v[0], v[2], v[3], f);
    } else {
      add(v[1], v[2], v[3], f);
      add(v[1], v[3], v[0], f);
    }
  }
  std::vector<std::pair<Face, Face>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(mesh, std::back_inserter(pairs));
  for (const auto& [a, b] : pairs) {
    Index fa = facet_of[a.idx()], fb = facet_of[b.idx()];
    if (fa == fb) continue;  // the two triangles of one quad
    out.emplace_back(std::min(fa, fb), std::max(fa, fb));
  }
}

}  // namespace

std::vector<std::pair<Index, Index>> cgal_intersecting_facet_pairs(const PolySurface& s, int diagonal) {
  std::vector<std::pair<Index, Index>> out;
  collect(s, diagonal, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool cgal_does_self_intersect(const PolySurface& s) {
  return CGAL::Polygon_mesh_processing::does_self_intersect(to_surface_mesh(s));
}

}  // namespace hexgap::reference
