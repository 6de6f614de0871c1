#include "algorithms/parameterization/pgp.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>

#include "algorithms/parameterization/frame_aligned.h"
#include "algorithms/parameterization/param_measures.h"
#include "algorithms/solvers/conjugate_gradient.h"
#include "algorithms/solvers/sparse_assembly.h"
#include "kernel/grid_map.h"
#include "kernel/predicates.h"
#include "kernel/union_find.h"

namespace hexgap {
namespace {

constexpr double kPhaseQuantum = 1.0 / (1 << 24);  // phases are multiples of it (exact sums with integers)
constexpr double kSnapPhase = 1e-6;                // in cells: phases this close to 0 become 0
// Below it, the neighbours' predictions of a phase cancel out: a singular
// phase, its tets invalid. Measured at 3% (fandisk with 3% tets, HexMe
// notch): 0.5 gave 18.3% / 73.5% of the volume in hexes, 0.3 19.7 / 83.0,
// 0.1 24.9 / 91.1 (before the curl scales were normalised), 0 the same as 0.1.
constexpr double kWeakCoherence = 0.1;
constexpr int kUnitSweeps = 30;                    // Gauss-Seidel sweeps on the unit circle
constexpr double kNormalCos = 0.8660254037844386;  // cos 30 degrees: an axis follows a boundary normal
constexpr Index kMaxIterations = 2000;
constexpr double kFrameTolerance = 1e-6;  // orthonormality of a usable frame

// Axis k of frame a matches sign[k] * axis perm[k] of frame b: a signed
// permutation, the rotation part of a grid map (its shift stays 0), with the
// group's compose and inverse (kernel/grid_map.h).
using Matching = GridMap;

// For each vertex, the ids of its edges in `edges` (a compressed table).
class IncidentEdges {
 public:
  IncidentEdges(std::size_t vertices, const std::vector<std::array<Index, 2>>& edges) : start_(vertices + 1, 0) {
    for (const auto& e : edges) {
      ++start_[e[0] + 1];
      ++start_[e[1] + 1];
    }
    for (std::size_t v = 0; v < vertices; ++v) start_[v + 1] += start_[v];
    edge_.resize(start_.back());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      edge_[fill[edges[e][0]]++] = e;
      edge_[fill[edges[e][1]]++] = e;
    }
  }
  const std::size_t* begin(Index v) const { return edge_.data() + start_[v]; }
  const std::size_t* end(Index v) const { return edge_.data() + start_[v + 1]; }

 private:
  std::vector<std::size_t> start_, edge_;
};

// The edges of the mesh with the matching of their frames and the predicted
// turn of each axis of the first vertex's frame (in cells).
class EdgeField {
 public:
  EdgeField(const TetMesh& mesh, std::vector<std::array<Index, 2>> edges, const std::vector<Frame>& frames, double h)
      : mesh_(mesh), axes_(frames), h_(h), edges_(std::move(edges)) {
    match_.resize(edges_.size());
    ok_.assign(edges_.size(), 0);
    // A frame that is not orthonormal (non-finite, zero or scaled axes)
    // matches nothing: its edges drop out of every solve instead of
    // poisoning it with NaN or with turns of thousands of cells.
    auto usable = [](const Frame& f) {
      for (int i = 0; i < 3; ++i) {
        const Vec3& a = f[i];
        if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z))) return false;
        if (!(std::fabs(norm(a) - 1) <= kFrameTolerance)) return false;
        if (!(std::fabs(dot(a, f[(i + 1) % 3])) <= kFrameTolerance)) return false;
      }
      return true;
    };
    for (std::size_t e = 0; e < edges_.size(); ++e)
      ok_[e] = usable(frames[edges_[e][0]]) && usable(frames[edges_[e][1]]) &&
                       match_frames(frames[edges_[e][0]], frames[edges_[e][1]], match_[e].perm, match_[e].sign)
                   ? 1
                   : 0;
  }
  const std::vector<std::array<Index, 2>>& edges() const { return edges_; }
  bool ok(std::size_t e) const { return ok_[e] != 0; }
  const Matching& matching(std::size_t e) const { return match_[e]; }
  // The vectors whose projections on an edge predict its turns: the frame
  // axes unless replaced (guided_axes), matched as the frames are.
  void set_axes(std::vector<Frame> axes) { axes_ = std::move(axes); }
  // cos and sin of 2 pi turn(e, k) for every edge and axis, computed once the
  // axes are final (the solve and the sweeps read them many times).
  void freeze_turns() {
    rotation_.resize(edges_.size());
    for (std::size_t e = 0; e < edges_.size(); ++e)
      for (int k = 0; k < 3; ++k) {
        const double phi = 2 * M_PI * turn(e, k);
        rotation_[e][2 * k] = std::cos(phi);
        rotation_[e][2 * k + 1] = std::sin(phi);
      }
  }
  double turn_cos(std::size_t e, int k) const { return rotation_[e][2 * k]; }
  double turn_sin(std::size_t e, int k) const { return rotation_[e][2 * k + 1]; }

  // Index of edge {a, b}, or -1.
  long find(Index a, Index b) const {
    const std::array<Index, 2> key{std::min(a, b), std::max(a, b)};
    auto it = std::lower_bound(edges_.begin(), edges_.end(), key);
    return it != edges_.end() && *it == key ? static_cast<long>(it - edges_.begin()) : -1;
  }
  // The matching from a's frame to b's; false when the edge has none.
  bool matching(Index a, Index b, Matching& m) const {
    const long e = find(a, b);
    if (e < 0 || !ok_[e]) return false;
    m = a < b ? match_[e] : inverse(match_[e]);
    return true;
  }
  // The turn of axis k of the first end's frame along edge e: the edge
  // projected on the mean of the two ends' matched axes, in cells.
  double turn(std::size_t e, int k) const {
    const Index i = edges_[e][0], j = edges_[e][1];
    const Vec3 d = mesh_.points[j] - mesh_.points[i];
    return (dot(axes_[i][k], d) + match_[e].sign[k] * dot(axes_[j][match_[e].perm[k]], d)) / (2 * h_);
  }
  // The predicted turn from a to b of axis k of a frame that matches a's by
  // m (axis k of it ~ m.sign[k] * axis m.perm[k] of a's).
  double turn_from_frame(Index a, Index b, int k, const Matching& m) const {
    return m.sign[k] * turn_from(a, b, m.perm[k]);
  }
  // The predicted turn from a to b of axis k of a's frame.
  double turn_from(Index a, Index b, int k) const {
    const long e = find(a, b);
    if (a < b) return turn(e, k);
    const Matching& m = match_[e];  // from b's frame to a's
    const Matching inv = inverse(m);
    return -inv.sign[k] * turn(e, inv.perm[k]);
  }

 private:
  const TetMesh& mesh_;
  std::vector<Frame> axes_;
  double h_;
  std::vector<std::array<Index, 2>> edges_;
  std::vector<Matching> match_;
  std::vector<char> ok_;
  std::vector<std::array<double, 6>> rotation_;
};

// The pipeline's CG solve, counted in the stats; the guess where the result is not finite.
Eigen::VectorXd solve_spd(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b, const Eigen::VectorXd& guess,
                          PgpStats& st) {
  const ConjugateGradientResult cg = solve_conjugate_gradient(A, b, guess, 1e-9, kMaxIterations);
  st.solver_iterations += cg.iterations;
  if (!cg.converged) ++st.unconverged_fits;
  return cg.x.allFinite() ? cg.x : guess;
}

// The root mean square over the triangles of the mesh and the axes of
// their first vertex of the predicted turns' sum around the triangle (in
// cells; zero for the gradient of a map). Triangles whose matchings do not
// compose are skipped.
double curl_rms(const TetMesh& mesh, const EdgeField& ef) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& f : tet_mesh_faces(mesh)) {
    const long e01 = ef.find(f[0], f[1]), e12 = ef.find(f[1], f[2]), e02 = ef.find(f[0], f[2]);
    if (!ef.ok(e01) || !ef.ok(e12) || !ef.ok(e02)) continue;
    const Matching &m01 = ef.matching(e01), &m12 = ef.matching(e12);
    if (!(compose(m01, m12) == ef.matching(e02))) continue;
    for (int k = 0; k < 3; ++k) {
      const double r = ef.turn(e01, k) + m01.sign[k] * ef.turn(e12, m01.perm[k]) - ef.turn(e02, k);
      sum += r * r;
      ++n;
    }
  }
  return n ? std::sqrt(sum / double(n)) : 0;
}

// The axes a guide map's gradients give each vertex: for axis k of the
// vertex's frame, in every incident tet where the guide is valid and
// positive, the row of its Jacobian (times the hex edge) that follows the
// axis best, signed to agree with it; their volume-weighted mean. An axis
// no tet follows (within 45 degrees) keeps the frame's. The guide is a
// gradient, so these axes are nearly curl-free: the curl correction taken
// from a real map. (Turns taken per edge from the map's own differences
// instead, averaged over the edge's valid tets, measured worse: the 200k-tet
// fandisk 84.9 / 73.2 -> 83.1 / 71.6.)
std::vector<Frame> guided_axes(const TetMesh& mesh, const std::vector<Frame>& frames, const Parameterization& guide,
                               double h, std::size_t& guided) {
  const std::size_t nv = mesh.points.size();
  std::vector<Frame> sum(nv, Frame{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 0}});
  std::vector<std::array<double, 3>> weight(nv, {0, 0, 0});
  for (Index t = 0; t < static_cast<Index>(mesh.tets.size()); ++t) {
    const auto& valid = guide.facet_valid[t];
    if (!(valid[0] && valid[1] && valid[2] && valid[3])) continue;
    std::array<Vec3, 4> g;
    double vol;
    if (!tet_gradients(mesh, t, g, vol)) continue;
    std::array<Vec3, 3> row{};
    for (int c = 0; c < 4; ++c)
      for (int j = 0; j < 3; ++j) row[j] = row[j] + (guide.corners[t][c][j] * h) * g[c];
    const double det = dot(row[0], cross(row[1], row[2]));
    if (!(det > 0) || !std::isfinite(det)) continue;
    for (Index v : mesh.tets[t])
      for (int k = 0; k < 3; ++k) {
        int best = 0;
        double best_dot = 0;
        for (int j = 0; j < 3; ++j) {
          const double d = dot(row[j], frames[v][k]);
          if (std::fabs(d) > std::fabs(best_dot)) {
            best = j;
            best_dot = d;
          }
        }
        if (!(std::fabs(best_dot) >= std::sqrt(0.5) * norm(row[best]))) continue;
        sum[v][k] = sum[v][k] + (best_dot > 0 ? vol : -vol) * row[best];
        weight[v][k] += vol;
      }
  }
  std::vector<Frame> axes = frames;
  guided = 0;
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k)
      if (weight[v][k] > 0) {
        axes[v][k] = (1 / weight[v][k]) * sum[v][k];
        ++guided;
      }
  return axes;
}

// The (vertex, axis) phases fixed at 0: axes within 30 degrees of the normal
// of an incident boundary triangle.
std::vector<char> boundary_phases(const TetMesh& mesh, const std::vector<Frame>& frames) {
  std::vector<char> fixed(3 * mesh.points.size(), 0);
  for (const auto& t : tet_boundary_triangles(mesh)) {
    const Vec3 nrm = cross(mesh.points[t[1]] - mesh.points[t[0]], mesh.points[t[2]] - mesh.points[t[0]]);
    const double len = norm(nrm);
    if (!(len > 0)) continue;
    for (Index v : t)
      for (int k = 0; k < 3; ++k)
        if (std::fabs(dot(frames[v][k], nrm)) >= kNormalCos * len) fixed[3 * v + k] = 1;
  }
  return fixed;
}

// For every node, the sum of the phases its neighbours predict for it (each
// neighbour's z turned by the edge's predicted turn), and their count.
class Predictions {
 public:
  Predictions(const EdgeField& ef, const IncidentEdges& incident) : ef_(ef), incident_(incident) {}
  // Sum over the incident matched edges of the neighbour's prediction for
  // node (v, k); returns the number of predictions.
  int sum(Index v, int k, const std::vector<double>& z, double& x, double& y) const {
    x = y = 0;
    int count = 0;
    for (const std::size_t* q = incident_.begin(v); q != incident_.end(v); ++q) {
      const std::size_t e = *q;
      if (!ef_.ok(e)) continue;
      const Matching& m = ef_.matching(e);
      const Index i = ef_.edges()[e][0], j = ef_.edges()[e][1];
      if (v == i) {  // a = R' D b, b = (j, perm[k])
        const double c = ef_.turn_cos(e, k), s = ef_.turn_sin(e, k);
        const std::size_t b = 3 * j + m.perm[k];
        const double bx = z[2 * b], by = m.sign[k] * z[2 * b + 1];
        x += c * bx + s * by;
        y += -s * bx + c * by;
      } else {  // v == j: b = D R a, a = (i, kk) with perm[kk] = k
        int kk = 0;
        while (m.perm[kk] != k) ++kk;
        const double c = ef_.turn_cos(e, kk), s = ef_.turn_sin(e, kk);
        const std::size_t a = 3 * i + kk;
        const double rx = c * z[2 * a] - s * z[2 * a + 1], ry = s * z[2 * a] + c * z[2 * a + 1];
        x += rx;
        y += m.sign[kk] * ry;
      }
      ++count;
    }
    return count;
  }

 private:
  const EdgeField& ef_;
  const IncidentEdges& incident_;
};

// The unit-length constraint of PGP, which the linear solve relaxes: sweeps
// that set every free node to the normalised sum of its neighbours'
// predictions (each lowers the energy on the unit circle).
void unit_sweeps(const TetMesh& mesh, const Predictions& pred, const std::vector<char>& fixed, std::vector<double>& z) {
  for (int sweep = 0; sweep < kUnitSweeps; ++sweep)
    for (Index v = 0; v < static_cast<Index>(mesh.points.size()); ++v)
      for (int k = 0; k < 3; ++k) {
        if (fixed[3 * v + k]) continue;
        double x, y;
        pred.sum(v, k, z, x, y);
        const double len = std::hypot(x, y);
        if (len > 0) {
          z[2 * (3 * v + k)] = x / len;
          z[2 * (3 * v + k) + 1] = y / len;
        }
      }
}

// Coherence of each node: |sum of predictions| / their count, in [0, 1]; 1
// when every neighbour agrees on the phase.
std::vector<double> coherence(const TetMesh& mesh, const Predictions& pred, const std::vector<double>& z) {
  std::vector<double> out(3 * mesh.points.size(), 0);
  for (Index v = 0; v < static_cast<Index>(mesh.points.size()); ++v)
    for (int k = 0; k < 3; ++k) {
      double x, y;
      const int n = pred.sum(v, k, z, x, y);
      out[3 * v + k] = n > 0 ? std::hypot(x, y) / n : 0;
    }
  return out;
}

// The phases: two reals per (vertex, axis) node, minimising the edge energy
// with the fixed nodes at (1, 0).
std::vector<double> solve_phases(const TetMesh& mesh, const EdgeField& ef, const Predictions& pred,
                                 std::vector<char> fixed, PgpStats& st) {
  const std::size_t nodes = 3 * mesh.points.size();
  // One node fixed in every coupled set that has none (its phase is free).
  UnionFind sets(nodes);
  for (std::size_t e = 0; e < ef.edges().size(); ++e) {
    if (!ef.ok(e)) continue;
    for (int k = 0; k < 3; ++k) sets.unite(3 * ef.edges()[e][0] + k, 3 * ef.edges()[e][1] + ef.matching(e).perm[k]);
  }
  std::vector<char> anchored(nodes, 0);
  for (Index i = 0; i < static_cast<Index>(nodes); ++i)
    if (fixed[i]) anchored[sets.find(i)] = 1;
  for (Index i = 0; i < static_cast<Index>(nodes); ++i)
    if (!anchored[sets.find(i)]) {
      anchored[sets.find(i)] = 1;
      fixed[i] = 1;
      ++st.free_components;
    }
  for (char f : fixed) st.fixed_phases += f ? 1 : 0;
  st.fixed_phases -= st.free_components;
  std::vector<Index> var(nodes, kNone);
  Index n = 0;
  for (std::size_t i = 0; i < nodes; ++i)
    if (!fixed[i]) var[i] = n++;
  SparseAssembly assembly(2 * n, 2 * n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * n);
  auto add_block = [&](Index a, Index b, double m00, double m01, double m10, double m11) {
    // a's rows, b's columns; b fixed at (1, 0) moves m.(1, 0) to the right-hand side.
    if (var[a] == kNone) return;
    if (var[b] == kNone) {
      rhs[2 * var[a]] -= m00;
      rhs[2 * var[a] + 1] -= m10;
      return;
    }
    assembly.add(2 * var[a], 2 * var[b], m00);
    assembly.add(2 * var[a], 2 * var[b] + 1, m01);
    assembly.add(2 * var[a] + 1, 2 * var[b], m10);
    assembly.add(2 * var[a] + 1, 2 * var[b] + 1, m11);
  };
  for (std::size_t e = 0; e < ef.edges().size(); ++e) {
    if (!ef.ok(e)) {
      ++st.unmatched_edges;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const Index a = 3 * ef.edges()[e][0] + k, b = 3 * ef.edges()[e][1] + ef.matching(e).perm[k];
      const double c = ef.turn_cos(e, k), s = ef.turn_sin(e, k);
      const double sg = ef.matching(e).sign[k];
      // |D b - R a|^2 with R the rotation by phi and D = diag(1, sg):
      // a'a + b'b - 2 a' (R' D) b, R' D = [[c, sg s], [-s, sg c]].
      add_block(a, a, 1, 0, 0, 1);
      add_block(b, b, 1, 0, 0, 1);
      add_block(a, b, -c, -sg * s, s, -sg * c);
      add_block(b, a, -c, s, -sg * s, -sg * c);
    }
  }
  for (Index r = 0; r < 2 * n; ++r) assembly.add(r, r, 1e-9);  // isolated nodes
  Eigen::SparseMatrix<double> A = assembly.finish();
  const Eigen::VectorXd x = solve_spd(A, rhs, Eigen::VectorXd::Zero(2 * n), st);
  std::vector<double> z(2 * nodes, 0);
  for (std::size_t i = 0; i < nodes; ++i) {
    if (var[i] == kNone) {
      z[2 * i] = 1;
    } else {
      z[2 * i] = x[2 * var[i]];
      z[2 * i + 1] = x[2 * var[i] + 1];
    }
  }
  unit_sweeps(mesh, pred, fixed, z);
  return z;
}

// The phase in cells, a multiple of kPhaseQuantum in [-1/2, 1/2]; within
// kSnapPhase of an integer it is that integer (0), as the integer-grid map
// snaps its values: a vertex the grid passes through lies on the grid.
double quantized_phase(double x, double y) {
  const double theta = std::atan2(y, x) / (2 * M_PI);
  if (std::fabs(theta) <= kSnapPhase) return 0;
  return std::round(theta / kPhaseQuantum) * kPhaseQuantum;
}

// The vertex frames re-labelled by a breadth-first walk over the edges so
// that neighbours' axes agree wherever the field allows it: the matchings
// become the identity away from singularities, and so do the transitions
// between the tets' (u,v,w) (§3.3 glues boundary charts only across
// identity transitions).
void relabel_frames(const std::vector<std::array<Index, 2>>& edges, const IncidentEdges& incident,
                    std::vector<Frame>& frames) {
  const std::size_t nv = frames.size();
  std::vector<char> seen(nv, 0);
  std::vector<Index> queue;
  for (std::size_t seed = 0; seed < nv; ++seed) {
    if (seen[seed]) continue;
    seen[seed] = 1;
    queue.assign(1, static_cast<Index>(seed));
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const Index t = queue[q];
      for (const std::size_t* e = incident.begin(t); e != incident.end(t); ++e) {
        const Index n = edges[*e][0] == t ? edges[*e][1] : edges[*e][0];
        if (seen[n]) continue;
        seen[n] = 1;
        std::array<int, 3> perm{}, sign{};
        if (match_frames(frames[t], frames[n], perm, sign)) {
          const Frame old = frames[n];
          for (int k = 0; k < 3; ++k) frames[n][k] = static_cast<double>(sign[k]) * old[perm[k]];
        }
        queue.push_back(n);
      }
    }
  }
}

// Per tet: the matchings from corner 0's frame to each corner's, and
// whether they compose.
struct TetMatchings {
  std::vector<std::array<Matching, 4>> match;
  std::vector<char> consistent;
};

TetMatchings tet_matchings(const TetMesh& mesh, const EdgeField& ef) {
  const std::size_t nt = mesh.tets.size();
  TetMatchings tm{std::vector<std::array<Matching, 4>>(nt), std::vector<char>(nt, 1)};
  for (Index t = 0; t < static_cast<Index>(nt); ++t) {
    const auto& T = mesh.tets[t];
    auto& m = tm.match[t];
    bool ok = true;
    for (int c = 1; c < 4 && ok; ++c) ok = ef.matching(T[0], T[c], m[c]);
    for (int b = 1; b < 4 && ok; ++b)
      for (int c = b + 1; c < 4 && ok; ++c) {
        Matching bc;
        ok = ef.matching(T[b], T[c], bc) && compose(m[b], bc) == m[c];
      }
    tm.consistent[t] = ok ? 1 : 0;
  }
  return tm;
}

// Corner values by a breadth-first walk over the faces: the corners shared
// with the tet the walk came from take its values (read in this tet's
// frame), the other one is unwrapped from them by the predicted turn. So
// the transitions are the identity across the walk's faces wherever the
// frames agree, and a signed permutation plus an integer shift elsewhere.
class CornerWalk {
 public:
  CornerWalk(const TetMesh& mesh, const EdgeField& ef, const TetMatchings& tm, const std::vector<double>& phase,
             const std::vector<std::array<Index, 4>>& nb, Parameterization& out)
      : mesh_(mesh), ef_(ef), tm_(tm), phase_(phase), nb_(nb), out_(out) {}

  void run() {
    const auto nt = static_cast<Index>(mesh_.tets.size());
    std::vector<char> done(nt, 0);
    std::vector<Index> queue;
    for (Index seed = 0; seed < nt; ++seed) {
      if (done[seed]) continue;
      done[seed] = 1;
      for (int k = 0; k < 3; ++k) out_.corners[seed][0][k] = theta(seed, 0, k);
      fill_from(seed, 0, {1, 0, 0, 0});
      if (!tm_.consistent[seed]) continue;
      queue.assign(1, seed);
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const Index t = queue[q];
        for (int f = 0; f < 4; ++f) {
          const Index n = nb_[t][f];
          if (n == kNone || done[n] || !tm_.consistent[n]) continue;
          done[n] = 1;
          step(t, n);
          queue.push_back(n);
        }
      }
    }
  }

 private:
  double theta(Index t, int c, int k) const {
    return tm_.match[t][c].sign[k] * phase_[3 * mesh_.tets[t][c] + tm_.match[t][c].perm[k]];
  }
  static double unwrap(double value, double target) { return value + std::round(target - value); }
  // Sets the corners of t not in `known` from the anchor corner a.
  void fill_from(Index t, int a, const std::array<char, 4>& known) {
    for (int c = 0; c < 4; ++c) {
      if (known[c]) continue;
      for (int k = 0; k < 3; ++k)
        out_.corners[t][c][k] =
            unwrap(theta(t, c, k),
                   out_.corners[t][a][k] +
                       (c == a ? 0.0 : ef_.turn_from_frame(mesh_.tets[t][a], mesh_.tets[t][c], k, tm_.match[t][a])));
    }
  }
  // n's corners from t's, across their shared face.
  void step(Index t, Index n) {
    std::array<char, 4> known{0, 0, 0, 0};
    int anchor = -1;
    for (int c = 0; c < 4; ++c) {
      const auto it = std::find(mesh_.tets[t].begin(), mesh_.tets[t].end(), mesh_.tets[n][c]);
      if (it == mesh_.tets[t].end()) continue;
      const int ct = static_cast<int>(it - mesh_.tets[t].begin());
      // From t's frame to n's through the shared vertex.
      const Matching tn = compose(tm_.match[t][ct], inverse(tm_.match[n][c]));
      for (int k = 0; k < 3; ++k)
        out_.corners[n][c][tn.perm[k]] = unwrap(theta(n, c, tn.perm[k]), tn.sign[k] * out_.corners[t][ct][k]);
      known[c] = 1;
      anchor = c;
    }
    fill_from(n, anchor, known);
  }

  const TetMesh& mesh_;
  const EdgeField& ef_;
  const TetMatchings& tm_;
  const std::vector<double>& phase_;
  const std::vector<std::array<Index, 4>>& nb_;
  Parameterization& out_;
};

// Faces whose sides are not related by the grid map their matchings name:
// cut (both facets invalid).
void cut_non_grid_faces(const TetMesh& mesh, const TetMatchings& tm, const std::vector<std::array<Index, 4>>& nb,
                        Parameterization& out, PgpStats& st) {
  for (Index t = 0; t < static_cast<Index>(mesh.tets.size()); ++t)
    for (int f = 0; f < 4; ++f) {
      const Index n = nb[t][f];
      if (n == kNone || n < t) continue;
      bool grid = tm.consistent[t] && tm.consistent[n];
      int g = -1;
      std::array<double, 3> shift{};
      bool first = true;
      for (int c = 0; c < 4; ++c) {
        const auto it = std::find(mesh.tets[t].begin(), mesh.tets[t].end(), mesh.tets[n][c]);
        if (it == mesh.tets[t].end()) {
          g = c;
          continue;
        }
        if (!grid) continue;
        const int ct = static_cast<int>(it - mesh.tets[t].begin());
        const Matching tn = compose(tm.match[t][ct], inverse(tm.match[n][c]));
        for (int k = 0; k < 3; ++k) {
          const double d = out.corners[n][c][tn.perm[k]] - tn.sign[k] * out.corners[t][ct][k];
          if (first) shift[k] = d;
          grid = grid && d == shift[k] && d == std::round(d);
        }
        first = false;
      }
      if (grid || g < 0) continue;
      out.facet_valid[t][f] = 0;
      out.facet_valid[n][g] = 0;
      ++st.cut_faces;
    }
}

// Tets flagged invalid: inconsistent matchings, non-finite or inverted
// values, or a free phase node the neighbours disagree on (weak); the
// distortion of the others.
void flag_invalid_tets(const TetMesh& mesh, const TetMatchings& tm, const std::vector<char>& fixed,
                       const std::vector<double>& agree, Parameterization& out, PgpStats& st) {
  std::vector<double> distortion;
  for (Index t = 0; t < static_cast<Index>(mesh.tets.size()); ++t) {
    const auto& T = mesh.tets[t];
    bool is_weak = false;
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 3; ++k) {
        const Index node = 3 * T[c] + tm.match[t][c].perm[k];
        is_weak = is_weak || (!fixed[node] && !(agree[node] >= kWeakCoherence));
      }
    auto as_vec = [&](int c) { return Vec3{out.corners[t][c][0], out.corners[t][c][1], out.corners[t][c][2]}; };
    bool finite = true;
    for (const UVW& c : out.corners[t])
      finite = finite && std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]);
    // orient3d needs finite values (a field with NaN axes gives NaN phases).
    const bool inverted =
        !tm.consistent[t] || !finite || orient3d(as_vec(0), as_vec(1), as_vec(2), as_vec(3)) != Sign::Positive;
    std::array<Vec3, 4> g;
    double vol;
    if (tm.consistent[t] && tet_gradients(mesh, t, g, vol))
      distortion.push_back(map_condition_number(g, out.corners[t]));
    st.inconsistent_tets += tm.consistent[t] ? 0 : 1;
    st.weak_tets += tm.consistent[t] && is_weak ? 1 : 0;
    if (inverted || is_weak) {
      out.facet_valid[t] = {0, 0, 0, 0};
      ++st.invalid_tets;
    }
  }
  if (!distortion.empty()) {
    std::sort(distortion.begin(), distortion.end());
    st.distortion_median = distortion[distortion.size() / 2];
    st.distortion_max = distortion.back();
  }
}

}  // namespace

Parameterization pgp_parameterization(const TetMesh& mesh, const FrameField& field, double hex_edge,
                                      const PgpOptions& options, PgpStats* stats) {
  PgpStats st;
  const std::size_t nt = mesh.tets.size(), nv = mesh.points.size();
  std::vector<Frame> frames = field.vertex_frames;
  frames.resize(nv, Frame{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}});
  std::vector<std::array<Index, 2>> edges = tet_mesh_edges(mesh);
  const IncidentEdges incident(nv, edges);
  relabel_frames(edges, incident, frames);
  EdgeField ef(mesh, std::move(edges), frames, hex_edge);
  st.curl_rms_before = curl_rms(mesh, ef);
  st.curl_rms_after = st.curl_rms_before;
  if (options.curl_correction) {
    Parameterization own_guide;
    if (!options.guide) own_guide = frame_aligned_parameterization(mesh, field, hex_edge, options.guide_options);
    const Parameterization& guide = options.guide ? *options.guide : own_guide;
    std::size_t guided = 0;
    ef.set_axes(guided_axes(mesh, frames, guide, hex_edge, guided));
    st.guided_axes_share = nv == 0 ? 0 : double(guided) / double(3 * nv);
    st.curl_rms_after = curl_rms(mesh, ef);
  }
  ef.freeze_turns();
  const std::vector<char> fixed = boundary_phases(mesh, frames);
  const Predictions pred(ef, incident);
  const std::vector<double> z = solve_phases(mesh, ef, pred, fixed, st);
  const std::vector<double> agree = coherence(mesh, pred, z);
  std::vector<double> phase(3 * nv);
  for (std::size_t i = 0; i < 3 * nv; ++i) phase[i] = quantized_phase(z[2 * i], z[2 * i + 1]);
  const TetMatchings tm = tet_matchings(mesh, ef);
  Parameterization out;
  out.corners.assign(nt, {});
  out.facet_valid.assign(nt, {1, 1, 1, 1});
  const auto nb = tet_face_neighbors(mesh);
  CornerWalk(mesh, ef, tm, phase, nb, out).run();
  cut_non_grid_faces(mesh, tm, nb, out, st);
  flag_invalid_tets(mesh, tm, fixed, agree, out, st);
  if (stats) *stats = st;
  return out;
}

}  // namespace hexgap
