// The small tet mesh the pipeline fuzz targets mesh: the cube [0,4]^3 split
// into 6 x 4^3 = 384 positive tets (its identity parameterization gives 8
// interior hexes).
#pragma once
#include "kernel/tet_mesh.h"

namespace hexgap::fuzz {

inline TetMesh cube_tets() {
  TetMesh m;
  const int n = 4;
  auto id = [n](int i, int j, int k) { return static_cast<Index>(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.points.push_back({double(i), double(j), double(k)});
  const int split[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Index v[8] = {id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
                      id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        for (const auto& t : split) m.tets.push_back({v[t[0]], v[t[1]], v[t[2]], v[t[3]]});
      }
  m.tet_refs.assign(m.tets.size(), 0);
  return m;
}

}  // namespace hexgap::fuzz
