#include "algorithms/fill/tetgen_fill.h"

#include <cmath>

#include "kernel/exact_volume.h"
#include "robust/surface_checks.h"

namespace hexgap {

Result<FilledMesh> fill_void(const VoidBoundary& v, const HexExtraction& hexes, const PolySurface& input_boundary,
                             const TetgenOptions& options) {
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
  // Volume of the hexes as the polyhedron bounded by the void's interface
  // triangles: with the void tets it must add up to the input volume.
  std::vector<std::array<Index, 3>> hex_side;
  for (const Facet& f : surface.facets)
    if (f.size() == 4) {  // reversed interface quads: flip back to face out of the hexes
      hex_side.push_back({f.v[0], f.v[2], f.v[1]});
      hex_side.push_back({f.v[0], f.v[3], f.v[2]});
      // A non-planar quad's two triangulations differ by the tet on its 4 corners.
      out.interface_warp_volume +=
          std::fabs(tet_volume(m.points[f.v[0]], m.points[f.v[1]], m.points[f.v[2]], m.points[f.v[3]]));
    }
  out.hex_volume = enclosed_volume(m.points, hex_side);
  out.void_volume = tet_mesh_volume(tets);
  return out;
}

}  // namespace hexgap
