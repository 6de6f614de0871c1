#include "algorithms/fill/void_optimise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "algorithms/fill/star_placement.h"
#include "algorithms/fill/void_leftovers.h"
#include "kernel/cells.h"
#include "kernel/face_key.h"
#include "kernel/progress.h"
#include "kernel/quality.h"
#include "robust/tet_store.h"

namespace hexgap {

namespace {

constexpr int kBoxSamples = 64;          // random places tried for a vertex before its pattern search
constexpr int kSmoothRounds = 40;        // pattern search rounds of a smoothing move
constexpr int kRelaxRounds = 12;         // and after each connectivity move of relax()
constexpr int kTidyRounds = 4;           // sweeps over the tets of a vertex removal
constexpr std::size_t kJointLimit = 12;  // vertices moved together at most (an inner vertex and its inner neighbours)

bool even_permutation(const Tet& of, const Tet& as) {
  int pos[4];
  for (int i = 0; i < 4; ++i) pos[i] = static_cast<int>(std::find(of.begin(), of.end(), as[i]) - of.begin());
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) inversions += pos[i] > pos[j];
  return inversions % 2 == 0;
}

class Optimiser {
 public:
  // `quads`: the quad faces of the other cells, on whose four corners no new
  // tet may stand (it would only fill the warp between the quad's two splits).
  Optimiser(TetStore& store, const std::unordered_set<FaceKey, FaceKeyHash>& quads, const VoidOptimiseOptions& o,
            VoidOptimiseStats& stats)
      : store_(store), quads_(quads), o_(o), stats_(stats) {}

  // One pass over the tets below the target, worst first; true when a move
  // was kept. `relaxing`: relax() is tried too (costly, so only once the
  // cheaper moves have nothing left to do).
  bool pass(bool relaxing) {
    std::vector<std::pair<double, TetId>> bad;
    for (TetId t = 0; t < static_cast<TetId>(store_.tet_slots()); ++t)
      if (store_.alive(t)) {
        const double r = fresh_rating(store_.tet(t));
        if (r < o_.target_degrees) bad.push_back({r, t});
      }
    std::sort(bad.begin(), bad.end());
    bool moved = false;
    for (const auto& [r, t] : bad)
      if (store_.alive(t) && fresh_rating(store_.tet(t)) < o_.target_degrees) moved |= improve(t, relaxing);
    return moved;
  }

  // The first kept move among the tet's edges, faces and inner vertices.
  bool improve(TetId t, bool relaxing) {
    const Tet T = store_.tet(t);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (remove_edge(T[i], T[j])) return true;
    for (int k = 0; k < 4; ++k)
      if (flip_23(t, k)) return true;
    if (o_.smooth) {
      for (Index v : T)
        if (!store_.is_locked(v) && unless_settled(v, smooth_failed_, [&](Index u) { return smooth(u); })) return true;
      for (Index v : T)
        if (!store_.is_locked(v) && relaxing && unless_settled(v, relax_failed_, [&](Index u) { return relax(u); }))
          return true;
      for (Index v : T)
        if (!store_.is_locked(v) && relaxing &&
            unless_settled(v, joint_failed_, [&](Index u) { return smooth_jointly(u); }))
          return true;
    }
    for (Index v : T)
      if (!store_.is_locked(v) && unless_settled(v, removal_failed_, [&](Index u) { return remove_vertex(u); }))
        return true;
    return false;
  }

 private:
  // A tet on a quad's four corners rates as inverted, old or new.
  double fresh_rating(const Tet& t) const {
    return quads_.count(make_key(t)) ? kInvertedRating : tet_rating(store_.points(), t);
  }

  double worst_of(const std::vector<TetId>& tets) const {
    double w = std::numeric_limits<double>::infinity();
    for (TetId t : tets) w = std::min(w, fresh_rating(store_.tet(t)));
    return w;
  }

  // The worst rating of a set of tets and how many of them are below the
  // target, all and those with a vertex inside the void. A move may not
  // raise the pair (inner, all) lexicographically.
  struct Summary {
    double worst = std::numeric_limits<double>::infinity();
    std::size_t below = 0, below_inner = 0;
    void add(double rating, bool inner, double target) {
      worst = std::min(worst, rating);
      below += rating < target;
      below_inner += rating < target && inner;
    }
    bool no_more_below_than(const Summary& o) const {
      return below_inner < o.below_inner || (below_inner == o.below_inner && below <= o.below);
    }
    bool fewer_below_than(const Summary& o) const { return no_more_below_than(o) && !o.no_more_below_than(*this); }
    // Worst strictly higher and counts no higher, or worst no lower and counts strictly lower.
    bool pays_against(const Summary& o) const {
      return (worst > o.worst && no_more_below_than(o)) || (worst >= o.worst && fewer_below_than(o));
    }
  };
  bool inner(const Tet& t) const {
    return std::any_of(t.begin(), t.end(), [&](Index v) { return !store_.is_locked(v); });
  }
  Summary summary_of(const std::vector<Tet>& tets) const {
    Summary out;
    for (const Tet& t : tets) out.add(fresh_rating(t), inner(t), o_.target_degrees);
    return out;
  }
  // Ids may repeat.
  Summary summary_of(std::vector<TetId> tets) const {
    std::sort(tets.begin(), tets.end());
    tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
    Summary out;
    for (TetId t : tets) out.add(fresh_rating(store_.tet(t)), inner(store_.tet(t)), o_.target_degrees);
    return out;
  }

  // A hash of v's star: its tets' ids (a changed tet gets a new id) and the
  // positions of their corners.
  std::uint64_t star_signature(Index v) const {
    std::uint64_t h = kFnvOffset;
    for (TetId t : store_.tets_around(v)) {
      fnv1a_mix(h, static_cast<std::uint64_t>(t));
      for (Index w : store_.tet(t))
        for (int axis = 0; axis < 3; ++axis) {
          std::uint64_t bits = 0;
          const double x = store_.points()[w][axis];
          std::memcpy(&bits, &x, sizeof bits);
          fnv1a_mix(h, bits);
        }
    }
    return h;
  }

  // Runs `move` on v unless v's star is as it was when `move` last failed there.
  template <class Move>
  bool unless_settled(Index v, std::unordered_map<Index, std::uint64_t>& failed, const Move& move) {
    const std::uint64_t signature = star_signature(v);
    if (auto it = failed.find(v); it != failed.end() && it->second == signature) return false;
    if (move(v)) return true;
    failed[v] = signature;
    return false;
  }

  // The re-tiling of `old` by `fresh`, unless it raises the counts below the
  // target (Summary::no_more_below_than; the callers have checked that the
  // worst rating rises).
  bool keep(const std::vector<TetId>& old, const std::vector<Tet>& fresh, std::size_t& counter) {
    if (!summary_of(fresh).no_more_below_than(summary_of(old))) return false;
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

  // Klincsek's programme: the triangulation of the ring of edge (a, b) that
  // maximises the worst rating of the tets (r_i, r_m, r_j, b) and
  // (r_i, r_j, r_m, a); its worst rating in `worst`. Empty when the ring does
  // not close or is longer than `max_ring`.
  std::vector<Tet> ring_tiling(Index a, Index b, const std::vector<TetId>& around, double& worst) const {
    const int k = static_cast<int>(around.size());
    if (k < 3 || k > o_.max_ring) return {};
    const std::vector<Index> r = ring(a, b, around);
    if (r.empty()) return {};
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
    worst = best[0][k - 1];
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
    return fresh;
  }

  // The best triangulation of the ring of edge (a, b) (`around`: its tets)
  // when it rates strictly better than they do; empty otherwise.
  std::vector<Tet> better_ring_tiling(Index a, Index b, const std::vector<TetId>& around) const {
    double worst = 0;
    std::vector<Tet> fresh = ring_tiling(a, b, around, worst);
    if (fresh.empty() || !(worst > worst_of(around))) return {};
    return fresh;
  }

  bool remove_edge(Index a, Index b) {
    const std::vector<TetId> around = store_.tets_around(a, b);
    const std::vector<Tet> fresh = better_ring_tiling(a, b, around);
    return !fresh.empty() && keep(around, fresh, stats_.edge_removals);
  }

  // The two tets on the face of t opposite corner k, t and the tet `u`
  // across it, as three around the edge between their apexes; empty on the
  // region's boundary.
  std::vector<Tet> flip_23_tets(TetId t, int k, TetId& u) const {
    u = store_.across(t, k);
    if (u == kNone) return {};
    const Tet& T = store_.tet(t);
    const Index d = T[k];
    const Index f0 = T[kTetOutwardFace[k][0]], f1 = T[kTetOutwardFace[k][1]], f2 = T[kTetOutwardFace[k][2]];
    Index e = kNone;
    for (Index v : store_.tet(u))
      if (v != f0 && v != f1 && v != f2) e = v;
    return {{d, e, f0, f1}, {d, e, f1, f2}, {d, e, f2, f0}};
  }

  // The 2-3 flip of t and the tet `u` across its face opposite corner k
  // when its three tets rate strictly better than the two; empty otherwise.
  std::vector<Tet> better_flip_23(TetId t, int k, TetId& u) const {
    std::vector<Tet> fresh = flip_23_tets(t, k, u);
    if (fresh.empty()) return {};
    double worst_new = std::numeric_limits<double>::infinity();
    for (const Tet& n : fresh) worst_new = std::min(worst_new, fresh_rating(n));
    if (!(worst_new > worst_of({t, u}))) return {};
    return fresh;
  }

  bool flip_23(TetId t, int k) {
    TetId u = kNone;
    const std::vector<Tet> fresh = better_flip_23(t, k, u);
    return !fresh.empty() && keep({t, u}, fresh, stats_.flips_23);
  }

  double star_rating(Index v, const std::vector<TetId>& star, Vec3 x) const {
    return hexgap::star_rating(store_, v, star, x);
  }
  Vec3 best_position(Index v, const std::vector<TetId>& star, int samples, int rounds, double& best) const {
    return best_star_position(store_, v, star, samples, rounds, best);
  }

  bool smooth(Index v) {
    const std::vector<TetId> star = store_.tets_around(v);
    if (star.empty()) return false;
    double best = 0;
    const Vec3 x = best_position(v, star, kBoxSamples, kSmoothRounds, best);
    if (!(best > star_rating(v, star, store_.points()[v]))) return false;
    const Summary before = summary_of(star);
    const std::size_t mark = store_.begin();
    if (store_.move(v, x) != TetRefusal::None) {
      ++stats_.refused_exact;
      return false;
    }
    if (!summary_of(star).no_more_below_than(before)) {
      store_.rollback(mark);
      return false;
    }
    store_.commit(mark);
    ++stats_.smoothing_moves;
    return true;
  }

  // The inner vertex v moved together with its inner neighbours (where v's
  // best place is blocked by tets it shares with them): one pattern search
  // over all their coordinates that lowers their stars' total shortfall
  // below the target (best_joint_positions), kept as one move when it pays
  // against what it moved (Summary::pays_against); otherwise rolled back.
  bool smooth_jointly(Index v) {
    std::vector<Index> cluster{v};
    for (Index w : link_vertices(v, store_.tets_around(v)))
      if (!store_.is_locked(w)) cluster.push_back(w);
    if (cluster.size() < 2 || cluster.size() > kJointLimit) return false;
    std::vector<TetId> tets;
    for (Index w : cluster)
      for (TetId t : store_.tets_around(w))
        if (std::find(tets.begin(), tets.end(), t) == tets.end()) tets.push_back(t);
    const Summary before = summary_of(tets);
    const std::vector<Vec3> x = best_joint_positions(store_, cluster, tets, o_.target_degrees, kSmoothRounds);
    const std::size_t mark = store_.begin();
    bool moved = false;
    for (std::size_t i = 0; i < cluster.size(); ++i) {
      if (same_coordinates(x[i], store_.points()[cluster[i]])) continue;
      moved = true;
      if (store_.move(cluster[i], x[i]) != TetRefusal::None) {
        ++stats_.refused_exact;
        store_.rollback(mark);
        return false;
      }
    }
    if (!moved || !summary_of(tets).pays_against(before)) {
      store_.rollback(mark);
      return false;
    }
    store_.commit(mark);
    ++stats_.joint_moves;
    return true;
  }

  // A connectivity move in the star of the inner vertex v that need not pay
  // by itself (an edge removal at an edge of v, or a 2-3 flip across a face
  // of a tet of v), followed by smoothing v: where v's star is at a local
  // optimum of its worst angle for its present connectivity. Kept when the
  // worst rating among the tets changed (killed or moved, against created or
  // moved) strictly rises and their counts below the target do not
  // (Summary::no_more_below_than); otherwise rolled back.
  bool relax(Index v) {
    const std::vector<TetId> star = store_.tets_around(v);
    if (star.empty()) return false;
    std::vector<std::pair<std::vector<TetId>, std::vector<Tet>>> candidates;
    for (Index w : link_vertices(v, star)) {
      std::vector<TetId> around = store_.tets_around(v, w);
      double worst = 0;
      std::vector<Tet> fresh = ring_tiling(v, w, around, worst);
      if (!fresh.empty()) candidates.push_back({std::move(around), std::move(fresh)});
    }
    for (TetId t : star)
      for (int k = 0; k < 4; ++k) {
        TetId u = kNone;
        std::vector<Tet> fresh = flip_23_tets(t, k, u);
        const bool u_in_star = std::find(star.begin(), star.end(), u) != star.end();
        if (!fresh.empty() && (!u_in_star || t < u)) candidates.push_back({{t, u}, std::move(fresh)});
      }
    for (const auto& [old, fresh] : candidates) {
      std::vector<TetId> changed = star;
      changed.insert(changed.end(), old.begin(), old.end());
      const Summary before = summary_of(std::move(changed));
      // The fresh tets without v do not move with it: one of them no better
      // than the worst before rules the candidate out.
      if (std::any_of(fresh.begin(), fresh.end(), [&](const Tet& t) {
            return std::find(t.begin(), t.end(), v) == t.end() && !(fresh_rating(t) > before.worst);
          }))
        continue;
      const std::size_t mark = store_.begin();
      std::vector<TetId> created;
      if (store_.replace(old, fresh, &created) != TetRefusal::None) continue;
      const std::vector<TetId> moved_star = store_.tets_around(v);
      double best = 0;
      const Vec3 x = best_position(v, moved_star, 0, kRelaxRounds, best);
      if (best > star_rating(v, moved_star, store_.points()[v])) store_.move(v, x);  // a refusal leaves v where it is
      created.insert(created.end(), moved_star.begin(), moved_star.end());
      const Summary after = summary_of(std::move(created));
      if (after.worst > before.worst && after.no_more_below_than(before)) {
        store_.commit(mark);
        ++stats_.relaxations;
        return true;
      }
      store_.rollback(mark);
    }
    return false;
  }

  // The distinct vertices other than v of the tets `star`.
  std::vector<Index> link_vertices(Index v, const std::vector<TetId>& star) const {
    std::vector<Index> out;
    for (TetId t : star)
      for (Index w : store_.tet(t))
        if (w != v && std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
    return out;
  }

  // A cavity re-tiled as the cone from its vertex w: a tet on every face of
  // the cavity's oriented boundary `faces` that does not hold w.
  static std::vector<Tet> cone_from(Index w, const std::vector<std::array<Index, 3>>& faces) {
    std::vector<Tet> fresh;
    for (const auto& f : faces)
      if (f[0] != w && f[1] != w && f[2] != w) fresh.push_back({f[0], f[2], f[1], w});
    return fresh;
  }

  // Edge removals and 2-3 flips among the tets with ids from `first` on (so
  // among the tets of one move), each raising the worst rating of the tets it
  // replaces; at most kTidyRounds sweeps.
  void tidy_fresh(TetId first) {
    auto fresh = [&](TetId t) { return t >= first && store_.alive(t); };
    for (int round = 0; round < kTidyRounds; ++round) {
      bool changed = false;
      for (TetId t = first; t < static_cast<TetId>(store_.tet_slots()); ++t) {
        if (!fresh(t)) continue;
        const Tet T = store_.tet(t);
        bool replaced = false;
        for (int i = 0; i < 4 && !replaced; ++i)
          for (int j = i + 1; j < 4 && !replaced; ++j) {
            const std::vector<TetId> around = store_.tets_around(T[i], T[j]);
            if (!std::all_of(around.begin(), around.end(), fresh)) continue;
            const std::vector<Tet> tiling = better_ring_tiling(T[i], T[j], around);
            replaced = !tiling.empty() && store_.replace(around, tiling) == TetRefusal::None;
          }
        for (int k = 0; k < 4 && !replaced; ++k) {
          TetId u = kNone;
          const std::vector<Tet> tiling = better_flip_23(t, k, u);
          replaced = !tiling.empty() && fresh(u) && store_.replace({t, u}, tiling) == TetRefusal::None;
        }
        changed |= replaced;
      }
      if (!changed) return;
    }
  }

  // The tets to re-tile when v is removed: v's star and, across each face of
  // it opposite v, the tet there when it rates below the target (or every
  // one, when `every_neighbour`).
  std::vector<TetId> removal_cavity(Index v, const std::vector<TetId>& star, bool every_neighbour) const {
    std::vector<TetId> out = star;
    for (TetId t : star) {
      const Tet& T = store_.tet(t);
      const int k = static_cast<int>(std::find(T.begin(), T.end(), v) - T.begin());
      const TetId u = store_.across(t, k);
      if (u != kNone && (every_neighbour || fresh_rating(store_.tet(u)) < o_.target_degrees) &&
          std::find(out.begin(), out.end(), u) == out.end())
        out.push_back(u);
    }
    return out;
  }

  // Vertex removal: the inner vertex v's cavity (removal_cavity) re-tiled as
  // the cone from one of its other vertices w, tidied by edge removals and
  // 2-3 flips among its own tets (tidy_fresh), and w smoothed when it is
  // inner, all as one move: where no place for v does well (a Steiner point
  // in a thin part of the void). Kept for the first w, best cone first, whose
  // result pays against what it changed (Summary::pays_against).
  bool remove_vertex(Index v) {
    const std::vector<TetId> star = store_.tets_around(v);
    if (star.empty()) return false;
    const std::vector<TetId> narrow = removal_cavity(v, star, false), wide = removal_cavity(v, star, true);
    // The same cavity twice would fail twice (a failed try is rolled back exactly).
    return remove_vertex(v, narrow) || (wide.size() > narrow.size() && remove_vertex(v, wide));
  }
  bool remove_vertex(Index v, const std::vector<TetId>& cavity) {
    std::vector<Tet> cavity_tets;
    for (TetId t : cavity) cavity_tets.push_back(store_.tet(t));
    const std::vector<std::array<Index, 3>> faces = oriented_boundary(cavity_tets);
    struct Cone {
      double worst;
      Index w;
      std::vector<Tet> tets;
    };
    std::vector<Cone> cones;
    for (Index w : link_vertices(v, cavity)) {
      std::vector<Tet> cone = cone_from(w, faces);
      double worst = std::numeric_limits<double>::infinity();
      for (const Tet& t : cone) worst = std::min(worst, fresh_rating(t));
      if (worst > kInvertedRating) cones.push_back({worst, w, std::move(cone)});
    }
    // Best cone first; ties by the vertex id, as (-worst, w) pairs sorted.
    std::sort(cones.begin(), cones.end(),
              [](const Cone& a, const Cone& b) { return a.worst > b.worst || (a.worst == b.worst && a.w < b.w); });
    for (const Cone& cone : cones) {
      const Index w = cone.w;
      std::vector<TetId> changed = cavity;  // and the tets that move with w
      if (!store_.is_locked(w))
        for (TetId t : store_.tets_around(w)) changed.push_back(t);
      const Summary before = summary_of(changed);
      const std::size_t mark = store_.begin();
      const TetId first = static_cast<TetId>(store_.tet_slots());
      if (store_.replace(cavity, cone.tets) != TetRefusal::None) continue;
      tidy_fresh(first);
      std::vector<TetId> after;
      if (!store_.is_locked(w)) {
        after = store_.tets_around(w);
        double best = 0;
        const Vec3 x = best_position(w, after, 0, kRelaxRounds, best);
        if (best > star_rating(w, after, store_.points()[w])) store_.move(w, x);  // a refusal leaves w where it is
      }
      for (TetId t = first; t < static_cast<TetId>(store_.tet_slots()); ++t)
        if (store_.alive(t)) after.push_back(t);
      if (summary_of(std::move(after)).pays_against(before)) {
        store_.commit(mark);
        ++stats_.vertex_removals;
        return true;
      }
      store_.rollback(mark);
    }
    return false;
  }

  TetStore& store_;
  // Per vertex and per move kind, the signature of its star when the move
  // last found nothing: an unchanged star is not searched again.
  std::unordered_map<Index, std::uint64_t> smooth_failed_, relax_failed_, joint_failed_, removal_failed_;
  const std::unordered_set<FaceKey, FaceKeyHash>& quads_;
  const VoidOptimiseOptions& o_;
  VoidOptimiseStats& stats_;
};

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
    const double r = tet_rating(mesh.points, t);
    stats.min_dihedral_before = std::min(stats.min_dihedral_before, r);
    stats.below_target_before += r < options.target_degrees;
  }
  Optimiser optimiser(store, quads, options, stats);
  ProgressTask progress("void optimisation (passes)", std::max(options.max_passes, 0));
  bool relaxing = false;
  while (stats.passes < static_cast<std::size_t>(std::max(options.max_passes, 0))) {
    progress.advance_to(static_cast<double>(stats.passes));
    ++stats.passes;
    if (optimiser.pass(relaxing)) continue;
    if (relaxing || !options.relax || !options.smooth) break;
    relaxing = true;
  }
  classify_below_target(store, on_boundary, boundary_faces, options, stats);
  const std::vector<Tet> kept = store.alive_tets();
  const int ref = block.refs.empty() ? 0 : block.refs.front();  // the void's tets share one
  block.vertices.clear();
  block.refs.assign(kept.size(), ref);
  for (const Tet& t : kept) {
    block.vertices.insert(block.vertices.end(), t.begin(), t.end());
    const double r = tet_rating(store.points(), t);
    stats.min_dihedral_after = std::min(stats.min_dihedral_after, r);
    stats.below_target_after += r < options.target_degrees;
  }
  mesh.points = store.points();
  stats.tets_after = kept.size();
  if (stats.vertex_removals > 0) remove_unused_points(mesh);
  return stats;
}

}  // namespace hexgap
