// --param auto: the candidate parameterizations, each through §3-§6, and
// the validated output with the highest output_score kept (ties: the
// earlier). Every candidate's two shares are in run.auto_candidates and an
// AutoChoice event.
#pragma once
#include "algorithms/pipeline/mesh_options.h"
#include "algorithms/pipeline/mesh_run.h"
#include "algorithms/pipeline/stage_clock.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

// §2 + §3-§6 with the parameterization the options name; Auto runs its
// candidates. `progress` is told every candidate's stages.
void computed_hex_dominant(MeshRun& run, const TetMesh& tets, const MeshOptions& options, const ProgressFn& progress,
                           StageClock& clock);

}  // namespace hexgap
