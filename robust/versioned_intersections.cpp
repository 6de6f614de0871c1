#include "robust/versioned_intersections.h"

#include <algorithm>

#include "kernel/face_key.h"

namespace hexgap {

std::size_t VersionedIntersections::SignatureHash::operator()(const std::array<Index, 4>& v) const {
  return hash_ids(v);
}

std::vector<std::pair<Index, Index>> VersionedIntersections::pairs(const PolySurface& s) {
  if (index_ && !std::equal(s.points.begin(), s.points.end(), seen_.points.begin(), seen_.points.end(),
                            [](Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }))
    *this = VersionedIntersections();  // other points: start again from this version
  const bool first = !index_;
  if (first) seen_.points = s.points;
  // This version's facets in seen_'s ids; the new ones appended.
  std::vector<Index> seen_id(s.facets.size());
  std::vector<char> present(seen_.facets.size() + s.facets.size(), 0);
  std::vector<Index> added;
  for (std::size_t f = 0; f < s.facets.size(); ++f) {
    auto [it, fresh] = id_of_.emplace(s.facets[f].v, static_cast<Index>(seen_.facets.size()));
    if (fresh) seen_.facets.push_back(s.facets[f]);
    seen_id[f] = it->second;
    if (present[it->second]) {  // the same facet twice in one version: no identity to go by
      *this = VersionedIntersections();
      return intersecting_facet_pairs(s);
    }
    if (fresh || it->second >= static_cast<Index>(present_.size()) || !present_[it->second])
      added.push_back(it->second);
    present[it->second] = 1;
  }
  present.resize(seen_.facets.size());
  std::vector<Index> removed;
  for (std::size_t g = 0; g < present_.size(); ++g)
    if (present_[g] && !present[g]) removed.push_back(static_cast<Index>(g));
  present_ = std::move(present);
  if (first) {
    for (const auto& [f, g] : intersecting_facet_pairs(seen_)) pairs_.insert({f, g});
    index_.emplace(seen_);
    checked_ += s.facets.size();
  } else {
    for (auto it = pairs_.begin(); it != pairs_.end();)
      it = present_[it->first] && present_[it->second] ? std::next(it) : pairs_.erase(it);
    index_->update(seen_, removed, added);
    for (const auto& p : index_->intersections_of(seen_, added)) pairs_.insert(p);
    checked_ += added.size();
  }
  std::vector<Index> here(seen_.facets.size(), kNone);  // seen_ id -> facet of s
  for (std::size_t f = 0; f < s.facets.size(); ++f) here[seen_id[f]] = static_cast<Index>(f);
  std::vector<std::pair<Index, Index>> out;
  for (const auto& [f, g] : pairs_) {
    const Index a = here[f], b = here[g];
    out.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace hexgap
