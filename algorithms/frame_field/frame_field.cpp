#include "algorithms/frame_field/frame_field.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <set>

#include "algorithms/solvers/conjugate_gradient.h"

namespace hexgap {
namespace {

Vec3 unit(Vec3 v) {
  const double n = norm(v);
  return n > 0 ? (1 / n) * v : Vec3{0, 0, 0};
}

// Per boundary vertex: the groups of incident boundary normals (area-weighted
// means of normals within the feature angle of each other).
std::vector<std::vector<Vec3>> normal_groups(const TetMesh& m, double cos_feature) {
  std::vector<std::vector<Vec3>> groups(m.points.size());
  std::vector<std::vector<Vec3>> sums(m.points.size());
  for (const auto& t : tet_boundary_triangles(m)) {
    const Vec3 n = cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
    const Vec3 u = unit(n);
    if (norm(u) == 0) continue;
    for (Index v : t) {
      auto& g = sums[v];
      bool placed = false;
      for (Vec3& s : g)
        if (dot(unit(s), u) >= cos_feature) {
          s = s + n;
          placed = true;
          break;
        }
      if (!placed) g.push_back(n);
    }
  }
  for (std::size_t v = 0; v < sums.size(); ++v)
    for (const Vec3& s : sums[v]) groups[v].push_back(unit(s));
  return groups;
}

Frame frame_of_normals(Vec3 n1, Vec3 n2) {
  const Vec3 a1 = unit(n1);
  Vec3 a2 = unit(n2 - dot(n2, a1) * a1);
  if (norm(a2) == 0) {
    const Vec3 h = std::fabs(a1.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    a2 = unit(cross(a1, h));
  }
  return {a1, a2, cross(a1, a2)};
}

double sq_dist(const SH9& a, const SH9& b) {
  double s = 0;
  for (int k = 0; k < 9; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

}  // namespace

double frame_field_energy(const TetMesh& mesh, const std::vector<SH9>& sh) {
  double e = 0;
  for (const auto& ed : tet_mesh_edges(mesh)) e += sq_dist(sh[ed[0]], sh[ed[1]]);
  return e;
}

Frame boundary_aligned_frame(const TetMesh& mesh) {
  // The zonal part s0 of the frames around n is a positive multiple of the
  // band-4 projection of (n . x)^4, so <sh_of_frame(F), sum> is the measure.
  SH9 sum{};
  for (const auto& t : tet_boundary_triangles(mesh)) {
    const Vec3 n = cross(mesh.points[t[1]] - mesh.points[t[0]], mesh.points[t[2]] - mesh.points[t[0]]);
    const double area2 = norm(n);
    if (!(area2 > 0)) continue;
    const SH9 z = frames_around((1 / area2) * n).s0;
    for (int k = 0; k < 9; ++k) sum[k] += area2 * z[k];
  }
  return nearest_frame(sum);
}

bool match_frames(const Frame& a, const Frame& b, std::array<int, 3>& perm, std::array<int, 3>& sign) {
  std::array<bool, 3> used{false, false, false};
  std::array<double, 3> strength{};
  for (int k = 0; k < 3; ++k) {
    int best = 0;
    double bd = -1;
    for (int j = 0; j < 3; ++j) {
      const double d = std::fabs(dot(a[k], b[j]));
      if (d > bd) {
        bd = d;
        best = j;
      }
    }
    if (used[best]) return false;
    used[best] = true;
    perm[k] = best;
    sign[k] = dot(a[k], b[best]) >= 0 ? 1 : -1;
    strength[k] = bd;
  }
  // A rotation only (b is right-handed like a): a reflection flips the
  // weakest axis, whose sign is the least certain.
  const int parity = (perm[0] == 0   ? (perm[1] == 1 ? 1 : -1)
                      : perm[0] == 1 ? (perm[1] == 2 ? 1 : -1)
                                     : (perm[1] == 0 ? 1 : -1));
  const Vec3 a3 = cross(a[0], a[1]), b3 = cross(b[0], b[1]);
  const int handed = dot(a3, a[2]) * dot(b3, b[2]) >= 0 ? 1 : -1;
  if (parity * sign[0] * sign[1] * sign[2] != handed) {
    const int weakest = static_cast<int>(std::min_element(strength.begin(), strength.end()) - strength.begin());
    sign[weakest] = -sign[weakest];
  }
  return true;
}

FrameField compute_frame_field(const TetMesh& mesh, const FrameFieldOptions& options) {
  FrameField out;
  const std::size_t nv = mesh.points.size();
  const double cos_feature = std::cos(options.feature_angle_degrees * M_PI / 180);
  const auto groups = normal_groups(mesh, cos_feature);
  // Tagged feature curves (e.g. the HexMe models' CAD curves): the mean
  // direction of the tagged edges at each vertex (sign-aligned).
  std::vector<Vec3> tangent(nv, Vec3{0, 0, 0});
  for (const auto& e : mesh.tags.edges) {
    if (e[0] < 0 || e[1] < 0 || static_cast<std::size_t>(e[0]) >= nv || static_cast<std::size_t>(e[1]) >= nv) continue;
    const Vec3 d = unit(mesh.points[e[1]] - mesh.points[e[0]]);
    for (Index v : e) tangent[v] = tangent[v] + (dot(tangent[v], d) < 0 ? -1.0 : 1.0) * d;
  }

  // Each vertex's coefficients: f = base + B y, with y its unknowns (9 inside,
  // 2 on a smooth boundary, none on a feature).
  enum Kind { Inside, Smooth, Fixed };
  std::vector<Kind> kind(nv, Inside);
  std::vector<SH9> base(nv, SH9{});
  std::vector<NormalFrameFamily> family(nv);
  std::vector<Index> first(nv, -1);
  Index unknowns = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    const auto& g = groups[v];
    if (g.empty()) {
      kind[v] = Inside;
      first[v] = unknowns;
      unknowns += 9;
      continue;
    }
    ++out.boundary_vertices;
    if (g.size() >= 2) {
      kind[v] = Fixed;
      ++out.feature_vertices;
      base[v] = sh_of_frame(frame_of_normals(g[0], g[1]));
    } else if (norm(unit(tangent[v] - dot(tangent[v], g[0]) * g[0])) > 0) {
      // On a tagged feature curve: one axis along the normal, one along the curve.
      kind[v] = Fixed;
      ++out.feature_vertices;
      ++out.tagged_feature_vertices;
      base[v] = sh_of_frame(frame_of_normals(g[0], tangent[v]));
    } else {
      kind[v] = Smooth;
      family[v] = frames_around(g[0]);
      base[v] = family[v].s0;
      first[v] = unknowns;
      unknowns += 2;
    }
  }
  // Columns of B for vertex v (dense 9 x k).
  auto column = [&](std::size_t v, int c, int k) -> double {
    if (kind[v] == Inside) return c == k ? 1.0 : 0.0;
    return c == 0 ? family[v].s1[k] : family[v].s2[k];
  };
  auto count = [&](std::size_t v) { return kind[v] == Inside ? 9 : (kind[v] == Smooth ? 2 : 0); };

  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns);
  const auto edges = tet_mesh_edges(mesh);
  for (const auto& e : edges) {
    // |base_i + B_i y_i - base_j - B_j y_j|^2
    const std::size_t i = static_cast<std::size_t>(e[0]), j = static_cast<std::size_t>(e[1]);
    SH9 d{};
    for (int k = 0; k < 9; ++k) d[k] = base[i][k] - base[j][k];
    const std::size_t ends[2] = {i, j};
    const double sgn[2] = {1, -1};
    for (int a = 0; a < 2; ++a)
      for (int ca = 0; ca < count(ends[a]); ++ca) {
        const Index ra = first[ends[a]] + ca;
        double r = 0;
        for (int k = 0; k < 9; ++k) r += sgn[a] * column(ends[a], ca, k) * d[k];
        rhs[ra] -= r;
        for (int b = 0; b < 2; ++b)
          for (int cb = 0; cb < count(ends[b]); ++cb) {
            // B_a^T B_b; an inside vertex's columns are unit vectors.
            double v = 0;
            if (kind[ends[a]] == Inside)
              v = column(ends[b], cb, ca);
            else if (kind[ends[b]] == Inside)
              v = column(ends[a], ca, cb);
            else
              for (int k = 0; k < 9; ++k) v += column(ends[a], ca, k) * column(ends[b], cb, k);
            if (v != 0) trip.emplace_back(ra, first[ends[b]] + cb, sgn[a] * sgn[b] * v);  // inside: 9 of 81
          }
      }
  }
  for (Index r = 0; r < unknowns; ++r) trip.emplace_back(r, r, 1e-9);  // a tiny regularisation: SPD always
  Eigen::SparseMatrix<double> K(unknowns, unknowns);
  K.setFromTriplets(trip.begin(), trip.end());
  Eigen::VectorXd y = Eigen::VectorXd::Zero(unknowns);
  if (unknowns > 0) {
    // Conjugate gradients with an incomplete Cholesky preconditioner: the
    // 9-coefficient blocks make a direct factorisation fill in badly (measured
    // on fandisk, 36k tets: SimplicialLDLT 18 s).
    const ConjugateGradientResult cg = solve_conjugate_gradient(K, rhs, y, 1e-10, 2000);
    y = cg.x;
    out.solver_iterations = cg.iterations;
    if (!y.allFinite()) y.setZero();
  }
  std::vector<SH9> relaxed(nv);
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 9; ++k) {
      double s = base[v][k];
      for (int c = 0; c < count(v); ++c) s += column(v, c, k) * y[first[v] + c];
      relaxed[v][k] = s;
    }
  out.relaxed_energy = frame_field_energy(mesh, relaxed);

  // Projection onto frames (smooth boundary vertices: onto their family).
  // An inside vertex's frame is kept beside its coefficients: the sweeps
  // start each search from it (nearest_frame's hint).
  std::vector<Frame> inside_frame(nv);
  auto project = [&](std::size_t v, const SH9& f, Frame* frame = nullptr) -> SH9 {
    if (kind[v] == Fixed) return base[v];
    if (kind[v] == Smooth) {
      double a = 0, b = 0;
      for (int k = 0; k < 9; ++k) {
        a += (f[k] - family[v].s0[k]) * family[v].s1[k];
        b += (f[k] - family[v].s0[k]) * family[v].s2[k];
      }
      const double t = std::atan2(b, a);
      SH9 g;
      for (int k = 0; k < 9; ++k)
        g[k] = family[v].s0[k] + std::cos(t) * family[v].s1[k] + std::sin(t) * family[v].s2[k];
      return g;
    }
    const Frame fr = nearest_frame(f, frame);
    if (frame) *frame = fr;
    return sh_of_frame(fr);
  };
  out.vertex_sh.resize(nv);
  // Independent per vertex (and per tet below): parallel, same result.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      if (kind[v] == Inside) {
        inside_frame[v] = nearest_frame(relaxed[v]);
        out.vertex_sh[v] = sh_of_frame(inside_frame[v]);
      } else {
        out.vertex_sh[v] = project(v, relaxed[v]);
      }
    }
  });

  if (options.nonlinear) {
    std::vector<std::vector<Index>> nbr(nv);
    for (const auto& e : edges) {
      nbr[e[0]].push_back(e[1]);
      nbr[e[1]].push_back(e[0]);
    }
    // Gauss-Seidel by colours: vertices of one colour share no edge, so
    // each colour's steps are independent and run in parallel with the same
    // result on any number of threads (a greedy colouring in vertex order).
    std::vector<int> colour(nv, -1);
    int colours = 0;
    std::vector<char> taken;
    for (std::size_t v = 0; v < nv; ++v) {
      if (kind[v] == Fixed || nbr[v].empty()) continue;
      taken.assign(colours + 1, 0);
      for (Index u : nbr[v])
        if (colour[u] >= 0) taken[colour[u]] = 1;
      int c = 0;
      while (taken[c]) ++c;
      colour[v] = c;
      colours = std::max(colours, c + 1);
    }
    std::vector<std::vector<Index>> by_colour(colours);
    for (std::size_t v = 0; v < nv; ++v)
      if (colour[v] >= 0) by_colour[colour[v]].push_back(static_cast<Index>(v));
    // A vertex is looked at again only when a neighbour changed since its
    // last look (phases count the colour steps; no neighbour changes in the
    // vertex's own phase): otherwise its candidate would be the same and
    // again refused or equal to its frame.
    std::vector<std::size_t> changed_at(nv, 0), looked_at(nv, 0);
    std::size_t phase = 0;
    for (int sweep = 0; sweep < options.nonlinear_sweeps; ++sweep) {
      ++out.nonlinear_sweeps_done;
      for (const std::vector<Index>& group : by_colour) {
        ++phase;
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, group.size(), 64),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                              const Index v = group[i];
                              std::size_t latest = 0;
                              for (Index u : nbr[v]) latest = std::max(latest, changed_at[u]);
                              if (looked_at[v] != 0 && latest <= looked_at[v]) continue;
                              looked_at[v] = phase;
                              SH9 mean{};
                              for (Index u : nbr[v])
                                for (int k = 0; k < 9; ++k)
                                  mean[k] += out.vertex_sh[u][k] / static_cast<double>(nbr[v].size());
                              Frame frame = inside_frame[v];
                              const SH9 candidate = project(v, mean, kind[v] == Inside ? &frame : nullptr);
                              double before = 0, after = 0;
                              for (Index u : nbr[v]) {
                                before += sq_dist(out.vertex_sh[v], out.vertex_sh[u]);
                                after += sq_dist(candidate, out.vertex_sh[u]);
                              }
                              if (after < before) {  // every accepted step lowers the energy
                                out.vertex_sh[v] = candidate;
                                inside_frame[v] = frame;
                                changed_at[v] = phase;
                              }
                            }
                          });
      }
    }
  }
  out.energy = frame_field_energy(mesh, out.vertex_sh);
  out.vertex_frames.resize(nv);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v)
      out.vertex_frames[v] = kind[v] == Inside ? inside_frame[v] : nearest_frame(out.vertex_sh[v]);
  });
  out.tet_frames.resize(mesh.tets.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.tets.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t t = r.begin(); t != r.end(); ++t) {
                        SH9 mean{};
                        for (Index v : mesh.tets[t])
                          for (int k = 0; k < 9; ++k) mean[k] += 0.25 * out.vertex_sh[v][k];
                        out.tet_frames[t] = nearest_frame(mean, &out.vertex_frames[mesh.tets[t][0]]);
                      }
                    });

  // Singular edges: the matchings around an interior edge do not compose to the identity.
  // (edge, tet) pairs sorted by edge: each edge's tets are one run.
  struct EdgeTet {
    std::array<Index, 2> e;
    Index t;
  };
  std::vector<EdgeTet> pairs;
  pairs.reserve(6 * mesh.tets.size());
  for (Index t = 0; t < static_cast<Index>(mesh.tets.size()); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        const Index p = mesh.tets[t][a], q = mesh.tets[t][b];
        pairs.push_back({{std::min(p, q), std::max(p, q)}, t});
      }
  // A total order (no two pairs are equal): the parallel sort gives the one result.
  tbb::parallel_sort(pairs.begin(), pairs.end(),
                     [](const EdgeTet& l, const EdgeTet& r) { return l.e != r.e ? l.e < r.e : l.t < r.t; });
  std::vector<char> on_boundary(nv, 0);
  for (std::size_t v = 0; v < nv; ++v) on_boundary[v] = !groups[v].empty();
  std::vector<Index> tets;
  for (std::size_t begin = 0, end = 0; begin < pairs.size(); begin = end) {
    const std::array<Index, 2> e = pairs[begin].e;
    tets.clear();
    for (end = begin; end < pairs.size() && pairs[end].e == e; ++end) tets.push_back(pairs[end].t);
    if (on_boundary[e[0]] && on_boundary[e[1]]) continue;  // boundary edges (and some interior chords) skipped
    // Order the ring: consecutive tets share a face containing the edge.
    std::vector<Index> ring{tets[0]};
    std::vector<char> used(tets.size(), 0);
    used[0] = 1;
    for (std::size_t step = 1; step < tets.size(); ++step) {
      const auto& cur = mesh.tets[ring.back()];
      bool found = false;
      for (std::size_t k = 0; k < tets.size() && !found; ++k) {
        if (used[k]) continue;
        int shared = 0;
        for (Index v : mesh.tets[tets[k]]) shared += std::count(cur.begin(), cur.end(), v) ? 1 : 0;
        if (shared == 3) {
          ring.push_back(tets[k]);
          used[k] = 1;
          found = true;
        }
      }
      if (!found) break;
    }
    if (ring.size() != tets.size()) continue;
    // Compose: carry axis k of the first frame around the ring.
    std::array<int, 3> axis{0, 1, 2}, sign{1, 1, 1};
    bool ok = true;
    for (std::size_t k = 0; k < ring.size() && ok; ++k) {
      std::array<int, 3> p{}, s{};
      ok = match_frames(out.tet_frames[ring[k]], out.tet_frames[ring[(k + 1) % ring.size()]], p, s);
      for (int c = 0; c < 3 && ok; ++c) {
        sign[c] *= s[axis[c]];
        axis[c] = p[axis[c]];
      }
    }
    if (!ok || axis != std::array<int, 3>{0, 1, 2} || sign != std::array<int, 3>{1, 1, 1}) {
      out.singular_edges.push_back(e);
      out.singular_length += norm(mesh.points[e[1]] - mesh.points[e[0]]);
    }
  }
  return out;
}

}  // namespace hexgap
