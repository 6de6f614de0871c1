#include "robust/self_intersection.h"

#include <CGAL/box_intersection_d.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "kernel/grid_cells.h"

namespace hexgap {

IndexedFacet indexed_facet(const PolySurface& s, Index f) {
  IndexedFacet out;
  const Facet& F = s.facets[f];
  for (int k = 0; k < 4; ++k) {
    out.id[k] = F.v[k];
    out.p[k] = F.v[k] == kNone ? Vec3{} : s.points[F.v[k]];
  }
  return out;
}

namespace {

using BoxD = CGAL::Box_intersection_d::Box_with_info_d<double, 3, Index>;

BoxD facet_box(const PolySurface& s, Index f) {
  const Facet& F = s.facets[f];
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c) lo[c] = hi[c] = s.points[F.v[0]][c];
  for (int k = 1; k < F.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], s.points[F.v[k]][c]);
      hi[c] = std::max(hi[c], s.points[F.v[k]][c]);
    }
  return BoxD(lo, hi, f);
}

void add_unsound(const PolySurface& s, std::vector<std::pair<Index, Index>>& out) {
  for (Index f = 0; f < static_cast<Index>(s.facets.size()); ++f)
    if (!facet_is_sound(indexed_facet(s, f))) out.emplace_back(f, f);
}

void sort_unique(std::vector<std::pair<Index, Index>>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

std::vector<std::pair<Index, Index>> intersecting_facet_pairs(const PolySurface& s) {
  std::vector<BoxD> boxes;
  boxes.reserve(s.facets.size());
  for (Index f = 0; f < static_cast<Index>(s.facets.size()); ++f) boxes.push_back(facet_box(s, f));
  std::vector<std::pair<Index, Index>> candidates;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const BoxD& a, const BoxD& b) {
    candidates.emplace_back(std::min(a.info(), b.info()), std::max(a.info(), b.info()));
  });
  std::vector<char> crosses(candidates.size(), 0);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, candidates.size(), 512), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i)
          crosses[i] = facets_cross(indexed_facet(s, candidates[i].first), indexed_facet(s, candidates[i].second));
      });
  std::vector<std::pair<Index, Index>> out;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (crosses[i]) out.push_back(candidates[i]);
  add_unsound(s, out);
  sort_unique(out);
  return out;
}

std::vector<std::pair<Index, Index>> intersecting_facet_pairs_brute_force(const PolySurface& s) {
  std::vector<std::pair<Index, Index>> out;
  const Index n = static_cast<Index>(s.facets.size());
  for (Index f = 0; f < n; ++f)
    for (Index g = f + 1; g < n; ++g)
      if (facets_cross(indexed_facet(s, f), indexed_facet(s, g))) out.emplace_back(f, g);
  add_unsound(s, out);
  sort_unique(out);
  return out;
}

// ---- incremental index ----

namespace {
constexpr int kMaxCellsPerFacet = 64;
}  // namespace

IncrementalIntersectionIndex::IncrementalIntersectionIndex(const PolySurface& s) {
  BoundingBox all;
  double extent_sum = 0;
  for (Index f = 0; f < static_cast<Index>(s.facets.size()); ++f) {
    Box b = box_of(s, f);
    double e = 0;
    for (int c = 0; c < 3; ++c) {
      e = std::max(e, b.hi[c] - b.lo[c]);
      all.add(Vec3{b.lo[0], b.lo[1], b.lo[2]});
      all.add(Vec3{b.hi[0], b.hi[1], b.hi[2]});
    }
    extent_sum += e;
  }
  if (!all.empty()) {
    for (int c = 0; c < 3; ++c) origin_[c] = all.min[c];
    double mean = s.facets.empty() ? 1 : extent_sum / static_cast<double>(s.facets.size());
    cell_ = 2 * mean;
  }
  if (!(cell_ > 0) || !std::isfinite(cell_)) cell_ = 1;
  for (Index f = 0; f < static_cast<Index>(s.facets.size()); ++f) insert(s, f);
}

IncrementalIntersectionIndex::Box IncrementalIntersectionIndex::box_of(const PolySurface& s, Index f) const {
  BoxD b = facet_box(s, f);
  Box out;
  for (int c = 0; c < 3; ++c) {
    out.lo[c] = b.min_coord(c);
    out.hi[c] = b.max_coord(c);
  }
  return out;
}

void IncrementalIntersectionIndex::cells_of(const Box& b, std::vector<CellKey>& out, bool& oversized) const {
  out.clear();
  long lo[3], hi[3];
  long count = 1;
  for (int c = 0; c < 3; ++c) {
    lo[c] = grid_cell(b.lo[c], origin_[c], cell_);
    hi[c] = grid_cell(b.hi[c], origin_[c], cell_);
    count *= hi[c] - lo[c] + 1;
    if (count > kMaxCellsPerFacet) break;
  }
  oversized = count > kMaxCellsPerFacet;
  if (oversized) return;
  for (long i = lo[0]; i <= hi[0]; ++i)
    for (long j = lo[1]; j <= hi[1]; ++j)
      for (long k = lo[2]; k <= hi[2]; ++k) out.push_back(grid_cell_key(i, j, k));
}

void IncrementalIntersectionIndex::insert(const PolySurface& s, Index f) {
  Box b = box_of(s, f);
  boxes_[f] = b;
  std::vector<CellKey> cells;
  bool oversized = false;
  cells_of(b, cells, oversized);
  if (oversized) oversized_.push_back(f);
  for (CellKey key : cells) grid_[key].push_back(f);
}

void IncrementalIntersectionIndex::erase(Index f) {
  auto it = boxes_.find(f);
  if (it == boxes_.end()) return;
  std::vector<CellKey> cells;
  bool oversized = false;
  cells_of(it->second, cells, oversized);
  auto drop = [f](std::vector<Index>& v) { v.erase(std::remove(v.begin(), v.end(), f), v.end()); };
  if (oversized) drop(oversized_);
  for (CellKey key : cells) {
    auto g = grid_.find(key);
    if (g == grid_.end()) continue;
    drop(g->second);
    if (g->second.empty()) grid_.erase(g);
  }
  boxes_.erase(it);
}

void IncrementalIntersectionIndex::update(const PolySurface& s, const std::vector<Index>& removed,
                                          const std::vector<Index>& added) {
  for (Index f : removed) erase(f);
  for (Index f : added) {
    erase(f);
    insert(s, f);
  }
}

std::vector<std::pair<Index, Index>> IncrementalIntersectionIndex::intersections_of(
    const PolySurface& s, const std::vector<Index>& facets) const {
  std::vector<std::pair<Index, Index>> out;
  std::vector<CellKey> cells;
  std::vector<Index> candidates;
  for (Index f : facets) {
    const IndexedFacet F = indexed_facet(s, f);
    if (!facet_is_sound(F)) out.emplace_back(f, f);
    Box b = box_of(s, f);
    bool oversized = false;
    cells_of(b, cells, oversized);
    candidates.clear();
    if (oversized) {
      for (const auto& [g, gb] : boxes_) candidates.push_back(g);
    } else {
      for (CellKey key : cells) {
        auto it = grid_.find(key);
        if (it != grid_.end()) candidates.insert(candidates.end(), it->second.begin(), it->second.end());
      }
      candidates.insert(candidates.end(), oversized_.begin(), oversized_.end());
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    for (Index g : candidates) {
      if (g == f) continue;
      const Box& gb = boxes_.at(g);
      bool overlap = true;
      for (int c = 0; c < 3; ++c) overlap = overlap && b.lo[c] <= gb.hi[c] && gb.lo[c] <= b.hi[c];
      if (overlap && facets_cross(F, indexed_facet(s, g))) out.emplace_back(std::min(f, g), std::max(f, g));
    }
  }
  sort_unique(out);
  return out;
}

}  // namespace hexgap
