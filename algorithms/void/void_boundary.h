// §5: the boundary of the void, purely combinatorial (void_surface.h): the
// quad-dominant boundary minus the hex faces that are its quads, plus the
// other boundary faces of the kept hexes, reversed. extract_hexes removed
// every hex that made it cross itself or lose manifoldness, so it is closed,
// oriented, 2-manifold and free of self-intersections; fill_void checks it
// again exactly before TetGen sees it (a failure there is a bug, reported).
#pragma once
#include "algorithms/hexes/extract_hexes.h"
#include "algorithms/void/void_surface.h"
#include "kernel/surface.h"

namespace hexgap {

using VoidBoundary = VoidSurface;

VoidBoundary void_boundary(const PolySurface& quad_boundary, const HexExtraction& hexes);

}  // namespace hexgap
