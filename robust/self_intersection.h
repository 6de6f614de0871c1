// Exact self-intersection of a polygon surface (triangles and quads). Two
// facets intersect when they meet anywhere other than in exactly the vertices
// and edges they share (by index), for any choice of diagonal of each quad
// (kernel/contact.h). Candidates from CGAL's Box_intersection_d on exact
// double bounding boxes; decisions by the kernel predicates; parallel with TBB.
// No precondition on the surface's topology.
#pragma once
#include <unordered_map>
#include <utility>
#include <vector>

#include "kernel/contact.h"
#include "kernel/surface.h"

namespace hexgap {

// Pairs (f, g), f < g, of facets of `s` that intersect; sorted, unique.
// A facet that is not sound on its own (degenerate, or a quad folding onto
// itself for one of its diagonals) is reported as the pair (f, f).
std::vector<std::pair<Index, Index>> intersecting_facet_pairs(const PolySurface& s);

// The same by testing all pairs (the brute-force oracle for tests).
std::vector<std::pair<Index, Index>> intersecting_facet_pairs_brute_force(const PolySurface& s);

IndexedFacet indexed_facet(const PolySurface& s, Index f);

// Incremental self-intersection for a surface under local edits: a hashed
// uniform grid of facet bounding boxes. After the surface changes, call
// update() with the facets removed and added (ids stay those of the surface);
// intersections_of() re-checks only the given facets against the indexed rest.
// Cost of a local re-check: independent of the surface size.
class IncrementalIntersectionIndex {
 public:
  explicit IncrementalIntersectionIndex(const PolySurface& s);
  // Facets `removed` are dropped from the index, facets `added` inserted
  // (their geometry read from `s`).
  void update(const PolySurface& s, const std::vector<Index>& removed, const std::vector<Index>& added);
  // Pairs (min, max) between each facet of `facets` and any indexed facet that
  // cross (plus (f, f) for a facet that is not sound).
  std::vector<std::pair<Index, Index>> intersections_of(const PolySurface& s, const std::vector<Index>& facets) const;
  std::size_t indexed_facets() const { return boxes_.size(); }

 private:
  struct Box {
    double lo[3], hi[3];
  };
  using CellKey = std::uint64_t;
  Box box_of(const PolySurface& s, Index f) const;
  void cells_of(const Box& b, std::vector<CellKey>& out, bool& oversized) const;
  void insert(const PolySurface& s, Index f);
  void erase(Index f);
  double origin_[3] = {0, 0, 0};
  double cell_ = 1;
  std::unordered_map<Index, Box> boxes_;
  std::unordered_map<CellKey, std::vector<Index>> grid_;
  std::vector<Index> oversized_;
};

}  // namespace hexgap
