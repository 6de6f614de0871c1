// A vertex of the quad-dominant boundary that is an integer point of the
// parameterization: hex extraction uses it for the grid point with the same
// key, so hexes and boundary quads share vertices (the paper's merge).
#pragma once
#include <array>

#include "kernel/vec3.h"

namespace hexgap {

struct BoundaryAnchor {
  Index vertex = kNone;        // in the quad-dominant boundary
  Index tet = kNone;           // the tet whose frame `grid` is in
  std::array<long, 3> grid{};  // integer (u,v,w)
};

}  // namespace hexgap
