#include "algorithms/boundary/hausdorff_screen.h"

#include <algorithm>
#include <cmath>

#include "kernel/grid_cells.h"

namespace hexgap {
namespace {

constexpr long kMaxCellsPerFacet = 512;  // larger input facets are tried for every query

}  // namespace

bool InputProximity::triangle_near(Vec3 a, Vec3 b, Vec3 c) const {
  for (const Vec3& s : {(1.0 / 3) * (a + b + c), 0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)})
    if (!near(s)) return false;
  return true;
}

InputProximity::InputProximity(const PolySurface& input, double eps) : input_(input), eps_(eps) {
  BoundingBox all;
  for (const Vec3& p : input.points) all.add(p);
  if (all.empty()) return;
  for (int c = 0; c < 3; ++c) origin_[c] = all.min[c];
  // Cells of about the mean edge length, never below eps: a query box
  // (2 eps wide) meets at most 3 cells along each axis.
  double mean = 0;
  for (const Facet& f : input.facets) mean += norm(input.points[f.v[1]] - input.points[f.v[0]]);
  mean = input.facets.empty() ? 1 : mean / static_cast<double>(input.facets.size());
  cell_ = std::max(mean, eps);
  if (!(cell_ > 0) || !std::isfinite(cell_)) cell_ = std::max(all.diagonal(), 1.0);
  for (Index f = 0; f < static_cast<Index>(input.facets.size()); ++f) {
    const Facet& F = input.facets[f];
    long lo[3], hi[3], count = 1;
    for (int c = 0; c < 3; ++c) {
      double a = input.points[F.v[0]][c], b = a;
      for (int k = 1; k < F.size(); ++k) {
        a = std::min(a, input.points[F.v[k]][c]);
        b = std::max(b, input.points[F.v[k]][c]);
      }
      lo[c] = grid_cell(a, origin_[c], cell_);
      hi[c] = grid_cell(b, origin_[c], cell_);
      count *= hi[c] - lo[c] + 1;
    }
    if (count > kMaxCellsPerFacet) {
      oversized_.push_back(f);
      continue;
    }
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long k = lo[2]; k <= hi[2]; ++k) grid_[grid_cell_key(i, j, k)].push_back(f);
  }
}

bool InputProximity::near(Vec3 p) const {
  if (!is_finite(p)) return false;
  auto within = [&](Index f) {
    const Facet& F = input_.facets[f];
    for (int k = 1; k + 1 < F.size(); ++k)
      if (point_triangle_distance(p, input_.points[F.v[0]], input_.points[F.v[k]], input_.points[F.v[k + 1]]) <= eps_)
        return true;
    return false;
  };
  for (Index f : oversized_)
    if (within(f)) return true;
  long lo[3], hi[3];
  for (int c = 0; c < 3; ++c) {
    lo[c] = grid_cell(p[c] - eps_, origin_[c], cell_);
    hi[c] = grid_cell(p[c] + eps_, origin_[c], cell_);
  }
  for (long i = lo[0]; i <= hi[0]; ++i)
    for (long j = lo[1]; j <= hi[1]; ++j)
      for (long k = lo[2]; k <= hi[2]; ++k) {
        const auto it = grid_.find(grid_cell_key(i, j, k));
        if (it == grid_.end()) continue;
        for (Index f : it->second)
          if (within(f)) return true;
      }
  return false;
}

RemovalScreen::RemovalScreen(const InputProximity& input, double eps, const std::vector<std::vector<Index>>& facets,
                             const std::vector<Vec3>& points)
    : input_(input), eps_(eps), P_(points), owned_by_(facets.size()) {
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (facets[f].empty()) continue;
    Vec3 c{0, 0, 0};
    for (Index v : facets[f]) c = c + P_[v];
    owned_by_[f].push_back((1.0 / static_cast<double>(facets[f].size())) * c);
  }
}

bool RemovalScreen::accepts(Index v, const std::vector<Index>& star, const std::vector<std::array<Index, 3>>& tris) {
  owned_.assign(1, P_[v]);  // the removed vertex is a point of the input surface too
  return owned_and_new_stay_near(star, tris);
}

bool RemovalScreen::accepts_replacement(const std::vector<Index>& old, const std::vector<std::array<Index, 3>>& tris) {
  owned_.clear();
  return owned_and_new_stay_near(old, tris);
}

bool RemovalScreen::owned_and_new_stay_near(const std::vector<Index>& star,
                                            const std::vector<std::array<Index, 3>>& tris) {
  // Output to input: samples of each new triangle.
  for (const auto& t : tris)
    if (!input_.triangle_near(P_[t[0]], P_[t[1]], P_[t[2]])) return false;
  // Input to output: the points the star owns.
  for (Index f : star)
    if (static_cast<std::size_t>(f) < owned_by_.size())
      owned_.insert(owned_.end(), owned_by_[f].begin(), owned_by_[f].end());
  owner_.assign(owned_.size(), -1);
  for (std::size_t i = 0; i < owned_.size(); ++i) {
    double best = HUGE_VAL;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const double d = point_triangle_distance(owned_[i], P_[tris[t][0]], P_[tris[t][1]], P_[tris[t][2]]);
      if (d < best) {
        best = d;
        owner_[i] = static_cast<int>(t);
      }
    }
    if (!(best <= eps_)) return false;
  }
  return true;
}

bool RemovalScreen::quad_stays_near(const std::array<Index, 4>& corners, const std::vector<int>& in_chart,
                                    const std::vector<Index>& others) const {
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < owned_.size(); ++i)
    if (std::find(in_chart.begin(), in_chart.end(), owner_[i]) != in_chart.end()) points.push_back(owned_[i]);
  for (Index f : others)
    if (static_cast<std::size_t>(f) < owned_by_.size())
      points.insert(points.end(), owned_by_[f].begin(), owned_by_[f].end());
  const Vec3 c0 = P_[corners[0]], c1 = P_[corners[1]], c2 = P_[corners[2]], c3 = P_[corners[3]];
  const std::array<std::array<Vec3, 3>, 4> tri{{{c0, c1, c2}, {c0, c2, c3}, {c1, c2, c3}, {c1, c3, c0}}};
  for (const auto& t : tri)
    if (!input_.triangle_near(t[0], t[1], t[2])) return false;
  for (int diagonal = 0; diagonal < 2; ++diagonal) {
    const auto& a = tri[2 * diagonal];
    const auto& b = tri[2 * diagonal + 1];
    for (const Vec3& p : points)
      if (!(std::min(point_triangle_distance(p, a[0], a[1], a[2]), point_triangle_distance(p, b[0], b[1], b[2])) <=
            eps_))
        return false;
  }
  return true;
}

void RemovalScreen::commit(const std::vector<Index>& star, Index first_new, std::size_t new_count) {
  owned_by_.resize(std::max(owned_by_.size(), static_cast<std::size_t>(first_new) + new_count));
  for (std::size_t i = 0; i < owned_.size(); ++i)
    owned_by_[static_cast<std::size_t>(first_new + owner_[i])].push_back(owned_[i]);
  for (Index f : star)
    if (static_cast<std::size_t>(f) < owned_by_.size()) std::vector<Vec3>().swap(owned_by_[f]);
}

}  // namespace hexgap
