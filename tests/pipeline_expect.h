// The check every end-to-end test makes of a pipeline run.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "algorithms/fill/tetgen_fill.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "kernel/cells.h"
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

// The tets whose four vertices are the corners of a hex face or a pyramid's
// base: flat slivers filling the warp between the quad's two diagonals
// (combinatorial, by sorted vertex ids).
inline std::size_t tets_on_hex_quads(const CellMesh& m) {
  std::set<std::array<Index, 4>> quads;
  auto add = [&](std::array<Index, 4> q) {
    std::sort(q.begin(), q.end());
    quads.insert(q);
  };
  const CellTopology& ht = topology(CellType::Hex);
  for (std::size_t h = 0; h < m.block(CellType::Hex).size(); ++h) {
    const Index* c = m.cell(CellType::Hex, h);
    for (int f = 0; f < 6; ++f)
      add({c[ht.faces[f].v[0]], c[ht.faces[f].v[1]], c[ht.faces[f].v[2]], c[ht.faces[f].v[3]]});
  }
  for (std::size_t p = 0; p < m.block(CellType::Pyramid).size(); ++p) {
    const Index* c = m.cell(CellType::Pyramid, p);
    add({c[0], c[1], c[2], c[3]});
  }
  std::size_t n = 0;
  for (std::size_t t = 0; t < m.block(CellType::Tet).size(); ++t) {
    const Index* c = m.cell(CellType::Tet, t);
    std::array<Index, 4> k{c[0], c[1], c[2], c[3]};
    std::sort(k.begin(), k.end());
    n += quads.count(k);
  }
  return n;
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
