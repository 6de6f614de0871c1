// §5-§6 for one set of extracted hexes: the void's boundary, its fill
// (TetGen; §6.1's recombination when asked; pyramids with --conforming),
// and the rounds that give hexes back to the void where TetGen could not
// keep the void's boundary or made tets flat to rounding. Each round drops
// at least one hex or stops, and at most kFillRounds run of each kind; a
// subset of valid hexes stays valid once §4's conflict rounds pass on it.
#pragma once
#include <vector>

#include "algorithms/fill/tetgen_fill.h"
#include "algorithms/hexes/extract_hexes.h"
#include "algorithms/pipeline/mesh_run.h"
#include "algorithms/pipeline/output_measures.h"
#include "algorithms/pipeline/stage_clock.h"
#include "kernel/result.h"
#include "kernel/surface.h"

namespace hexgap {

constexpr int kFillRounds = 4;

struct VoidFillRequest {
  const PolySurface* boundary = nullptr;        // the output's boundary the hexes were extracted against
  TetgenOptions tetgen;                         // for the void's calls
  const RecombineRequest* recombine = nullptr;  // §6.1; null: §6's tets only
  bool conforming = false;                      // pyramids on the void's hex faces
  bool optimise_void = false;                   // flips and smoothing of the void's tets (void_optimise.h)
  double boundary_slack = 0;                    // flat tets on the boundary peeled within it (boundary_peel.h)
};

// Fills the void left by `hexes`, dropping hexes in the rounds above (their
// counts in run.hex_stats, an event per round kept). The result is not yet
// validated: check_filled_mesh.
Result<FilledMesh> fill_void_in_rounds(HexExtraction& hexes, const VoidFillRequest& request, MeshRun& run,
                                       StageClock& clock);

// The validator on the filled mesh (hybrid interfaces allowed only when it
// has them) and the volume invariant: void + hexes = the volume inside the
// output's boundary, to 1e-9; the output's two shares from that validation.
// An Error of kind Internal names the failed checks.
Result<OutputShares> check_filled_mesh(const FilledMesh& filled);

// The mean edge of the extracted hexes (the lattice's step), 0 without hexes.
double mean_hex_edge(const HexExtraction& ex);

}  // namespace hexgap
