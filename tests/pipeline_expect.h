// The check every end-to-end test makes of a pipeline run.
#pragma once
#include <gtest/gtest.h>

#include "algorithms/fill/tetgen_fill.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "robust/cell_mesh_checks.h"

namespace hexgap::test {

// The options of the tests that aim at one stage: TetGen's fill, and no
// parameterization unless one is given (the CLI's defaults, MeshOptions{},
// run --param auto and --fill recombine, which their own tests cover).
inline MeshOptions plain_options() {
  MeshOptions o;
  o.fill = MeshOptions::Fill::Tetgen;
  o.param_source = MeshOptions::ParamSource::None;
  return o;
}

// Every exact check passes (hybrid interfaces allowed) and the cells fill the
// output boundary's volume. Returns the validation, for further expectations.
inline CellMeshValidation expect_valid_with_volume_kept(const MeshRun& run) {
  ValidationOptions vo;
  vo.allow_hybrid = true;
  CellMeshValidation v = validate_cell_mesh(run.mesh, vo);
  for (const auto& c : v.checks) EXPECT_TRUE(c.passed) << c.id << " (" << c.count << ")";
  EXPECT_NEAR(run.output_volume, run.boundary_volume, 1e-9 * run.boundary_volume);
  return v;
}

// The share of a validated mesh's volume in hexes.
inline double hex_volume_share(const CellMeshValidation& v) {
  return v.volume_by_type[static_cast<int>(CellType::Hex)] / v.total_volume;
}

// The hexes recombined from void tets in a mesh (ref 3, tetgen_fill.h).
inline std::size_t recombined_hex_count(const CellMesh& m) {
  std::size_t n = 0;
  for (int ref : m.block(CellType::Hex).refs) n += ref == kRecombinedHexRef;
  return n;
}

}  // namespace hexgap::test
