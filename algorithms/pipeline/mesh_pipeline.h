// The `hexgap mesh` pipeline: DESIGN.md's guaranteed baseline, the checked
// input tet mesh (tetrahedralized first when the input is a surface), then
// §2-§6, whose result replaces it only when it passed its own validation.
//
// The stages, each in its own file:
//   parameterization_sources.h  §2 and the map (--param ff, pgp, global, axis)
//   auto_parameterization.h     --param auto's candidates and the choice
//   hex_dominant.h              §3 and the boundary ladder (quad-dominant, input, baseline)
//   hexes_and_fill.h            §4-§6 and the push ladder
//   void_fill_rounds.h          §5-§6: the fill, its Steiner and flat-tet rounds, validation
#pragma once
#include <functional>
#include <string>

#include "algorithms/pipeline/mesh_options.h"
#include "algorithms/pipeline/mesh_run.h"
#include "algorithms/pipeline/output_measures.h"
#include "algorithms/pipeline/stage_clock.h"
#include "kernel/parameterization.h"
#include "kernel/result.h"
#include "kernel/surface.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

// Meshes a closed surface: exact input checks, TetGen (contained), baseline.
Result<MeshRun> mesh_surface(PolySurface surface, const std::string& source, const MeshOptions& options,
                             const ProgressFn& progress);

// Meshes a tet mesh: exact input checks, baseline. `param` (optional) must
// match the tet count; it is checked and recorded.
Result<MeshRun> mesh_tet_mesh(TetMesh tets, const std::string& source, const MeshOptions& options,
                              const Parameterization* param, const ProgressFn& progress);

}  // namespace hexgap
