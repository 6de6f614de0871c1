// The integer-grid map (frame_aligned.h, the ff and global maps) on tet
// frames nobody chose: the cube's own field with byte-driven damage (tets
// rotated by arbitrary angles, axes swapped, flipped, scaled, zeroed or
// NaN), or one global frame from the bytes; the hex edge, the patch angle
// and the patch inset (dyadic or not) chosen by the first bytes. Whatever
// the map is, the pipeline's output must pass the validator and keep the
// cube's volume.
#include <cmath>
#include <limits>

#include "algorithms/frame_field/frame_field.h"
#include "algorithms/parameterization/frame_aligned.h"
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
  const unsigned mode = next();
  const double h = 0.5 + (next() % 64) / 32.0;  // 0.5 to 2.5 cells of the cube's unit
  FrameAlignedOptions fo;
  fo.patch_angle_degrees = 1 + next() % 89;
  fo.patch_inset = mode & 2 ? (next() % 8) / 16.0 : (next() % 50) / 100.0;  // dyadic, or not
  fo.glue_seams = (mode & 4) == 0;
  auto damage = [&](Frame& f) { fuzz::damage_frame(f, next); };
  FrameAlignedStats st;
  Parameterization p;
  if (mode & 1) {
    Frame g = boundary_aligned_frame(mesh);
    while (pos < size) damage(g);
    p = global_frame_parameterization(mesh, g, h, fo, &st);
  } else {
    while (pos < size) damage(field.tet_frames[next() % field.tet_frames.size()]);
    p = frame_aligned_parameterization(mesh, field, h, fo, &st);
  }
  FUZZ_REQUIRE(p.size() == mesh.tets.size());
  FUZZ_REQUIRE(st.invalid_tets <= mesh.tets.size());
  FUZZ_REQUIRE(st.seams_glued <= st.seam_faces);
  FUZZ_REQUIRE(st.periods_glued <= st.period_faces);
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
