// A global parameterization aligned with a frame field: an integer-grid map
// in the manner of CubeCover, with greedy rounding.
//
// 1. The per-tet frames are matched to their neighbours by a breadth-first
//    walk (the closest of the 24 cube rotations): the matched axes.
// 2. The unknowns are the (u,v,w) of every tet corner, tied by exact
//    relations (RelationUnionFind): equal across a face whose matched axes
//    agree; along one isovalue on a boundary triangle whose normal follows
//    one matched axis (a boundary patch, on an integer or, with
//    patch_inset, a fixed fraction beyond one); and across a seam face (where the
//    walk went around a singular edge and the axes differ by a rotation R) by
//    the grid map x_t = R x_n + T with T an integer vector: rounded from a
//    fit in which the seams are cut for the clearest face of a seam sheet,
//    then implied by the relations for the faces next to it, so that a
//    sheet is glued by one translation. The same holds for periods: the
//    faces whose axes agree but which stay on the cut once it is reduced
//    to the singular edges' and the handles' sheets (around a bore the
//    grid winds and comes back shifted by an integer); those whose shift
//    rounds to zero in a first cut fit are glued as identities before the
//    patches are fixed. A relation that contradicts the
//    ones already made (around a singular edge, or at a patch fixed at
//    another level) is refused and the face stays cut and invalid.
// 3. Least-squares fits of the gradients to the matched axes divided by
//    the hex edge (one coupled sparse system, conjugate gradients with an
//    aggregation multigrid preconditioner): seams cut (then each coordinate
//    shifted by the constant that brings the patches nearest to integers);
//    seams cut with every patch fixed at its nearest integer, then again
//    after patch completion (these give the seam shifts); seams glued,
//    patches fixed. A seam relation that would move a fixed patch is refused.
//
// 4. The tets the last fit leaves inverted, and those around them, are
//    untangled (untangle.h): a foldover-free energy minimised over the same
//    unknowns, so every relation still holds exactly.
//
// So hexes continue across glued seams (their transitions are grid maps, which
// §4 recognises), and boundary faces lie on integer isovalues as §3 needs.
// Not CubeCover in full: singular edges are not constrained onto integer grid
// lines (the facets on them are flagged invalid), the rounding is all at
// once rather than one patch at a time (PGP3D is pgp.h). Every
// tet inverted or flat in (u,v,w) is flagged invalid; the later stages check
// everything exactly, so any result stays valid.
#pragma once
#include "algorithms/frame_field/frame_field.h"
#include "kernel/parameterization.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

struct FrameAlignedStats {
  std::size_t patches = 0;              // boundary patches snapped to integers
  std::size_t completed_triangles = 0;  // free boundary triangles that joined a patch (FrameAlignedOptions)
  double max_rounding = 0;              // largest |value - integer| moved by the rounding
  std::size_t invalid_tets = 0;         // inverted or flat (facets on singular edges are flagged, not counted here)
  std::size_t matching_failures = 0;    // neighbour frames with no clear matching
  std::size_t seam_faces = 0;           // faces across which the matched axes differ by a rotation
  std::size_t seams_glued = 0;          // of those, glued by an integer grid map
  std::size_t period_faces = 0;         // identity faces on the reduced cut, their shift not zero in a cut fit
  std::size_t periods_glued = 0;        // of those, glued by an integer translation
  std::size_t relations_refused = 0;    // scalar relations contradicting earlier ones (faces left cut)
  double distortion_median = 0, distortion_max = 0;  // per tet: condition number of the map's Jacobian
  std::size_t solver_iterations = 0;                 // conjugate gradient iterations, the three fits together
  std::size_t unconverged_fits = 0;                  // fits stopped by the iteration cap (the result is used as is)
  // The foldover-free refinement (FrameAlignedOptions::untangle): tets with
  // a non-positive Jacobian in the last fit and after it (floating point),
  // the tets of its local problem, its eps rounds and L-BFGS steps.
  std::size_t untangle_inverted_before = 0, untangle_inverted_after = 0, untangle_region_tets = 0;
  int untangle_rounds = 0, untangle_iterations = 0;
};

struct FrameAlignedOptions {
  // Glue seams by integer grid maps (step 2). Off: every seam stays cut and
  // invalid, as the first fit left it (measured: the HexMe notch 85.0% of the
  // volume in hexes cut, 90.3% glued; fandisk at 3% 29.0% cut, 24.4% glued,
  // its seams' shifts being far from integers). `--seams cut|glue`.
  bool glue_seams = true;
  // A boundary triangle whose normal is within this angle of a matched axis
  // is a boundary patch (one integer value of that coordinate). Measured
  // with one global frame at 3% (docs/decisions/010-global-frame-and-auto.md): 10
  // degrees suits curved models (fertility 36.6% -> 44.6%), 30 the CAD ones
  // (fandisk 82.9% against 80.7%), so --param auto tries both there.
  double patch_angle_degrees = 30;
  // In cells, in [0, 0.5): 0 puts the patches on integer isovalues, so the
  // cells below them have a face on the boundary (a boundary quad in §3,
  // when the Hausdorff bound allows it, else the hex is dropped). An inset
  // puts them that far beyond an integer on the outward side: the cells
  // below stay whole and inside, and the void between them and the input
  // boundary is a thin layer (no quad needed, the boundary stays the
  // input's). Measured with the global frame at 3% and 35 degrees, inset
  // 0.25 (docs/decisions/010-global-frame-and-auto.md): bunny 74.2%, bone 59.0%,
  // fertility 53.7%, rocker arm 52.9%, where no inset gives 54.4-61.8,
  // 33.8-42.1, 36.6-44.6, 24.2-30.1; fandisk 79.1% against 82.9%. At 40
  // degrees the sum over the 21 shared models is 1442.9 against 1421.5; at
  // finer sizes 35 does better (bunny at 161k tets 84.4% against 80.9%), so
  // --param auto runs both.
  double patch_inset = 0;
  // Patch completion (frame_aligned.cpp, complete_patches): after the
  // patches are fixed, a free boundary triangle next to a patch joins it when
  // its normal is within this angle of the patch's axis and its corners lie
  // within `completion_margin` cells of the unit squares the patch reaches,
  // so that squares a patch covers in part become whole (quads in §3). 0
  // turns it off. Measured (docs/decisions/007-integer-grid-map.md): 45
  // degrees and 1 cell against none, the bunny's frame-field map 87.1 / 38.0
  // -> 87.6 / 42.1 (% of the volume in hexes / of the boundary's area in
  // quads), the rocker arm's global frame 89.4 / 47.7 -> 89.8 / 51.9.
  double completion_angle_degrees = 45;
  double completion_margin = 1;
  // After the last fit, the foldover-free refinement (untangle.h).
  bool untangle = true;
  // Periods (frame_aligned.cpp, find_periods): the identity faces on the
  // reduced cut may carry an integer translation, as seams do, so a grid
  // can wind around a bore or a handle. Off: every identity face is glued
  // with no shift (measured, docs/decisions/007-integer-grid-map.md: the
  // rocker arm's frame-field map off 3,793 invalid tets and 841 extraction
  // charts, on 41 and 39). global_frame_parameterization never cuts them.
  bool cut_periods = true;
};

Parameterization frame_aligned_parameterization(const TetMesh& mesh, const FrameField& field, double hex_edge,
                                                const FrameAlignedOptions& options = {},
                                                FrameAlignedStats* stats = nullptr);

// The same map for one frame everywhere (e.g. boundary_aligned_frame): no
// seam and no singular edge, so the grid is one chart wherever the map is
// valid, and only the boundary patches (normals within 30 degrees of an axis
// of `frame`) bend it. Measured at 3% (docs/decisions/010-global-frame-and-auto.md): on
// fandisk 82.9% of the volume in hexes against 76.7% with the frame field.
Parameterization global_frame_parameterization(const TetMesh& mesh, const Frame& frame, double hex_edge,
                                               const FrameAlignedOptions& options = {},
                                               FrameAlignedStats* stats = nullptr);

}  // namespace hexgap
