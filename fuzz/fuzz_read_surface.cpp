// Raw bytes into the surface readers (the first byte picks the format); an
// accepted surface goes through the exact topology and intersection checks.
#include <string>

#include "fuzz/fuzz_target.h"
#include "robust/self_intersection.h"
#include "robust/surface_topology.h"
#include "tools/io/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kExt[] = {".obj", ".off", ".stl", ".ply"};
  std::string name = std::string("fuzz") + kExt[data[0] % 4];
  auto s = hexgap::io::parse_surface(name, std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  if (!s.ok()) {
    FUZZ_REQUIRE(s.error().message.find(name) == 0);  // every error names its source
    FUZZ_REQUIRE(s.error().message.find('\n') == std::string::npos);
    return 0;
  }
  const hexgap::PolySurface& surface = s.value();
  for (const auto& f : surface.facets)
    for (int k = 0; k < f.size(); ++k)
      FUZZ_REQUIRE(f.v[k] >= 0 && f.v[k] < static_cast<hexgap::Index>(surface.points.size()));
  hexgap::analyse_surface_topology(surface);
  if (surface.facets.size() <= 2000) hexgap::intersecting_facet_pairs(surface);
  return 0;
}
