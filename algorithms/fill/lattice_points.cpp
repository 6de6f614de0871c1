#include "algorithms/fill/lattice_points.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "kernel/distance.h"
#include "kernel/grid_cells.h"

namespace hexgap {
namespace {

constexpr long kMaxCellsPerTriangle = 512;  // larger triangles are tried for every query

// The void's triangles in a grid of hex-edge cells: distance and crossing queries.
class TriangleIndex {
 public:
  TriangleIndex(const PolySurface& s, double cell, const double origin[3]) : grid_(origin, cell) {
    for (const auto& t : triangulate(s, &facet_of_)) tris_.push_back({s.points[t[0]], s.points[t[1]], s.points[t[2]]});
    for (Index f = 0; f < static_cast<Index>(tris_.size()); ++f) {
      BoundingBox b;
      for (const Vec3& p : tris_[f]) b.add(p);
      const GridCell lo = grid_.cell_of(b.min), hi = grid_.cell_of(b.max);
      const long count = (hi.i - lo.i + 1) * (hi.j - lo.j + 1) * (hi.k - lo.k + 1);
      if (count > kMaxCellsPerTriangle) {
        oversized_.push_back(f);
        continue;
      }
      for (long i = lo.i; i <= hi.i; ++i)
        for (long j = lo.j; j <= hi.j; ++j)
          for (long k = lo.k; k <= hi.k; ++k) cells_[grid_cell_key(i, j, k)].push_back(f);
    }
  }

  // Some triangle within r of p (r <= the cell size).
  bool within(Vec3 p, double r) const {
    bool hit = false;
    visit(p, p, [&](Index f) { hit = hit || point_triangle_distance(p, tris_[f][0], tris_[f][1], tris_[f][2]) < r; });
    return hit;
  }

  // Segment pq meets some triangle (slightly grown: a near miss counts),
  // those of facet `except` aside.
  bool crossed(Vec3 p, Vec3 q, Index except = kNone) const {
    bool hit = false;
    visit(p, q, [&](Index f) { hit = hit || (facet_of_[f] != except && segment_meets(p, q, tris_[f])); });
    return hit;
  }

 private:
  template <class F>
  void visit(Vec3 a, Vec3 b, F&& f) const {
    BoundingBox box;
    box.add(a);
    box.add(b);
    const double g = grid_.cell();
    const GridCell lo = grid_.cell_of(box.min - Vec3{g, g, g}), hi = grid_.cell_of(box.max + Vec3{g, g, g});
    for (long i = lo.i; i <= hi.i; ++i)
      for (long j = lo.j; j <= hi.j; ++j)
        for (long k = lo.k; k <= hi.k; ++k) {
          auto it = cells_.find(grid_cell_key(i, j, k));
          if (it == cells_.end()) continue;
          for (Index t : it->second) f(t);
        }
    for (Index t : oversized_) f(t);
  }

  static bool segment_meets(Vec3 p, Vec3 q, const std::array<Vec3, 3>& t) {
    constexpr double kSlack = 1e-6;
    const Vec3 d = q - p, e1 = t[1] - t[0], e2 = t[2] - t[0];
    const Vec3 h = cross(d, e2);
    const double det = dot(e1, h);
    if (std::fabs(det) <= 1e-300) return false;  // parallel: the distance test covers the ends
    const double inv = 1.0 / det;
    const Vec3 s = p - t[0];
    const double u = inv * dot(s, h);
    if (u < -kSlack || u > 1 + kSlack) return false;
    const Vec3 qv = cross(s, e1);
    const double v = inv * dot(d, qv);
    if (v < -kSlack || u + v > 1 + kSlack) return false;
    const double w = inv * dot(e2, qv);
    return w >= -kSlack && w <= 1 + kSlack;
  }

  UniformGrid grid_;
  std::vector<std::array<Vec3, 3>> tris_;
  std::vector<Index> facet_of_;
  std::unordered_map<std::uint64_t, std::vector<Index>> cells_;
  std::vector<Index> oversized_;
};

// Points placed so far, for the spacing test.
class PointIndex {
 public:
  PointIndex(double cell, const double origin[3]) : grid_(origin, cell) {}
  void add(Vec3 p) {
    const GridCell c = grid_.cell_of(p);
    cells_[c.key()].push_back(p);
  }
  bool any_within(Vec3 p, double r) const {
    const GridCell c = grid_.cell_of(p);
    for (long i = c.i - 1; i <= c.i + 1; ++i)
      for (long j = c.j - 1; j <= c.j + 1; ++j)
        for (long k = c.k - 1; k <= c.k + 1; ++k) {
          auto it = cells_.find(grid_cell_key(i, j, k));
          if (it == cells_.end()) continue;
          for (const Vec3& x : it->second)
            if (norm(x - p) < r) return true;
        }
    return false;
  }

 private:
  UniformGrid grid_;
  std::unordered_map<std::uint64_t, std::vector<Vec3>> cells_;
};

}  // namespace

FrameSampler::FrameSampler(const TetMesh& mesh, const std::vector<LatticeFrame>& tet_frames, double cell)
    : frames_(tet_frames) {
  BoundingBox box;
  for (const Vec3& p : mesh.points) box.add(p);
  if (box.empty()) return;
  const double origin[3] = {box.min.x, box.min.y, box.min.z};
  grid_ = UniformGrid(origin, cell > 0 && std::isfinite(cell) ? cell : 1.0);
  centroids_.resize(mesh.tets.size());
  for (Index t = 0; t < static_cast<Index>(mesh.tets.size()) && t < static_cast<Index>(frames_.size()); ++t) {
    if (!(norm(frames_[t][0]) > 0)) continue;  // no frame there
    const auto& v = mesh.tets[t];
    centroids_[t] = 0.25 * (mesh.points[v[0]] + mesh.points[v[1]] + mesh.points[v[2]] + mesh.points[v[3]]);
    cells_[grid_.cell_of(centroids_[t]).key()].push_back(t);
  }
}

LatticeFrame FrameSampler::at(Vec3 p) const {
  const GridCell c = grid_.cell_of(p);
  Index best = kNone;
  double best_d = std::numeric_limits<double>::infinity();
  for (long i = c.i - 1; i <= c.i + 1; ++i)
    for (long j = c.j - 1; j <= c.j + 1; ++j)
      for (long k = c.k - 1; k <= c.k + 1; ++k) {
        auto it = cells_.find(grid_cell_key(i, j, k));
        if (it == cells_.end()) continue;
        for (Index t : it->second) {
          const double d = norm(centroids_[t] - p);
          if (d < best_d) {
            best_d = d;
            best = t;
          }
        }
      }
  if (best == kNone) return {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  return frames_[best];
}

LatticePoints frontal_lattice_points(const PolySurface& void_surface, const std::vector<LatticeSeed>& seeds,
                                     const FrameSampler& frames, double h, std::size_t budget) {
  LatticePoints out;
  if (!(h > 0) || !std::isfinite(h) || void_surface.points.empty()) return out;
  BoundingBox box;
  for (const Facet& f : void_surface.facets)
    for (int k = 0; k < f.size(); ++k) box.add(void_surface.points[f.v[k]]);
  if (box.empty()) return out;
  const double origin[3] = {box.min.x, box.min.y, box.min.z};
  const TriangleIndex surface(void_surface, h, origin);
  PointIndex placed(h, origin);
  for (const Facet& f : void_surface.facets)
    for (int k = 0; k < f.size(); ++k) placed.add(void_surface.points[f.v[k]]);
  auto inside_box = [&](Vec3 p) {
    for (int c = 0; c < 3; ++c)
      if (!(p[c] > box.min[c] && p[c] < box.max[c])) return false;
    return true;
  };
  // Accepts q reached from p (for a seed, p on facet `from`, which the
  // crossing test then ignores).
  auto accept = [&](Vec3 p, Vec3 q, Index from) {
    if (!inside_box(q)) return false;
    if (surface.within(q, kSurfaceMargin * h)) {
      ++out.refused_near_surface;
      return false;
    }
    if (placed.any_within(q, kPointSpacing * h)) {
      ++out.refused_near_point;
      return false;
    }
    if (surface.crossed(p, q, from)) {
      ++out.refused_crossing;
      return false;
    }
    return true;
  };
  std::deque<Vec3> front;
  for (const auto& s : seeds) {
    if (out.points.size() >= budget) break;
    if (!is_finite(s.from) || !is_finite(s.to) || !accept(s.from, s.to, s.facet)) continue;
    out.points.push_back(s.to);
    placed.add(s.to);
    front.push_back(s.to);
    ++out.seeds;
  }
  while (!front.empty()) {
    const Vec3 p = front.front();
    front.pop_front();
    const LatticeFrame f = frames.at(p);
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {1.0, -1.0}) {
        if (out.points.size() >= budget) {
          out.capped = true;
          return out;
        }
        const Vec3 q = p + (sign * h) * f[axis];
        if (!is_finite(q) || !accept(p, q, kNone)) continue;
        out.points.push_back(q);
        placed.add(q);
        front.push_back(q);
      }
  }
  return out;
}

}  // namespace hexgap
