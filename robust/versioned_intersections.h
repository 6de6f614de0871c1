// Self-intersection of a surface that changes from one version to the next
// by facets disappearing and appearing, its points fixed (the hex conflict
// rounds of §4: each round drops a few hexes, so a few facets of the void's
// boundary go and a few appear).
//
// Whether two facets cross depends on nothing but their own vertices (ids
// and positions): so a version's pairs are the previous version's pairs
// whose two facets are still there, plus the pairs of the facets that are
// new. Only those are checked, against an incremental index
// (self_intersection.h), with the same exact predicates: pairs(s) equals
// intersecting_facet_pairs(s) for every version s (tested against it).
// A facet is identified by its vertex ids in order (Facet::v).
#pragma once
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

#include "robust/self_intersection.h"

namespace hexgap {

class VersionedIntersections {
 public:
  // The pairs (f, g), f <= g, of facets of `s` that intersect (f == g: a
  // facet not sound on its own); sorted, unique. A version with other points
  // than the last one, or with one facet twice, is checked whole (and
  // starts the history again).
  std::vector<std::pair<Index, Index>> pairs(const PolySurface& s);
  std::size_t checked_facets() const { return checked_; }  // facets checked over all versions

 private:
  struct SignatureHash {
    std::size_t operator()(const std::array<Index, 4>& v) const;
  };
  PolySurface seen_;  // every facet of any version; ids stable
  std::unordered_map<std::array<Index, 4>, Index, SignatureHash> id_of_;
  std::vector<char> present_;  // per facet of seen_: in the last version
  std::optional<IncrementalIntersectionIndex> index_;
  std::set<std::pair<Index, Index>> pairs_;  // in seen_'s ids
  std::size_t checked_ = 0;
};

}  // namespace hexgap
