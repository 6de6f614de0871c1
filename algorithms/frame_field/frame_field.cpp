#include "algorithms/frame_field/frame_field.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <set>

#include "algorithms/frame_field/frame_optimise.h"
#include "algorithms/solvers/conjugate_gradient.h"
#include "algorithms/solvers/sparse_assembly.h"
#include "kernel/progress.h"

namespace hexgap {
namespace {

// The relaxed field's conjugate gradients stop at this residual, relative
// to the right-hand side's (see relaxed_field).
constexpr double kRelaxedTolerance = 1e-6;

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

// Per boundary vertex with one normal group: the largest angle (degrees)
// between an incident boundary triangle's normal and the group's mean; 0
// elsewhere.
std::vector<double> normal_spread(const TetMesh& m, const std::vector<std::vector<Vec3>>& groups) {
  std::vector<double> cos_min(m.points.size(), 1.0);
  for (const auto& t : tet_boundary_triangles(m)) {
    const Vec3 u = unit(cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]));
    if (norm(u) == 0) continue;
    for (Index v : t)
      if (groups[v].size() == 1) cos_min[v] = std::min(cos_min[v], dot(u, groups[v][0]));
  }
  std::vector<double> spread(m.points.size(), 0);
  for (std::size_t v = 0; v < spread.size(); ++v) spread[v] = std::acos(std::clamp(cos_min[v], -1.0, 1.0)) * 180 / M_PI;
  return spread;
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

namespace {

// Tagged feature curves (e.g. the HexMe models' CAD curves): the mean
// direction of the tagged edges at each vertex (sign-aligned).
std::vector<Vec3> tagged_tangents(const TetMesh& mesh) {
  const std::size_t nv = mesh.points.size();
  std::vector<Vec3> tangent(nv, Vec3{0, 0, 0});
  for (const auto& e : mesh.tags.edges) {
    if (e[0] < 0 || e[1] < 0 || static_cast<std::size_t>(e[0]) >= nv || static_cast<std::size_t>(e[1]) >= nv) continue;
    const Vec3 d = unit(mesh.points[e[1]] - mesh.points[e[0]]);
    for (Index v : e) tangent[v] = tangent[v] + (dot(tangent[v], d) < 0 ? -1.0 : 1.0) * d;
  }
  return tangent;
}

// Each vertex's coefficients: f = base + B y, with y its unknowns (9 inside,
// 2 on a smooth boundary, none on a feature).
struct VertexConstraints {
  enum Kind { Inside, Smooth, Fixed };
  std::vector<Kind> kind;
  std::vector<SH9> base;
  std::vector<NormalFrameFamily> family;
  std::vector<Vec3> kept_axis;  // Smooth vertices: the unit direction one axis keeps (the normal)
  std::vector<Index> first;     // the vertex's first unknown
  Index unknowns = 0;

  // Column c of B for vertex v, entry k (dense 9 x count).
  double column(std::size_t v, int c, int k) const {
    if (kind[v] == Inside) return c == k ? 1.0 : 0.0;
    return c == 0 ? family[v].s1[k] : family[v].s2[k];
  }
  int count(std::size_t v) const { return kind[v] == Inside ? 9 : (kind[v] == Smooth ? 2 : 0); }

  // Projection onto frames (smooth boundary vertices: onto their family).
  // `frame`, for an inside vertex, is the search's hint and receives the frame.
  SH9 project(std::size_t v, const SH9& f, Frame* frame = nullptr) const {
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
  }
};

VertexConstraints vertex_constraints(const TetMesh& mesh, const std::vector<std::vector<Vec3>>& groups,
                                     const FrameFieldOptions& options, FrameField& out) {
  const std::size_t nv = mesh.points.size();
  const std::vector<Vec3> tangent = tagged_tangents(mesh);
  const std::vector<double> spread =
      options.free_spread_degrees > 0 ? normal_spread(mesh, groups) : std::vector<double>(nv, 0);
  VertexConstraints c;
  c.kind.assign(nv, VertexConstraints::Inside);
  c.base.assign(nv, SH9{});
  c.family.resize(nv);
  c.kept_axis.assign(nv, Vec3{0, 0, 0});
  c.first.assign(nv, -1);
  for (std::size_t v = 0; v < nv; ++v) {
    const auto& g = groups[v];
    if (g.empty()) {
      c.first[v] = c.unknowns;
      c.unknowns += 9;
      continue;
    }
    ++out.boundary_vertices;
    if (g.size() == 1) c.kept_axis[v] = g[0];
    if (g.size() >= 2) {
      c.kind[v] = VertexConstraints::Fixed;
      ++out.feature_vertices;
      c.base[v] = sh_of_frame(frame_of_normals(g[0], g[1]));
    } else if (norm(unit(tangent[v] - dot(tangent[v], g[0]) * g[0])) > 0) {
      // On a tagged feature curve: one axis along the normal, one along the curve.
      c.kind[v] = VertexConstraints::Fixed;
      ++out.feature_vertices;
      ++out.tagged_feature_vertices;
      c.base[v] = sh_of_frame(frame_of_normals(g[0], tangent[v]));
    } else if (options.free_spread_degrees > 0 && spread[v] > options.free_spread_degrees) {
      ++out.free_boundary_vertices;  // inside's 9 unknowns: no normal constraint
      c.first[v] = c.unknowns;
      c.unknowns += 9;
    } else {
      c.kind[v] = VertexConstraints::Smooth;
      c.family[v] = frames_around(g[0]);
      c.base[v] = c.family[v].s0;
      c.first[v] = c.unknowns;
      c.unknowns += 2;
    }
  }
  return c;
}

// The normal equations of the sum over edges of |base_i + B_i y_i - base_j - B_j y_j|^2.
void assemble_smoothness(const std::vector<std::array<Index, 2>>& edges, const VertexConstraints& c,
                         SparseAssembly& assembly, Eigen::VectorXd& rhs) {
  for (const auto& e : edges) {
    const std::size_t i = static_cast<std::size_t>(e[0]), j = static_cast<std::size_t>(e[1]);
    SH9 d{};
    for (int k = 0; k < 9; ++k) d[k] = c.base[i][k] - c.base[j][k];
    const std::size_t ends[2] = {i, j};
    const double sgn[2] = {1, -1};
    for (int a = 0; a < 2; ++a)
      for (int ca = 0; ca < c.count(ends[a]); ++ca) {
        const Index ra = c.first[ends[a]] + ca;
        double r = 0;
        for (int k = 0; k < 9; ++k) r += sgn[a] * c.column(ends[a], ca, k) * d[k];
        rhs[ra] -= r;
        for (int b = 0; b < 2; ++b)
          for (int cb = 0; cb < c.count(ends[b]); ++cb) {
            // B_a^T B_b; an inside vertex's columns are unit vectors.
            double v = 0;
            if (c.kind[ends[a]] == VertexConstraints::Inside)
              v = c.column(ends[b], cb, ca);
            else if (c.kind[ends[b]] == VertexConstraints::Inside)
              v = c.column(ends[a], ca, cb);
            else
              for (int k = 0; k < 9; ++k) v += c.column(ends[a], ca, k) * c.column(ends[b], cb, k);
            if (v != 0) assembly.add(ra, c.first[ends[b]] + cb, sgn[a] * sgn[b] * v);  // inside: 9 of 81
          }
      }
  }
}

// The least-squares field under the constraints: every vertex's coefficients.
std::vector<SH9> relaxed_field(const std::vector<std::array<Index, 2>>& edges, const VertexConstraints& c,
                               FrameField& out) {
  SparseAssembly assembly(c.unknowns, c.unknowns);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(c.unknowns);
  assemble_smoothness(edges, c, assembly, rhs);
  for (Index r = 0; r < c.unknowns; ++r) assembly.add(r, r, 1e-9);  // a tiny regularisation: SPD always
  const Eigen::SparseMatrix<double> K = assembly.finish();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(c.unknowns);
  if (c.unknowns > 0) {
    // Conjugate gradients preconditioned by a multigrid V-cycle (a direct
    // factorisation of the 9-coefficient blocks fills in badly: fandisk,
    // 36k tets, SimplicialLDLT 18 s). An incomplete Cholesky factor needed
    // more iterations as the mesh grew (400k tets: 121 against 49) and
    // was still iterating after 13 minutes at 11.6M tets. The residual
    // need only be small beside the projection onto frames that follows:
    // at 1e-6 of |b| the built-in part at 2M tets takes 44 iterations
    // instead of 68 at 1e-10 (30 s against 50), and its field after L-BFGS
    // has the same 226 singular edges and energy (docs/decisions/028).
    const ConjugateGradientResult cg =
        solve_conjugate_gradient(K, rhs, y, kRelaxedTolerance, 2000, Preconditioner::Multigrid);
    y = cg.x;
    out.solver_iterations = cg.iterations;
    if (!y.allFinite()) y.setZero();
  }
  std::vector<SH9> relaxed(c.kind.size());
  for (std::size_t v = 0; v < c.kind.size(); ++v)
    for (int k = 0; k < 9; ++k) {
      double s = c.base[v][k];
      for (int col = 0; col < c.count(v); ++col) s += c.column(v, col, k) * y[c.first[v] + col];
      relaxed[v][k] = s;
    }
  return relaxed;
}

// Projection onto frames. An inside vertex's frame is kept beside its
// coefficients: the sweeps start each search from it (nearest_frame's hint).
// Independent per vertex: parallel, same result.
void project_field(const VertexConstraints& c, const std::vector<SH9>& relaxed, std::vector<Frame>& inside_frame,
                   FrameField& out) {
  const std::size_t nv = c.kind.size();
  out.vertex_sh.resize(nv);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      if (c.kind[v] == VertexConstraints::Inside) {
        inside_frame[v] = nearest_frame(relaxed[v]);
        out.vertex_sh[v] = sh_of_frame(inside_frame[v]);
      } else {
        out.vertex_sh[v] = c.project(v, relaxed[v]);
      }
    }
  });
}

// Each vertex's neighbours along the edges, in edge order.
std::vector<std::vector<Index>> vertex_neighbours(const std::vector<std::array<Index, 2>>& edges, std::size_t nv) {
  std::vector<std::vector<Index>> nbr(nv);
  for (const auto& e : edges) {
    nbr[e[0]].push_back(e[1]);
    nbr[e[1]].push_back(e[0]);
  }
  return nbr;
}

// Gauss-Seidel by colours: vertices of one colour share no edge, so each
// colour's steps are independent and run in parallel with the same result on
// any number of threads (a greedy colouring in vertex order; fixed vertices
// have none).
std::vector<std::vector<Index>> colour_classes(const std::vector<std::vector<Index>>& nbr, const VertexConstraints& c) {
  const std::size_t nv = nbr.size();
  std::vector<int> colour(nv, -1);
  int colours = 0;
  std::vector<char> taken;
  for (std::size_t v = 0; v < nv; ++v) {
    if (c.kind[v] == VertexConstraints::Fixed || nbr[v].empty()) continue;
    taken.assign(colours + 1, 0);
    for (Index u : nbr[v])
      if (colour[u] >= 0) taken[colour[u]] = 1;
    int k = 0;
    while (taken[k]) ++k;
    colour[v] = k;
    colours = std::max(colours, k + 1);
  }
  std::vector<std::vector<Index>> by_colour(colours);
  for (std::size_t v = 0; v < nv; ++v)
    if (colour[v] >= 0) by_colour[colour[v]].push_back(static_cast<Index>(v));
  return by_colour;
}

// The non-linear improvement: each vertex moves to the projection of its
// neighbours' mean when that lowers the energy around it. A vertex is looked
// at again only when a neighbour changed since its last look (phases count
// the colour steps; no neighbour changes in the vertex's own phase):
// otherwise its candidate would be the same and again refused or equal to
// its frame.
void nonlinear_sweeps(const std::vector<std::array<Index, 2>>& edges, const VertexConstraints& c, int sweeps,
                      std::vector<Frame>& inside_frame, FrameField& out) {
  const std::size_t nv = c.kind.size();
  const std::vector<std::vector<Index>> nbr = vertex_neighbours(edges, nv);
  const std::vector<std::vector<Index>> by_colour = colour_classes(nbr, c);
  std::vector<std::size_t> changed_at(nv, 0), looked_at(nv, 0);
  std::size_t phase = 0;
  auto step = [&](Index v) {
    std::size_t latest = 0;
    for (Index u : nbr[v]) latest = std::max(latest, changed_at[u]);
    if (looked_at[v] != 0 && latest <= looked_at[v]) return;
    looked_at[v] = phase;
    SH9 mean{};
    for (Index u : nbr[v])
      for (int k = 0; k < 9; ++k) mean[k] += out.vertex_sh[u][k] / static_cast<double>(nbr[v].size());
    Frame frame = inside_frame[v];
    const SH9 candidate = c.project(v, mean, c.kind[v] == VertexConstraints::Inside ? &frame : nullptr);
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
  };
  ProgressTask progress("frame field (sweeps)", sweeps);
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    progress.advance_to(sweep);
    ++out.nonlinear_sweeps_done;
    for (const std::vector<Index>& group : by_colour) {
      ++phase;
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, group.size(), 64),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) step(group[i]);
                        });
    }
  }
}

// The frames improved by L-BFGS (frame_optimise.h): inside (and free
// boundary) vertices turn freely, smooth boundary vertices about their
// normal, feature vertices stay.
void lbfgs_frames(const std::vector<std::array<Index, 2>>& edges, const VertexConstraints& c,
                  const FrameFieldOptions& options, std::vector<Frame>& inside_frame, FrameField& out) {
  const std::size_t nv = c.kind.size();
  FrameOptimiseProblem p;
  p.neighbours = vertex_neighbours(edges, nv);
  p.freedom.resize(nv);
  p.axis.assign(nv, Vec3{0, 0, 0});
  std::vector<Frame> frames(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    switch (c.kind[v]) {
      case VertexConstraints::Fixed:
        p.freedom[v] = FrameFreedom::Fixed;
        break;
      case VertexConstraints::Smooth:
        p.freedom[v] = FrameFreedom::AboutAxis;
        p.axis[v] = c.kept_axis[v];
        frames[v] = with_axis_along(nearest_frame(out.vertex_sh[v]), c.kept_axis[v]);
        break;
      case VertexConstraints::Inside:
        p.freedom[v] = FrameFreedom::Free;
        frames[v] = inside_frame[v];
        break;
    }
  }
  out.lbfgs_iterations_done = optimise_frames(p, c.base, frames, options.lbfgs_iterations, 1e-6).iterations;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      if (c.kind[v] == VertexConstraints::Fixed) continue;
      out.vertex_sh[v] = sh_of_frame(frames[v]);
      if (c.kind[v] == VertexConstraints::Inside) inside_frame[v] = frames[v];
    }
  });
}

// Every vertex's frame, and every tet's: the frame nearest the mean of its
// corners' coefficients, searched from its first corner's.
void vertex_and_tet_frames(const TetMesh& mesh, const VertexConstraints& c, const std::vector<Frame>& inside_frame,
                           FrameField& out) {
  const std::size_t nv = mesh.points.size();
  out.vertex_frames.resize(nv);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v)
      out.vertex_frames[v] = c.kind[v] == VertexConstraints::Inside ? inside_frame[v] : nearest_frame(out.vertex_sh[v]);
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
}

// The tets around an edge in ring order (consecutive tets share a face
// containing the edge); shorter than `tets` when they do not close a ring.
std::vector<Index> ordered_ring(const TetMesh& mesh, const std::vector<Index>& tets) {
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
  return ring;
}

// Whether the matchings of the tet frames around `ring` compose to the
// identity (axis k of the first frame carried around the ring).
bool ring_is_regular(const std::vector<Frame>& tet_frames, const std::vector<Index>& ring) {
  std::array<int, 3> axis{0, 1, 2}, sign{1, 1, 1};
  for (std::size_t k = 0; k < ring.size(); ++k) {
    std::array<int, 3> p{}, s{};
    if (!match_frames(tet_frames[ring[k]], tet_frames[ring[(k + 1) % ring.size()]], p, s)) return false;
    for (int c = 0; c < 3; ++c) {
      sign[c] *= s[axis[c]];
      axis[c] = p[axis[c]];
    }
  }
  return axis == std::array<int, 3>{0, 1, 2} && sign == std::array<int, 3>{1, 1, 1};
}

// The angle (degrees) of the rotation taking frame a to frame b read in a's
// labels (the matching's); 180 when no matching is clear.
double rotation_degrees(const Frame& a, const Frame& b) {
  std::array<int, 3> p{}, s{};
  if (!match_frames(a, b, p, s)) return 180;
  double trace = 0;
  for (int k = 0; k < 3; ++k) trace += s[k] * dot(a[k], b[p[k]]);
  return std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0)) * 180 / M_PI;
}

// The measures of a field's quality at the boundary (FrameField's).
void boundary_measures(const TetMesh& mesh, const std::vector<std::vector<Vec3>>& groups, FrameField& out) {
  BoundingBox box;
  for (const Vec3& p : mesh.points) box.add(p);
  out.singular_length_diagonals = box.diagonal() > 0 ? out.singular_length / box.diagonal() : 0;
  for (const auto& e : out.singular_edges)
    out.singular_edges_on_boundary += !groups[e[0]].empty() || !groups[e[1]].empty();
  std::vector<double> turn;
  for (const auto& t : tet_boundary_triangles(mesh))
    for (int k = 0; k < 3; ++k)
      if (t[k] < t[(k + 1) % 3])  // each edge once (the boundary is closed: its twin has the other order)
        turn.push_back(rotation_degrees(out.vertex_frames[t[k]], out.vertex_frames[t[(k + 1) % 3]]));
  if (turn.empty()) return;
  const std::size_t p90 = turn.size() * 9 / 10;
  std::nth_element(turn.begin(), turn.begin() + static_cast<std::ptrdiff_t>(p90), turn.end());
  out.boundary_rotation_p90_degrees = turn[p90];
}

// Singular edges: the matchings around an interior edge do not compose to
// the identity. Edges with both ends on the boundary are skipped (boundary
// edges, and some interior chords).
void find_singular_edges(const TetMesh& mesh, const std::vector<std::vector<Vec3>>& groups, FrameField& out) {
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
  std::vector<Index> tets;
  for (std::size_t begin = 0, end = 0; begin < pairs.size(); begin = end) {
    const std::array<Index, 2> e = pairs[begin].e;
    tets.clear();
    for (end = begin; end < pairs.size() && pairs[end].e == e; ++end) tets.push_back(pairs[end].t);
    if (!groups[e[0]].empty() && !groups[e[1]].empty()) continue;
    const std::vector<Index> ring = ordered_ring(mesh, tets);
    if (ring.size() != tets.size() || ring_is_regular(out.tet_frames, ring)) continue;
    out.singular_edges.push_back(e);
    out.singular_length += norm(mesh.points[e[1]] - mesh.points[e[0]]);
  }
}

}  // namespace

// §2 after Ray et al. 2016: the least-squares spherical-harmonic field under
// the boundary's constraints, projected onto frames, improved by sweeps.
FrameField compute_frame_field(const TetMesh& mesh, const FrameFieldOptions& options) {
  FrameField out;
  const double cos_feature = std::cos(options.feature_angle_degrees * M_PI / 180);
  const auto groups = normal_groups(mesh, cos_feature);
  const VertexConstraints c = vertex_constraints(mesh, groups, options, out);
  const auto edges = tet_mesh_edges(mesh);
  const std::vector<SH9> relaxed = relaxed_field(edges, c, out);
  out.relaxed_energy = frame_field_energy(mesh, relaxed);
  std::vector<Frame> inside_frame(mesh.points.size());
  project_field(c, relaxed, inside_frame, out);
  if (options.nonlinear) nonlinear_sweeps(edges, c, options.nonlinear_sweeps, inside_frame, out);
  if (options.lbfgs_iterations > 0) lbfgs_frames(edges, c, options, inside_frame, out);
  out.energy = frame_field_energy(mesh, out.vertex_sh);
  vertex_and_tet_frames(mesh, c, inside_frame, out);
  find_singular_edges(mesh, groups, out);
  boundary_measures(mesh, groups, out);
  return out;
}

}  // namespace hexgap
