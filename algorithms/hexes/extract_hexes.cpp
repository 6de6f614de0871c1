#include "algorithms/hexes/extract_hexes.h"

#include <CGAL/box_intersection_d.h>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "kernel/cells.h"
#include "kernel/check.h"
#include "kernel/contact.h"
#include "kernel/face_key.h"
#include "kernel/hex_jacobian.h"
#include "kernel/param_predicates.h"
#include "robust/self_intersection.h"
#include "robust/surface_topology.h"

namespace hexgap {
namespace {

constexpr double kMaxParam = 1 << 26;       // values beyond: the tet is unusable (too distorted)
constexpr long kMaxPointsPerTet = 4096;      // integer points scanned per tet


bool usable(const std::array<UVW, 4>& c) {
  for (const auto& q : c)
    for (double x : q)
      if (!std::isfinite(x) || std::fabs(x) > kMaxParam) return false;
  ParamTet t{Vec3{c[0][0], c[0][1], c[0][2]}, Vec3{c[1][0], c[1][1], c[1][2]}, Vec3{c[2][0], c[2][1], c[2][2]},
             Vec3{c[3][0], c[3][1], c[3][2]}};
  return orient3d(t[0], t[1], t[2], t[3]) != Sign::Zero;
}

Vec3 as_vec(const UVW& u) { return {u[0], u[1], u[2]}; }

// A grid map x -> R x + t: R a signed permutation (the cube group), t integer.
struct GridMap {
  int perm[3] = {0, 1, 2};
  int sign[3] = {1, 1, 1};
  long shift[3] = {0, 0, 0};
  std::array<long, 3> apply(const std::array<long, 3>& x) const {
    std::array<long, 3> y{};
    for (int r = 0; r < 3; ++r) y[r] = sign[r] * x[perm[r]] + shift[r];
    return y;
  }
};

// (a o b)(x) = a(b(x)).
GridMap compose(const GridMap& a, const GridMap& b) {
  GridMap c;
  for (int r = 0; r < 3; ++r) {
    c.perm[r] = b.perm[a.perm[r]];
    c.sign[r] = a.sign[r] * b.sign[a.perm[r]];
    c.shift[r] = a.sign[r] * b.shift[a.perm[r]] + a.shift[r];
  }
  return c;
}

std::vector<GridMap> cube_rotations() {
  std::vector<GridMap> out;
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (int p = 0; p < 6; ++p)
    for (int s = 0; s < 8; ++s) {
      GridMap g;
      for (int r = 0; r < 3; ++r) {
        g.perm[r] = perms[p][r];
        g.sign[r] = (s >> r) & 1 ? -1 : 1;
      }
      // Keep rotations only (determinant +1): odd permutations need an odd number of -1.
      const bool odd_perm = p >= 3;
      const int minus = ((s & 1) != 0) + ((s & 2) != 0) + ((s & 4) != 0);
      if ((minus % 2 == 1) == odd_perm) out.push_back(g);
    }
  return out;
}

constexpr double kTransitionTolerance = 1e-6;

// The grid map sending each pair's first value onto its second, if one exists.
bool find_transition(const std::array<std::pair<UVW, UVW>, 3>& pairs, const std::vector<GridMap>& rotations, GridMap& out) {
  for (const GridMap& r : rotations) {
    GridMap g = r;
    bool fits = true;
    for (int c = 0; c < 3 && fits; ++c) {
      const double t = pairs[0].second[c] - g.sign[c] * pairs[0].first[g.perm[c]];
      const double rounded = std::round(t);
      if (!(std::fabs(t - rounded) <= kTransitionTolerance) || std::fabs(rounded) > kMaxParam) {
        fits = false;
        break;
      }
      g.shift[c] = static_cast<long>(rounded);
      for (int k = 1; k < 3 && fits; ++k)
        fits = std::fabs(g.sign[c] * pairs[k].first[g.perm[c]] + static_cast<double>(g.shift[c]) - pairs[k].second[c]) <=
               kTransitionTolerance;
    }
    if (fits) {
      out = g;
      return true;
    }
  }
  return false;
}

struct GridKey {
  Index chart;
  long i, j, k;
  bool operator<(const GridKey& o) const { return std::tie(chart, i, j, k) < std::tie(o.chart, o.i, o.j, o.k); }
};

// Metric tensor condition number at one corner (J = three edge vectors).
double metric_condition(Vec3 a, Vec3 b, Vec3 c) {
  Eigen::Matrix3d J;
  J << a.x, b.x, c.x, a.y, b.y, c.y, a.z, b.z, c.z;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(J.transpose() * J, Eigen::EigenvaluesOnly);
  double lo = es.eigenvalues().minCoeff(), hi = es.eigenvalues().maxCoeff();
  return lo > 0 ? hi / lo : HUGE_VAL;
}

bool positive_hex(const std::vector<Vec3>& pts, const std::array<Index, 8>& h) {
  const CellTopology& topo = topology(CellType::Hex);
  for (int c = 0; c < 8; ++c) {
    const auto& ct = topo.corner_tets[c];
    if (orient3d(pts[h[ct[0]]], pts[h[ct[1]]], pts[h[ct[2]]], pts[h[ct[3]]]) != Sign::Positive) return false;
  }
  std::array<Vec3, 8> P;
  for (int k = 0; k < 8; ++k) P[k] = pts[h[k]];
  return hex_jacobian_verdict(P, 3) == JacobianVerdict::Positive;
}

bool well_shaped(const std::vector<Vec3>& pts, const std::array<Index, 8>& h, double max_condition) {
  const CellTopology& topo = topology(CellType::Hex);
  for (int c = 0; c < 8; ++c) {
    const auto& ct = topo.corner_tets[c];
    const Vec3 o = pts[h[ct[0]]];
    if (!(metric_condition(pts[h[ct[1]]] - o, pts[h[ct[2]]] - o, pts[h[ct[3]]] - o) <= max_condition)) return false;
  }
  return true;
}

using BoxD = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

BoxD box_of(const std::vector<Vec3>& pts, const Index* v, int n, std::size_t info) {
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c) lo[c] = hi[c] = pts[v[0]][c];
  for (int k = 1; k < n; ++k)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], pts[v[k]][c]);
      hi[c] = std::max(hi[c], pts[v[k]][c]);
    }
  return BoxD(lo, hi, info);
}

// Hexes any of whose faces meets the input boundary (no shared vertices: any contact counts).
std::vector<char> touching_boundary(const std::vector<Vec3>& pts, const std::vector<std::array<Index, 8>>& hexes,
                                    const PolySurface& boundary) {
  std::vector<BoxD> hb, bb;
  for (std::size_t h = 0; h < hexes.size(); ++h) hb.push_back(box_of(pts, hexes[h].data(), 8, h));
  for (std::size_t f = 0; f < boundary.facets.size(); ++f)
    bb.push_back(box_of(boundary.points, boundary.facets[f].v.data(), boundary.facets[f].size(), f));
  std::vector<char> touch(hexes.size(), 0);
  const auto& topo = topology(CellType::Hex);
  const Index offset = static_cast<Index>(boundary.points.size());  // hex ids never equal boundary ids
  CGAL::box_intersection_d(hb.begin(), hb.end(), bb.begin(), bb.end(), [&](const BoxD& a, const BoxD& b) {
    const std::size_t h = a.info();
    if (touch[h]) return;
    const IndexedFacet g = indexed_facet(boundary, static_cast<Index>(b.info()));
    for (int f = 0; f < 6 && !touch[h]; ++f) {
      IndexedFacet q;
      for (int k = 0; k < 4; ++k) {
        Index v = hexes[h][topo.faces[f].v[k]];
        q.p[k] = pts[v];
        q.id[k] = v + offset;
      }
      if (facets_cross(q, g)) touch[h] = 1;
    }
  });
  return touch;
}

}  // namespace

PolySurface hex_union_boundary(const std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& hexes,
                               std::vector<Index>* owner) {
  const auto& topo = topology(CellType::Hex);
  std::map<FaceKey, std::pair<int, std::pair<Index, int>>> faces;  // key -> (count, (hex, local face))
  for (Index h = 0; h < static_cast<Index>(hexes.size()); ++h)
    for (int f = 0; f < 6; ++f) {
      std::array<Index, 4> ids{};
      for (int k = 0; k < 4; ++k) ids[k] = hexes[h][topo.faces[f].v[k]];
      auto& e = faces[make_key(ids)];
      e.first++;
      e.second = {h, f};
    }
  PolySurface s;
  s.points = points;
  if (owner) owner->clear();
  for (const auto& [key, e] : faces) {
    if (e.first != 1) continue;
    auto [h, f] = e.second;
    const auto& lf = topo.faces[f];
    s.facets.push_back(Facet::quad(hexes[h][lf.v[0]], hexes[h][lf.v[1]], hexes[h][lf.v[2]], hexes[h][lf.v[3]]));
    if (owner) owner->push_back(h);
  }
  return s;
}

HexExtraction extract_hexes(const TetMesh& mesh, const PolySurface& boundary, const Parameterization& param,
                            const HexExtractionOptions& options) {
  HexExtraction out;
  const std::size_t nt = mesh.tets.size();
  std::vector<char> ok(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) ok[t] = t < param.size() && usable(param.corners[t]);
  out.usable_tets = static_cast<std::size_t>(std::count(ok.begin(), ok.end(), 1));

  // Charts: a breadth-first walk glues a neighbour across a face flagged
  // valid on both sides when a grid map (one of the 24 rotations of the cube
  // group, then an integer translation) sends the neighbour's (u,v,w) at the
  // three shared vertices onto this tet's, within kTransitionTolerance (the
  // paper's snapping; this only decides gluing, never validity). Each tet
  // gets the map from its own (u,v,w) to its chart's frame, so grid points
  // are identified by exact integer keys in that frame.
  const auto nb = tet_face_neighbors(mesh);
  const std::vector<GridMap> rotations = cube_rotations();
  std::vector<Index> chart_of(nt, kNone);
  std::vector<GridMap> to_chart(nt);
  std::vector<Index> queue;
  for (std::size_t seed = 0; seed < nt; ++seed) {
    if (!ok[seed] || chart_of[seed] != kNone) continue;
    chart_of[seed] = static_cast<Index>(seed);
    to_chart[seed] = GridMap{};
    queue.assign(1, static_cast<Index>(seed));
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const Index t = queue[qi];
      for (int f = 0; f < 4; ++f) {
        const Index n = nb[t][f];
        if (n == kNone || !ok[n] || chart_of[n] != kNone || !param.facet_valid[t][f]) continue;
        int g = 0;  // n's local face towards t: the corner of n not in t
        for (; g < 4; ++g)
          if (std::find(mesh.tets[t].begin(), mesh.tets[t].end(), mesh.tets[n][g]) == mesh.tets[t].end()) break;
        if (g == 4 || !param.facet_valid[n][g]) continue;
        std::array<std::pair<UVW, UVW>, 3> pairs;  // (n's value, t's value) at the shared vertices
        int m = 0;
        for (int a = 0; a < 4; ++a) {
          if (a == f) continue;
          const Index v = mesh.tets[t][a];
          const int b = static_cast<int>(std::find(mesh.tets[n].begin(), mesh.tets[n].end(), v) - mesh.tets[n].begin());
          pairs[m++] = {param.corners[n][b], param.corners[t][a]};
        }
        GridMap local;
        if (!find_transition(pairs, rotations, local)) continue;
        chart_of[n] = chart_of[t];
        to_chart[n] = compose(to_chart[t], local);
        queue.push_back(n);
      }
    }
  }

  // Integer points per chart, located exactly in (u,v,w), mapped by barycentric coordinates.
  std::map<GridKey, Index> point_of;
  std::set<Index> chart_ids;
  for (std::size_t t = 0; t < nt; ++t) {
    if (!ok[t]) continue;
    const auto& c = param.corners[t];
    const ParamTet ut{as_vec(c[0]), as_vec(c[1]), as_vec(c[2]), as_vec(c[3])};
    long lo[3], hi[3], count = 1;
    for (int a = 0; a < 3; ++a) {
      double mn = std::min({c[0][a], c[1][a], c[2][a], c[3][a]}), mx = std::max({c[0][a], c[1][a], c[2][a], c[3][a]});
      lo[a] = static_cast<long>(std::ceil(mn));
      hi[a] = static_cast<long>(std::floor(mx));
      count *= std::max(0L, hi[a] - lo[a] + 1);
    }
    if (count == 0 || count > kMaxPointsPerTet) continue;
    const Index chart = chart_of[t];
    chart_ids.insert(chart);
    // Barycentric coordinates from (u,v,w): solve [c1-c0 c2-c0 c3-c0] l = q - c0.
    Eigen::Matrix3d A;
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 3; ++k) A(a, k) = c[k + 1][a] - c[0][a];
    const Eigen::Matrix3d Ainv = A.inverse();
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long k = lo[2]; k <= hi[2]; ++k) {
          const Vec3 q{double(i), double(j), double(k)};
          if (!point_in_tet_closed(q, ut)) continue;
          const std::array<long, 3> g = to_chart[t].apply({i, j, k});
          GridKey key{chart, g[0], g[1], g[2]};
          if (point_of.count(key)) continue;
          Eigen::Vector3d l = Ainv * Eigen::Vector3d(q.x - c[0][0], q.y - c[0][1], q.z - c[0][2]);
          const auto& T = mesh.tets[t];
          Vec3 x = (1 - l.sum()) * mesh.points[T[0]] + l[0] * mesh.points[T[1]] + l[1] * mesh.points[T[2]] + l[2] * mesh.points[T[3]];
          if (!is_finite(x)) continue;
          point_of[key] = static_cast<Index>(out.points.size());
          out.points.push_back(x);
        }
  }
  out.charts = chart_ids.size();

  // Candidate hexes: unit cells with all 8 corners in the same chart.
  std::vector<std::array<Index, 8>> cand;
  const long d[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& [key, id] : point_of) {
    std::array<Index, 8> h{};
    bool all = true;
    for (int c = 0; c < 8 && all; ++c) {
      auto it = point_of.find(GridKey{key.chart, key.i + d[c][0], key.j + d[c][1], key.k + d[c][2]});
      all = it != point_of.end();
      if (all) h[c] = it->second;
    }
    if (all) cand.push_back(h);
  }
  out.candidates = cand.size();

  std::vector<std::array<Index, 8>> kept;
  for (auto h : cand) {
    // An orientation-reversing parameterization gives mirrored cells: the
    // mirrored corner order (0,3,2,1,4,7,6,5) is then the positive one.
    if (!positive_hex(out.points, h)) {
      const std::array<Index, 8> mirrored{h[0], h[3], h[2], h[1], h[4], h[7], h[6], h[5]};
      if (positive_hex(out.points, mirrored)) h = mirrored;
    }
    if (!positive_hex(out.points, h)) {
      ++out.dropped_inverted;
    } else if (!well_shaped(out.points, h, options.max_condition)) {
      ++out.dropped_shape;
    } else {
      kept.push_back(h);
    }
  }
  {
    std::vector<char> touch = touching_boundary(out.points, kept, boundary);
    std::vector<std::array<Index, 8>> inside;
    for (std::size_t h = 0; h < kept.size(); ++h) {
      if (touch[h]) ++out.dropped_boundary;
      else inside.push_back(kept[h]);
    }
    kept.swap(inside);
  }

  // Conflicts on the union boundary, removed until none: each round drops at
  // least one hex, so rounds <= candidates.
  out.round_bound = kept.size() + 1;
  for (;;) {
    ++out.rounds;
    HEXGAP_CHECK_MSG(out.rounds <= out.round_bound, "hex conflict rounds exceeded their bound");
    std::vector<Index> owner;
    PolySurface ub = hex_union_boundary(out.points, kept, &owner);
    const std::vector<Index> nonmanifold = analyse_surface_topology(ub, 0).problem_facets;
    std::set<Index> blamed_faces(nonmanifold.begin(), nonmanifold.end());
    for (auto [a, b] : intersecting_facet_pairs(ub)) {
      blamed_faces.insert(a);
      blamed_faces.insert(b);
    }
    if (blamed_faces.empty()) break;
    std::set<Index> blamed_hexes;
    for (Index f : blamed_faces) blamed_hexes.insert(owner[f]);
    std::vector<std::array<Index, 8>> rest;
    for (Index h = 0; h < static_cast<Index>(kept.size()); ++h)
      if (!blamed_hexes.count(h)) rest.push_back(kept[h]);
    out.dropped_conflict += kept.size() - rest.size();
    HEXGAP_CHECK(rest.size() < kept.size());
    kept.swap(rest);
  }

  // Compact the points to those used.
  std::vector<Index> remap(out.points.size(), kNone);
  std::vector<Vec3> used;
  for (auto& h : kept)
    for (Index& v : h) {
      if (remap[v] == kNone) {
        remap[v] = static_cast<Index>(used.size());
        used.push_back(out.points[v]);
      }
      v = remap[v];
    }
  out.points = std::move(used);
  out.hexes = std::move(kept);
  return out;
}

}  // namespace hexgap
