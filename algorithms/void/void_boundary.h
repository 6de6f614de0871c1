// §5: the boundary of the void, purely combinatorial: the input boundary
// (outward) plus the boundary quads of the kept hexes, reversed (the void's
// outward side faces into the hexes). Their vertex sets are disjoint (hex
// vertices are new points), and the hexes touch neither the boundary nor
// each other except along shared faces (extract_hexes), so the result is a
// closed, oriented 2-manifold without self-intersection; fill_void checks it
// again exactly before TetGen sees it.
#pragma once
#include "algorithms/hexes/extract_hexes.h"
#include "kernel/surface.h"

namespace hexgap {

struct VoidBoundary {
  PolySurface surface;     // points: boundary points, then hex points (offset)
  Index hex_offset = 0;    // hex point i is surface point hex_offset + i
  std::size_t interface_quads = 0;
};

VoidBoundary void_boundary(const PolySurface& input_boundary, const HexExtraction& hexes);

}  // namespace hexgap
