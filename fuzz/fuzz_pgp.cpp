// PGP3D on frame fields nobody chose: the cube's own (axis-aligned) field
// with byte-driven damage: vertices rotated by arbitrary angles, axes
// swapped, flipped, scaled, zeroed or NaN; the hex edge and the curl
// correction chosen by the first bytes. Whatever PGP makes of it, the
// pipeline's output must pass the validator and keep the cube's volume.
#include <cmath>
#include <limits>

#include "algorithms/frame_field/frame_field.h"
#include "algorithms/parameterization/pgp.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "fuzz/cube_tets.h"
#include "fuzz/frame_damage.h"
#include "fuzz/fuzz_target.h"
#include "robust/cell_mesh_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexgap;
  static const TetMesh mesh = fuzz::cube_tets();
  static const FrameField base = compute_frame_field(mesh);
  FrameField field = base;
  std::size_t pos = 0;
  auto next = [&]() -> unsigned { return pos < size ? data[pos++] : 0u; };
  PgpOptions po;
  po.curl_correction = next() % 2 == 0;
  const double h = 0.5 + (next() % 64) / 32.0;  // 0.5 to 2.5 cells of the cube's unit
  while (pos < size) fuzz::damage_frame(field.vertex_frames[next() % field.vertex_frames.size()], next);
  PgpStats st;
  const Parameterization p = pgp_parameterization(mesh, field, h, po, &st);
  FUZZ_REQUIRE(p.size() == mesh.tets.size());
  FUZZ_REQUIRE(st.invalid_tets <= mesh.tets.size());
  MeshOptions options;
  options.fill = MeshOptions::Fill::Tetgen;  // the plain §6 fill: the fuzzed stages are §3-§5
  auto run = mesh_tet_mesh(mesh, "fuzz", options, &p, nullptr);
  FUZZ_REQUIRE(run.ok());
  ValidationOptions vo;
  vo.allow_hybrid = true;
  const CellMeshValidation v = validate_cell_mesh(run.value().mesh, vo);
  FUZZ_REQUIRE(v.valid());
  const MeshRun& r = run.value();
  FUZZ_REQUIRE(std::fabs(r.output_volume - r.boundary_volume) <= 1e-9 * 64);
  if (!r.boundary_stats.used) FUZZ_REQUIRE(std::fabs(r.boundary_volume - 64.0) <= 1e-9 * 64);
  FUZZ_REQUIRE(r.hex_stats.rounds <= r.hex_stats.round_bound);
  return 0;
}
