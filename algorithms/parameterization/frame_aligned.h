// A global parameterization aligned with a frame field, with seams: the
// per-tet frames are matched to their neighbours by a breadth-first walk
// (the closest of the 24 cube rotations), then u, v, w are per-vertex P1
// fields whose gradients fit the matched axes divided by the hex edge, in
// the least-squares sense (three sparse Poisson problems, one Cholesky
// factorisation each). Boundary triangles whose normal follows one matched
// axis form patches on which that coordinate is a single unknown; the patch
// values are then rounded to integers (after the common shift that rounds
// them best) and the fields solved again with them fixed: boundary faces lie
// on integer isovalues, as §3 needs (a greedy mixed-integer rounding).
//
// Seams: a face across which the propagated axes still disagree (the walk
// went around a singular edge) is cut: the corners on its two sides are
// separate unknowns with no relation, and the face is flagged invalid.
//
// What it is not: CubeCover or PGP. Seams get no transition constraint (so
// the grid does not continue across them: no hex crosses a seam), and there
// is no integer rounding of the seams' jumps. The tets touching a singular
// edge, and every tet inverted or flat in (u,v,w), are flagged invalid. The
// later stages check everything exactly: any result stays valid.
#pragma once
#include "algorithms/frame_field/frame_field.h"
#include "kernel/parameterization.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

struct FrameAlignedStats {
  std::size_t patches = 0;            // boundary patches snapped to integers
  double max_rounding = 0;            // largest |value - integer| moved by the rounding
  std::size_t invalid_tets = 0;       // inverted, flat or singular
  std::size_t matching_failures = 0;  // neighbour frames with no clear matching
  std::size_t seam_faces = 0;         // faces across which the matched axes disagree (cut, flagged invalid)
  double distortion_median = 0, distortion_max = 0;  // per tet: condition number of the map's Jacobian
};

Parameterization frame_aligned_parameterization(const TetMesh& mesh, const FrameField& field, double hex_edge,
                                                FrameAlignedStats* stats = nullptr);

}  // namespace hexgap
