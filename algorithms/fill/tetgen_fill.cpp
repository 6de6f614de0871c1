#include "algorithms/fill/tetgen_fill.h"

#include <cmath>

#include "kernel/exact_volume.h"
#include "robust/surface_checks.h"

namespace hexgap {

Result<FilledMesh> fill_void(const VoidBoundary& v, const HexExtraction& hexes, const PolySurface& quad_boundary,
                             const TetgenOptions& options, const std::vector<std::array<Index, 5>>* pyramids,
                             std::vector<Vec3>* boundary_steiner) {
  FilledMesh out;
  CellMesh& m = out.mesh;
  // Void-surface points used by its facets keep their order (a monotone
  // renumbering, so split_quad picks the same diagonal before and after).
  std::vector<Index> renumber(v.surface.points.size(), kNone);
  if (!v.surface.facets.empty()) {
    PolySurface surface = v.surface;
    auto check = check_and_normalise_surface(surface, "void boundary");
    if (!check) return Error{"the void boundary is not valid: " + check.error().message};
    if (check.value().reoriented) return Error{"internal: the void boundary was oriented inwards"};
    std::vector<char> used(v.surface.points.size(), 0);
    for (const Facet& f : v.surface.facets)
      for (int k = 0; k < f.size(); ++k) used[f.v[k]] = 1;
    Index next = 0;
    for (std::size_t i = 0; i < used.size(); ++i)
      if (used[i]) renumber[i] = next++;
    // TetGen gets triangles, quads split by split_quad (both diagonals were
    // proven intersection-free; a non-planar quad handed over as one polygon
    // confuses TetGen's facet recovery, measured).
    PolySurface triangles;
    triangles.points = surface.points;
    for (const auto& t : triangulate(surface)) triangles.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
    auto tg = tetrahedralize_surface(triangles, options, boundary_steiner);
    if (!tg) {
      // The next safer TetGen call: no quality or size refinement (-pY only),
      // which measured here survives void boundaries that crash -q.
      TetgenOptions plain = options;
      plain.radius_edge = 0;
      plain.max_edge = 0;
      auto retry = tetrahedralize_surface(triangles, plain, boundary_steiner);
      if (!retry) return Error{"filling the void failed: " + tg.error().message + "; without refinement: " + retry.error().message};
      tg = std::move(retry);
      out.plain_retry = true;
    }
    const TetMesh& tets = tg.value().mesh;
    m.points = tets.points;  // void surface points first (renumbered), then TetGen's Steiner points
    for (const auto& t : tets.tets) m.add_cell(CellType::Tet, t.data(), 0);
    out.void_tets = tets.tets.size();
    out.void_volume = tet_mesh_volume(tets);
  }
  // Points that are not on the void's boundary (inside hexes, or boundary
  // vertices covered by hex quads only) are appended when first used.
  auto id_of = [&](Index s) {
    if (renumber[s] == kNone) {
      renumber[s] = static_cast<Index>(m.points.size());
      m.points.push_back(v.surface.points[s]);
    }
    return renumber[s];
  };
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
      double vol = 0;
      for (const auto& t : split_quad(Facet::quad(w[0], w[1], w[2], w[3])))
        vol += tet_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[w[4]]);
      out.hex_volume += std::fabs(vol);
    }
    out.pyramids = pyramids->size();
  }
  std::vector<std::array<Index, 8>> cells;
  for (const auto& h : hexes.hexes) {
    std::array<Index, 8> w{};
    for (int k = 0; k < 8; ++k) w[k] = id_of(v.hex_point_id[h[k]]);
    m.add_cell(CellType::Hex, w.data(), 1);
    cells.push_back(w);
  }
  // The hexes as polyhedra bounded by their union's faces, split like the void's.
  out.hex_volume += enclosed_volume(m.points, triangulate(hex_union_boundary(m.points, cells)));
  // The boundary: the quad-dominant boundary's triangles, its quads that are
  // hex faces, and its other quads as the two triangles TetGen kept.
  PolySurface outer;
  outer.points = m.points;
  for (Index f = 0; f < static_cast<Index>(quad_boundary.facets.size()); ++f) {
    const Facet& F = quad_boundary.facets[f];
    Facet g = F;
    for (int k = 0; k < F.size(); ++k) g.v[k] = id_of(F.v[k]);
    if (F.size() == 3) {
      m.triangles.push_back({g.v[0], g.v[1], g.v[2]});
      m.triangle_refs.push_back(0);
    } else if (v.covered_quad[f]) {
      m.quads.push_back({g.v[0], g.v[1], g.v[2], g.v[3]});
      m.quad_refs.push_back(0);
    } else {
      for (const auto& t : split_quad(g)) {
        m.triangles.push_back(t);
        m.triangle_refs.push_back(0);
      }
    }
    outer.facets.push_back(g);
  }
  outer.points = m.points;
  out.boundary_volume = enclosed_volume(m.points, triangulate(outer));
  // The hybrid interface is recorded as quads with ref kHybridInterfaceRef
  // (oriented out of the hexes), so a solver or a later pass can find it.
  for (std::size_t f = 0; f < v.surface.facets.size(); ++f) {
    const Facet& F = v.surface.facets[f];
    if (F.size() != 4 || v.hex_owner[f] == kNone) continue;
    m.quads.push_back({renumber[F.v[3]], renumber[F.v[2]], renumber[F.v[1]], renumber[F.v[0]]});
    m.quad_refs.push_back(kHybridInterfaceRef);
    ++out.hybrid_interfaces;
    out.interface_warp_volume +=
        std::fabs(tet_volume(m.points[renumber[F.v[0]]], m.points[renumber[F.v[1]]], m.points[renumber[F.v[2]]],
                             m.points[renumber[F.v[3]]]));
  }
  remove_unused_points(m);
  return out;
}

}  // namespace hexgap
