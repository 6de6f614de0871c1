// §4-§6 against one boundary: the hexes extracted from the map, the void
// filled (void_fill_rounds.h), the result validated. Two ladders, each step
// an improvement only, so that a failed step falls back to the one below:
//   fill:  --conforming recombination -> recombination -> TetGen's tets
//   push:  the outer hexes pushed -> stopping a quarter cell farther -> no push
#pragma once
#include <vector>

#include "algorithms/boundary/boundary_anchor.h"
#include "algorithms/parameterization/transitions.h"
#include "algorithms/pipeline/mesh_options.h"
#include "algorithms/pipeline/mesh_run.h"
#include "algorithms/pipeline/stage_clock.h"
#include "kernel/parameterization.h"
#include "kernel/result.h"
#include "kernel/surface.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

// The inputs every extraction of one parameterization shares.
struct HexStageInput {
  const TetMesh& tets;
  const Parameterization& param;
  const Transitions& transitions;  // decided once per parameterization
  const MeshOptions& options;
  // How far §6 may move the boundary it fills against (fill/boundary_peel.h),
  // proven locally: the quad-dominant boundary is certified this much inside
  // its bound; 0 for the input boundary, which stays exact.
  double boundary_slack = 0;
};

// §4-§6 against `boundary` (the quad-dominant boundary with its anchors, or
// the input boundary without). On success run.mesh is the validated
// hex-dominant mesh; on failure run.mesh is untouched and the Error says why
// (kind Internal when a check of hexgap's own failed). The run's hex and
// fill counts and events describe the attempt kept.
Status hexes_and_fill(MeshRun& run, const HexStageInput& in, const PolySurface& boundary,
                      const std::vector<BoundaryAnchor>& anchors, StageClock& clock);

}  // namespace hexgap
