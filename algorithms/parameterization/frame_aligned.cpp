#include "algorithms/parameterization/frame_aligned.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "kernel/cells.h"
#include "kernel/predicates.h"
#include "kernel/union_find.h"

namespace hexgap {
namespace {

constexpr double kSnap = 1e-6;  // in cells

// Gradients of the four barycentric functions of a tet, and its volume.
bool tet_gradients(const TetMesh& m, Index t, std::array<Vec3, 4>& g, double& vol) {
  const auto& T = m.tets[t];
  const Vec3 p0 = m.points[T[0]], e1 = m.points[T[1]] - p0, e2 = m.points[T[2]] - p0, e3 = m.points[T[3]] - p0;
  const double det = dot(e1, cross(e2, e3));
  if (!(std::fabs(det) > 0)) return false;
  vol = std::fabs(det) / 6;
  g[1] = (1 / det) * cross(e2, e3);
  g[2] = (1 / det) * cross(e3, e1);
  g[3] = (1 / det) * cross(e1, e2);
  g[0] = -1.0 * (g[1] + g[2] + g[3]);
  return true;
}

}  // namespace

Parameterization frame_aligned_parameterization(const TetMesh& mesh, const FrameField& field, double hex_edge,
                                                FrameAlignedStats* stats) {
  FrameAlignedStats st;
  const std::size_t nt = mesh.tets.size();
  // Matched axes per tet by a breadth-first walk over face neighbours.
  const auto nb = tet_face_neighbors(mesh);
  std::vector<Frame> axes(nt);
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
        std::array<int, 3> perm{}, sign{};
        if (match_frames(axes[t], field.tet_frames[n], perm, sign)) {
          for (int k = 0; k < 3; ++k) axes[n][k] = static_cast<double>(sign[k]) * field.tet_frames[n][perm[k]];
        } else {
          axes[n] = axes[t];
          ++st.matching_failures;
        }
        queue.push_back(n);
      }
    }
  }
  // Corner classes: the corners of two face neighbours at their shared
  // vertices are one unknown when their matched axes agree (identity
  // matching); elsewhere the face is a seam: no relation, and no hex across.
  auto corner = [](Index t, int c) { return static_cast<Index>(4 * t + c); };
  UnionFind classes(4 * nt);
  std::vector<std::array<unsigned char, 4>> seam(nt, {0, 0, 0, 0});
  for (Index t = 0; t < static_cast<Index>(nt); ++t)
    for (int f = 0; f < 4; ++f) {
      const Index n = nb[t][f];
      if (n == kNone || n < t) continue;
      std::array<int, 3> perm{}, sign{};
      const bool same = match_frames(axes[t], axes[n], perm, sign) && perm == std::array<int, 3>{0, 1, 2} &&
                        sign == std::array<int, 3>{1, 1, 1};
      int g = 0;  // n's face towards t
      for (; g < 4; ++g)
        if (std::find(mesh.tets[t].begin(), mesh.tets[t].end(), mesh.tets[n][g]) == mesh.tets[t].end()) break;
      if (!same) {
        seam[t][f] = 1;
        if (g < 4) seam[n][g] = 1;
        ++st.seam_faces;
        continue;
      }
      for (int a = 0; a < 4; ++a) {
        if (a == f) continue;
        const Index v = mesh.tets[t][a];
        const int b = static_cast<int>(std::find(mesh.tets[n].begin(), mesh.tets[n].end(), v) - mesh.tets[n].begin());
        classes.unite(corner(t, a), corner(n, b));
      }
    }
  std::vector<Index> class_of(4 * nt);
  Index nclasses = 0;
  {
    std::map<Index, Index> id;
    for (Index c = 0; c < static_cast<Index>(4 * nt); ++c) {
      auto it = id.emplace(classes.find(c), nclasses);
      if (it.second) ++nclasses;
      class_of[c] = it.first->second;
    }
  }

  // Boundary patches per coordinate: triangles whose normal is within 30
  // degrees of matched axis k, glued across edges.
  const auto& topo = topology(CellType::Tet);
  struct BTri {
    std::array<Index, 3> v;  // corner classes
    int axis;
  };
  std::vector<BTri> btris;
  for (Index t = 0; t < static_cast<Index>(nt); ++t)
    for (int f = 0; f < 4; ++f) {
      if (nb[t][f] != kNone) continue;
      std::array<Index, 3> v{}, p{};
      for (int i = 0; i < 3; ++i) {
        p[i] = mesh.tets[t][topo.faces[f].v[i]];
        v[i] = class_of[corner(t, topo.faces[f].v[i])];
      }
      Vec3 n = cross(mesh.points[p[1]] - mesh.points[p[0]], mesh.points[p[2]] - mesh.points[p[0]]);
      const double len = norm(n);
      int axis = -1;
      for (int k = 0; k < 3 && len > 0; ++k)
        if (std::fabs(dot(axes[t][k], n)) >= std::cos(M_PI / 6) * len) axis = k;
      btris.push_back({v, axis});
    }
  const std::size_t nc = static_cast<std::size_t>(nclasses);
  std::array<std::vector<Index>, 3> patch_of;  // per axis, per corner class: patch id (after union), or -1
  std::array<Index, 3> patch_count{0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    // Union over vertices: the vertices of one patch share one value of coordinate k.
    UnionFind uf(nc);
    std::vector<char> in(nc, 0);
    for (const BTri& b : btris)
      if (b.axis == k) {
        for (Index v : b.v) in[v] = 1;
        uf.unite(b.v[0], b.v[1]);
        uf.unite(b.v[1], b.v[2]);
      }
    patch_of[k].assign(nc, -1);
    std::map<Index, Index> id;
    for (std::size_t v = 0; v < nc; ++v)
      if (in[v]) {
        auto it = id.emplace(uf.find(static_cast<Index>(v)), static_cast<Index>(id.size())).first;
        patch_of[k][v] = it->second;
      }
    patch_count[k] = static_cast<Index>(id.size());
    st.patches += id.size();
  }
  // Stiffness matrix (shared) and right-hand sides.
  std::vector<std::array<Vec3, 4>> grads(nt);
  std::vector<double> vols(nt, 0);
  std::vector<char> good(nt, 0);
  for (Index t = 0; t < static_cast<Index>(nt); ++t) good[t] = tet_gradients(mesh, t, grads[t], vols[t]);
  Parameterization out;
  out.corners.assign(nt, {});
  out.facet_valid.assign(nt, {1, 1, 1, 1});
  std::vector<std::array<double, 3>> value(nc, {0, 0, 0});
  for (int k = 0; k < 3; ++k) {
    // Unknowns: free vertices, then one per patch.
    std::vector<Index> var(nc);
    Index nfree = 0;
    for (std::size_t v = 0; v < nc; ++v) var[v] = patch_of[k][v] >= 0 ? -1 : nfree++;
    for (std::size_t v = 0; v < nc; ++v)
      if (patch_of[k][v] >= 0) var[v] = nfree + patch_of[k][v];
    const Index n = nfree + patch_count[k];
    auto solve = [&](const std::vector<double>* fixed_patch) {
      std::vector<Eigen::Triplet<double>> trip;
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
      for (Index t = 0; t < static_cast<Index>(nt); ++t) {
        if (!good[t]) continue;
        const Vec3 g = (1 / hex_edge) * axes[t][k];
        for (int i = 0; i < 4; ++i) {
          const Index vi = var[class_of[corner(t, i)]];
          rhs[vi] += vols[t] * dot(grads[t][i], g);
          for (int j = 0; j < 4; ++j)
            trip.emplace_back(vi, var[class_of[corner(t, j)]], vols[t] * dot(grads[t][i], grads[t][j]));
        }
      }
      double scale = 0;
      for (const auto& tr : trip) scale = std::max(scale, std::fabs(tr.value()));
      for (Index r = 0; r < n; ++r) trip.emplace_back(r, r, 1e-10 * std::max(scale, 1e-300));  // fixes the translation
      if (fixed_patch)
        for (Index p = 0; p < patch_count[k]; ++p) trip.emplace_back(nfree + p, nfree + p, 1e8 * std::max(scale, 1e-300));
      Eigen::SparseMatrix<double> K(n, n);
      K.setFromTriplets(trip.begin(), trip.end());
      if (fixed_patch)
        for (Index p = 0; p < patch_count[k]; ++p) rhs[nfree + p] += 1e8 * std::max(scale, 1e-300) * (*fixed_patch)[p];
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
      Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
      if (solver.info() == Eigen::Success) x = solver.solve(rhs);
      if (!x.allFinite()) x.setZero();
      return x;
    };
    Eigen::VectorXd x = solve(nullptr);
    if (patch_count[k] > 0) {
      // The common shift that rounds the patch values best, then rounding.
      double best_c = 0, best_err = HUGE_VAL;
      for (int s = 0; s < 100; ++s) {
        const double c = s / 100.0;
        double err = 0;
        for (Index p = 0; p < patch_count[k]; ++p) {
          const double y = x[nfree + p] + c;
          err += (y - std::round(y)) * (y - std::round(y));
        }
        if (err < best_err) {
          best_err = err;
          best_c = c;
        }
      }
      std::vector<double> fixed(patch_count[k]);
      for (Index p = 0; p < patch_count[k]; ++p) {
        fixed[p] = std::round(x[nfree + p] + best_c);
        st.max_rounding = std::max(st.max_rounding, std::fabs(fixed[p] - x[nfree + p] - best_c));
      }
      x = solve(&fixed);
      for (Index p = 0; p < patch_count[k]; ++p) x[nfree + p] = fixed[p];  // exactly the integers
    }
    // Values within kSnap of an integer are made that integer: the solver's
    // residual would otherwise put isolines a rounding away from vertices
    // (near-degenerate pieces in §3.2 and isovalue corners missed by §3.3).
    for (std::size_t v = 0; v < nc; ++v) {
      const double y = x[var[v]], r = std::round(y);
      value[v][k] = std::fabs(y - r) <= kSnap ? r : y;
    }
  }
  // Per tet corner values; invalid: inverted or flat in (u,v,w), or around a singular edge.
  std::set<Index> singular_vertices;
  for (const auto& e : field.singular_edges) {
    singular_vertices.insert(e[0]);
    singular_vertices.insert(e[1]);
  }
  std::vector<double> distortion;
  for (Index t = 0; t < static_cast<Index>(nt); ++t) {
    const auto& T = mesh.tets[t];
    for (int c = 0; c < 4; ++c) {
      const auto& x = value[class_of[corner(t, c)]];
      out.corners[t][c] = {x[0], x[1], x[2]};
    }
    auto as_vec = [&](int c) { return Vec3{out.corners[t][c][0], out.corners[t][c][1], out.corners[t][c][2]}; };
    bool bad = orient3d(as_vec(0), as_vec(1), as_vec(2), as_vec(3)) != Sign::Positive;
    int singular_corners = 0;
    for (Index v : T) singular_corners += singular_vertices.count(v) ? 1 : 0;
    bad = bad || singular_corners >= 2;
    if (good[t]) {
      Eigen::Matrix3d J;  // d(uvw)/dx
      for (int k = 0; k < 3; ++k) {
        Vec3 g{0, 0, 0};
        for (int i = 0; i < 4; ++i) g = g + value[class_of[corner(t, i)]][k] * grads[t][i];
        J.row(k) << g.x, g.y, g.z;
      }
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(J);
      const auto s = svd.singularValues();
      distortion.push_back(s[2] > 0 ? s[0] / s[2] : HUGE_VAL);
    }
    if (bad) {
      out.facet_valid[t] = {0, 0, 0, 0};
      ++st.invalid_tets;
    }
    for (int f = 0; f < 4; ++f)
      if (seam[t][f]) out.facet_valid[t][f] = 0;
  }
  if (!distortion.empty()) {
    std::sort(distortion.begin(), distortion.end());
    st.distortion_median = distortion[distortion.size() / 2];
    st.distortion_max = distortion.back();
  }
  if (stats) *stats = st;
  return out;
}

}  // namespace hexgap
