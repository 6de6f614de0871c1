// PGP3D (Sokolov et al. 2016): a periodic global parameterization aligned
// with a frame field, as the alternative of §7.2.2 (`--param pgp`,
// `--param pgp-nocurl`).
//
// Every vertex carries, for each axis of its own frame, a phase written as a
// unit complex number z = exp(2 pi i theta). Along an edge (i, j), the
// matching of the two frames (the closest signed axis permutation) relates
// axis k of i to axis perm[k] of j, and the frame predicts how far the phase
// turns: d = (a_k . (p_j - p_i)) / h cells, with a_k the mean of the two
// matched axes. The energy sum |z_j' - exp(2 pi i d) z_i|^2 over edges and
// axes (z_j' conjugated when the matching flips the axis) is quadratic; on
// every boundary vertex the phase of each axis that follows a boundary normal
// is fixed at 0 (so the boundary lies on integer isovalues, as §3 needs),
// which makes it a sparse linear solve (conjugate gradients, incomplete
// Cholesky) instead of the eigenproblem of the unconstrained method.
//
// Curl correction (optional, default on): the frame's unit axes predict
// turns that do not sum to zero around a triangle (the field is no gradient),
// and the phases then slip. With the correction, the turns follow instead
// the gradients of an integer-grid map of the same field (frame_aligned.h:
// a relaxed least-squares fit of the frames with the boundary on integers,
// rounded and untangled), averaged per vertex over the tets where that map
// is valid; axes no valid tet follows keep the frame's. A map's gradient is
// curl-free within its charts and already fits the boundary's integer
// spacing, so PGP's phases keep whole cells where the map does and join
// smoothly across the seams the map leaves cut.
//
// Per tet, the corner values are the phases read in the frame of its first
// corner, each unwrapped by the integer that brings its difference to the
// first corner nearest to the prediction. Phases are rounded to multiples of
// 2^-24 of a cell, so a shared vertex's values in two tets differ exactly by
// a signed permutation and an integer shift: transitions are exact grid maps.
// A tet is invalid when its corners' matchings do not compose, when its
// neighbours' predictions of a phase cancel out (the singular regions), or
// when it is inverted or flat in (u,v,w); a face whose two sides differ by
// anything but a grid map (a phase slip) is invalid on both sides. Floating
// point throughout; the later stages check everything exactly.
#pragma once
#include "algorithms/frame_field/frame_field.h"
#include "algorithms/parameterization/frame_aligned.h"
#include "kernel/parameterization.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

struct PgpOptions {
  bool curl_correction = true;
  // The correction's map: computed with guide_options unless given here
  // (any map of the same tet mesh; its invalid facets are left out).
  const Parameterization* guide = nullptr;
  FrameAlignedOptions guide_options;
};

struct PgpStats {
  std::size_t fixed_phases = 0;       // boundary (vertex, axis) phases fixed at 0
  std::size_t free_components = 0;    // coupled sets with no boundary phase (one phase fixed each)
  std::size_t unmatched_edges = 0;    // neighbour frames with no clear matching
  std::size_t inconsistent_tets = 0;  // corner matchings that do not compose
  std::size_t weak_tets = 0;          // a collapsed phase magnitude at a corner
  std::size_t cut_faces = 0;          // interior faces whose transition is not an exact grid map (a phase slip)
  std::size_t invalid_tets = 0;       // all reasons, inverted and flat included
  double curl_rms_before = 0, curl_rms_after = 0;    // triangle curl of the predicted turns, in cells
  double guided_axes_share = 0;                      // (vertex, axis) pairs whose turns the correction's map gives
  double distortion_median = 0, distortion_max = 0;  // per tet: condition number of the map's Jacobian
  std::size_t solver_iterations = 0, unconverged_fits = 0;
};

Parameterization pgp_parameterization(const TetMesh& mesh, const FrameField& field, double hex_edge,
                                      const PgpOptions& options = {}, PgpStats* stats = nullptr);

}  // namespace hexgap
