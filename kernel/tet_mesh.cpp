#include "kernel/tet_mesh.h"

#include <algorithm>

#include "kernel/cells.h"
#include "kernel/check.h"
#include "kernel/exact_volume.h"

namespace hexgap {

std::vector<std::array<Index, 4>> tet_face_neighbors(const TetMesh& mesh) {
  // Every (face, tet, local face) sorted by the face's sorted vertices: the
  // two sides of an interior face end up next to each other (a sort is
  // several times faster than hashing at 100k+ tets).
  struct Side {
    std::array<Index, 3> key;
    Index tet;
    int face;
  };
  const auto& topo = topology(CellType::Tet);
  std::vector<Side> sides;
  sides.reserve(4 * mesh.tets.size());
  for (Index t = 0; t < static_cast<Index>(mesh.tets.size()); ++t)
    for (int f = 0; f < 4; ++f) {
      std::array<Index, 3> ids{};
      for (int i = 0; i < 3; ++i) ids[i] = mesh.tets[t][topo.faces[f].v[i]];
      std::sort(ids.begin(), ids.end());
      sides.push_back({ids, t, f});
    }
  std::sort(sides.begin(), sides.end(),
            [](const Side& a, const Side& b) { return a.key != b.key ? a.key < b.key : a.tet < b.tet; });
  std::vector<std::array<Index, 4>> nb(mesh.tets.size(), {kNone, kNone, kNone, kNone});
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    HEXGAP_CHECK_MSG(j - i <= 2, "face shared by more than two tets");
    if (j - i == 2) {
      nb[sides[i].tet][sides[i].face] = sides[i + 1].tet;
      nb[sides[i + 1].tet][sides[i + 1].face] = sides[i].tet;
    }
    i = j;
  }
  return nb;
}

std::vector<std::array<Index, 3>> tet_boundary_triangles(const TetMesh& mesh) {
  const auto& topo = topology(CellType::Tet);
  auto nb = tet_face_neighbors(mesh);
  std::vector<std::array<Index, 3>> out;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int f = 0; f < 4; ++f)
      if (nb[t][f] == kNone)
        out.push_back(
            {mesh.tets[t][topo.faces[f].v[0]], mesh.tets[t][topo.faces[f].v[1]], mesh.tets[t][topo.faces[f].v[2]]});
  return out;
}

std::vector<std::array<Index, 2>> tet_mesh_edges(const TetMesh& mesh) {
  std::vector<std::array<Index, 2>> e;
  e.reserve(6 * mesh.tets.size());
  for (const auto& t : mesh.tets)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) e.push_back({std::min(t[a], t[b]), std::max(t[a], t[b])});
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

std::vector<std::array<Index, 3>> tet_mesh_faces(const TetMesh& mesh) {
  std::vector<std::array<Index, 3>> f;
  f.reserve(4 * mesh.tets.size());
  for (const auto& t : mesh.tets)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<Index, 3> v{};
      int n = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip) v[n++] = t[i];
      std::sort(v.begin(), v.end());
      f.push_back(v);
    }
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  return f;
}

double tet_mesh_volume(const TetMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.tets)
    v += tet_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
  return v;
}

}  // namespace hexgap
