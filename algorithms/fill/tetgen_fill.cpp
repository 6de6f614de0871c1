#include "algorithms/fill/tetgen_fill.h"

#include <cmath>

#include "kernel/exact_volume.h"
#include "robust/surface_checks.h"

namespace hexgap {

Result<FilledMesh> fill_void(const VoidBoundary& v, const HexExtraction& hexes, const PolySurface& input_boundary,
                             const TetgenOptions& options, const std::vector<std::array<Index, 5>>* pyramids) {
  PolySurface surface = v.surface;
  auto check = check_and_normalise_surface(surface, "void boundary");
  if (!check) return Error{"the void boundary is not valid: " + check.error().message};
  // The unreferenced-vertex removal renumbers: map the hex points through it.
  std::vector<Index> renumber(v.surface.points.size(), kNone);
  {
    std::vector<char> used(v.surface.points.size(), 0);
    for (const Facet& f : v.surface.facets)
      for (int k = 0; k < f.size(); ++k) used[f.v[k]] = 1;
    Index next = 0;
    for (std::size_t i = 0; i < used.size(); ++i)
      if (used[i]) renumber[i] = next++;
  }
  if (check.value().reoriented) return Error{"internal: the void boundary was oriented inwards"};
  // Input boundary points keep the lowest indices through the renumbering.
  Index boundary_points = 0;
  for (Index i = 0; i < v.hex_offset; ++i)
    if (renumber[i] != kNone) ++boundary_points;
  // TetGen gets triangles: each interface quad split along its 0-2 diagonal
  // (both diagonals were proven intersection-free above). A non-planar quad
  // handed over as one polygon confuses TetGen's facet recovery (measured).
  PolySurface triangles;
  triangles.points = surface.points;
  for (const auto& t : triangulate(surface)) triangles.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
  auto tg = tetrahedralize_surface(triangles, options);
  if (!tg) return Error{"filling the void failed: " + tg.error().message};
  const TetMesh& tets = tg.value().mesh;

  FilledMesh out;
  CellMesh& m = out.mesh;
  m.points = tets.points;  // void surface points first (renumbered), then TetGen's Steiner points
  for (const auto& t : tets.tets) m.add_cell(CellType::Tet, t.data(), 0);
  out.void_tets = tets.tets.size();
  if (pyramids) {
    for (const auto& y : *pyramids) {
      Index w[5];
      for (int k = 0; k < 5; ++k) {
        w[k] = renumber[y[k]];
        if (w[k] == kNone) return Error{"internal: a pyramid corner is not on the void boundary"};
      }
      m.add_cell(CellType::Pyramid, w, 1);
      // Its base is a hex face: the pyramid's split of it and the hex's
      // bilinear face differ by at most the tet on the 4 base corners.
      out.interface_warp_volume += std::fabs(tet_volume(m.points[w[0]], m.points[w[1]], m.points[w[2]], m.points[w[3]]));
    }
    out.pyramids = pyramids->size();
  }
  // Hex points that are not on the void boundary (interior hexes only) are appended.
  std::vector<Index> hex_point(hexes.points.size(), kNone);
  for (std::size_t i = 0; i < hexes.points.size(); ++i) {
    Index r = renumber[v.hex_offset + static_cast<Index>(i)];
    if (r != kNone) {
      hex_point[i] = r;
    } else {
      hex_point[i] = static_cast<Index>(m.points.size());
      m.points.push_back(hexes.points[i]);
    }
  }
  for (const auto& h : hexes.hexes) {
    Index w[8];
    for (int k = 0; k < 8; ++k) w[k] = hex_point[h[k]];
    m.add_cell(CellType::Hex, w, 1);
  }
  // Boundary triangles: the input boundary's, renumbered.
  for (const Facet& f : input_boundary.facets) {
    if (f.size() != 3) continue;
    m.triangles.push_back({renumber[f.v[0]], renumber[f.v[1]], renumber[f.v[2]]});
    m.triangle_refs.push_back(0);
  }
  out.hybrid_interfaces = v.interface_quads;
  // The interface is recorded in the output as quads with ref kHybridInterfaceRef
  // (oriented out of the hexes), so a solver or a later pass can find it.
  for (const Facet& f : surface.facets)
    if (f.size() == 4) {
      m.quads.push_back({f.v[3], f.v[2], f.v[1], f.v[0]});
      m.quad_refs.push_back(kHybridInterfaceRef);
    }
  // Volume of the hexes (and pyramids) as the polyhedron bounded by the void's
  // inner facets as TetGen received them: with the void tets it must add up
  // to the input volume.
  std::vector<std::array<Index, 3>> inner;
  for (const Facet& f : surface.facets) {
    bool is_inner = false;  // any corner that is not an input boundary point
    for (int k = 0; k < f.size(); ++k) is_inner = is_inner || f.v[k] >= boundary_points;
    if (!is_inner) continue;
    inner.push_back({f.v[0], f.v[2], f.v[1]});  // reversed: out of the hexes
    if (f.size() == 4) {
      inner.push_back({f.v[0], f.v[3], f.v[2]});
      // A non-planar quad's two triangulations differ by the tet on its 4 corners.
      out.interface_warp_volume +=
          std::fabs(tet_volume(m.points[f.v[0]], m.points[f.v[1]], m.points[f.v[2]], m.points[f.v[3]]));
    }
  }
  out.hex_volume = enclosed_volume(m.points, inner);
  out.void_volume = tet_mesh_volume(tets);
  return out;
}

}  // namespace hexgap
