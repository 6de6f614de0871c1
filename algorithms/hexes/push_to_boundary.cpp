#include "algorithms/hexes/push_to_boundary.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "algorithms/hexes/boundary_contact.h"
#include "algorithms/hexes/extract_hexes.h"
#include "algorithms/hexes/hex_shape.h"
#include "kernel/cells.h"
#include "kernel/check.h"
#include "kernel/surface_distance.h"

namespace hexgap {
namespace {

constexpr int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                  {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

// A hex's volume as 24 tets around its centroid (floating point, a figure).
double hex_volume(const std::vector<Vec3>& pts, const std::array<Index, 8>& h) {
  const auto& topo = topology(CellType::Hex);
  Vec3 c{0, 0, 0};
  for (Index v : h) c = c + 0.125 * pts[v];
  double vol = 0;
  for (int f = 0; f < 6; ++f) {
    const auto& fv = topo.faces[f].v;
    Vec3 m{0, 0, 0};
    for (int k = 0; k < 4; ++k) m = m + 0.25 * pts[h[fv[k]]];
    for (int k = 0; k < 4; ++k) {
      const Vec3 a = pts[h[fv[k]]], b = pts[h[fv[(k + 1) % 4]]];
      vol += dot(cross(a - c, b - c), m - c) / 6;
    }
  }
  return std::fabs(vol);
}

// The proposed move of every active vertex of the hex union's boundary:
// along the union's outward normal (area-weighted over its quads), by at
// most `step` cells (a cell: the vertex's mean hex edge) and no nearer than
// `margin` cells to the boundary. A vertex within reach with no room left is
// no longer active.
std::vector<Vec3> proposed_moves(const std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& hexes,
                                 const PolySurface& skin, std::vector<char>& active, const SurfaceDistance& tree,
                                 const PushOptions& o) {
  const std::size_t np = points.size();
  std::vector<Vec3> normal(np, Vec3{0, 0, 0});
  for (const Facet& f : skin.facets) {
    const Vec3 n = cross(points[f.v[2]] - points[f.v[0]], points[f.v[3]] - points[f.v[1]]);
    for (int k = 0; k < 4; ++k) normal[f.v[k]] = normal[f.v[k]] + n;
  }
  std::vector<double> edge_sum(np, 0), edge_count(np, 0);
  for (const auto& h : hexes)
    for (const auto& e : kHexEdges) {
      const double l = norm(points[h[e[0]]] - points[h[e[1]]]);
      for (int k = 0; k < 2; ++k) {
        edge_sum[h[e[k]]] += l;
        edge_count[h[e[k]]] += 1;
      }
    }
  std::vector<Vec3> move(np, Vec3{0, 0, 0});
  for (std::size_t v = 0; v < np; ++v) {
    const double nn = norm(normal[v]);
    if (!active[v] || !(nn > 0) || edge_count[v] == 0) {
      active[v] = 0;
      continue;
    }
    const Vec3 d = (1 / nn) * normal[v];
    const double len = edge_sum[v] / edge_count[v];
    const double gap = tree.distance_along(points[v], d);
    if (!(len > 0) || !(gap <= o.reach * len)) continue;
    double m = std::min(gap - o.margin * len, o.step * len);
    // The nearest boundary point may be nearer than along the normal (an
    // oblique boundary): halved until the margin holds, at most four times.
    for (int k = 0; k < 5 && m > 0; ++k, m *= 0.5) {
      if (tree.distance(points[v] + m * d) >= o.margin * len) break;
      if (k == 4) m = 0;
    }
    if (m > 0)
      move[v] = m * d;
    else
      active[v] = 0;
  }
  return move;
}

bool moves(Vec3 m) { return m.x != 0 || m.y != 0 || m.z != 0; }

// Each hex's floor (the header's two cases): `in_band` hexes may leave the
// band, down to min_scaled_jacobian, while the budget lasts; `left` marks
// those below it in the current positions. A floor above the band makes
// the band start there (no hex may leave it: the rule before the budget).
class ShapeFloors {
 public:
  ShapeFloors(const std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& hexes,
              const PushOptions& options)
      : high_(std::max(options.high_scaled_jacobian, options.min_scaled_jacobian)),
        floor_(hexes.size()),
        in_band_(hexes.size(), 0),
        left_(hexes.size(), 0) {
    std::size_t band = 0;
    for (std::size_t h = 0; h < hexes.size(); ++h) {
      const double own = min_corner_scaled_jacobian(points, hexes[h]);
      in_band_[h] = own >= high_;
      band += in_band_[h];
      floor_[h] =
          std::max(kMinHexScaledJacobian, in_band_[h] ? options.min_scaled_jacobian : own - options.below_floor_slack);
    }
    const double keep = std::ceil(options.keep_high_share * static_cast<double>(hexes.size()));
    budget_ = static_cast<double>(band) > keep ? band - static_cast<std::size_t>(keep) : 0;
  }
  // Whether hex h, now at scaled Jacobian sj, may stay so; updates the budget.
  bool within(Index h, double sj) {
    if (!(sj >= floor_[h])) return false;
    if (!in_band_[h]) return true;
    const bool below = sj < high_;
    if (below == static_cast<bool>(left_[h])) return true;
    if (below && spent_ >= budget_) return false;
    left_[h] = below;
    below ? ++spent_ : --spent_;
    return true;
  }
  std::size_t spent() const { return spent_; }
  struct Snapshot {
    std::vector<char> left;
    std::size_t spent;
  };
  Snapshot snapshot() const { return {left_, spent_}; }
  void restore(const Snapshot& s) {
    left_ = s.left;
    spent_ = s.spent;
  }

 private:
  double high_;
  std::vector<double> floor_;
  std::vector<char> in_band_, left_;
  std::size_t budget_ = 0, spent_ = 0;
};

// One pass's moves settled: every hex they affect is checked (no contact
// with the boundary, positive, well shaped, within its floor); the corners of
// a failing hex have their moves halved, at most 3 times, then undone.
// Returns each mover's level (0: the full move, 1-3: halved that often, 4: undone).
std::vector<int> settle_moves(std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& hexes,
                              const std::vector<std::vector<Index>>& hexes_at, const std::vector<Vec3>& move,
                              const std::vector<Index>& movers, const BoundaryContacts& contacts,
                              const std::vector<Index>& id_of, const PushOptions& options, ShapeFloors& floors,
                              PushStats& st) {
  std::set<Index> affected;
  for (Index v : movers)
    for (Index h : hexes_at[v]) affected.insert(h);
  const std::vector<Vec3> origin = points;
  const ShapeFloors::Snapshot at_origin = floors.snapshot();
  std::vector<int> level(points.size(), 0);
  auto scale = [](int l) { return l >= 4 ? 0.0 : std::ldexp(1.0, -l); };
  std::vector<Index> pending(affected.begin(), affected.end());
  // Each round that does not end the pass raises some vertex's level, at
  // most 4 times each: a checked bound.
  const std::size_t round_bound = 4 * movers.size() + 1;
  std::size_t rounds = 0;
  while (!pending.empty()) {
    ++st.rounds;
    HEXGAP_CHECK_MSG(++rounds <= round_bound, "push rounds exceeded their bound");
    for (Index v : movers) points[v] = origin[v] + scale(level[v]) * move[v];
    std::vector<std::array<Index, 8>> subset;
    for (Index h : pending) subset.push_back(hexes[h]);
    const std::vector<char> touch = contacts.touching(points, subset, id_of);
    std::set<Index> next, lower;  // each vertex lowered once per round
    bool failed = false;
    for (std::size_t i = 0; i < pending.size(); ++i) {
      const auto& h = hexes[pending[i]];
      const bool ok = !touch[i] && positive_hex(points, h) && well_shaped(points, h, options.max_condition) &&
                      floors.within(pending[i], min_corner_scaled_jacobian(points, h));
      if (ok) continue;
      failed = true;
      for (Index v : h)
        if (moves(move[v]) && level[v] < 4) lower.insert(v);
    }
    for (Index v : lower) {
      ++level[v];
      for (Index g : hexes_at[v]) next.insert(g);
    }
    if (!failed) break;
    // Nothing left to lower: the failing hexes' corners are all back where
    // they were, where they passed (cannot fail then; a guard).
    if (lower.empty()) {
      for (Index v : movers) {
        points[v] = origin[v];
        level[v] = 4;
      }
      floors.restore(at_origin);
      break;
    }
    pending.assign(next.begin(), next.end());
  }
  return level;
}

double total_volume(const std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& hexes) {
  double v = 0;
  for (const auto& h : hexes) v += hex_volume(points, h);
  return v;
}

}  // namespace

PushStats push_hexes_to_boundary(std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& hexes,
                                 const std::vector<char>& anchored, const PolySurface& boundary,
                                 const std::vector<Index>& id_of, const PushOptions& options) {
  PushStats st;
  if (hexes.empty()) return st;
  const SurfaceDistance tree(boundary);  // floating point: proposes moves only
  const std::size_t np = points.size();
  // The union's boundary faces (its topology does not change; its positions do).
  const PolySurface skin = hex_union_boundary(points, hexes);
  double edge = 0;
  for (const Facet& f : skin.facets) edge += norm(points[f.v[1]] - points[f.v[0]]);
  const BoundaryContacts contacts(boundary,
                                  skin.facets.empty() ? 0 : 2 * edge / static_cast<double>(skin.facets.size()));
  std::vector<std::vector<Index>> hexes_at(np);
  for (Index h = 0; h < static_cast<Index>(hexes.size()); ++h)
    for (Index v : hexes[h]) hexes_at[v].push_back(h);
  ShapeFloors floors(points, hexes, options);
  const double before = total_volume(points, hexes);
  std::vector<char> ever_moved(np, 0);
  // Active: may still move. A vertex at the margin or whose whole move was
  // undone leaves the set (its neighbours' later moves could make room
  // again; measured: keeping them changed the shares by 0.1-0.3 points and
  // cost most of the time); one out of reach stays (its normal turns as its
  // neighbours move).
  std::vector<char> active(np, 0);
  for (const Facet& f : skin.facets)
    for (int k = 0; k < 4; ++k) active[f.v[k]] = !anchored[f.v[k]];
  for (int pass = 0; pass < options.passes; ++pass) {
    const std::vector<Vec3> move = proposed_moves(points, hexes, skin, active, tree, options);
    std::vector<Index> movers;
    for (Index v = 0; v < static_cast<Index>(np); ++v)
      if (moves(move[v])) movers.push_back(v);
    if (movers.empty()) break;
    const std::vector<int> level =
        settle_moves(points, hexes, hexes_at, move, movers, contacts, id_of, options, floors, st);
    for (Index v : movers) {
      if (level[v] >= 4) {
        ++st.undone;
        active[v] = 0;
      } else {
        ever_moved[v] = 1;
      }
    }
  }
  st.left_band = floors.spent();
  st.moved = static_cast<std::size_t>(std::count(ever_moved.begin(), ever_moved.end(), 1));
  st.volume_gained = total_volume(points, hexes) - before;
  return st;
}

}  // namespace hexgap
