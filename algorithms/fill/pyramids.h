// --conforming: a pyramid on each hex quad of the void interface, so that
// every face of the final mesh matches (triangles against triangles). Apexes
// are floating constructions (the quad's centre moved into the void by a
// third of its mean edge); every decision is exact: a pyramid is kept only
// when it is strictly positive and the new void boundary stays free of
// crossings; conflicting pyramids are removed until none remain (each round
// removes at least one: rounds <= quads + 1). A quad without a pyramid stays
// a hybrid interface.
#pragma once
#include <vector>

#include "algorithms/void/void_boundary.h"

namespace hexgap {

struct PyramidLayer {
  VoidBoundary void_surface;                     // interface quads replaced by pyramid sides
  std::vector<std::array<Index, 5>> pyramids;    // indices into void_surface.surface.points
  std::size_t kept_hybrid = 0, rounds = 0;
};

PyramidLayer add_pyramids(const VoidBoundary& v);

}  // namespace hexgap
