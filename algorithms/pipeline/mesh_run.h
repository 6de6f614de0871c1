// The record of one `hexgap mesh` run: the output mesh, every stage's time
// and memory, each stage's counts, and the events (decisions and
// workarounds) in the order they happened. Filled by the pipeline
// (mesh_pipeline.h); worded and reported by tools/cli.
#pragma once
#include <string>
#include <vector>

#include "algorithms/fill/tetgen_fill.h"
#include "algorithms/parameterization/transitions.h"
#include "algorithms/pipeline/events.h"
#include "algorithms/pipeline/feature_alignment.h"
#include "algorithms/pipeline/output_measures.h"
#include "algorithms/tetrahedralize/bridge_split.h"
#include "kernel/cell_mesh.h"
#include "kernel/parameterization.h"

namespace hexgap {

struct StageRecord {
  std::string name;
  double seconds = 0;
  long peak_rss_kib = 0;        // peak resident memory of hexgap so far
  long peak_child_rss_kib = 0;  // peak of contained children (TetGen) so far
};

struct MeshRun {
  CellMesh mesh;
  OutputShares shares;                 // of `mesh`, from the validation it passed (0, 0 for the tet baseline)
  FeatureAlignment feature_alignment;  // of the output's hex edges along the input's feature curves
  std::vector<StageRecord> stages;
  std::vector<Event> events;  // warnings and decisions, in order (events.h)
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
  BridgeSplitStats bridge_split;  // the tet mesh's boundary-bridging edges split (bridge_split.h)
  bool parameterization_used = false;
  struct HexStats {
    std::size_t usable_tets = 0, charts = 0, candidates = 0;
    std::size_t dropped_inverted = 0, dropped_shape = 0, dropped_boundary = 0, dropped_conflict = 0;
    std::size_t dropped_dihedral = 0;
    std::size_t shape_repaired = 0, shape_repair_moves = 0;  // candidates mended before the shape filter
    std::size_t kept = 0, rounds = 0, round_bound = 0;
    std::size_t dropped_for_tetgen = 0;     // given back to the void around Steiner points TetGen put on its boundary
    std::size_t dropped_for_flat_tets = 0;  // given back to the void at the corners of fill tets flat to rounding
    std::size_t later_sheet_points = 0;     // grid points on a later sheet of their chart (extract_hexes.h)
    std::size_t pushed_points = 0, push_undone = 0;  // push_to_boundary: vertices moved, moves undone
    std::size_t push_left_band = 0;  // push_to_boundary: hexes that left the 0.95 band (PushStats::left_band)
    double push_volume = 0;          // the hexes' volume the push added
    bool push_retracted = false;     // the void was filled again without the push
  } hex_stats;
  struct FrameStats {  // when the frame field made the parameterization
    bool used = false;
    double relaxed_energy = 0, energy = 0;
    std::size_t boundary_vertices = 0, feature_vertices = 0, tagged_feature_vertices = 0, singular_edges = 0,
                nonlinear_sweeps = 0, lbfgs_iterations = 0;
    double singular_length = 0, singular_length_diagonals = 0, boundary_rotation_p90_degrees = 0;
    std::size_t singular_edges_on_boundary = 0;
    std::size_t completed_triangles = 0;  // boundary triangles that joined a patch (FrameAlignedOptions)
    std::size_t patches = 0, invalid_tets = 0, matching_failures = 0, seam_faces = 0, seams_glued = 0, period_faces = 0,
                periods_glued = 0, relations_refused = 0;
    // FrameAlignedStats::untangle_*
    std::size_t untangle_inverted_before = 0, untangle_inverted_after = 0, untangle_region_tets = 0;
    int untangle_iterations = 0;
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
                screened_removals = 0, flipped_edges = 0;
    std::size_t simplify_restarts = 0, simplify_bound = 0, anchored_points = 0, snapped_points = 0;
    std::size_t triangles = 0;
    std::size_t inconsistent_charts = 0, singular_corner_charts = 0;  // groups not made quads (paint_charts.h)
    double volume = 0;                                                // enclosed by it (floating)
    double quad_area_share = 0;                                       // of its area, in quads (floating)
  } boundary_stats;
  TransitionCounts transitions;  // the parameterization's faces by kind (transitions.h)
  std::size_t hybrid_interfaces = 0;
  double interface_warp_volume = 0;            // see FilledMesh::interface_warp_volume
  RecombineStats recombination;                // --fill recombine
  std::size_t paired_pyramids = 0;             // void tet pairs merged into pyramids on hybrid quads (pyramids.h)
  VoidOptimiseStats void_optimisation;         // the kept fill's (void_optimise.h)
  std::size_t boundary_warp_tets_removed = 0;  // ... on an output-boundary quad's (FilledMesh)
  std::size_t boundary_peeled = 0;             // flat tets peeled off the boundary (FilledMesh)
  std::size_t warp_tets_removed = 0;           // void tets on a hex quad's four corners (FilledMesh::warp_tets_removed)
  std::vector<LatticeFrame> field_tet_frames;  // --fill recombine: the frame field's, per input tet
};

}  // namespace hexgap
