#include "robust/surface_checks.h"

#include "kernel/exact_volume.h"
#include "robust/self_intersection.h"
#include "robust/surface_topology.h"
#include "robust/tet_mesh_checks.h"

namespace hexgap {

Result<SurfaceCheckReport> check_and_normalise_surface(PolySurface& s, const std::string& source) {
  SurfaceCheckReport rep;
  auto fail = [&](const std::string& what) { return Error{source + ": " + what}; };
  if (s.facets.empty()) return fail("the surface has no facets");
  for (std::size_t f = 0; f < s.facets.size(); ++f)
    for (int k = 0; k < s.facets[f].size(); ++k)
      if (s.facets[f].v[k] < 0 || s.facets[f].v[k] >= static_cast<Index>(s.points.size()))
        return fail("facet " + std::to_string(f) + " refers to a vertex out of range");
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (!is_finite(s.points[i]))
      return fail("vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
  rep.unreferenced_vertices_removed = remove_unreferenced_vertices(s);
  if (rep.unreferenced_vertices_removed)
    rep.warnings.push_back(std::to_string(rep.unreferenced_vertices_removed) + " unreferenced vertices were removed");

  SurfaceTopology topo = analyse_surface_topology(s, 1);
  rep.facets = s.facets.size();
  rep.triangles = s.triangle_count();
  rep.quads = s.quad_count();
  rep.components = topo.components;
  rep.euler_characteristic = topo.euler_characteristic;
  if (!topo.is_solid_boundary()) {
    std::string what = topo.problems.empty() ? std::string("not a closed oriented 2-manifold") : topo.problems[0];
    return fail(what);
  }
  auto [a, b] = find_duplicated_point(s.points, {});
  if (a != kNone)
    return fail("vertices " + std::to_string(a) + " and " + std::to_string(b) +
                " have identical coordinates (duplicated vertices)");
  auto pairs = intersecting_facet_pairs(s);
  if (!pairs.empty())
    return fail("the surface intersects itself: " + std::to_string(pairs.size()) +
                " intersecting facet pairs, e.g. facets " + std::to_string(pairs[0].first) + " and " +
                std::to_string(pairs[0].second));
  Sign vol = enclosed_volume_sign(s.points, triangulate(s));
  if (vol == Sign::Zero) return fail("the surface encloses zero volume");
  if (vol == Sign::Negative) {
    flip_orientation(s);
    rep.reoriented = true;
    rep.warnings.push_back("the surface was oriented inwards: every facet was flipped");
  }
  return rep;
}

}  // namespace hexgap
