// Meshes the built-in part through the installed library and checks the
// result with the installed validator: exit 0 only for a valid hex-dominant
// mesh with hexes in it.
#include <cstdio>

#include "algorithms/models/builtin_part.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "robust/cell_mesh_checks.h"
#include "tools/io/mesh_io.h"

int main(int argc, char** argv) {
  hexgap::MeshOptions options;
  options.hex_size = 0.4;  // coarse: a few hundred hexes
  auto run = hexgap::mesh_surface(hexgap::make_block_with_hole(), "built-in part", options, nullptr);
  if (!run) {
    std::fprintf(stderr, "%s\n", run.error().message.c_str());
    return 1;
  }
  hexgap::ValidationOptions check;
  check.allow_hybrid = true;
  const hexgap::CellMeshValidation v = hexgap::validate_cell_mesh(run.value().mesh, check);
  const std::size_t hexes = run.value().mesh.block(hexgap::CellType::Hex).size();
  std::printf("%zu hexes, %s\n", hexes, v.valid() ? "valid" : "INVALID");
  if (argc > 1 && !hexgap::io::write_cell_mesh(run.value().mesh, argv[1]).ok()) return 1;
  return v.valid() && hexes > 0 ? 0 : 1;
}
