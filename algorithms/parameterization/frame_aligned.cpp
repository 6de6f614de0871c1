#include "algorithms/parameterization/frame_aligned.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "algorithms/parameterization/param_measures.h"
#include "algorithms/parameterization/relation_union_find.h"
#include "algorithms/parameterization/untangle.h"
#include "algorithms/solvers/conjugate_gradient.h"
#include "algorithms/solvers/row_assembly.h"
#include "kernel/cells.h"
#include "kernel/predicates.h"

namespace hexgap {
namespace {

constexpr double kSnap = 1e-6;          // in cells: root values this close to an integer become it
constexpr double kMaxShift = 1e9;       // seam shifts beyond this are not glued (exactness of the offsets)
constexpr Index kMaxIterations = 2000;  // conjugate gradient iterations per fit
// Patch completion: a joining triangle's far corner lies within this many
// cells of the patch's level in the aligned fit. With no tet flat on the
// boundary (tetrahedralize/bridge_split.h), one cell against half a cell took
// the rocker arm's default output from 52.7% to 60.8% of the boundary's area
// in quads and the bone's from 58.0% to 60.9%; 1.5 cells gained no more and
// cost volume (decision 024). With an inset the patches give no quad, and one
// cell lowered the hexes' median scaled Jacobian (the bone at 3%, 35 degrees,
// inset 0.25: 0.951 -> 0.912), so half a cell stays.
constexpr double kCompletionLevelReach = 1.0;
constexpr double kInsetCompletionLevelReach = 0.5;

// The scalar unknown of coordinate k at corner c of tet t.
Index scalar_id(Index t, int c, int k) { return static_cast<Index>((4 * t + c) * 3 + k); }

int local_index(const TetMesh& m, Index t, Index v) {
  return static_cast<int>(std::find(m.tets[t].begin(), m.tets[t].end(), v) - m.tets[t].begin());
}

// The frames re-labelled by a breadth-first walk so that face neighbours
// agree wherever the field allows it.
// `parent` gets each tet's predecessor in the walk (kNone for its seeds):
// the walk's tree, across whose faces the axes agree.
std::vector<Frame> matched_axes(const TetMesh& mesh, const FrameField& field,
                                const std::vector<std::array<Index, 4>>& nb, std::size_t& failures,
                                std::vector<Index>& parent) {
  const std::size_t nt = mesh.tets.size();
  std::vector<Frame> axes(nt);
  parent.assign(nt, kNone);
  std::vector<char> seen(nt, 0);
  for (std::size_t seed = 0; seed < nt; ++seed) {
    if (seen[seed]) continue;
    seen[seed] = 1;
    axes[seed] = field.tet_frames[seed];
    std::vector<Index> queue{static_cast<Index>(seed)};
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const Index t = queue[q];
      for (int f = 0; f < 4; ++f) {
        const Index n = nb[t][f];
        if (n == kNone || seen[n]) continue;
        seen[n] = 1;
        parent[n] = t;
        std::array<int, 3> perm{}, sign{};
        if (match_frames(axes[t], field.tet_frames[n], perm, sign)) {
          for (int k = 0; k < 3; ++k) axes[n][k] = static_cast<double>(sign[k]) * field.tet_frames[n][perm[k]];
        } else {
          axes[n] = axes[t];
          ++failures;
        }
        queue.push_back(n);
      }
    }
  }
  return axes;
}

// The gradient fit over the current relations: minimises, over every tet
// and coordinate k, vol * |grad x_k - axis_k / h|^2, where each corner value
// is sign * root + offset and the roots listed in `fixed` keep their value.
// Returns the value of every scalar. Floating point (a construction): the
// relations themselves hold exactly by the form of the result.
class GradientFit {
 public:
  GradientFit(const TetMesh& mesh, const std::vector<Frame>& axes, double hex_edge)
      : mesh_(mesh), axes_(axes), h_(hex_edge) {
    const std::size_t nt = mesh.tets.size();
    grads_.resize(nt);
    vols_.assign(nt, 0);
    good_.assign(nt, 0);
    // A tet whose frame has a non-finite axis gives no gradient target (its
    // corners follow their neighbours), as a degenerate tet.
    auto finite = [](const Frame& f) {
      for (const Vec3& a : f)
        if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z)) return false;
      return true;
    };
    for (Index t = 0; t < static_cast<Index>(nt); ++t)
      good_[t] = tet_gradients(mesh, t, grads_[t], vols_[t]) && finite(axes[t]);
  }
  bool good(Index t) const { return good_[t] != 0; }
  std::size_t iterations() const { return iterations_; }
  std::size_t unconverged() const { return unconverged_; }
  const std::array<Vec3, 4>& gradients(Index t) const { return grads_[t]; }

  // Every scalar through its root (read from the flattened union-find, which
  // must not change while this lives); each free root's unknown (kNone: fixed).
  struct Unknowns {
    const RelationUnionFind* uf;
    std::vector<Index> var;
    Index n = 0;
    RelationUnionFind::Expr ex(std::size_t s) const { return uf->flat(static_cast<Index>(s)); }
    std::size_t scalars() const { return var.size(); }
  };
  Unknowns unknowns(RelationUnionFind& uf, const std::vector<double>& fixed) const {
    const std::size_t ns = 12 * mesh_.tets.size();
    uf.flatten();
    Unknowns u{&uf, std::vector<Index>(ns, kNone), 0};
    for (std::size_t s = 0; s < ns; ++s) {
      const Index r = u.ex(s).root;
      if (u.var[r] == kNone && (fixed.empty() || std::isnan(fixed[r]))) u.var[r] = u.n++;
    }
    return u;
  }

  // The fit's normal equations over the unknowns u (fixed roots on the
  // right-hand side), each unknown's row assembled on its own
  // (row_assembly.h): its uses are held only here, not during the solve.
  void normal_equations(const Unknowns& u, const std::vector<double>& fixed, Eigen::SparseMatrix<double>& A,
                        Eigen::VectorXd& rhs) const {
    const std::size_t ns = u.scalars();
    const auto& var = u.var;
    const Index n = u.n;
    // Each unknown's uses, the scalars whose root it is, in scalar order:
    // its row is then assembled on its own, tet by tet in tet order.
    std::vector<std::size_t> start(static_cast<std::size_t>(n) + 1, 0);
    for (std::size_t s = 0; s < ns; ++s)
      if (const Index v = var[u.ex(s).root]; v != kNone && good_[s / 12]) ++start[v + 1];
    for (Index v = 0; v < n; ++v) start[v + 1] += start[v];
    std::vector<Index> uses(start[n]);
    {
      std::vector<std::size_t> next(start.begin(), start.end() - 1);
      for (std::size_t s = 0; s < ns; ++s)
        if (const Index v = var[u.ex(s).root]; v != kNone && good_[s / 12]) uses[next[v]++] = static_cast<Index>(s);
    }
    // Row v: for each use (tet t, corner i, coordinate k), its products with
    // the tet's four corners of coordinate k; a fixed corner goes to the
    // right-hand side.
    rhs = Eigen::VectorXd::Zero(n);
    auto each_product = [&](Index v, auto&& unknown, auto&& known) {
      for (std::size_t q = start[v]; q < start[v + 1]; ++q) {
        const Index s = uses[q];
        const Index t = s / 12;
        const int i = static_cast<int>(s / 3 % 4), k = static_cast<int>(s % 3);
        const RelationUnionFind::Expr ei = u.ex(s);
        known(ei.sign * vols_[t] * dot(grads_[t][i], (1 / h_) * axes_[t][k]));
        for (int j = 0; j < 4; ++j) {
          const RelationUnionFind::Expr ej = u.ex(scalar_id(t, j, k));
          const double K = vols_[t] * dot(grads_[t][i], grads_[t][j]);
          const Index col = var[ej.root];
          const double constant = col == kNone ? ej.sign * fixed[ej.root] + ej.offset : ej.offset;
          if (col != kNone) unknown(col, ei.sign * ej.sign * K);
          known(-(ei.sign * K * constant));
        }
      }
    };
    Eigen::SparseMatrix<double> assembled =
        assemble_rows(n, [&](Eigen::Index v, auto&& add) { each_product(Index(v), add, [](double) {}); });
    A.swap(assembled);  // Eigen 3.4's sparse matrices have no move
    tbb::parallel_for(tbb::blocked_range<Index>(0, n, 1024), [&](const tbb::blocked_range<Index>& r) {
      for (Index v = r.begin(); v != r.end(); ++v)
        each_product(
            v, [](Eigen::Index, double) {}, [&](double b) { rhs[v] += b; });
    });
  }

  std::vector<double> solve(RelationUnionFind& uf, const std::vector<double>& fixed, const std::vector<double>* warm,
                            bool snap) const {
    const std::size_t ns = 12 * mesh_.tets.size();
    const Unknowns u = unknowns(uf, fixed);
    const auto& var = u.var;
    const Index n = u.n;
    Eigen::SparseMatrix<double> A;
    Eigen::VectorXd rhs;
    normal_equations(u, fixed, A, rhs);
    // A tiny diagonal term fixes the translations left free (no patch fixed).
    double mean_diag = 0;
    for (Index r = 0; r < n; ++r) mean_diag += A.coeff(r, r);
    mean_diag = n > 0 ? mean_diag / n : 1;
    if (!(mean_diag > 0) || !std::isfinite(mean_diag)) mean_diag = 1;
    for (Index r = 0; r < n; ++r) A.coeffRef(r, r) += 1e-9 * mean_diag;
    Eigen::VectorXd y0 = Eigen::VectorXd::Zero(n);
    if (warm)
      for (std::size_t s = 0; s < ns; ++s) {
        const RelationUnionFind::Expr e = u.ex(s);
        const Index v = var[e.root];
        if (v != kNone && std::isfinite((*warm)[s])) y0[v] = e.sign * ((*warm)[s] - e.offset);
      }
    // Conjugate gradients preconditioned by a multigrid V-cycle: the
    // iterations stay nearly flat as the mesh grows (measured per fit: 200k
    // tets, 36 iterations against 234 with an incomplete Cholesky factor;
    // 2M tets, 62 against the 2,000-iteration cap with the diagonal).
    const ConjugateGradientResult cg =
        solve_conjugate_gradient(A, rhs, y0, 1e-10, kMaxIterations, Preconditioner::Multigrid);
    Eigen::VectorXd y = cg.x;
    iterations_ += cg.iterations;
    if (!cg.converged) ++unconverged_;
    if (!y.allFinite()) y.setZero();
    return values(u, fixed, std::vector<double>(y.data(), y.data() + n), snap);
  }

  // Every scalar's value from the unknowns x.
  std::vector<double> values(const Unknowns& u, const std::vector<double>& fixed, const std::vector<double>& x,
                             bool snap) const {
    std::vector<double> out(u.scalars());
    for (std::size_t s = 0; s < u.scalars(); ++s) {
      const RelationUnionFind::Expr e = u.ex(s);
      double root_value = u.var[e.root] == kNone ? fixed[e.root] : x[u.var[e.root]];
      if (snap && std::fabs(root_value - std::round(root_value)) <= kSnap) root_value = std::round(root_value);
      out[s] = e.sign * root_value + e.offset;
    }
    return out;
  }

  // The map `value` (over the same relations) made foldover-free where the
  // relations allow it (untangle.h); the fixed roots keep their values.
  std::vector<double> untangle(RelationUnionFind& uf, const std::vector<double>& fixed,
                               const std::vector<double>& value, const MapUntangleOptions& options,
                               MapUntangleStats& stats) const {
    const Unknowns u = unknowns(uf, fixed);
    const std::size_t nt = mesh_.tets.size();
    std::vector<double> volumes(nt, 0);
    for (std::size_t t = 0; t < nt; ++t)
      if (good_[t]) volumes[t] = vols_[t];
    MapUntangleProblem p{h_, &grads_, &volumes, &axes_, [&](Index t) {
                           TetMapTerms terms;
                           for (int c = 0; c < 4; ++c)
                             for (int k = 0; k < 3; ++k) {
                               const RelationUnionFind::Expr e = u.ex(scalar_id(t, c, k));
                               MapTerm& m = terms[c][k];
                               m.var = u.var[e.root];
                               m.sign = static_cast<float>(e.sign);
                               m.constant = m.var == kNone ? e.sign * fixed[e.root] + e.offset : e.offset;
                             }
                           return terms;
                         }};
    std::vector<double> x(u.n, 0.0);
    for (std::size_t s = 0; s < u.scalars(); ++s) {
      const RelationUnionFind::Expr e = u.ex(s);
      if (const Index v = u.var[e.root]; v != kNone) x[v] = e.sign * (value[s] - e.offset);
    }
    untangle_map(p, x, options, &stats);
    return values(u, fixed, x, true);
  }

 private:
  const TetMesh& mesh_;
  const std::vector<Frame>& axes_;
  double h_;
  std::vector<std::array<Vec3, 4>> grads_;
  std::vector<double> vols_;
  std::vector<char> good_;
  mutable std::size_t iterations_ = 0, unconverged_ = 0;
};

struct InteriorFace {
  Index t, n;
  int f;  // t's local face
  int g;  // n's local face
  bool matched, identity;
  std::array<int, 3> perm, sign;  // sign[k] * axes[n][perm[k]] ~ axes[t][k]
  bool tree = false;              // a face of the matching walk's tree
  bool period = false;            // an identity face on the reduced cut: glued by a translation, as a seam
};

// The integer shift of a seam face from the aligned fit.
struct SeamShift {
  const InteriorFace* face;
  std::array<double, 3> shift;
  double residual;
};

// The map's construction, step by step: the relations between corner
// scalars (union-find with sign and offset), the fixed values of the
// boundary patches, the faces glued so far.
class IntegerGridMap {
 public:
  IntegerGridMap(const TetMesh& mesh, const FrameField& field, double hex_edge, FrameAlignedStats& st)
      : mesh_(mesh),
        nt_(mesh.tets.size()),
        nb_(tet_face_neighbors(mesh)),
        axes_(matched_axes(mesh, field, nb_, st.matching_failures, parent_)),
        fit_(mesh, axes_, hex_edge),
        uf_(12 * nt_),
        glued_(nt_, {1, 1, 1, 1}),  // boundary faces stay valid
        fixed_(12 * nt_, std::nan("")),
        st_(st) {}

  const GradientFit& fit() const { return fit_; }
  const std::vector<std::array<unsigned char, 4>>& glued() const { return glued_; }

  // Interior faces and the matching of their two sides.
  void find_interior_faces() {
    for (Index t = 0; t < static_cast<Index>(nt_); ++t)
      for (int f = 0; f < 4; ++f) {
        const Index n = nb_[t][f];
        if (n == kNone) continue;
        glued_[t][f] = 0;
        if (n < t) continue;
        InteriorFace F{t, n, f, 0, false, false, {}, {}};
        for (; F.g < 4; ++F.g)
          if (local_index(mesh_, t, mesh_.tets[n][F.g]) == 4) break;
        if (F.g == 4) continue;
        F.matched = match_frames(axes_[t], axes_[n], F.perm, F.sign);
        F.identity = F.matched && F.perm == std::array<int, 3>{0, 1, 2} && F.sign == std::array<int, 3>{1, 1, 1};
        F.tree = parent_[n] == t || parent_[t] == n;
        faces_.push_back(F);
      }
  }

  // The cut reduced to what the grid needs (CubeCover's cut graph): every
  // face off the walk's tree, then, while an interior edge that is not
  // singular lies on one face of the cut only, that face glued. What stays
  // are the sheets from the singular edges to the boundary and the sheets
  // that cut the handles; across the identity faces among them the grid
  // may shift by an integer (a period: around the bore of a rocker arm, the
  // axis along the wall turns with it and comes back shifted by the bore's
  // circumference in cells). Those faces become `period` faces, glued as
  // seams with a translation; the others keep a zero shift. Returns their
  // number.
  std::size_t find_periods(const std::vector<std::array<Index, 2>>& singular_edges) {
    using Edge = std::pair<Index, Index>;
    // The cut faces' edges, sorted: edge e is edges[e], its faces
    // on[start[e] .. start[e + 1]); each cut face's three edge ids.
    std::vector<std::pair<Edge, std::size_t>> uses;
    std::vector<char> cut(faces_.size(), 0);
    for (std::size_t i = 0; i < faces_.size(); ++i) {
      if (faces_[i].tree) continue;
      cut[i] = 1;
      for (const Edge& e : face_edges(faces_[i])) uses.push_back({e, i});
    }
    std::sort(uses.begin(), uses.end());
    std::vector<Edge> edges;
    std::vector<std::size_t> start, on(uses.size());
    std::vector<std::array<std::size_t, 3>> edge_of(faces_.size());
    std::vector<int> slot(faces_.size(), 0);
    for (std::size_t j = 0; j < uses.size(); ++j) {
      if (edges.empty() || edges.back() != uses[j].first) {
        edges.push_back(uses[j].first);
        start.push_back(j);
      }
      on[j] = uses[j].second;
      edge_of[uses[j].second][slot[uses[j].second]++] = edges.size() - 1;
    }
    start.push_back(uses.size());
    // Cut faces on each edge still cut; -1 for an edge on the boundary or
    // singular, where the cut stays.
    std::vector<int> count(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) count[e] = static_cast<int>(start[e + 1] - start[e]);
    auto keep = [&](Index a, Index b) {
      const Edge key{std::min(a, b), std::max(a, b)};
      const auto it = std::lower_bound(edges.begin(), edges.end(), key);
      if (it != edges.end() && *it == key) count[it - edges.begin()] = -1;
    };
    const auto& topo = topology(CellType::Tet);
    for (Index t = 0; t < static_cast<Index>(nt_); ++t)
      for (int f = 0; f < 4; ++f) {
        if (nb_[t][f] != kNone) continue;
        const auto& fv = topo.faces[f].v;
        for (int i = 0; i < 3; ++i) keep(mesh_.tets[t][fv[i]], mesh_.tets[t][fv[(i + 1) % 3]]);
      }
    for (const auto& e : singular_edges) keep(e[0], e[1]);
    std::vector<std::size_t> queue;
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (count[e] == 1) queue.push_back(e);
    while (!queue.empty()) {
      const std::size_t e = queue.back();
      queue.pop_back();
      if (count[e] != 1) continue;
      for (std::size_t j = start[e]; j < start[e + 1]; ++j) {
        const std::size_t i = on[j];
        if (!cut[i]) continue;
        cut[i] = 0;
        for (std::size_t d : edge_of[i])
          if (count[d] > 0 && --count[d] == 1) queue.push_back(d);
      }
    }
    std::size_t periods = 0;
    for (std::size_t i = 0; i < faces_.size(); ++i)
      if (cut[i] && faces_[i].identity) {
        faces_[i].period = true;
        ++periods;
      }
    return periods;
  }

  // Periods whose shift rounds to zero in a fit with every period and seam
  // cut are glued as identity faces, before any patch is fixed.
  void glue_zero_periods() {
    const std::vector<double> cut = fit_.solve(uf_, {}, nullptr, false);
    for (InteriorFace& F : faces_) {
      if (!F.period) continue;
      bool zero = true;
      for (int k = 0; k < 3; ++k) zero = zero && std::fabs(mean_shift(F, cut, k)) < 0.5;
      if (!zero) continue;
      F.period = false;
      if (relate_as_identity(F))
        mark_glued(F);
      else
        ++st_.relations_refused;
    }
  }

  // Faces whose axes agree and that are no period: one value per
  // coordinate on both sides (these relations alone never contradict each
  // other).
  void glue_identity_faces() {
    for (const InteriorFace& F : faces_) {
      if (!F.identity || F.period) continue;
      relate_as_identity(F);
      mark_glued(F);
    }
  }

  // Boundary patches: a boundary triangle whose normal is within
  // options.patch_angle_degrees of matched axis k keeps one value of
  // coordinate k.
  void relate_boundary_patches(const FrameAlignedOptions& options) {
    const auto& topo = topology(CellType::Tet);
    const double cos_patch = std::cos(options.patch_angle_degrees * M_PI / 180);
    for (Index t = 0; t < static_cast<Index>(nt_); ++t)
      for (int f = 0; f < 4; ++f) {
        if (nb_[t][f] != kNone) continue;
        const auto& fv = topo.faces[f].v;
        const Vec3 p0 = mesh_.points[mesh_.tets[t][fv[0]]];
        const Vec3 nrm = cross(mesh_.points[mesh_.tets[t][fv[1]]] - p0, mesh_.points[mesh_.tets[t][fv[2]]] - p0);
        const double len = norm(nrm);
        for (int k = 0; k < 3 && len > 0; ++k) {
          if (!(std::fabs(dot(axes_[t][k], nrm)) >= cos_patch * len)) continue;
          // An inset patch lies `patch_inset` cells beyond an integer on the
          // outward side (+k when the outward normal follows +k), so the last
          // whole cell below it stays inside, that far from the boundary.
          const double offset = (dot(axes_[t][k], nrm) > 0 ? 1.0 : -1.0) * options.patch_inset;
          for (int i = 0; i < 3; ++i) {
            patch_scalars_.push_back(scalar_id(t, fv[i], k));
            patch_offset_.push_back(offset);
          }
          if (!uf_.relate(scalar_id(t, fv[0], k), scalar_id(t, fv[1], k), 1, 0)) ++st_.relations_refused;
          if (!uf_.relate(scalar_id(t, fv[1], k), scalar_id(t, fv[2], k), 1, 0)) ++st_.relations_refused;
          patch_axis_[{t, f}] = k;
        }
      }
  }

  // Patch completion. A unit square that a patch covers only in part is no
  // quad in §3 (measured on the bunny with the frame field: 30% of the
  // boundary's area). A free boundary triangle sharing an edge with a patch
  // joins it when the normal is within options.completion_angle_degrees of
  // the patch's axis, its far corner stays within kCompletionLevelReach
  // (with an inset, kInsetCompletionLevelReach) of the patch's level, and
  // every corner's (u,v) lies within options.completion_margin cells of a
  // square the patch reaches in `aligned`. Joined triangles let their neighbours join in turn (the
  // squares stay those of the patch as fixed). Returns the number of
  // triangles that joined; the caller fits again.
  std::size_t complete_patches(const std::vector<double>& aligned, const FrameAlignedOptions& options) {
    if (options.completion_angle_degrees <= 0) return 0;
    Completion c(*this, aligned, options);
    for (std::size_t q = 0; q < c.queue.size(); ++q) c.grow_from(c.queue[q]);
    return c.joined;
  }

  std::vector<double> refit(const std::vector<double>& warm) { return fit_.solve(uf_, fixed_, &warm, false); }

 private:
  // complete_patches' state: the boundary triangles, by edge; each one's
  // patch (its root before any triangle joined: roots move as sets merge)
  // and axis; the squares each patch reaches.
  struct Completion {
    struct Tri {
      Index t;
      int f;
    };
    IntegerGridMap& map;
    const std::vector<double>& aligned;
    double margin, cos_limit, level_reach;
    std::vector<Tri> tris;
    std::map<std::pair<Index, Index>, std::vector<std::size_t>> by_edge;
    std::vector<int> axis_of;
    std::vector<Index> patch_of;
    std::set<std::tuple<Index, long, long>> reached;
    std::vector<std::size_t> queue;
    std::size_t joined = 0;

    Completion(IntegerGridMap& m, const std::vector<double>& values, const FrameAlignedOptions& options)
        : map(m),
          aligned(values),
          margin(options.completion_margin),
          cos_limit(std::cos(options.completion_angle_degrees * M_PI / 180)),
          level_reach(options.patch_inset > 0 ? kInsetCompletionLevelReach : kCompletionLevelReach) {
      for (Index t = 0; t < static_cast<Index>(map.nt_); ++t)
        for (int f = 0; f < 4; ++f) {
          if (map.nb_[t][f] != kNone) continue;
          const Tri x{t, f};
          for (int i = 0; i < 3; ++i) by_edge[edge_key(x, i)].push_back(tris.size());
          tris.push_back(x);
        }
      axis_of.assign(tris.size(), -1);
      patch_of.assign(tris.size(), kNone);
      for (std::size_t i = 0; i < tris.size(); ++i) {
        auto it = map.patch_axis_.find({tris[i].t, tris[i].f});
        if (it == map.patch_axis_.end()) continue;
        const int k = it->second;
        axis_of[i] = k;
        const Index root = map.uf_.find(scalar_id(tris[i].t, corner(tris[i], 0), k)).root;
        if (std::isnan(map.fixed_[root])) continue;
        std::array<double, 2> centre{0, 0};
        for (int v = 0; v < 3; ++v) {
          const auto uv = uv_of(tris[i], v, k);
          reach(root, uv);
          centre[0] += uv[0] / 3;
          centre[1] += uv[1] / 3;
        }
        reach(root, centre);
        patch_of[i] = root;
        queue.push_back(i);
      }
    }

    static int corner(const Tri& x, int i) { return topology(CellType::Tet).faces[x.f].v[i]; }
    Index vertex(const Tri& x, int i) const { return map.mesh_.tets[x.t][corner(x, i)]; }
    std::pair<Index, Index> edge_key(const Tri& x, int i) const {
      const Index a = vertex(x, i), b = vertex(x, (i + 1) % 3);
      return {std::min(a, b), std::max(a, b)};
    }
    std::array<double, 2> uv_of(const Tri& x, int i, int k) const {
      std::array<double, 2> uv{};
      for (int a = 0, m = 0; a < 3; ++a)
        if (a != k) uv[m++] = aligned[scalar_id(x.t, corner(x, i), a)];
      return uv;
    }
    void reach(Index patch, const std::array<double, 2>& uv) {
      reached.insert({patch, std::lround(std::floor(uv[0])), std::lround(std::floor(uv[1]))});
    }
    bool near_reached(Index patch, const std::array<double, 2>& uv) const {
      for (double du : {-margin, 0.0, margin})
        for (double dv : {-margin, 0.0, margin})
          if (reached.count({patch, std::lround(std::floor(uv[0] + du)), std::lround(std::floor(uv[1] + dv))}))
            return true;
      return false;
    }

    // Free triangles across the edges of patch triangle p, joined where they fit.
    void grow_from(std::size_t p) {
      const Tri& P = tris[p];
      const int k = axis_of[p];
      const Index root = map.uf_.find(scalar_id(P.t, corner(P, 0), k)).root;
      const double level = aligned[scalar_id(P.t, corner(P, 0), k)];
      for (int e = 0; e < 3; ++e)
        for (std::size_t j : by_edge[edge_key(P, e)]) {
          if (axis_of[j] >= 0 || !fits(tris[j], k, root, level, patch_of[p], edge_key(P, e))) continue;
          const Tri& T = tris[j];
          const Index s0 = scalar_id(T.t, corner(T, 0), k), s1 = scalar_id(T.t, corner(T, 1), k),
                      s2 = scalar_id(T.t, corner(T, 2), k);
          if (!map.relate_keeping_fixed(s0, s1, 1, 0) || !map.relate_keeping_fixed(s1, s2, 1, 0)) continue;
          axis_of[j] = k;
          patch_of[j] = patch_of[p];
          map.patch_axis_[{T.t, T.f}] = k;
          queue.push_back(j);
          ++joined;
        }
    }

    // T may join the patch (root, level) of axis k across the shared edge.
    bool fits(const Tri& T, int k, Index root, double level, Index patch, std::pair<Index, Index> edge) const {
      const Vec3 p0 = map.mesh_.points[vertex(T, 0)];
      const Vec3 nrm = cross(map.mesh_.points[vertex(T, 1)] - p0, map.mesh_.points[vertex(T, 2)] - p0);
      const double len = norm(nrm);
      if (!(len > 0) || !(std::fabs(dot(map.axes_[T.t][k], nrm)) >= cos_limit * len)) return false;
      int shared = 0;
      for (int v = 0; v < 3; ++v) {
        const Index s = scalar_id(T.t, corner(T, v), k);
        if (vertex(T, v) == edge.first || vertex(T, v) == edge.second) {
          if (map.uf_.find(s).root != root) return false;  // not related through glued faces: another frame
          ++shared;
        } else if (!(std::fabs(aligned[s] - level) <= level_reach)) {
          return false;
        }
        if (!near_reached(patch, uv_of(T, v, k))) return false;
      }
      return shared == 2;
    }
  };

 public:
  // First fit with the seams cut: the coordinates are independent here, so
  // each may be shifted by a constant; the shift that puts the patch values
  // nearest to their targets (integers, or integers plus their offsets) is
  // applied.
  std::vector<double> shifted_cut_fit() {
    std::vector<double> cut = fit_.solve(uf_, {}, nullptr, false);
    for (int k = 0; k < 3; ++k) {
      double best_c = 0, best_err = HUGE_VAL;
      for (int step = 0; step < 100; ++step) {
        const double c = step / 100.0;
        double err = 0;
        for (std::size_t i = 0; i < patch_scalars_.size(); ++i)
          if (const Index s = patch_scalars_[i]; s % 3 == k) {
            const double y = cut[s] + c - patch_offset_[i];
            err += (y - std::round(y)) * (y - std::round(y));
          }
        if (err < best_err) {
          best_err = err;
          best_c = c;
        }
      }
      for (std::size_t s = k; s < cut.size(); s += 3) cut[s] += best_c;
    }
    return cut;
  }

  // Every patch at the target nearest its value in the shifted first fit
  // (the first scalar of a set decides its offset), then the fit again with
  // the seams still cut: the boundary lies on its isovalues before any seam
  // is glued. With a dyadic inset (0.25) every fixed value is exact.
  std::vector<double> aligned_fit(const std::vector<double>& cut) {
    for (std::size_t i = 0; i < patch_scalars_.size(); ++i) {
      const Index s = patch_scalars_[i];
      const auto e = uf_.find(s);
      if (!std::isnan(fixed_[e.root])) continue;
      const double root_value = e.sign * (cut[s] - e.offset);
      fixed_[e.root] = e.sign * (std::round(cut[s] - patch_offset_[i]) + patch_offset_[i] - e.offset);
      st_.max_rounding = std::max(st_.max_rounding, std::fabs(fixed_[e.root] - root_value));
      ++st_.patches;
    }
    return fit_.solve(uf_, fixed_, &cut, false);
  }

  // The integer shift of each matched seam face in the aligned fit.
  std::vector<SeamShift> seam_shifts(const std::vector<double>& aligned) {
    std::vector<SeamShift> seams;
    for (const InteriorFace& F : faces_) {
      if (!F.matched || (F.identity && !F.period)) continue;
      ++(F.period ? st_.period_faces : st_.seam_faces);
      SeamShift s{&F, {0, 0, 0}, 0};
      bool finite = true;
      for (int k = 0; k < 3; ++k) {
        const double mean = mean_shift(F, aligned, k);
        finite = finite && std::fabs(mean) < kMaxShift;
        s.shift[k] = std::round(mean);
        s.residual = std::max(s.residual, std::fabs(mean - s.shift[k]));
      }
      if (finite) seams.push_back(s);
    }
    return seams;
  }

  // The shift of coordinate k across F that the relations already imply
  // (through the faces glued so far), if any.
  bool implied_shift(const InteriorFace& F, int k, double& o) {
    for (int m = 0; m < 3; ++m) {
      int a, b;
      shared_corners(F, m, a, b);
      const auto ea = uf_.find(scalar_id(F.t, a, k)), eb = uf_.find(scalar_id(F.n, b, F.perm[k]));
      if (ea.root != eb.root || ea.sign != F.sign[k] * eb.sign) continue;
      o = ea.offset - F.sign[k] * eb.offset;
      return true;
    }
    return false;
  }

  bool glue_face(const InteriorFace& F, const std::array<double, 3>& shift) {
    bool all = true;
    for (int m = 0; m < 3; ++m) {
      int a, b;
      shared_corners(F, m, a, b);
      for (int k = 0; k < 3; ++k)
        if (!relate_keeping_fixed(scalar_id(F.t, a, k), scalar_id(F.n, b, F.perm[k]), F.sign[k], shift[k])) {
          all = false;
          ++st_.relations_refused;
        }
    }
    if (all) {
      mark_glued(F);
      ++(F.period ? st_.periods_glued : st_.seams_glued);
    }
    return all;
  }

  // Seam sheets glued outward from their clearest face (least residual
  // first): a face next to a glued one takes the shift the relations imply,
  // not its own rounding, so one sheet asks one integer translation of
  // itself (measured on the bunny's frame-field map: 100 -> 136 of 207 seam
  // faces glued, fertility 488 -> 691 of 1,210; decision 007). A face
  // contradicting the relations made so far stays cut, and the walk does not
  // cross it.
  void glue_seams(std::vector<SeamShift> seams) {
    std::sort(seams.begin(), seams.end(),
              [](const SeamShift& a, const SeamShift& b) { return a.residual < b.residual; });
    std::map<std::pair<Index, Index>, std::vector<std::size_t>> by_edge;
    for (std::size_t i = 0; i < seams.size(); ++i)
      for (const auto& e : face_edges(*seams[i].face)) by_edge[e].push_back(i);
    std::vector<char> done(seams.size(), 0);
    for (std::size_t seed = 0; seed < seams.size(); ++seed) {
      if (done[seed]) continue;
      std::vector<std::size_t> queue{seed};
      done[seed] = 1;
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const SeamShift& s = seams[queue[q]];
        std::array<double, 3> shift = s.shift;
        for (int k = 0; k < 3; ++k) implied_shift(*s.face, k, shift[k]);
        if (!glue_face(*s.face, shift)) continue;
        for (const auto& e : face_edges(*s.face))
          for (std::size_t j : by_edge[e])
            if (!done[j]) {
              done[j] = 1;
              queue.push_back(j);
            }
      }
    }
  }

  std::vector<double> final_fit(const std::vector<double>& aligned) { return fit_.solve(uf_, fixed_, &aligned, true); }
  std::vector<double> untangled(const std::vector<double>& value, const MapUntangleOptions& options,
                                MapUntangleStats& stats) {
    return fit_.untangle(uf_, fixed_, value, options, stats);
  }

 private:
  // The shift of coordinate k across F in `values`: the mean over F's three
  // shared corners of t's value minus n's, mapped by F's matching.
  double mean_shift(const InteriorFace& F, const std::vector<double>& values, int k) const {
    double sum = 0;
    for (int m = 0; m < 3; ++m) {
      int a, b;
      shared_corners(F, m, a, b);
      sum += values[scalar_id(F.t, a, k)] - F.sign[k] * values[scalar_id(F.n, b, F.perm[k])];
    }
    return sum / 3;
  }
  // Every coordinate equal on both sides at F's three shared corners (F's
  // axes agree); false when the relations refused one.
  bool relate_as_identity(const InteriorFace& F) {
    bool all = true;
    for (int m = 0; m < 3; ++m) {
      int a, b;
      shared_corners(F, m, a, b);
      for (int k = 0; k < 3; ++k) all = uf_.relate(scalar_id(F.t, a, k), scalar_id(F.n, b, k), 1, 0) && all;
    }
    return all;
  }
  // The three edges of F's triangle, each as (smaller vertex, larger).
  std::array<std::pair<Index, Index>, 3> face_edges(const InteriorFace& F) const {
    std::array<Index, 3> v{};
    for (int m = 0; m < 3; ++m) {
      int a, b;
      shared_corners(F, m, a, b);
      v[m] = mesh_.tets[F.t][a];
    }
    return {std::minmax(v[0], v[1]), std::minmax(v[1], v[2]), std::minmax(v[0], v[2])};
  }
  // Corner m (0..2) of the face shared by F's two tets: local index a in t, b in n.
  void shared_corners(const InteriorFace& F, int m, int& a, int& b) const {
    int seen = 0;
    for (a = 0; a < 4; ++a) {
      if (a == F.f) continue;
      if (seen++ == m) break;
    }
    b = local_index(mesh_, F.n, mesh_.tets[F.t][a]);
  }
  void mark_glued(const InteriorFace& F) {
    glued_[F.t][F.f] = 1;
    glued_[F.n][F.g] = 1;
  }
  // x_a = s * x_b + o, refused when it contradicts the relations made so far
  // or the integers the patches were fixed at (a glued seam never moves the
  // boundary off its isovalues). The merged set keeps its fixed value.
  bool relate_keeping_fixed(Index a, Index b, int s, double o) {
    const auto ea = uf_.find(a), eb = uf_.find(b);
    if (ea.root != eb.root && !std::isnan(fixed_[ea.root]) && !std::isnan(fixed_[eb.root]) &&
        ea.sign * fixed_[ea.root] + ea.offset != s * (eb.sign * fixed_[eb.root] + eb.offset) + o)
      return false;
    const double fa = fixed_[ea.root], fb = fixed_[eb.root];
    if (!uf_.relate(a, b, s, o)) return false;
    if (ea.root != eb.root && std::isnan(fb) && !std::isnan(fa)) {
      // The old root is now ra = k * rb + c, so rb = k * (ra - c).
      const auto r = uf_.find(ea.root);
      fixed_[r.root] = r.sign * (fa - r.offset);
    }
    return true;
  }

  const TetMesh& mesh_;
  std::size_t nt_;
  std::vector<std::array<Index, 4>> nb_;
  std::vector<Index> parent_;  // the matching walk's tree (matched_axes)
  std::vector<Frame> axes_;
  GradientFit fit_;
  RelationUnionFind uf_;
  std::vector<std::array<unsigned char, 4>> glued_;
  std::vector<InteriorFace> faces_;
  std::vector<Index> patch_scalars_;
  std::map<std::pair<Index, int>, int> patch_axis_;  // (tet, face) of a boundary patch triangle -> its axis
  std::vector<double> patch_offset_;  // per patch scalar: its target's offset from the integers (options.patch_inset)
  std::vector<double> fixed_;         // per root: its fixed value, NaN when free
  FrameAlignedStats& st_;
};

// Per tet corner values; invalid: a tet inverted or flat in (u,v,w), a
// facet left cut, or a facet on a singular edge (the tet's other facets
// stay valid: measured better than flagging every tet with two singular
// corners, docs/decisions/007-integer-grid-map.md).
Parameterization corner_values(const TetMesh& mesh, const FrameField& field, const IntegerGridMap& map,
                               const std::vector<double>& value, FrameAlignedStats& st) {
  const std::size_t nt = mesh.tets.size();
  Parameterization out;
  out.corners.assign(nt, {});
  out.facet_valid.assign(nt, {1, 1, 1, 1});
  std::set<std::array<Index, 2>> singular_edge_set;
  for (const auto& e : field.singular_edges) singular_edge_set.insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
  std::vector<double> distortion;
  for (Index t = 0; t < static_cast<Index>(nt); ++t) {
    for (int c = 0; c < 4; ++c)
      out.corners[t][c] = {value[scalar_id(t, c, 0)], value[scalar_id(t, c, 1)], value[scalar_id(t, c, 2)]};
    auto as_vec = [&](int c) { return Vec3{out.corners[t][c][0], out.corners[t][c][1], out.corners[t][c][2]}; };
    const bool bad = orient3d(as_vec(0), as_vec(1), as_vec(2), as_vec(3)) != Sign::Positive;
    if (map.fit().good(t)) distortion.push_back(map_condition_number(map.fit().gradients(t), out.corners[t]));
    if (bad) {
      out.facet_valid[t] = {0, 0, 0, 0};
      ++st.invalid_tets;
    }
    for (int f = 0; f < 4; ++f)
      if (!map.glued()[t][f]) out.facet_valid[t][f] = 0;
    for (int f = 0; f < 4; ++f)
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) {
          if (a == f || b == f) continue;
          const Index p = mesh.tets[t][a], q = mesh.tets[t][b];
          if (singular_edge_set.count({std::min(p, q), std::max(p, q)})) out.facet_valid[t][f] = 0;
        }
  }
  if (!distortion.empty()) {
    std::sort(distortion.begin(), distortion.end());
    st.distortion_median = distortion[distortion.size() / 2];
    st.distortion_max = distortion.back();
  }
  return out;
}

}  // namespace

Parameterization frame_aligned_parameterization(const TetMesh& mesh, const FrameField& field, double hex_edge,
                                                const FrameAlignedOptions& options, FrameAlignedStats* stats) {
  FrameAlignedStats st;
  IntegerGridMap map(mesh, field, hex_edge, st);
  map.find_interior_faces();
  if (options.cut_periods) map.find_periods(field.singular_edges);
  map.glue_identity_faces();
  map.relate_boundary_patches(options);
  if (options.cut_periods) map.glue_zero_periods();
  std::vector<double> value;
  {  // the aligned fit is released before the untangling, the map's peak
    std::vector<double> aligned = map.aligned_fit(map.shifted_cut_fit());
    st.completed_triangles = map.complete_patches(aligned, options);
    if (st.completed_triangles > 0) aligned = map.refit(aligned);
    std::vector<SeamShift> seams = map.seam_shifts(aligned);
    if (options.glue_seams) map.glue_seams(std::move(seams));
    value = map.final_fit(aligned);
  }
  if (options.untangle) {
    MapUntangleStats us;
    value = map.untangled(value, MapUntangleOptions{}, us);
    st.untangle_inverted_before = us.inverted_before;
    st.untangle_inverted_after = us.inverted_after;
    st.untangle_region_tets = us.region_tets;
    st.untangle_rounds = us.rounds;
    st.untangle_iterations = us.iterations;
  }
  Parameterization out = corner_values(mesh, field, map, value, st);
  st.solver_iterations = map.fit().iterations();
  st.unconverged_fits = map.fit().unconverged();
  if (stats) *stats = st;
  return out;
}

Parameterization global_frame_parameterization(const TetMesh& mesh, const Frame& frame, double hex_edge,
                                               const FrameAlignedOptions& options, FrameAlignedStats* stats) {
  FrameField field;
  field.tet_frames.assign(mesh.tets.size(), frame);
  // One frame never turns around a loop, so the grid has no period to
  // take: a shift measured across a handle's sheet is the fit's noise
  // (measured: HexMe i14c at 35 degrees, inset 0.25, recombined, fell
  // from at least 88% to 85.9% of the volume in hexes with periods cut).
  FrameAlignedOptions one_frame = options;
  one_frame.cut_periods = false;
  return frame_aligned_parameterization(mesh, field, hex_edge, one_frame, stats);
}

}  // namespace hexgap
