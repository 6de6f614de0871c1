#include "algorithms/void/void_boundary.h"

namespace hexgap {

VoidBoundary void_boundary(const PolySurface& quad_boundary, const HexExtraction& hexes) {
  return combine_boundary_and_hexes(quad_boundary, hexes.points, hexes.boundary_vertex, hexes.hexes);
}

}  // namespace hexgap
