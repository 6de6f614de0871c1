#include "algorithms/void/void_boundary.h"

namespace hexgap {

VoidBoundary void_boundary(const PolySurface& input_boundary, const HexExtraction& hexes) {
  VoidBoundary out;
  out.surface.points = input_boundary.points;
  out.surface.facets = input_boundary.facets;
  out.hex_offset = static_cast<Index>(input_boundary.points.size());
  out.surface.points.insert(out.surface.points.end(), hexes.points.begin(), hexes.points.end());
  PolySurface ub = hex_union_boundary(hexes.points, hexes.hexes);
  for (const Facet& f : ub.facets) {
    const Index o = out.hex_offset;
    out.surface.facets.push_back(Facet::quad(f.v[3] + o, f.v[2] + o, f.v[1] + o, f.v[0] + o));
  }
  out.interface_quads = ub.facets.size();
  return out;
}

}  // namespace hexgap
