// Raw bytes into the volume readers (the first byte picks the format); an
// accepted mesh goes through the whole validator, which must not fail on any
// input, and its verdict must not depend on the run (determinism).
#include <string>

#include "fuzz/fuzz_target.h"
#include "robust/cell_mesh_checks.h"
#include "tools/io/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kExt[] = {".mesh", ".msh", ".vtk", ".vtu"};
  std::string name = std::string("fuzz") + kExt[data[0] % 4];
  auto m = hexgap::io::parse_cell_mesh(name, std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  if (!m.ok()) {
    FUZZ_REQUIRE(m.error().message.find(name) == 0);
    FUZZ_REQUIRE(m.error().message.find('\n') == std::string::npos);
    return 0;
  }
  if (m.value().cell_count() > 3000) return 0;
  hexgap::CellMeshValidation a = hexgap::validate_cell_mesh(m.value());
  hexgap::CellMeshValidation b = hexgap::validate_cell_mesh(m.value());
  FUZZ_REQUIRE(a.valid() == b.valid());
  return 0;
}
