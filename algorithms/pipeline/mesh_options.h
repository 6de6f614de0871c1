// What a caller chooses for a `hexgap mesh` run, with the CLI's defaults: a
// default-constructed MeshOptions is `hexgap mesh IN -o OUT` (--param auto,
// --fill recombine, --push 0.7), except the sizes, which the entry points
// derive from the input (default_hex_size, tetgen_options).
#pragma once
#include <vector>

#include "algorithms/boundary/paint_charts.h"
#include "algorithms/tetrahedralize/tetgen_contained.h"
#include "kernel/vec3.h"
#include "robust/contained_process.h"

namespace hexgap {

struct MeshOptions {
  double tet_size = 0;  // TetGen target edge; 0 = default (diagonal / 25, or 4/3 of hex_size when smaller)
  double hex_size = 0;  // target hex edge (used by the hex stages; recorded); 0 = default_hex_size
  // Certified bound on the boundary's Hausdorff distance; < 0: default_hausdorff.
  double hausdorff = -1;
  double radius_edge = 1.5;   // TetGen quality bound
  bool optimise_void = true;  // flips and smoothing of the void's tets after the fill (void_optimise.h)
  bool conforming = false;    // pyramids on the void's hex faces (no hybrid interface where safe)
  // How the void is filled (§6): TetGen's tets, or (§6.1) frame-aligned
  // points in the void, TetGen, and hexes recombined from its tets.
  enum class Fill { Tetgen, Recombine } fill = Fill::Recombine;
  // Where the parameterization comes from when the caller passes none.
  // FrameField: the CubeCover-style integer-grid map (frame_aligned.h);
  // Pgp / PgpNoCurl: PGP3D with and without curl correction (pgp.h);
  // Global: the integer-grid map of the boundary's dominant frame (one
  // chart, no singular edge; global_frame_parameterization). Auto: FrameField
  // and Global, keeping the output with the highest output_score
  // (auto_parameterization.h). None: the baseline.
  enum class ParamSource { None, Axis, FrameField, Pgp, PgpNoCurl, Global, Auto } param_source = ParamSource::Auto;
  // Auto: the candidates run two at a time on a machine with two cores or
  // more (the same output as one after another, tested;
  // auto_parameterization.h).
  bool parallel_candidates = true;
  // ... but one after another from this many tets on: side by side their
  // peaks in memory add up (measured in docs/decisions/025-candidates-in-sequence.md:
  // at 200k tets 434 against 627 MiB for fandisk, 31.9 against 24.0 s).
  std::size_t side_by_side_tet_limit = 100000;
  // FrameField: how the projected field is improved (frame_field.h):
  // L-BFGS on the frames, energy-lowering sweeps, or not at all (the
  // projected linear solution). Measured in docs/decisions/009-frame-field.md.
  enum class FieldSolve { Linear, Sweeps, Lbfgs } ff_solve = FieldSolve::Lbfgs;
  bool glue_seams = true;  // FrameAlignedOptions::glue_seams
  // FrameFieldOptions::free_spread_degrees: smooth boundary vertices whose
  // triangles' normals spread more than this are not constrained (0: all are).
  double ff_free_spread_degrees = 10;
  // FrameAlignedOptions::patch_angle_degrees and patch_inset for ff and
  // global (auto's candidates too); when not set (angle 0, inset < 0) the
  // maps' defaults (30, 0) hold.
  double patch_angle_degrees = 0;
  double patch_inset = -1;
  double patch_completion_degrees = 45;  // FrameAlignedOptions::completion_angle_degrees (0: off)
  bool untangle_map = true;              // FrameAlignedOptions::untangle
  double feature_angle_degrees = 60;     // FrameFieldOptions::feature_angle_degrees
  QuadFilter quad_filter;                // §3.3's optional filter of non-flat or distorted quads (off)
  double hex_min_dihedral = 0;           // §4's optional dihedral-angle filter, degrees (0: off)
  // §4's extracted hexes stretched towards the boundary (push_to_boundary.h),
  // with this as PushOptions::min_scaled_jacobian (the floor of the hexes
  // that may leave the 0.95 band, within its budget); NaN: off. When
  // the void cannot be filled after the push, hexes are extracted and the
  // void filled again with the push stopping kRetryPushMargin from the
  // boundary, then without it.
  double push_min_scaled_jacobian = 0.7;
  double push_margin = 0;    // cells left to the boundary; 0: PushOptions' default (0.1)
  ContainmentLimits limits;  // for every TetGen call
  // Wall-clock limit of each TetGen call on the void (§6, §6.1); 0: derived,
  // 30 s + 0.1 ms per tet of the mesh, at most limits.seconds. A void is
  // smaller than the domain, and TetGen's refinement can loop on some voids
  // (measured: a call on the built-in part's 3,000-tet void still running
  // after 10 minutes), so waiting the whole limit there is a hang, not work.
  double void_fill_seconds = 0;  // when set, also the §6.1 lattice call's (otherwise 10 s + 0.02 ms per tet)
};

// The push's margin when the void could not be filled after the default
// one (a quarter cell: the inset patches' own layer).
constexpr double kRetryPushMargin = 0.25;

// The default hex edge is the edge of kDefaultCells cubes holding the
// model's volume: the paper's setting (its bunny, 161k tets with the hex edge
// equal to their mean edge, holds 11,800 such cubes), and the same work for
// every shape, where a fraction of the diagonal gave the shared models from
// 138 to 6,893 cells. Never below kMinDefaultHexSize of the bounding-box
// diagonal (a thin sheet would ask for millions of tets); never above 2.53%
// of it (a box filling its bounding box).
constexpr double kDefaultCells = 12000;
constexpr double kMinDefaultHexSize = 0.005;
// Floating point: a size, not a decision. `volume` may be signed.
double default_hex_size(double volume, double diagonal);
// The default Hausdorff bound: kDefaultHausdorffCells of the hex edge, at
// least kDefaultHausdorff of the bounding-box diagonal. A quad of edge h on a
// surface of curvature radius R stands about h^2 / (4 R) off it across its
// diagonal, so a bound tied to the diagonal alone refuses the quads of a
// curved model at the default size (measured, bunny --param ff: 1e-3 of
// the diagonal, a sixteenth of the hex edge, kept 327 of its 1,210 quad
// charts, 8% of the boundary's area in quads; a quarter of the hex edge
// kept 39%, and the volume in hexes rose from 64.7% to 74.7%).
constexpr double kDefaultHausdorff = 1e-3;
constexpr double kDefaultHausdorffCells = 0.25;
// Floating point: a size. `hex_size` 0 (unknown: a given map) gives the diagonal's bound.
double default_hausdorff(double hex_size, double diagonal);

// TetGen's settings for a run. The default target edge is 4% of the
// bounding-box diagonal of `points`, or 4/3 of the hex edge when that is
// smaller (the same at the default hex edge of 3%): tets much coarser than
// the cells bend the map near the boundary (docs/decisions/014-default-sizes.md).
TetgenOptions tetgen_options(const MeshOptions& options, const std::vector<Vec3>& points);

}  // namespace hexgap
