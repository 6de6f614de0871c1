#include "algorithms/parameterization/transitions.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "kernel/param_predicates.h"

namespace hexgap {
namespace {

Vec3 as_vec(const UVW& u) { return {u[0], u[1], u[2]}; }

// The grid map sending each pair's first value onto its second: an exact one
// if any rotation gives one, else the first within kTransitionTolerance.
bool fit_grid_map(const std::array<std::pair<UVW, UVW>, 3>& pairs, GridMap& out, bool& exact) {
  bool found = false;
  for (const GridMap& r : cube_rotations()) {
    GridMap g = r;
    bool fits = true;
    for (int c = 0; c < 3 && fits; ++c) {
      const double t = pairs[0].second[c] - g.sign[c] * pairs[0].first[g.perm[c]];
      const double rounded = std::round(t);
      fits = std::fabs(t - rounded) <= kTransitionTolerance && std::fabs(rounded) <= kMaxGridValue;
      if (!fits) break;
      g.shift[c] = static_cast<long>(rounded);
      for (int k = 1; k < 3 && fits; ++k)
        fits = std::fabs(g.sign[c] * pairs[k].first[g.perm[c]] + rounded - pairs[k].second[c]) <= kTransitionTolerance;
    }
    if (!fits) continue;
    bool is_exact = true;
    for (int k = 0; k < 3 && is_exact; ++k) is_exact = maps_exactly(g, pairs[k].first, pairs[k].second);
    if (is_exact) {
      out = g;
      exact = true;
      return true;
    }
    if (!found) {
      out = g;
      exact = false;
      found = true;
    }
  }
  return found;
}

// The local corner of tet n that is not a vertex of tet t (n's face towards t).
int face_towards(const TetMesh& mesh, Index n, Index t) {
  for (int g = 0; g < 4; ++g)
    if (std::find(mesh.tets[t].begin(), mesh.tets[t].end(), mesh.tets[n][g]) == mesh.tets[t].end()) return g;
  return -1;
}

// The local corner of `cur` other than a, b and `entry` (its face holding a and
// b opposite it is the other face on the edge); -1 when the tet lacks the edge.
int other_face_on_edge(const TetMesh& mesh, Index cur, Index a, Index b, int entry) {
  const auto& T = mesh.tets[cur];
  int has = 0;
  for (int k = 0; k < 4; ++k) has += T[k] == a || T[k] == b;
  if (has != 2) return -1;
  for (int k = 0; k < 4; ++k)
    if (k != entry && T[k] != a && T[k] != b) return k;
  return -1;
}

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace

bool usable_param_tet(const std::array<UVW, 4>& c) {
  for (const auto& q : c)
    for (double x : q)
      if (!std::isfinite(x) || std::fabs(x) > kMaxGridValue) return false;
  return orient3d(as_vec(c[0]), as_vec(c[1]), as_vec(c[2]), as_vec(c[3])) != Sign::Zero;
}

bool Transitions::across(Index t, int f, GridMap& out) const {
  const FaceTransition& ft = face[static_cast<std::size_t>(t)][f];
  if (ft.kind == TransitionKind::Singular) return false;
  out = ft.map;
  return true;
}

Transitions compute_transitions(const TetMesh& mesh, const Parameterization& param) {
  Transitions tr;
  const std::size_t nt = mesh.tets.size();
  tr.neighbor = tet_face_neighbors(mesh);
  tr.usable.assign(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) tr.usable[t] = t < param.size() && usable_param_tet(param.corners[t]);
  tr.counts.unusable_tets = static_cast<std::size_t>(std::count(tr.usable.begin(), tr.usable.end(), 0));
  tr.face.assign(nt, {});
  for (std::size_t t = 0; t < nt; ++t)
    for (int f = 0; f < 4; ++f) {
      const Index n = tr.neighbor[t][f];
      if (n == kNone || n < static_cast<Index>(t)) continue;  // each interior face once, from its smaller tet
      FaceTransition& here = tr.face[t][f];
      const int g = face_towards(mesh, n, static_cast<Index>(t));
      bool fitted = false, exact = false;
      if (g >= 0 && tr.usable[t] && tr.usable[n] && param.facet_valid[t][f] && param.facet_valid[n][g]) {
        std::array<std::pair<UVW, UVW>, 3> pairs;  // (n's value, t's value) at the shared vertices
        int m = 0;
        for (int a = 0; a < 4; ++a) {
          if (a == f) continue;
          const Index v = mesh.tets[t][a];
          const auto b = std::find(mesh.tets[n].begin(), mesh.tets[n].end(), v) - mesh.tets[n].begin();
          pairs[m++] = {param.corners[n][b], param.corners[t][a]};
        }
        fitted = fit_grid_map(pairs, here.map, exact);
      }
      TransitionKind kind = TransitionKind::Singular;
      if (fitted)
        kind = here.map.is_identity()            ? TransitionKind::Identity
               : here.map.is_rotation_identity() ? TransitionKind::Translation
                                                 : TransitionKind::Rotation;
      here.kind = kind;
      here.exact = exact;
      if (g >= 0) {
        FaceTransition& there = tr.face[n][g];
        there.kind = kind;
        there.exact = exact;
        there.map = inverse(here.map);
      }
      switch (kind) {
        case TransitionKind::Identity:
          ++tr.counts.identity;
          break;
        case TransitionKind::Translation:
          ++tr.counts.translation;
          break;
        case TransitionKind::Rotation:
          ++tr.counts.rotation;
          break;
        case TransitionKind::Singular:
          ++tr.counts.singular;
          break;
      }
      if (fitted) ++(exact ? tr.counts.exact : tr.counts.within_tolerance);
    }

  // Singular edges: interior edges whose closed fan of faces all glue and
  // compose to a map other than the identity.
  tr.on_singular_edge.assign(mesh.points.size(), 0);
  std::unordered_set<std::uint64_t> seen;
  seen.reserve(nt * 2);
  const int edge_corners[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (std::size_t t0 = 0; t0 < nt; ++t0)
    for (const auto& ec : edge_corners) {
      const Index a = mesh.tets[t0][ec[0]], b = mesh.tets[t0][ec[1]];
      if (!seen.insert(edge_key(a, b)).second) continue;
      GridMap around;  // from the current tet's values to t0's
      Index cur = static_cast<Index>(t0);
      int exit = other_face_on_edge(mesh, cur, a, b, -1);
      bool closed = false, broken = false;
      for (std::size_t step = 0; step <= nt && !broken; ++step) {
        const Index n = tr.neighbor[cur][exit];
        GridMap m;
        if (n == kNone || !tr.across(cur, exit, m)) {
          broken = true;
          break;
        }
        around = compose(around, m);
        const int entry = face_towards(mesh, n, cur);
        cur = n;
        if (cur == static_cast<Index>(t0)) {
          closed = true;
          break;
        }
        exit = other_face_on_edge(mesh, cur, a, b, entry);
        if (exit < 0) broken = true;
      }
      if (closed && !around.is_identity()) {
        ++tr.counts.singular_edges;
        tr.on_singular_edge[a] = tr.on_singular_edge[b] = 1;
      }
    }
  return tr;
}

bool transition_around_boundary_edge(const TetMesh& mesh, const Transitions& tr, Index from, int from_face, Index a,
                                     Index b, Index& to, GridMap& map) {
  GridMap around;
  Index cur = from;
  int exit = other_face_on_edge(mesh, cur, a, b, from_face);
  for (std::size_t step = 0; step <= mesh.tets.size(); ++step) {
    if (exit < 0) return false;
    const Index n = tr.neighbor[cur][exit];
    if (n == kNone) {
      to = cur;
      map = around;
      return true;
    }
    GridMap m;
    if (!tr.across(cur, exit, m)) return false;
    around = compose(around, m);
    const int entry = face_towards(mesh, n, cur);
    cur = n;
    exit = other_face_on_edge(mesh, cur, a, b, entry);
  }
  return false;
}

std::vector<std::array<BoundaryEdgeTransition, 3>> boundary_edge_transitions(
    const TetMesh& mesh, const Transitions& tr, const std::vector<std::array<Index, 3>>& triangles,
    const std::vector<Index>& tets) {
  std::unordered_map<std::uint64_t, std::vector<std::pair<Index, int>>> by_edge;
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      by_edge[edge_key(triangles[i][k], triangles[i][(k + 1) % 3])].push_back({static_cast<Index>(i), k});
  std::vector<std::array<BoundaryEdgeTransition, 3>> out(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const Index t = tets[i];
    if (t < 0 || t >= static_cast<Index>(mesh.tets.size())) continue;
    int face = -1;  // the tet's local face holding the triangle: opposite its corner not on it
    for (int f = 0; f < 4 && face < 0; ++f)
      if (std::find(triangles[i].begin(), triangles[i].end(), mesh.tets[t][f]) == triangles[i].end()) face = f;
    for (int k = 0; k < 3; ++k) {
      const Index a = triangles[i][k], b = triangles[i][(k + 1) % 3];
      const auto& users = by_edge[edge_key(a, b)];
      if (users.size() != 2) continue;  // not a manifold edge: nothing related across it
      const auto [j, kj] = users[0].first == static_cast<Index>(i) ? users[1] : users[0];
      (void)kj;
      BoundaryEdgeTransition& e = out[i][k];
      e.neighbor = j;
      if (face < 0 || !tr.usable[t]) continue;
      Index end = kNone;
      GridMap m;
      if (transition_around_boundary_edge(mesh, tr, t, face, a, b, end, m) && end == tets[j] && tr.usable[end]) {
        e.related = true;
        e.map = m;
      }
    }
  }
  return out;
}

}  // namespace hexgap
