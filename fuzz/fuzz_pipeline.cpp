// The pipeline on perturbed parameterizations of a small tet mesh (a 4x4x4
// cube split into 384 tets: the identity parameterization gives 8 interior hexes). Structured mutations of an exact
// grid parameterization: Gaussian-like noise, snapping exactly onto integers, inverted blocks, axes swapped between
// neighbouring tets, NaN / infinities, huge values, random validity flags, tets re-expressed through a random grid map
// (a seam: one of the 24 cube rotations and an integer shift); the void filled with or without §6.1's recombination,
// with or without pyramids (--conforming). The output must pass the validator and keep the input volume; the hex
// conflict loop must stay within its bound; and when every mutation is a re-expression (the map is then the identity
// map seen through seams), the hex count must be the seamless map's.
#include <cmath>
#include <limits>

#include "algorithms/pipeline/mesh_pipeline.h"
#include "fuzz/cube_tets.h"
#include "fuzz/fuzz_target.h"
#include "kernel/cell_mesh.h"
#include "kernel/grid_map.h"
#include "robust/cell_mesh_checks.h"
#include "robust/hausdorff.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexgap;
  const TetMesh mesh = fuzz::cube_tets();
  Parameterization p;
  for (const auto& t : mesh.tets) {
    std::array<UVW, 4> c;
    for (int k = 0; k < 4; ++k) c[k] = {mesh.points[t[k]].x, mesh.points[t[k]].y, mesh.points[t[k]].z};
    p.corners.push_back(c);
    p.facet_valid.push_back({1, 1, 1, 1});
  }
  const Parameterization seamless = p;
  std::size_t pos = 0;
  auto next = [&]() -> unsigned { return pos < size ? data[pos++] : 0u; };
  bool only_seams = size == 0 || data[0] % 64 == 0;  // no noise so far
  // First byte: a per-vertex noise amplitude (the same value in every tet, so
  // charts stay glued and hexes get distorted instead of disappearing).
  {
    const double amp = (next() % 64) / 64.0;
    std::vector<Vec3> d(mesh.points.size());
    unsigned h = 2166136261u;
    for (std::size_t i = 0; i < d.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        h = (h ^ static_cast<unsigned>(i * 3 + c + (size ? data[0] : 0))) * 16777619u;
        d[i][c] = amp * ((h % 2001) / 1000.0 - 1.0);
      }
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
      for (int k = 0; k < 4; ++k)
        for (int c = 0; c < 3; ++c) p.corners[t][k][c] += d[mesh.tets[t][k]][c];
  }
  while (pos < size) {
    const std::size_t t = next() % p.size();
    const int corner = static_cast<int>(next() % 4), axis = static_cast<int>(next() % 3);
    double& x = p.corners[t][corner][axis];
    const unsigned kind = next() % 9;
    only_seams = only_seams && kind == 8;
    switch (kind) {
      case 0:
        x += (static_cast<int>(next()) - 128) / 128.0;
        break;  // noise up to one cell
      case 1:
        x = std::round(x);
        break;  // snap exactly
      case 2:
        std::swap(p.corners[t][0], p.corners[t][1]);
        break;  // invert the tet
      case 3:
        std::swap(p.corners[t][corner][0], p.corners[t][corner][1]);
        break;  // swap axes
      case 4:
        x = std::numeric_limits<double>::quiet_NaN();
        break;
      case 5:
        x = (next() % 2 ? 1 : -1) * std::numeric_limits<double>::infinity();
        break;
      case 6:
        x *= 1e300;
        break;
      case 7:
        p.facet_valid[t][corner] = static_cast<unsigned char>(next() % 2);
        break;
      default: {  // a seam around tet t
        GridMap g = cube_rotations()[next() % 24];
        for (long& s : g.shift) s = static_cast<long>(next() % 9) - 4;
        for (UVW& c : p.corners[t]) c = g.apply(c);
        break;
      }
    }
  }
  // The last byte's low bit: the void filled by TetGen alone, or with §6.1's
  // lattice points and recombined hexes; its next bit: --conforming (pyramids
  // on the hex faces of the void, recombined hexes' included).
  MeshOptions options;
  options.fill = size > 0 && (data[size - 1] & 1) ? MeshOptions::Fill::Recombine : MeshOptions::Fill::Tetgen;
  if (size > 0 && (data[size - 1] & 2)) options.conforming = true;
  auto run = mesh_tet_mesh(mesh, "fuzz", options, &p, nullptr);
  FUZZ_REQUIRE(run.ok());
  if (only_seams) {
    auto plain = mesh_tet_mesh(mesh, "fuzz", options, &seamless, nullptr);
    FUZZ_REQUIRE(plain.ok());
    FUZZ_REQUIRE(run.value().mesh.block(CellType::Hex).size() == plain.value().mesh.block(CellType::Hex).size());
  }
  ValidationOptions vo;
  vo.allow_hybrid = true;  // hex quads against two void triangles are the documented interface
  CellMeshValidation v = validate_cell_mesh(run.value().mesh, vo);
  FUZZ_REQUIRE(v.valid());
  const MeshRun& r = run.value();
  // The cells fill the output's boundary (void tets + hexes as polyhedra) ...
  FUZZ_REQUIRE(std::fabs(r.output_volume - r.boundary_volume) <= 1e-9 * 64);
  FUZZ_REQUIRE(std::fabs(v.total_volume - r.boundary_volume) <= r.interface_warp_volume + 1e-9 * 64);
  // ... which is the input's boundary, or proven within the Hausdorff bound of it.
  if (r.boundary_stats.used) {
    PolySurface input;
    input.points = mesh.points;
    for (const auto& t : tet_boundary_triangles(mesh)) input.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
    FUZZ_REQUIRE(certify_hausdorff(v.boundary, input, r.hausdorff_used).certified);
    FUZZ_REQUIRE(std::fabs(r.boundary_volume - 64.0) <= 96 * r.hausdorff_used + 1e-9 * 64);  // area x eps
    FUZZ_REQUIRE(r.boundary_stats.simplify_restarts <= r.boundary_stats.simplify_bound);
    FUZZ_REQUIRE(r.boundary_stats.imprint_restarts <= r.boundary_stats.imprint_bound);
  } else {
    FUZZ_REQUIRE(std::fabs(r.boundary_volume - 64.0) <= 1e-9 * 64);
  }
  FUZZ_REQUIRE(run.value().hex_stats.rounds <= run.value().hex_stats.round_bound);
  return 0;
}
