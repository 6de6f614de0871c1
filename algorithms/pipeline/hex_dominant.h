// §3-§6 from one parameterization, with the boundary ladder: the hexes are
// extracted against the quad-dominant boundary (so that they may reach it);
// when it cannot be made or its fill fails, against the input boundary; when
// that fails too the baseline stays. Never a lost volume, never an invalid
// mesh: each step replaces run.mesh only with a mesh that passed validation.
#pragma once
#include "algorithms/pipeline/mesh_options.h"
#include "algorithms/pipeline/mesh_run.h"
#include "algorithms/pipeline/stage_clock.h"
#include "kernel/parameterization.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

// Precondition: run.mesh is the baseline (or a valid mesh to keep when all
// fails); `tets` passed check_and_normalise_tet_mesh; `param` has one entry per tet.
void hex_dominant(MeshRun& run, const TetMesh& tets, const Parameterization& param, const MeshOptions& options,
                  StageClock& clock);

}  // namespace hexgap
