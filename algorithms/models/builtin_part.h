// The built-in default model: a CAD-like block with a cylindrical through
// hole, generated in code as a closed, outward-oriented triangle surface.
// Every planar face is exactly planar (coordinates set exactly on the planes).
#pragma once
#include "kernel/surface.h"

namespace hexgap {

struct BlockWithHole {
  double half_x = 2.0, half_y = 1.25, height = 1.5;  // block [-hx,hx] x [-hy,hy] x [0,h]
  double hole_radius = 0.6;                          // hole along z through the centre
  int segments = 48;                                 // polygon segments of the hole
};

PolySurface make_block_with_hole(const BlockWithHole& params = {});

// Exact volume of the polygonal solid make_block_with_hole builds (analytic, for tests).
double block_with_hole_volume(const BlockWithHole& params);

}  // namespace hexgap
