// What a run decided or worked around, as data: a kind and its named
// numbers. The library words none of it; tools/cli/event_text.h turns events
// into the notes a user reads and the JSON report's "events".
#pragma once
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hexgap {

enum class EventKind {
  InputWarning,         // texts: source, the input check's warning
  DefaultHexSize,       // hex_size, cubes, percent_of_diagonal
  DefaultHexSizeFloor,  // hex_size, floor_percent, cubes
  NoParameterization,
  ParameterizationReordered,  // a given map's corners followed the input check's flipped tets
  AxisParameterization,       // hex_size
  GlobalParameterization,     // axis0_{x,y,z}, axis1_{x,y,z}, hex_size, patches, patch_angle, patch_inset, invalid_tets
  PgpParameterization,  // curl_corrected, hex_size, fixed_phases, curl_rms_before/after, invalid/weak/inconsistent
                        // tets, cut_faces
  IntegerGridParameterization,  // hex_size, seams_glued, seam_faces, periods_glued, period_faces, singular_edges,
                                // invalid_tets, untangle_inverted_before, untangle_inverted_after
  SteinerRetry,                 // steiner_points, hexes_dropped
  FlatTetRetry,                 // corners, hexes_dropped
  RecombinationAbandoned,       // texts: why
  PlainTetgenFill,              // TetGen's refinement failed on the void; -pY
  RecombinationFallback,        // texts: RecombineStats::fallback
  Recombination,                // the RecombineStats' counts
  ConformingRecombination,      // hexes, given_back
  ConformingPyramids,           // pyramids, hybrid_quads
  PairedPyramids,               // pairs
  HybridInterfaces,             // quads, warp_volume
  PushRetracted,                // wider_kept (1: a quarter cell from it; 0: without); texts: the failures
  QuadDominantBoundaryUsed,     // quads, triangles, hausdorff
  InputBoundaryKept,            // quad_hex_share, quad_boundary_share, input_hex_share, input_boundary_share
  InputBoundarySkipped,         // score: the quad-dominant output's, out of the input boundary's reach
  QuadDominantBoundaryFailed,   // texts: why
  BaselineKept,                 // texts: why
  CandidatesInSequence,         // tets, limit: auto's candidates one after another (memory)
  AutoChoice,                   // texts: each candidate's name, then the kept one's; numbers: each one's two shares
  FeatureCurves,                // tagged, curves_followed, curves, length_followed_percent
};

// snake_case, for the JSON report ("steiner_retry").
const char* event_kind_name(EventKind kind);

struct Event {
  using Numbers = std::vector<std::pair<std::string, double>>;
  using Texts = std::vector<std::string>;
  Event(EventKind k, Numbers n = {}, Texts t = {}) : kind(k), numbers(std::move(n)), texts(std::move(t)) {}

  EventKind kind;
  Numbers numbers;  // named, in the order given
  Texts texts;      // names, and reasons passed up by a stage
  // The number called `name`; checked (HEXGAP_CHECK) that the event has it.
  double number(std::string_view name) const;
};

}  // namespace hexgap
