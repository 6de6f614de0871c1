#include "algorithms/pipeline/feature_alignment.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "kernel/cells.h"

namespace hexgap {
namespace {

using Edge = std::array<Index, 2>;

Edge ordered(Index a, Index b) { return {std::min(a, b), std::max(a, b)}; }

std::vector<Edge> sharp_edges(const TetMesh& m, double feature_angle_degrees) {
  std::map<Edge, std::vector<Vec3>> normals;
  for (const auto& t : tet_boundary_triangles(m)) {
    Vec3 n = cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
    const double len = norm(n);
    if (!(len > 0)) continue;
    n = (1 / len) * n;
    for (int k = 0; k < 3; ++k) normals[ordered(t[k], t[(k + 1) % 3])].push_back(n);
  }
  const double cos_limit = std::cos(feature_angle_degrees * M_PI / 180);
  std::vector<Edge> out;
  for (const auto& [e, n] : normals)
    if (n.size() == 2 && dot(n[0], n[1]) < cos_limit) out.push_back(e);
  return out;
}

// Curves as lists of edges: chains between vertices whose feature degree is not 2, then loops.
std::vector<std::vector<Edge>> chain(const std::vector<Edge>& edges) {
  std::unordered_map<Index, std::vector<std::size_t>> at;
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (Index v : edges[i]) at[v].push_back(i);
  std::vector<char> used(edges.size(), 0);
  std::vector<std::vector<Edge>> curves;
  auto walk = [&](std::size_t first, Index from) {
    std::vector<Edge> curve;
    std::size_t e = first;
    Index v = from;
    while (!used[e]) {
      used[e] = 1;
      curve.push_back(edges[e]);
      v = edges[e][0] == v ? edges[e][1] : edges[e][0];
      const auto& next = at[v];
      if (next.size() != 2) break;
      e = next[0] == e ? next[1] : next[0];
    }
    curves.push_back(std::move(curve));
  };
  for (const auto& [v, list] : at)
    if (list.size() != 2)
      for (std::size_t e : list)
        if (!used[e]) walk(e, v);
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (!used[e]) walk(e, edges[e][0]);
  return curves;
}

double point_segment_distance(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double l2 = dot(ab, ab);
  double t = l2 > 0 ? dot(p - a, ab) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * ab));
}

}  // namespace

FeatureAlignment feature_alignment(const TetMesh& input, const CellMesh& output, double feature_angle_degrees,
                                   double tolerance) {
  FeatureAlignment out;
  std::vector<Edge> edges;
  if (!input.tags.edges.empty()) {
    out.tagged = true;
    for (const auto& e : input.tags.edges) edges.push_back(ordered(e[0], e[1]));
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  } else {
    edges = sharp_edges(input, feature_angle_degrees);
  }
  // Hex edges, hashed by the grid cells their grown boxes touch.
  std::vector<Edge> hex_edges;
  {
    const auto& topo = topology(CellType::Hex);
    const CellBlock& hexes = output.block(CellType::Hex);
    std::vector<Edge> all;
    for (std::size_t h = 0; h < hexes.size(); ++h) {
      const Index* c = output.cell(CellType::Hex, h);
      for (int f = 0; f < topo.face_count; ++f)
        for (int k = 0; k < 4; ++k) all.push_back(ordered(c[topo.faces[f].v[k]], c[topo.faces[f].v[(k + 1) % 4]]));
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    hex_edges = std::move(all);
  }
  double mean = 0;
  for (const Edge& e : hex_edges) mean += norm(output.points[e[1]] - output.points[e[0]]);
  const double cell = hex_edges.empty() ? 1 : std::max(mean / static_cast<double>(hex_edges.size()), 4 * tolerance);
  auto key = [&](long i, long j, long k) { return (i * 73856093L) ^ (j * 19349663L) ^ (k * 83492791L); };
  std::unordered_map<long, std::vector<std::size_t>> grid;
  for (std::size_t i = 0; i < hex_edges.size(); ++i) {
    const Vec3 a = output.points[hex_edges[i][0]], b = output.points[hex_edges[i][1]];
    long lo[3], hi[3];
    for (int c = 0; c < 3; ++c) {
      lo[c] = static_cast<long>(std::floor((std::min(a[c], b[c]) - tolerance) / cell));
      hi[c] = static_cast<long>(std::floor((std::max(a[c], b[c]) + tolerance) / cell));
    }
    for (long x = lo[0]; x <= hi[0]; ++x)
      for (long y = lo[1]; y <= hi[1]; ++y)
        for (long z = lo[2]; z <= hi[2]; ++z) grid[key(x, y, z)].push_back(i);
  }
  auto followed_at = [&](Vec3 p, Vec3 dir) {
    auto it = grid.find(key(static_cast<long>(std::floor(p.x / cell)), static_cast<long>(std::floor(p.y / cell)),
                            static_cast<long>(std::floor(p.z / cell))));
    if (it == grid.end()) return false;
    for (std::size_t i : it->second) {
      const Vec3 a = output.points[hex_edges[i][0]], b = output.points[hex_edges[i][1]];
      const double len = norm(b - a);
      if (!(len > 0) || point_segment_distance(p, a, b) > tolerance) continue;
      if (std::fabs(dot(dir, b - a)) >= 0.98 * len) return true;
    }
    return false;
  };
  for (const auto& curve : chain(edges)) {
    double length = 0, followed = 0;
    for (const Edge& e : curve) {
      const Vec3 a = input.points[e[0]], b = input.points[e[1]];
      const double len = norm(b - a);
      if (!(len > 0)) continue;
      const Vec3 dir = (1 / len) * (b - a);
      int hits = 0;
      for (double t : {0.25, 0.5, 0.75}) hits += followed_at(a + t * (b - a), dir) ? 1 : 0;
      length += len;
      followed += len * hits / 3.0;
    }
    if (!(length > 0)) continue;
    ++out.curves;
    out.length += length;
    out.length_followed += followed;
    if (followed >= 0.9 * length) ++out.curves_followed;
  }
  return out;
}

}  // namespace hexgap
