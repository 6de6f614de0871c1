// The one place per format that maps file node orders to kernel/cells.h.
// perm[k] = index in the file's list of the node that is internal node k;
// every permutation used here is an involution, so the same table converts
// back.
#pragma once
#include <array>

#include "kernel/cells.h"

namespace hexgap::io {

enum class Format { Medit, Gmsh, Vtk };

// nullptr when the file order equals the internal one.
inline const int* file_order(Format f, CellType t) {
  static const int kVtkWedge[6] = {0, 2, 1, 3, 5, 4};  // VTK's (0,1,2) faces away from (3,4,5)
  if (f == Format::Vtk && t == CellType::Prism) return kVtkWedge;
  return nullptr;
}

// Copies a cell's nodes from file order into internal order (or back: involutions).
inline void permute_nodes(Format f, CellType t, const long long* in, long long* out) {
  const int* p = file_order(f, t);
  for (int k = 0; k < vertex_count(t); ++k) out[k] = in[p ? p[k] : k];
}

}  // namespace hexgap::io
