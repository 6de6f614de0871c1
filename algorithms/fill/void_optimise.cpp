#include "algorithms/fill/void_optimise.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "kernel/cells.h"
#include "kernel/face_key.h"
#include "kernel/progress.h"
#include "kernel/quality.h"
#include "robust/tet_store.h"

namespace hexgap {

namespace {

constexpr double kInverted = -1;  // the rating of a tet that floating point finds not positive

// Floating-point rating of a tet: its smallest dihedral angle, or kInverted.
// It only ranks moves; the store decides positivity exactly.
double rating(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  if (!(dot(cross(b - a, c - a), d - a) > 0)) return kInverted;
  return tet_min_dihedral_degrees(a, b, c, d);
}

double rating(const std::vector<Vec3>& p, const Tet& t) { return rating(p[t[0]], p[t[1]], p[t[2]], p[t[3]]); }

bool even_permutation(const Tet& of, const Tet& as) {
  int pos[4];
  for (int i = 0; i < 4; ++i) pos[i] = static_cast<int>(std::find(of.begin(), of.end(), as[i]) - of.begin());
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) inversions += pos[i] > pos[j];
  return inversions % 2 == 0;
}

// A pattern search (the six axis steps, halved when none helps) for the
// point that maximises rate(x), from `start`; returns it, its rating in `rated`.
template <class Rate>
Vec3 pattern_search(Vec3 start, double step, const Rate& rate, double& rated) {
  Vec3 x = start;
  rated = rate(x);
  const double smallest = 1e-3 * step;
  const Vec3 directions[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int round = 0; round < 40 && step > smallest; ++round) {
    Vec3 better = x;
    double best = rated;
    for (const Vec3& d : directions) {
      const Vec3 y = x + step * d;
      if (const double q = rate(y); q > best) {
        best = q;
        better = y;
      }
    }
    if (best > rated) {
      rated = best;
      x = better;
    } else {
      step *= 0.5;
    }
  }
  return x;
}

class Optimiser {
 public:
  // `quads`: the quad faces of the other cells, on whose four corners no new
  // tet may stand (it would only fill the warp between the quad's two splits).
  Optimiser(TetStore& store, const std::unordered_set<FaceKey, FaceKeyHash>& quads, const VoidOptimiseOptions& o,
            VoidOptimiseStats& stats)
      : store_(store), quads_(quads), o_(o), stats_(stats) {}

  // One pass over the tets below the target, worst first; true when a move was kept.
  bool pass() {
    std::vector<std::pair<double, TetId>> bad;
    for (TetId t = 0; t < static_cast<TetId>(store_.tet_slots()); ++t)
      if (store_.alive(t)) {
        const double r = fresh_rating(store_.tet(t));
        if (r < o_.target_degrees) bad.push_back({r, t});
      }
    std::sort(bad.begin(), bad.end());
    bool moved = false;
    for (const auto& [r, t] : bad)
      if (store_.alive(t) && fresh_rating(store_.tet(t)) < o_.target_degrees) moved |= improve(t);
    return moved;
  }

  // The first kept move among the tet's edges, faces and inner vertices.
  bool improve(TetId t) {
    const Tet T = store_.tet(t);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (remove_edge(T[i], T[j])) return true;
    for (int k = 0; k < 4; ++k)
      if (flip_23(t, k)) return true;
    if (o_.smooth)
      for (Index v : T)
        if (!store_.is_locked(v) && smooth(v)) return true;
    for (Index v : T)
      if (!store_.is_locked(v) && contract(v)) return true;
    return false;
  }

 private:
  // A tet on a quad's four corners rates as inverted, old or new.
  double fresh_rating(const Tet& t) const { return quads_.count(make_key(t)) ? kInverted : rating(store_.points(), t); }

  double worst_of(const std::vector<TetId>& tets) const {
    double w = std::numeric_limits<double>::infinity();
    for (TetId t : tets) w = std::min(w, fresh_rating(store_.tet(t)));
    return w;
  }

  bool keep(const std::vector<TetId>& old, const std::vector<Tet>& fresh, std::size_t& counter) {
    const TetRefusal r = store_.replace(old, fresh);
    if (r != TetRefusal::None) {
      ++stats_.refused_exact;
      return false;
    }
    ++counter;
    return true;
  }

  // The ring of edge (a, b): r_0 ... r_{k-1} with every (a, b, r_i, r_i+1)
  // an even permutation of a tet around the edge (so the ring turns
  // counter-clockwise seen from b). Empty when the ring does not close (an
  // edge on the void's boundary) or is too long.
  std::vector<Index> ring(Index a, Index b, const std::vector<TetId>& around) const {
    std::unordered_map<Index, Index> next;
    for (TetId t : around) {
      const Tet& T = store_.tet(t);
      Index others[2];
      int n = 0;
      for (Index v : T)
        if (v != a && v != b) others[n++] = v;
      if (even_permutation(T, {a, b, others[0], others[1]}))
        next[others[0]] = others[1];
      else
        next[others[1]] = others[0];
    }
    std::vector<Index> loop{next.begin()->first};
    while (loop.size() <= around.size()) {
      auto it = next.find(loop.back());
      if (it == next.end()) return {};
      if (it->second == loop.front()) break;
      loop.push_back(it->second);
    }
    if (loop.size() != around.size()) return {};
    return loop;
  }

  // Klincsek's programme: the triangulation of the ring that maximises the
  // worst rating of the tets (r_i, r_m, r_j, b) and (r_i, r_j, r_m, a).
  bool remove_edge(Index a, Index b) {
    const std::vector<TetId> around = store_.tets_around(a, b);
    const int k = static_cast<int>(around.size());
    if (k < 3 || k > o_.max_ring) return false;
    const std::vector<Index> r = ring(a, b, around);
    if (r.empty()) return false;
    auto triangle = [&](int i, int m, int j) {
      return std::min(fresh_rating({r[i], r[m], r[j], b}), fresh_rating({r[i], r[j], r[m], a}));
    };
    constexpr double kNoTriangle = -std::numeric_limits<double>::infinity();
    std::vector<std::vector<double>> best(k, std::vector<double>(k, std::numeric_limits<double>::infinity()));
    std::vector<std::vector<int>> choice(k, std::vector<int>(k, -1));
    for (int len = 2; len < k; ++len)
      for (int i = 0; i + len < k; ++i) {
        const int j = i + len;
        best[i][j] = kNoTriangle;
        for (int m = i + 1; m < j; ++m) {
          const double q = std::min({best[i][m], best[m][j], triangle(i, m, j)});
          if (q > best[i][j]) {
            best[i][j] = q;
            choice[i][j] = m;
          }
        }
      }
    if (!(best[0][k - 1] > worst_of(around))) return false;
    std::vector<Tet> fresh;
    std::vector<std::pair<int, int>> todo{{0, k - 1}};
    while (!todo.empty()) {
      const auto [i, j] = todo.back();
      todo.pop_back();
      if (j - i < 2) continue;
      const int m = choice[i][j];
      fresh.push_back({r[i], r[m], r[j], b});
      fresh.push_back({r[i], r[j], r[m], a});
      todo.push_back({i, m});
      todo.push_back({m, j});
    }
    return keep(around, fresh, stats_.edge_removals);
  }

  // The two tets on the face of t opposite corner k become three around the
  // edge between their apexes.
  bool flip_23(TetId t, int k) {
    const TetId u = store_.across(t, k);
    if (u == kNone) return false;
    const Tet& T = store_.tet(t);
    const Index d = T[k];
    const Index f0 = T[kTetOutwardFace[k][0]], f1 = T[kTetOutwardFace[k][1]], f2 = T[kTetOutwardFace[k][2]];
    Index e = kNone;
    for (Index v : store_.tet(u))
      if (v != f0 && v != f1 && v != f2) e = v;
    const std::vector<Tet> fresh{{d, e, f0, f1}, {d, e, f1, f2}, {d, e, f2, f0}};
    double worst_new = std::numeric_limits<double>::infinity();
    for (const Tet& n : fresh) worst_new = std::min(worst_new, fresh_rating(n));
    if (!(worst_new > worst_of({t, u}))) return false;
    return keep({t, u}, fresh, stats_.flips_23);
  }

  // The worst rating of v's star with v at x.
  double star_rating(Index v, const std::vector<TetId>& star, Vec3 x) const {
    const auto& p = store_.points();
    double w = std::numeric_limits<double>::infinity();
    for (TetId t : star) {
      Vec3 c[4];
      for (int i = 0; i < 4; ++i) c[i] = store_.tet(t)[i] == v ? x : p[store_.tet(t)[i]];
      w = std::min(w, rating(c[0], c[1], c[2], c[3]));
    }
    return w;
  }

  // A pattern search for the position of v that maximises its star's worst
  // rating, from the better of its place and its neighbours' centroid.
  bool smooth(Index v) {
    const std::vector<TetId> star = store_.tets_around(v);
    if (star.empty()) return false;
    const auto& p = store_.points();
    Vec3 centroid{0, 0, 0};
    double spacing = 0;
    int n = 0;
    for (TetId t : star)
      for (Index w : store_.tet(t))
        if (w != v) {
          centroid = centroid + p[w];
          spacing += norm(p[w] - p[v]);
          ++n;
        }
    centroid = (1.0 / n) * centroid;
    const double start = star_rating(v, star, p[v]);
    const Vec3 from = star_rating(v, star, centroid) > start ? centroid : p[v];
    double best = 0;
    const Vec3 x = pattern_search(
        from, 0.1 * spacing / n, [&](Vec3 y) { return star_rating(v, star, y); }, best);
    if (!(best > start)) return false;
    if (store_.move(v, x) != TetRefusal::None) {
      ++stats_.refused_exact;
      return false;
    }
    ++stats_.smoothing_moves;
    return true;
  }

  // Edge contraction: the inner vertex v merged into the neighbour w that
  // rates best; v's star becomes the cone from w over the part of v's link
  // away from w, whose boundary is v's link (so the store's check holds).
  bool contract(Index v) {
    const std::vector<TetId> star = store_.tets_around(v);
    std::vector<Index> neighbours;
    for (TetId t : star)
      for (Index w : store_.tet(t))
        if (w != v && std::find(neighbours.begin(), neighbours.end(), w) == neighbours.end()) neighbours.push_back(w);
    double best = worst_of(star);
    std::vector<Tet> chosen;
    for (Index w : neighbours) {
      std::vector<Tet> fresh;
      double worst = std::numeric_limits<double>::infinity();
      for (TetId t : star) {
        Tet T = store_.tet(t);
        if (std::find(T.begin(), T.end(), w) != T.end()) continue;
        std::replace(T.begin(), T.end(), v, w);
        worst = std::min(worst, fresh_rating(T));
        fresh.push_back(T);
      }
      if (worst > best) {
        best = worst;
        chosen = std::move(fresh);
      }
    }
    if (chosen.empty()) return false;
    return keep(star, chosen, stats_.contractions);
  }

  TetStore& store_;
  const std::unordered_set<FaceKey, FaceKeyHash>& quads_;
  const VoidOptimiseOptions& o_;
  VoidOptimiseStats& stats_;
};

// The smallest dihedral angle at edge (a, b) of tet t, in degrees.
double dihedral_at(const std::vector<Vec3>& p, const Tet& t, Index a, Index b) {
  Index o[2];
  int n = 0;
  for (Index v : t)
    if (v != a && v != b) o[n++] = v;
  const Vec3 e = p[b] - p[a];
  const Vec3 n1 = cross(e, p[o[0]] - p[a]), n2 = cross(e, p[o[1]] - p[a]);
  double angle = 0;
  angle_degrees(n1, n2, angle);
  return angle;
}

// Why a tet below the target stays there (VoidOptimiseStats, one reason each).
void classify_remaining(const TetStore& store, const std::vector<char>& on_boundary,
                        const std::unordered_set<FaceKey, FaceKeyHash>& boundary_faces, const VoidOptimiseOptions& o,
                        VoidOptimiseStats& stats) {
  const auto& p = store.points();
  for (TetId t = 0; t < static_cast<TetId>(store.tet_slots()); ++t) {
    if (!store.alive(t)) continue;
    const Tet& T = store.tet(t);
    if (!(rating(p, T) < o.target_degrees)) continue;
    if (std::any_of(T.begin(), T.end(), [&](Index v) { return !on_boundary[v]; })) {
      ++stats.below_with_inner_vertex;
      continue;
    }
    bool forced_angle = false;
    for (int i = 0; i < 4 && !forced_angle; ++i)
      for (int j = i + 1; j < 4 && !forced_angle; ++j) {
        const std::vector<TetId> around = store.tets_around(T[i], T[j]);
        int faces_on_boundary = 0;
        double angle = 0;
        for (TetId u : around) {
          angle += dihedral_at(p, store.tet(u), T[i], T[j]);
          for (int k = 0; k < 4; ++k) {
            const Tet& U = store.tet(u);
            const Index a = U[(k + 1) % 4], b = U[(k + 2) % 4], c = U[(k + 3) % 4];
            const bool has_edge = (a == T[i] || b == T[i] || c == T[i]) && (a == T[j] || b == T[j] || c == T[j]);
            if (has_edge && boundary_faces.count(make_key(std::array<Index, 3>{a, b, c}))) ++faces_on_boundary;
          }
        }
        forced_angle = faces_on_boundary >= 2 && angle < o.target_degrees;
      }
    if (forced_angle) {
      ++stats.below_boundary_angle;
      continue;
    }
    int faces = 0;
    for (int k = 0; k < 4; ++k)
      faces += boundary_faces.count(make_key(std::array<Index, 3>{T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]})) > 0;
    if (faces >= 2)
      ++stats.below_boundary_faces;
    else
      ++stats.below_no_move;
  }
}

}  // namespace

VoidOptimiseStats optimise_void_tets(CellMesh& mesh, const VoidOptimiseOptions& options) {
  VoidOptimiseStats stats;
  CellBlock& block = mesh.block(CellType::Tet);
  const std::size_t count = block.size();
  stats.tets_before = stats.tets_after = count;
  if (count == 0) return stats;
  std::vector<Tet> tets(count);
  for (std::size_t t = 0; t < count; ++t) {
    const Index* q = mesh.cell(CellType::Tet, t);
    tets[t] = {q[0], q[1], q[2], q[3]};
  }
  // Locked: the vertices of every other cell and of the void's boundary faces.
  std::vector<char> on_boundary(mesh.points.size(), 0);
  for (int type = 0; type < kCellTypeCount; ++type)
    if (static_cast<CellType>(type) != CellType::Tet)
      for (Index v : mesh.cells[type].vertices) on_boundary[v] = 1;
  std::unordered_set<FaceKey, FaceKeyHash> boundary_faces;
  for (const auto& f : oriented_boundary(tets)) {
    boundary_faces.insert(make_key(f));
    for (Index v : f) on_boundary[v] = 1;
  }
  std::unordered_set<FaceKey, FaceKeyHash> quads;
  for (int type = 0; type < kCellTypeCount; ++type) {
    const CellType ct = static_cast<CellType>(type);
    if (ct == CellType::Tet) continue;
    const CellTopology& topo = topology(ct);
    for (std::size_t i = 0; i < mesh.block(ct).size(); ++i)
      for (int f = 0; f < topo.face_count; ++f) {
        if (topo.faces[f].size != 4) continue;
        std::array<Index, 4> q{};
        for (int k = 0; k < 4; ++k) q[k] = mesh.cell(ct, i)[topo.faces[f].v[k]];
        quads.insert(make_key(q));
      }
  }
  TetStore store(mesh.points, tets);
  for (std::size_t v = 0; v < on_boundary.size(); ++v)
    if (on_boundary[v]) store.lock_vertex(static_cast<Index>(v));
  for (const Tet& t : tets) {
    const double r = rating(mesh.points, t);
    stats.min_dihedral_before = std::min(stats.min_dihedral_before, r);
    stats.below_target_before += r < options.target_degrees;
  }
  Optimiser optimiser(store, quads, options, stats);
  ProgressTask progress("void optimisation (passes)", std::max(options.max_passes, 0));
  while (stats.passes < static_cast<std::size_t>(std::max(options.max_passes, 0))) {
    progress.advance_to(static_cast<double>(stats.passes));
    ++stats.passes;
    if (!optimiser.pass()) break;
  }
  classify_remaining(store, on_boundary, boundary_faces, options, stats);
  const std::vector<Tet> kept = store.alive_tets();
  const int ref = block.refs.empty() ? 0 : block.refs.front();  // the void's tets share one
  block.vertices.clear();
  block.refs.assign(kept.size(), ref);
  for (const Tet& t : kept) {
    block.vertices.insert(block.vertices.end(), t.begin(), t.end());
    const double r = rating(store.points(), t);
    stats.min_dihedral_after = std::min(stats.min_dihedral_after, r);
    stats.below_target_after += r < options.target_degrees;
  }
  mesh.points = store.points();
  stats.tets_after = kept.size();
  if (stats.contractions > 0) remove_unused_points(mesh);
  return stats;
}

}  // namespace hexgap
