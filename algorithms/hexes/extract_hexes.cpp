#include "algorithms/hexes/extract_hexes.h"

#include <CGAL/box_intersection_d.h>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include "algorithms/hexes/boundary_contact.h"
#include "algorithms/hexes/hex_shape.h"
#include "algorithms/hexes/push_to_boundary.h"
#include "algorithms/hexes/shape_repair.h"
#include "algorithms/hexes/void_conflicts.h"
#include "algorithms/void/void_surface.h"
#include "kernel/cells.h"
#include "kernel/check.h"
#include "kernel/contact.h"
#include "kernel/face_key.h"
#include "kernel/hex_jacobian.h"
#include "kernel/param_predicates.h"
#include "kernel/quality.h"
#include "robust/self_intersection.h"
#include "robust/surface_topology.h"

namespace hexgap {
namespace {

constexpr long kMaxPointsPerTet = 4096;  // integer points scanned per tet

Vec3 as_vec(const UVW& u) { return {u[0], u[1], u[2]}; }

struct GridKey {
  Index chart;
  long i, j, k;
  bool operator<(const GridKey& o) const { return std::tie(chart, i, j, k) < std::tie(o.chart, o.i, o.j, o.k); }
};

// The point of `sheets` nearest to p (floating point: a choice of candidate,
// never a decision of validity).
Index nearest_sheet(const std::vector<Vec3>& pts, const std::vector<Index>& sheets, Vec3 p) {
  Index best = sheets.front();
  for (Index id : sheets)
    if (norm(pts[id] - p) < norm(pts[best] - p)) best = id;
  return best;
}

bool within_dihedral(const std::vector<Vec3>& pts, const std::array<Index, 8>& h, double min_degrees) {
  std::array<Vec3, 8> P;
  for (int k = 0; k < 8; ++k) P[k] = pts[h[k]];
  const auto range = hex_dihedral_range(P);
  return range[0] >= min_degrees && range[1] <= 180 - min_degrees;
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

namespace {
// Grid points that are the same point computed twice (within a billionth
// of the diagonal): a grid point and a boundary vertex (once by the imprint,
// once from barycentric coordinates), or two grid points of different charts
// (charts split by faces flagged invalid meet there). The first takes the
// boundary vertex's id and position; the second is aliased to the first
// point (returned: alias[i] is the point standing for i). A construction
// choice: every check after it is exact. Without it the void between the
// copies filled with needle tets that other programs read as duplicate
// vertices and elements (measured: gmsh -check on the built-in part).
std::vector<Index> merge_near_points(HexExtraction& out, const PolySurface& boundary) {
  std::vector<Index> alias(out.points.size());
  std::iota(alias.begin(), alias.end(), Index{0});
  BoundingBox box;
  for (const Vec3& p : boundary.points) box.add(p);
  for (const Vec3& p : out.points) box.add(p);
  const double tol = 1e-9 * box.diagonal();
  if (!(tol > 0) || !std::isfinite(tol)) return alias;
  const double cell = 4 * tol;
  using Cell = std::array<long, 3>;
  auto cell_of = [&](const Vec3& p) {
    return Cell{static_cast<long>(std::floor(p.x / cell)), static_cast<long>(std::floor(p.y / cell)),
                static_cast<long>(std::floor(p.z / cell))};
  };
  // Points near p in `grid` (ids), within tol.
  auto near = [&](const std::map<Cell, std::vector<Index>>& grid, const std::vector<Vec3>& pts, const Vec3& p) {
    std::vector<Index> hits;
    const Cell c = cell_of(p);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (Index v : it->second)
            if (norm(pts[v] - p) <= tol) hits.push_back(v);
        }
    return hits;
  };
  std::map<Cell, std::vector<Index>> boundary_grid, point_grid;
  for (Index v = 0; v < static_cast<Index>(boundary.points.size()); ++v)
    if (is_finite(boundary.points[v])) boundary_grid[cell_of(boundary.points[v])].push_back(v);
  std::map<Index, Index> point_at_vertex;  // boundary vertex -> grid point holding it
  for (Index i = 0; i < static_cast<Index>(out.points.size()); ++i)
    if (out.boundary_vertex[i] != kNone) point_at_vertex.emplace(out.boundary_vertex[i], i);
  for (Index i = 0; i < static_cast<Index>(out.points.size()); ++i) {
    const Vec3 p = out.points[i];
    if (!is_finite(p)) continue;
    if (out.boundary_vertex[i] == kNone) {
      const std::vector<Index> vs = near(boundary_grid, boundary.points, p);
      const std::vector<Index> ps = near(point_grid, out.points, p);
      if (vs.size() == 1) {
        auto it = point_at_vertex.find(vs[0]);
        if (it == point_at_vertex.end()) {
          out.points[i] = boundary.points[vs[0]];
          out.boundary_vertex[i] = vs[0];
          point_at_vertex.emplace(vs[0], i);
          ++out.snapped_points;
        } else {
          alias[i] = it->second;
          ++out.merged_points;
          continue;
        }
      } else if (vs.empty() && ps.size() == 1) {
        alias[i] = ps[0];
        ++out.merged_points;
        continue;
      }
    }
    point_grid[cell_of(out.points[i])].push_back(i);
  }
  return alias;
}
}  // namespace

std::array<double, 2> hex_dihedral_range(const std::array<Vec3, 8>& P) {
  const CellTopology& topo = topology(CellType::Hex);
  std::array<Vec3, 6> normal;  // outward, Newell's mean normal of each (maybe non-planar) face
  for (int f = 0; f < 6; ++f) {
    Vec3 n{0, 0, 0};
    for (int i = 0; i < 4; ++i) n = n + cross(P[topo.faces[f].v[i]], P[topo.faces[f].v[(i + 1) % 4]]);
    normal[f] = n;
  }
  std::array<double, 2> range{180, 0};
  for (int f = 0; f < 6; ++f)
    for (int g = f + 1; g < 6; ++g) {
      int shared = 0;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) shared += topo.faces[f].v[i] == topo.faces[g].v[j] ? 1 : 0;
      if (shared != 2) continue;  // opposite faces
      double between;
      if (!angle_degrees(normal[f], normal[g], between)) between = 180;  // a flat face: the worst angle
      const double dihedral = 180 - between;                             // interior angle at the shared edge
      range[0] = std::min(range[0], dihedral);
      range[1] = std::max(range[1], dihedral);
    }
  return range;
}

namespace {

// Charts: a breadth-first walk glues a neighbour across every face with a
// transition (parameterization/transitions.h). Each tet gets the map from
// its own (u,v,w) to its chart's frame, so grid points are identified by
// exact integer keys in that frame.
struct Charts {
  std::vector<Index> chart_of;    // per tet: its chart (the seed tet's id), kNone when unusable
  std::vector<GridMap> to_chart;  // per tet: its (u,v,w) -> its chart's
};

Charts glue_charts(const Transitions& tr, std::size_t nt) {
  Charts c{std::vector<Index>(nt, kNone), std::vector<GridMap>(nt)};
  std::vector<Index> queue;
  for (std::size_t seed = 0; seed < nt; ++seed) {
    if (!tr.usable[seed] || c.chart_of[seed] != kNone) continue;
    c.chart_of[seed] = static_cast<Index>(seed);
    c.to_chart[seed] = GridMap{};
    queue.assign(1, static_cast<Index>(seed));
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const Index t = queue[qi];
      for (int f = 0; f < 4; ++f) {
        const Index n = tr.neighbor[t][f];
        GridMap local;  // n's values -> t's
        if (n == kNone || c.chart_of[n] != kNone || !tr.across(t, f, local)) continue;
        c.chart_of[n] = c.chart_of[t];
        c.to_chart[n] = compose(c.to_chart[t], local);
        queue.push_back(n);
      }
    }
  }
  return c;
}

// Integer points per chart, located exactly in (u,v,w), mapped by
// barycentric coordinates. A chart may cover one (u,v,w) more than once
// (it wraps around singular edges): each key keeps every distinct 3D
// point it maps to, its sheets (measured on a 201k-tet fandisk: 90% of the
// keys met twice had a second sheet, 0.7 to 2.4 units away). Hits closer
// than `same` are one point found by neighbouring tets.
struct GridPoints {
  std::map<GridKey, std::vector<Index>> point_of;  // per key: its sheets' points
  std::vector<char> secondary;                     // per point: not the first sheet of its key
};

// The integer points of tet t, added to `g` (their positions to out.points);
// false when its box holds none, or more than kMaxPointsPerTet.
bool add_tet_grid_points(const TetMesh& mesh, const Parameterization& param, const Charts& charts, std::size_t t,
                         double same, GridPoints& g, HexExtraction& out) {
  const auto& c = param.corners[t];
  const ParamTet ut{as_vec(c[0]), as_vec(c[1]), as_vec(c[2]), as_vec(c[3])};
  long lo[3], hi[3], count = 1;
  for (int a = 0; a < 3; ++a) {
    double mn = std::min({c[0][a], c[1][a], c[2][a], c[3][a]}), mx = std::max({c[0][a], c[1][a], c[2][a], c[3][a]});
    lo[a] = static_cast<long>(std::ceil(mn));
    hi[a] = static_cast<long>(std::floor(mx));
    count *= std::max(0L, hi[a] - lo[a] + 1);
  }
  if (count == 0 || count > kMaxPointsPerTet) return false;
  const Index chart = charts.chart_of[t];
  // Barycentric coordinates from (u,v,w): solve [c1-c0 c2-c0 c3-c0] l = q - c0.
  Eigen::Matrix3d A;
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < 3; ++k) A(a, k) = c[k + 1][a] - c[0][a];
  const Eigen::Matrix3d Ainv = A.inverse();
  const auto& T = mesh.tets[t];
  for (long i = lo[0]; i <= hi[0]; ++i)
    for (long j = lo[1]; j <= hi[1]; ++j)
      for (long k = lo[2]; k <= hi[2]; ++k) {
        const Vec3 q{double(i), double(j), double(k)};
        if (!point_in_tet_closed(q, ut)) continue;
        const std::array<long, 3> gk = charts.to_chart[t].apply(std::array<long, 3>{i, j, k});
        const GridKey key{chart, gk[0], gk[1], gk[2]};
        Eigen::Vector3d l = Ainv * Eigen::Vector3d(q.x - c[0][0], q.y - c[0][1], q.z - c[0][2]);
        Vec3 x = (1 - l.sum()) * mesh.points[T[0]] + l[0] * mesh.points[T[1]] + l[1] * mesh.points[T[2]] +
                 l[2] * mesh.points[T[3]];
        if (!is_finite(x)) continue;
        auto& sheets = g.point_of[key];
        bool known = false;
        for (Index id : sheets) known = known || norm(out.points[id] - x) <= same;
        if (known) continue;
        sheets.push_back(static_cast<Index>(out.points.size()));
        g.secondary.push_back(sheets.size() > 1 ? 1 : 0);
        out.later_sheet_points += sheets.size() > 1 ? 1 : 0;
        out.points.push_back(x);
      }
  return true;
}

GridPoints grid_points(const TetMesh& mesh, const Parameterization& param, const Transitions& tr, const Charts& charts,
                       HexExtraction& out) {
  GridPoints g;
  BoundingBox box;
  for (const Vec3& p : mesh.points) box.add(p);
  const double same = 1e-9 * box.diagonal();
  std::set<Index> chart_ids;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    if (!tr.usable[t]) continue;
    if (add_tet_grid_points(mesh, param, charts, t, same, g, out)) chart_ids.insert(charts.chart_of[t]);
  }
  out.charts = chart_ids.size();
  return g;
}

// Anchors: boundary vertices that are grid points of a chart. An anchor
// that disagrees with another (one key, two vertices; one vertex, two keys)
// is refused.
void place_anchors(const std::vector<BoundaryAnchor>& anchors, const PolySurface& boundary, const Transitions& tr,
                   const Charts& charts, const GridPoints& g, HexExtraction& out) {
  const auto nt = static_cast<Index>(charts.chart_of.size());
  out.boundary_vertex.assign(out.points.size(), kNone);
  std::map<GridKey, Index> vertex_of_key;
  std::map<Index, GridKey> key_of_vertex;
  std::set<GridKey> bad_keys;
  std::set<Index> bad_vertices;
  for (const BoundaryAnchor& a : anchors) {
    if (a.tet < 0 || a.tet >= nt || !tr.usable[a.tet] || charts.chart_of[a.tet] == kNone || a.vertex < 0 ||
        a.vertex >= static_cast<Index>(boundary.points.size()))
      continue;
    const std::array<long, 3> gk = charts.to_chart[a.tet].apply(a.grid);
    const GridKey key{charts.chart_of[a.tet], gk[0], gk[1], gk[2]};
    auto [kit, knew] = vertex_of_key.emplace(key, a.vertex);
    if (!knew && kit->second != a.vertex) bad_keys.insert(key);
    auto [vit, vnew] = key_of_vertex.emplace(a.vertex, key);
    if (!vnew && (vit->second < key || key < vit->second)) bad_vertices.insert(a.vertex);
  }
  for (const auto& [key, v] : vertex_of_key) {
    auto it = g.point_of.find(key);
    if (bad_keys.count(key) || bad_vertices.count(v) || it == g.point_of.end()) {
      ++out.anchors_refused;
      continue;
    }
    const Index id = nearest_sheet(out.points, it->second, boundary.points[v]);  // the sheet at the anchor
    out.points[id] = boundary.points[v];
    out.boundary_vertex[id] = v;
    ++out.anchored_points;
  }
}

// Candidate hexes: unit cells with all 8 corners in the same chart. With
// several sheets, each corner takes the sheet nearest corner 0's point (a
// wrong choice only makes a cell the filters drop).
std::vector<std::array<Index, 8>> candidate_cells(const GridPoints& g, const std::vector<Index>& alias,
                                                  const std::vector<Vec3>& points) {
  std::vector<std::array<Index, 8>> cand;
  const long d[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& [key, sheets] : g.point_of)
    for (Index origin : sheets) {
      std::array<Index, 8> h{};
      h[0] = alias[origin];
      bool all = true;
      for (int c = 1; c < 8 && all; ++c) {
        auto it = g.point_of.find(GridKey{key.chart, key.i + d[c][0], key.j + d[c][1], key.k + d[c][2]});
        all = it != g.point_of.end();
        if (all) h[c] = alias[nearest_sheet(points, it->second, points[origin])];
      }
      if (all) cand.push_back(h);
    }
  return cand;
}

// The cells that are positive (an orientation-reversing parameterization
// gives mirrored cells: the mirrored corner order (0,3,2,1,4,7,6,5) is then
// the positive one), well shaped and within the dihedral filter.
std::vector<std::array<Index, 8>> shape_filter(const std::vector<std::array<Index, 8>>& cand,
                                               const HexExtractionOptions& options, HexExtraction& out) {
  std::vector<std::array<Index, 8>> kept;
  for (auto h : cand) {
    if (!positive_hex(out.points, h)) {
      const std::array<Index, 8> mirrored{h[0], h[3], h[2], h[1], h[4], h[7], h[6], h[5]};
      if (positive_hex(out.points, mirrored)) h = mirrored;
    }
    if (!positive_hex(out.points, h)) {
      ++out.dropped_inverted;
    } else if (!well_shaped(out.points, h, options.max_condition)) {
      ++out.dropped_shape;
    } else if (options.min_dihedral_degrees > 0 && !within_dihedral(out.points, h, options.min_dihedral_degrees)) {
      ++out.dropped_dihedral;
    } else {
      kept.push_back(h);
    }
  }
  return kept;
}

// Per point: anchored on a boundary vertex (the repair and the push leave it).
std::vector<char> anchored_points(const HexExtraction& out) {
  std::vector<char> anchored(out.points.size(), 0);
  for (std::size_t i = 0; i < out.points.size(); ++i) anchored[i] = out.boundary_vertex[i] != kNone;
  return anchored;
}

// The candidates' free corners moved where that makes more of them well
// shaped (shape_repair.h); anchored corners stay on the boundary.
void repair_shapes(const std::vector<std::array<Index, 8>>& cand, const HexExtractionOptions& options,
                   HexExtraction& out) {
  const ShapeRepairStats rs = repair_hex_shapes(out.points, cand, anchored_points(out), options.max_condition);
  out.shape_repaired = rs.mended;
  out.shape_repair_moves = rs.moves;
}

void drop_touching_boundary(std::vector<std::array<Index, 8>>& kept, const PolySurface& boundary,
                            const std::vector<Index>& id_of, HexExtraction& out) {
  const std::vector<char> touch = touching_boundary(out.points, kept, boundary, id_of);
  std::vector<std::array<Index, 8>> inside;
  for (std::size_t h = 0; h < kept.size(); ++h) {
    if (touch[h])
      ++out.dropped_boundary;
    else
      inside.push_back(kept[h]);
  }
  kept.swap(inside);
}

// The outer hexes stretched towards the boundary (push_to_boundary.h).
void push_outer_hexes(std::vector<std::array<Index, 8>>& kept, const PolySurface& boundary,
                      const std::vector<Index>& id_of, const HexExtractionOptions& options, HexExtraction& out) {
  const std::vector<char> anchored = anchored_points(out);
  PushOptions po = options.push;
  po.max_condition = options.max_condition;
  const PushStats ps = push_hexes_to_boundary(out.points, kept, anchored, boundary, id_of, po);
  out.pushed_points = ps.moved;
  out.push_undone = ps.undone;
  out.push_left_band = ps.left_band;
  out.push_volume = ps.volume_gained;
}

// The points compacted to those the kept hexes use.
void keep_used_points(std::vector<std::array<Index, 8>> kept, HexExtraction& out) {
  std::vector<Index> remap(out.points.size(), kNone);
  std::vector<Vec3> used;
  std::vector<Index> used_anchor;
  for (auto& h : kept)
    for (Index& v : h) {
      if (remap[v] == kNone) {
        remap[v] = static_cast<Index>(used.size());
        used.push_back(out.points[v]);
        used_anchor.push_back(out.boundary_vertex[v]);
      }
      v = remap[v];
    }
  out.points = std::move(used);
  out.boundary_vertex = std::move(used_anchor);
  out.hexes = std::move(kept);
}

}  // namespace

HexExtraction extract_hexes(const TetMesh& mesh, const PolySurface& boundary, const Parameterization& param,
                            const HexExtractionOptions& options, const std::vector<BoundaryAnchor>& anchors,
                            const Transitions* transitions) {
  HexExtraction out;
  const Transitions own = transitions ? Transitions{} : compute_transitions(mesh, param);
  const Transitions& tr = transitions ? *transitions : own;
  out.usable_tets = static_cast<std::size_t>(std::count(tr.usable.begin(), tr.usable.end(), 1));
  const Charts charts = glue_charts(tr, mesh.tets.size());
  const GridPoints g = grid_points(mesh, param, tr, charts, out);
  place_anchors(anchors, boundary, tr, charts, g, out);
  const std::vector<Index> alias = merge_near_points(out, boundary);
  std::vector<Index> id_of(out.points.size());
  for (std::size_t i = 0; i < out.points.size(); ++i)
    id_of[i] =
        out.boundary_vertex[i] != kNone ? out.boundary_vertex[i] : static_cast<Index>(boundary.points.size() + i);
  const std::vector<std::array<Index, 8>> cand = candidate_cells(g, alias, out.points);
  out.candidates = cand.size();
  repair_shapes(cand, options, out);
  std::vector<std::array<Index, 8>> kept = shape_filter(cand, options, out);
  drop_touching_boundary(kept, boundary, id_of, out);
  // The conflict rounds below check the union again after the push.
  if (options.push_to_boundary) push_outer_hexes(kept, boundary, id_of, options, out);
  // Conflicts on the void's boundary (void_conflicts.h).
  const ConflictStats cs = drop_conflicting_hexes(boundary, out.points, out.boundary_vertex, g.secondary, kept);
  out.dropped_conflict = cs.dropped;
  out.rounds = cs.rounds;
  out.round_bound = cs.round_bound;
  keep_used_points(std::move(kept), out);
  return out;
}

}  // namespace hexgap
