// Why a tet of the void is still below the optimiser's target once it has
// done what it can (fill/void_optimise.h): one reason per tet, the first that
// applies, counted in VoidOptimiseStats:
//  - a vertex strictly inside the void (no move found for it);
//  - at an edge where the void's own angle, between two of its boundary
//    faces, is below the target, so every tet there is too;
//  - two or more faces on the void's boundary;
//  - none of these: all four vertices on the boundary, and no move helped.
// Combinatorial, with floating-point angles: it only reports.
#pragma once
#include <unordered_set>
#include <vector>

#include "algorithms/fill/void_optimise.h"
#include "kernel/face_key.h"
#include "robust/tet_store.h"

namespace hexgap {

// `on_boundary`: per point, on the void's boundary or another cell;
// `boundary_faces`: the void's boundary faces.
void classify_below_target(const TetStore& store, const std::vector<char>& on_boundary,
                           const std::unordered_set<FaceKey, FaceKeyHash>& boundary_faces, const VoidOptimiseOptions& o,
                           VoidOptimiseStats& stats);

}  // namespace hexgap
