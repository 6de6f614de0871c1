#include "robust/quality_checks.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>

#include "kernel/quality.h"

namespace hexgap {

CheckResult quad_corner_tets(const CellMesh& mesh, std::size_t max_examples) {
  CheckResult c("quality.quad_corner_tets", "no tet has exactly the four corners of a hex's quad face as vertices");
  std::set<std::array<Index, 4>> quads;
  const CellTopology& hex = topology(CellType::Hex);
  const Index np = static_cast<Index>(mesh.points.size());
  for (std::size_t i = 0; i < mesh.block(CellType::Hex).size(); ++i) {
    const Index* v = mesh.cell(CellType::Hex, i);
    for (int f = 0; f < hex.face_count; ++f) {
      std::array<Index, 4> key;
      for (int k = 0; k < 4; ++k) key[k] = v[hex.faces[f].v[k]];
      std::sort(key.begin(), key.end());
      quads.insert(key);
    }
  }
  for (std::size_t i = 0; i < mesh.block(CellType::Tet).size(); ++i) {
    const Index* v = mesh.cell(CellType::Tet, i);
    std::array<Index, 4> key{v[0], v[1], v[2], v[3]};
    if (std::any_of(key.begin(), key.end(), [&](Index x) { return x < 0 || x >= np; })) continue;
    std::sort(key.begin(), key.end());
    if (!quads.count(key)) continue;
    c.passed = false;
    if (c.examples.size() < max_examples)
      c.examples.push_back("tet " + std::to_string(i) + " lies on a hex quad's corners");
    ++c.count;
  }
  return c;
}

CheckResult flat_tets(const CellMesh& mesh, std::size_t max_examples) {
  CheckResult c("quality.flat_tets",
                "no tet has a scaled Jacobian below 1e-6 (too flat for a solver's floating point)");
  const Index np = static_cast<Index>(mesh.points.size());
  for (std::size_t i = 0; i < mesh.block(CellType::Tet).size(); ++i) {
    const Index* v = mesh.cell(CellType::Tet, i);
    if (std::any_of(v, v + 4, [&](Index x) { return x < 0 || x >= np; })) continue;
    const double sj = scaled_jacobian(mesh, CellType::Tet, i);
    if (!(sj < kFlatTetJacobian)) continue;
    c.passed = false;
    if (c.examples.size() < max_examples) {
      char value[32];
      std::snprintf(value, sizeof value, "%.3g", sj);
      c.examples.push_back("tet " + std::to_string(i) + " has a scaled Jacobian of " + value);
    }
    ++c.count;
  }
  return c;
}

std::vector<CheckResult> quality_checks(const CellMesh& mesh, std::size_t max_examples) {
  return {quad_corner_tets(mesh, max_examples), flat_tets(mesh, max_examples)};
}

}  // namespace hexgap
