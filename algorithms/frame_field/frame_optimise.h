// The smoothness energy of a frame field minimised over the frames
// themselves (Ray et al. 2016: L-BFGS on rotations, after the projected
// linear solution).
//
// Unknowns: a small rotation omega per vertex (a_i -> R(omega) a_i, applied
// after every step, so the search space is the frames, never the linear
// relaxation): three for a free vertex, one (the angle about its axis) for a
// vertex whose frame must keep an axis along a given direction (a smooth
// boundary vertex and its normal), none for a fixed vertex. The energy is
// the field's, sum over edges of |f_i - f_j|^2 of the band-4 coefficients.
//
// Limited-memory BFGS (10 pairs) with a backtracking Armijo search; the
// gradient of every vertex is computed in parallel from a fixed neighbour
// order and every sum is taken in vertex order, so the result does not depend
// on the thread count. Floating point throughout: the field decides no
// topology.
#pragma once
#include <cstddef>
#include <vector>

#include "algorithms/frame_field/frame_basis.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

enum class FrameFreedom { Free, AboutAxis, Fixed };

struct FrameOptimiseProblem {
  std::vector<std::vector<Index>> neighbours;  // per vertex, the other ends of its edges
  std::vector<FrameFreedom> freedom;
  std::vector<Vec3> axis;  // AboutAxis: the unit direction one axis keeps
};

struct FrameOptimiseStats {
  std::size_t iterations = 0;
  double energy_before = 0, energy_after = 0;
  bool converged = false;  // false: stopped by the iteration cap
};

// `f` (orthonormal) with its axis nearest to the unit vector n set exactly
// along n, the other two orthonormalised again (right-handed).
Frame with_axis_along(Frame f, Vec3 n);

// `frames`: unit, right-handed; AboutAxis frames must already have an axis
// along their direction. Improves them in place (the energy never rises);
// `fixed_sh` gives the coefficients of Fixed vertices (used as they are).
FrameOptimiseStats optimise_frames(const FrameOptimiseProblem& problem, const std::vector<SH9>& fixed_sh,
                                   std::vector<Frame>& frames, int max_iterations, double relative_tolerance);

}  // namespace hexgap
