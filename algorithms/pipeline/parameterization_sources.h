// §2 and the map: the parameterization MeshOptions::param_source names
// (--param axis, global, ff, pgp, pgp-nocurl), its measures recorded in the
// run's frame_stats and an event. Auto is auto_parameterization.h's.
#pragma once
#include "algorithms/pipeline/mesh_options.h"
#include "algorithms/pipeline/mesh_run.h"
#include "algorithms/pipeline/stage_clock.h"
#include "kernel/parameterization.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

// The parameterization named by options.param_source, at the hex edge
// options.hex_size (set by the entry points: checked). With --fill
// recombine, the frames the void's lattice follows go to run.field_tet_frames.
Parameterization computed_parameterization(MeshRun& run, const TetMesh& tets, const MeshOptions& options,
                                           StageClock& clock);

// --fill recombine with a parameterization read from a file: the frame
// field (the run's options), whose frames steer the void's lattice as when
// the map is computed here, so a saved map read back gives the same mesh.
void frame_field_for_lattice(MeshRun& run, const TetMesh& tets, const MeshOptions& options, StageClock& clock);

}  // namespace hexgap
