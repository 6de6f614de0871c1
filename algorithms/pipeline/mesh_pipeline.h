// The `hexgap mesh` pipeline: DESIGN.md's guaranteed baseline, the checked
// input tet mesh (tetrahedralized first when the input is a surface), then
// §2-§6, whose result replaces it only when it passed its own validation.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>
#include "algorithms/fill/tetgen_fill.h"
#include "algorithms/pipeline/feature_alignment.h"

#include "algorithms/boundary/paint_charts.h"
#include "kernel/cell_mesh.h"
#include "kernel/parameterization.h"
#include "kernel/result.h"
#include "kernel/surface.h"
#include "kernel/tet_mesh.h"
#include "robust/contained_process.h"

namespace hexgap {

struct MeshOptions {
  double tet_size = 0;  // TetGen target edge; 0 = default (diagonal / 25, or 4/3 of hex_size when smaller)
  double hex_size = 0;  // target hex edge (used by the hex stages; recorded); 0 = default_hex_size
  double hausdorff =
      -1;  // certified bound on the boundary's Hausdorff distance; < 0: kDefaultHausdorff of the diagonal
  double radius_edge = 1.5;  // TetGen quality bound
  bool conforming = false;   // pyramids on the void's hex faces (no hybrid interface where safe)
  // How the void is filled (§6): TetGen's tets, or (§6.1) frame-aligned
  // points in the void, TetGen, and hexes recombined from its tets.
  enum class Fill { Tetgen, Recombine } fill = Fill::Tetgen;
  // Where the parameterization comes from when the caller passes none.
  // FrameField: the CubeCover-style integer-grid map (frame_aligned.h);
  // Pgp / PgpNoCurl: PGP3D with and without curl correction (pgp.h);
  // Global: the integer-grid map of the boundary's dominant frame (one
  // chart, no singular edge; global_frame_parameterization). Auto: FrameField,
  // Axis and Global (with and without inset patches), keeping the output with
  // the most volume in hexes.
  enum class ParamSource { None, Axis, FrameField, Pgp, PgpNoCurl, Global, Auto } param_source = ParamSource::None;
  bool ff_nonlinear = true;  // FrameField: the non-linear improvement of the projected field (measured: bunny 8.7%
                             // -> 27.1% at 80 degrees)
  bool glue_seams = true;    // FrameAlignedOptions::glue_seams
  // FrameAlignedOptions::patch_angle_degrees and patch_inset for ff and
  // global; when neither is set (angle 0, inset < 0) the maps' defaults (30,
  // 0) hold and --param auto runs global both so and inset by 0.25 at 35 and
  // at 40 degrees.
  double patch_angle_degrees = 0;
  double patch_inset = -1;
  double feature_angle_degrees = 60;  // FrameFieldOptions::feature_angle_degrees
  QuadFilter quad_filter;             // §3.3's optional filter of non-flat or distorted quads (off)
  double hex_min_dihedral = 0;        // §4's optional dihedral-angle filter, degrees (0: off)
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
// The default Hausdorff bound, as a fraction of the bounding-box diagonal.
constexpr double kDefaultHausdorff = 1e-3;
// How two valid outputs are compared (--param auto's candidates; the
// quad-dominant boundary against the input's): the share of the volume in
// hexes plus kBoundaryQuadWeight times the share of the boundary's area in
// quads (docs/decisions/015-hexes-and-boundary-quads.md). Floating point: a
// choice between validated meshes, never a decision of validity.
constexpr double kBoundaryQuadWeight = 0.5;
inline double output_score(double hex_volume_share, double boundary_quad_area_share) {
  return hex_volume_share + kBoundaryQuadWeight * boundary_quad_area_share;
}

struct StageRecord {
  std::string name;
  double seconds = 0;
  long peak_rss_kib = 0;        // peak resident memory of hexgap so far
  long peak_child_rss_kib = 0;  // peak of contained children (TetGen) so far
};

struct MeshRun {
  CellMesh mesh;
  FeatureAlignment feature_alignment;  // of the output's hex edges along the input's feature curves
  std::vector<StageRecord> stages;
  std::vector<std::string> notes;  // warnings and decisions, one line each
  // --param auto: every candidate's name, share of the volume in hexes and
  // share of the boundary's area in quads, in the order run (the kept one is
  // `auto_kept`); empty otherwise.
  struct AutoCandidate {
    std::string name;
    double hex_volume_share = 0, boundary_quad_area_share = 0;
  };
  std::vector<AutoCandidate> auto_candidates;
  std::string auto_kept;
  bool input_was_surface = false;
  double input_volume = 0;     // floating point, reported
  double output_volume = 0;    // the cells' volume (floating sum)
  double boundary_volume = 0;  // enclosed by the output's boundary: output_volume equals it to 1e-9
  double hausdorff_used = 0;   // the bound the output boundary is certified within (0: the input boundary)
  double tet_size_used = 0;
  double hex_size_used = 0;
  std::string tetgen_switches;
  bool parameterization_used = false;
  struct HexStats {
    std::size_t usable_tets = 0, charts = 0, candidates = 0, dropped_inverted = 0, dropped_shape = 0,
                dropped_boundary = 0, dropped_conflict = 0, kept = 0, rounds = 0, round_bound = 0, dropped_dihedral = 0,
                dropped_for_tetgen = 0,      // given back to the void around Steiner points TetGen put on its boundary
        dropped_for_flat_tets = 0,           // given back to the void at the corners of fill tets flat to rounding
        later_sheet_points = 0,              // grid points on a later sheet of their chart (extract_hexes.h)
        pushed_points = 0, push_undone = 0,  // push_to_boundary: vertices moved, moves undone
        push_left_band = 0;                  // push_to_boundary: hexes that left the 0.95 band (PushStats::left_band)
    double push_volume = 0;                  // the hexes' volume the push added
    bool push_retracted = false;             // the void was filled again without the push
  } hex_stats;
  struct FrameStats {  // when the frame field made the parameterization
    bool used = false;
    double relaxed_energy = 0, energy = 0;
    std::size_t boundary_vertices = 0, feature_vertices = 0, tagged_feature_vertices = 0, singular_edges = 0,
                nonlinear_sweeps = 0;
    double singular_length = 0;
    std::size_t patches = 0, invalid_tets = 0, matching_failures = 0, seam_faces = 0, seams_glued = 0,
                relations_refused = 0;
    double max_rounding = 0, distortion_median = 0, distortion_max = 0;
    double valid_tet_share = 0;
    std::string method;  // "integer-grid map", "pgp" or "pgp-nocurl"
    std::size_t fixed_phases = 0, weak_tets = 0, inconsistent_tets = 0, cut_faces = 0;  // PGP
    double curl_rms_before = 0, curl_rms_after = 0;                                     // PGP
  } frame_stats;
  Parameterization parameterization;  // the one used (when computed or given)
  struct BoundaryStats {              // §3: the quad-dominant boundary
    bool used = false;                // the hexes were extracted against it (else: the input boundary)
    std::string fallback;             // why not, when not
    double hausdorff = 0;             // the certified bound
    std::size_t imprint_restarts = 0, imprint_bound = 0, flagged_invalid = 0, vertices_added = 0;
    std::size_t filtered_quads = 0;  // quad charts painted as triangles by the QuadFilter
    std::size_t quad_charts = 0, quads = 0, demoted_quads = 0, removed_vertices = 0, rejected_removals = 0,
                screened_removals = 0;
    std::size_t simplify_restarts = 0, simplify_bound = 0, anchored_points = 0, snapped_points = 0;
    std::size_t triangles = 0;
    std::size_t inconsistent_charts = 0, singular_corner_charts = 0;  // groups not made quads (paint_charts.h)
    double volume = 0;                                                // enclosed by it (floating)
  } boundary_stats;
  TransitionCounts transitions;  // the parameterization's faces by kind (transitions.h)
  std::size_t hybrid_interfaces = 0;
  double interface_warp_volume = 0;            // see FilledMesh::interface_warp_volume
  RecombineStats recombination;                // --fill recombine
  std::size_t paired_pyramids = 0;             // void tet pairs merged into pyramids on hybrid quads (pyramids.h)
  std::vector<LatticeFrame> field_tet_frames;  // --fill recombine: the frame field's, per input tet
};

using ProgressFn = std::function<void(const StageRecord&)>;

// Meshes a closed surface: exact input checks, TetGen (contained), baseline.
Result<MeshRun> mesh_surface(PolySurface surface, const std::string& source, const MeshOptions& options,
                             const ProgressFn& progress);

// Meshes a tet mesh: exact input checks, baseline. `param` (optional) must
// match the tet count; it is checked and recorded.
Result<MeshRun> mesh_tet_mesh(TetMesh tets, const std::string& source, const MeshOptions& options,
                              const Parameterization* param, const ProgressFn& progress);

}  // namespace hexgap
