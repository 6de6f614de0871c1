#include "algorithms/fill/recombine.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "algorithms/hexes/hex_shape.h"
#include "kernel/cells.h"

namespace hexgap {
namespace {

constexpr double kAxisCos = 0.8;      // an edge follows an axis when within ~37 degrees of it
constexpr double kCornerSlack = 0.5;  // a closing corner within half a hex edge of where the cube puts it

using Corners = std::array<Index, 8>;

// Vertex -> sorted neighbours and vertex -> tets, compressed rows.
struct Incidence {
  std::vector<std::size_t> nb_start, tet_start;
  std::vector<Index> nb, tet;
  explicit Incidence(const TetMesh& m) {
    const std::size_t n = m.points.size();
    std::vector<std::vector<Index>> adj(n);
    std::vector<std::size_t> count(n + 1, 0);
    for (const auto& t : m.tets)
      for (int i = 0; i < 4; ++i) {
        ++count[t[i] + 1];
        for (int j = 0; j < 4; ++j)
          if (i != j) adj[t[i]].push_back(t[j]);
      }
    nb_start.assign(n + 1, 0);
    for (std::size_t v = 0; v < n; ++v) {
      std::sort(adj[v].begin(), adj[v].end());
      adj[v].erase(std::unique(adj[v].begin(), adj[v].end()), adj[v].end());
      nb_start[v + 1] = nb_start[v] + adj[v].size();
    }
    nb.reserve(nb_start[n]);
    for (auto& a : adj) nb.insert(nb.end(), a.begin(), a.end());
    tet_start = count;
    for (std::size_t v = 0; v < n; ++v) tet_start[v + 1] += tet_start[v];
    tet.resize(tet_start[n]);
    std::vector<std::size_t> fill(tet_start.begin(), tet_start.end() - 1);
    for (Index t = 0; t < static_cast<Index>(m.tets.size()); ++t)
      for (Index v : m.tets[t]) tet[fill[v]++] = t;
  }
  bool adjacent(Index a, Index b) const {
    return std::binary_search(nb.begin() + nb_start[a], nb.begin() + nb_start[a + 1], b);
  }
};

struct Candidate {
  Corners corners;
  std::vector<Index> tets;
  std::array<FaceKey, 6> faces;  // the hex's quads
  std::array<std::array<std::array<Index, 3>, 2>, 6> face_triangles;
  double shape = 0;
};

class Recombiner {
 public:
  Recombiner(const TetMesh& m, const std::unordered_map<FaceKey, Index, FaceKeyHash>& bf, const std::vector<char>& quad,
             const FrameSampler& frames, const RecombineOptions& o)
      : m_(m), inc_(m), boundary_(bf), is_quad_(quad), frames_(frames), o_(o) {
    const auto& topo = topology(CellType::Tet);
    across_.reserve(4 * m.tets.size());
    for (Index t = 0; t < static_cast<Index>(m.tets.size()); ++t)
      for (int f = 0; f < 4; ++f) {
        std::array<Index, 3> ids{};
        for (int i = 0; i < 3; ++i) ids[i] = m.tets[t][topo.faces[f].v[i]];
        auto [it, fresh] = across_.emplace(make_key(ids), std::array<Index, 2>{t, kNone});
        if (!fresh) it->second[1] = t;
      }
  }

  Recombination run() {
    Recombination out;
    out.hex_of_tet.assign(m_.tets.size(), kNone);
    std::set<std::array<Index, 8>> seen;
    std::vector<Candidate> good;
    for (Index a = 0; a < static_cast<Index>(m_.points.size()); ++a) {
      if (inc_.tet_start[a] == inc_.tet_start[a + 1]) continue;
      for (const Corners& c : guesses(a)) {
        Corners sorted = c;
        std::sort(sorted.begin(), sorted.end());
        if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end() || !seen.insert(sorted).second) continue;
        ++out.candidates;
        Candidate cand;
        cand.corners = c;
        if (!tiles(cand)) {
          ++out.refused_tiling;
          continue;
        }
        cand.shape = worst_shape(m_.points, c);
        if (!positive_hex(m_.points, c) || !(cand.shape <= o_.max_condition) ||
            !(min_corner_scaled_jacobian(m_.points, c) >= kMinHexScaledJacobian)) {  // well_shaped, NaN refused
          ++out.refused_shape;
          continue;
        }
        if (!boundary_ok(cand)) {
          ++out.refused_boundary;
          continue;
        }
        good.push_back(std::move(cand));
      }
    }
    std::stable_sort(good.begin(), good.end(),
                     [](const Candidate& x, const Candidate& y) { return x.shape < y.shape; });
    std::vector<std::array<FaceKey, 6>> hex_faces;
    for (const Candidate& c : good) {
      if (!compatible(c, out, hex_faces)) {
        ++out.refused_conflict;
        continue;
      }
      const Index id = static_cast<Index>(out.hexes.size());
      for (Index t : c.tets) out.hex_of_tet[t] = id;
      out.hexes.push_back(c.corners);
      hex_faces.push_back(c.faces);
      for (int f = 0; f < 6; ++f) {
        auto it = boundary_.find(make_key(c.face_triangles[f][0]));
        if (it != boundary_.end()) out.covered_facets.push_back(it->second);
      }
    }
    return out;
  }

 private:
  // Common neighbour of all of `of` (except `not_a`) nearest `target`, within
  // kCornerSlack hex edges; kNone if none.
  Index closing(std::initializer_list<Index> of, Index not_a, Vec3 target) const {
    const Index first = *of.begin();
    Index best = kNone;
    double best_d = kCornerSlack * o_.hex_edge;
    for (std::size_t k = inc_.nb_start[first]; k < inc_.nb_start[first + 1]; ++k) {
      const Index x = inc_.nb[k];
      if (x == not_a) continue;
      bool all = true;
      for (Index y : of) all = all && (y == first || inc_.adjacent(y, x));
      if (!all) continue;
      const double d = norm(m_.points[x] - target);
      if (d < best_d) {
        best_d = d;
        best = x;
      }
    }
    return best;
  }

  std::vector<Corners> guesses(Index a) const {
    std::vector<Corners> out;
    const Vec3 pa = m_.points[a];
    const LatticeFrame f = frames_.at(pa);
    Index along[3][2];
    for (int axis = 0; axis < 3; ++axis)
      for (int s = 0; s < 2; ++s) {
        const Vec3 dir = (s == 0 ? 1.0 : -1.0) * f[axis];
        along[axis][s] = kNone;
        double best = kAxisCos;
        for (std::size_t k = inc_.nb_start[a]; k < inc_.nb_start[a + 1]; ++k) {
          const Index x = inc_.nb[k];
          const Vec3 e = m_.points[x] - pa;
          const double len = norm(e);
          if (!(len >= 0.5 * o_.hex_edge && len <= 1.6 * o_.hex_edge)) continue;
          const double c = dot(e, dir) / len;
          if (c > best) {
            best = c;
            along[axis][s] = x;
          }
        }
      }
    for (int oct = 0; oct < 8; ++oct) {
      Index b = along[0][oct & 1], d = along[1][(oct >> 1) & 1], e = along[2][(oct >> 2) & 1];
      if (b == kNone || d == kNone || e == kNone) continue;
      const Vec3 pb = m_.points[b] - pa, pd = m_.points[d] - pa, pe = m_.points[e] - pa;
      if (dot(cross(pb, pd), pe) < 0) std::swap(b, d);  // right-handed: corner tet (0,1,3,4) positive
      const Vec3 B = m_.points[b], D = m_.points[d], E = m_.points[e];
      const Index c = closing({b, d}, a, B + D - pa);
      const Index ff = closing({b, e}, a, B + E - pa);
      const Index hh = closing({d, e}, a, D + E - pa);
      if (c == kNone || ff == kNone || hh == kNone) continue;
      const Index g = closing({c, ff, hh}, kNone, B + D + E - 2.0 * pa);
      if (g == kNone) continue;
      out.push_back({a, b, c, d, e, ff, g, hh});
    }
    return out;
  }

  // The tets spanned by the corners tile the hex (see recombine.h).
  bool tiles(Candidate& c) const {
    auto corner = [&](Index v) { return std::find(c.corners.begin(), c.corners.end(), v) != c.corners.end(); };
    for (Index v : c.corners)
      for (std::size_t k = inc_.tet_start[v]; k < inc_.tet_start[v + 1]; ++k) {
        const Index t = inc_.tet[k];
        const auto& q = m_.tets[t];
        if (corner(q[0]) && corner(q[1]) && corner(q[2]) && corner(q[3])) c.tets.push_back(t);
      }
    std::sort(c.tets.begin(), c.tets.end());
    c.tets.erase(std::unique(c.tets.begin(), c.tets.end()), c.tets.end());
    if (c.tets.size() < 5) return false;
    // Faces used once by the tets, oriented out of them.
    std::unordered_map<FaceKey, std::array<Index, 3>, FaceKeyHash> once;
    const auto& tt = topology(CellType::Tet);
    for (Index t : c.tets)
      for (int f = 0; f < 4; ++f) {
        std::array<Index, 3> ids{};
        for (int i = 0; i < 3; ++i) ids[i] = m_.tets[t][tt.faces[f].v[i]];
        const FaceKey key = make_key(ids);
        auto it = once.find(key);
        if (it == once.end())
          once.emplace(key, ids);
        else
          once.erase(it);
      }
    if (once.size() != 12) return false;
    const auto& ht = topology(CellType::Hex);
    std::array<int, 6> used{};
    for (const auto& [key, tri] : once) {
      bool placed = false;
      for (int f = 0; f < 6 && !placed; ++f) {
        int pos[3];
        bool in = true;
        for (int i = 0; i < 3 && in; ++i) {
          pos[i] = -1;
          for (int k = 0; k < 4; ++k)
            if (c.corners[ht.faces[f].v[k]] == tri[i]) pos[i] = k;
          in = pos[i] >= 0;
        }
        if (!in) continue;
        // Same cyclic order as the (outward) hex face: the steps sum to 4.
        const int turn = (pos[1] - pos[0] + 4) % 4 + (pos[2] - pos[1] + 4) % 4 + (pos[0] - pos[2] + 4) % 4;
        if (turn != 4 || used[f] == 2) return false;
        c.face_triangles[f][used[f]++] = tri;
        placed = true;
      }
      if (!placed) return false;
    }
    for (int f = 0; f < 6; ++f) {
      if (used[f] != 2) return false;
      std::array<Index, 4> q{};
      for (int k = 0; k < 4; ++k) q[k] = c.corners[ht.faces[f].v[k]];
      c.faces[f] = make_key(q);
    }
    return true;
  }

  // A face on the boundary is one boundary quad, both of its triangles.
  bool boundary_ok(const Candidate& c) const {
    for (int f = 0; f < 6; ++f) {
      auto t0 = boundary_.find(make_key(c.face_triangles[f][0]));
      auto t1 = boundary_.find(make_key(c.face_triangles[f][1]));
      const bool b0 = t0 != boundary_.end(), b1 = t1 != boundary_.end();
      if (!b0 && !b1) continue;
      if (!(b0 && b1) || t0->second != t1->second || !is_quad_[t0->second]) return false;
    }
    return true;
  }

  // No tet already in a hex; across each face, either tets that stay, the
  // boundary, or one hex with this same face.
  bool compatible(const Candidate& c, const Recombination& out,
                  const std::vector<std::array<FaceKey, 6>>& faces) const {
    for (Index t : c.tets)
      if (out.hex_of_tet[t] != kNone) return false;
    for (int f = 0; f < 6; ++f)
      for (int k = 0; k < 2; ++k) {
        auto it = across_.find(make_key(c.face_triangles[f][k]));
        if (it == across_.end()) continue;
        for (Index t : it->second) {
          if (t == kNone || std::binary_search(c.tets.begin(), c.tets.end(), t)) continue;
          const Index g = out.hex_of_tet[t];
          if (g == kNone) continue;
          if (std::find(faces[g].begin(), faces[g].end(), c.faces[f]) == faces[g].end()) return false;
        }
      }
    return true;
  }

  const TetMesh& m_;
  Incidence inc_;
  const std::unordered_map<FaceKey, Index, FaceKeyHash>& boundary_;
  const std::vector<char>& is_quad_;
  const FrameSampler& frames_;
  RecombineOptions o_;
  std::unordered_map<FaceKey, std::array<Index, 2>, FaceKeyHash> across_;
};

}  // namespace

Recombination recombine_hexes(const TetMesh& tets,
                              const std::unordered_map<FaceKey, Index, FaceKeyHash>& boundary_facet_of,
                              const std::vector<char>& facet_is_quad, const FrameSampler& frames,
                              const RecombineOptions& options) {
  return Recombiner(tets, boundary_facet_of, facet_is_quad, frames, options).run();
}

}  // namespace hexgap
