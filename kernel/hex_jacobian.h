// Exact certificate that the trilinear map of a hex has a positive Jacobian
// determinant everywhere in the cell (the way Gmsh bounds it: the determinant
// is a polynomial of degree 2 in each of u, v, w; its 27 Bernstein
// coefficients bound it from below and above).
//
//  Positive : every Bernstein coefficient > 0 (after at most `max_depth`
//             exact subdivisions): proven positive everywhere.
//  NotPositive : some Bernstein corner coefficient <= 0: the determinant is
//             <= 0 at that point of the cell (proven).
//  Unknown  : neither proven within the subdivision budget.
// Exact for all finite input (interval filter, then rationals).
#pragma once
#include <array>

#include "kernel/vec3.h"

namespace hexgap {

enum class JacobianVerdict { Positive, NotPositive, Unknown };

// Corners in kernel/cells.h's hex order.
JacobianVerdict hex_jacobian_verdict(const std::array<Vec3, 8>& corners, int max_depth = 4);

}  // namespace hexgap
