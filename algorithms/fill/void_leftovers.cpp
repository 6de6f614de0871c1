#include "algorithms/fill/void_leftovers.h"

#include <algorithm>

#include "algorithms/fill/star_placement.h"
#include "kernel/quality.h"

namespace hexgap {

namespace {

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

}  // namespace

void classify_below_target(const TetStore& store, const std::vector<char>& on_boundary,
                           const std::unordered_set<FaceKey, FaceKeyHash>& boundary_faces, const VoidOptimiseOptions& o,
                           VoidOptimiseStats& stats) {
  const auto& p = store.points();
  for (TetId t = 0; t < static_cast<TetId>(store.tet_slots()); ++t) {
    if (!store.alive(t)) continue;
    const Tet& T = store.tet(t);
    if (!(tet_rating(p, T) < o.target_degrees)) continue;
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

}  // namespace hexgap
