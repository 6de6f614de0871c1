#include "algorithms/models/builtin_part.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "kernel/check.h"

namespace hexgap {
namespace {

struct RingPoint {
  double angle, x, y;
};

// Outer ring: the rays of the hole's vertices projected on the rectangle, plus
// its four corners, sorted by angle in [0, 2 pi).
std::vector<RingPoint> outer_ring(const BlockWithHole& p) {
  std::vector<RingPoint> ring;
  const double two_pi = 2 * M_PI;
  for (int i = 0; i < p.segments; ++i) {
    double a = two_pi * i / p.segments, c = std::cos(a), s = std::sin(a);
    double tx = std::fabs(c) > 0 ? p.half_x / std::fabs(c) : HUGE_VAL;
    double ty = std::fabs(s) > 0 ? p.half_y / std::fabs(s) : HUGE_VAL;
    RingPoint r{a, 0, 0};
    if (tx <= ty) {
      r.x = c > 0 ? p.half_x : -p.half_x;  // exactly on the side plane
      r.y = tx * s;
    } else {
      r.x = ty * c;
      r.y = s > 0 ? p.half_y : -p.half_y;
    }
    ring.push_back(r);
  }
  for (int k = 0; k < 4; ++k) {
    double x = (k == 0 || k == 3) ? p.half_x : -p.half_x, y = k < 2 ? p.half_y : -p.half_y;
    double a = std::atan2(y, x);
    if (a < 0) a += two_pi;
    ring.push_back({a, x, y});
  }
  std::sort(ring.begin(), ring.end(), [](const RingPoint& a, const RingPoint& b) { return a.angle < b.angle; });
  for (std::size_t i = 1; i < ring.size(); ++i)
    HEXGAP_CHECK_MSG(!(ring[i].x == ring[i - 1].x && ring[i].y == ring[i - 1].y),
                     "a hole ray hits a block corner: change segments");
  return ring;
}

}  // namespace

PolySurface make_block_with_hole(const BlockWithHole& p) {
  HEXGAP_CHECK(p.segments >= 8 && p.hole_radius > 0 && p.hole_radius < std::min(p.half_x, p.half_y) && p.height > 0);
  const std::vector<RingPoint> outer = outer_ring(p);
  const int K = static_cast<int>(outer.size()), N = p.segments;
  const double seg = 2 * M_PI * p.hole_radius / N;
  const int layers = std::max(1, static_cast<int>(std::lround(p.height / (2 * seg))));

  PolySurface s;
  std::vector<std::vector<Index>> O(layers + 1), I(layers + 1);
  for (int l = 0; l <= layers; ++l) {
    double z = l == layers ? p.height : p.height * l / layers;
    for (const RingPoint& r : outer) {
      O[l].push_back(static_cast<Index>(s.points.size()));
      s.points.push_back({r.x, r.y, z});
    }
    for (int i = 0; i < N; ++i) {
      double a = 2 * M_PI * i / N;
      I[l].push_back(static_cast<Index>(s.points.size()));
      s.points.push_back({p.hole_radius * std::cos(a), p.hole_radius * std::sin(a), z});
    }
  }
  auto quad = [&](Index a, Index b, Index c, Index d) {
    s.facets.push_back(Facet::triangle(a, b, c));
    s.facets.push_back(Facet::triangle(a, c, d));
  };
  // Caps: zip the hole polygon and the outer ring by angle (both star-shaped
  // around the axis, so the triangles tile the annulus). Top faces +z.
  for (int cap = 0; cap < 2; ++cap) {
    const int l = cap == 0 ? layers : 0;
    int i = 0, j = 0;
    while (i < N || j < K) {
      double next_inner = i < N ? 2 * M_PI * (i + 1) / N : HUGE_VAL;
      double next_outer = j < K ? (j + 1 < K ? outer[j + 1].angle : 2 * M_PI) : HUGE_VAL;
      Index a = I[l][i % N], b = O[l][j % K], c;
      if (next_inner <= next_outer) {
        c = I[l][(i + 1) % N];
        ++i;
      } else {
        c = O[l][(j + 1) % K];
        ++j;
      }
      if (cap == 0)
        s.facets.push_back(Facet::triangle(a, b, c));
      else
        s.facets.push_back(Facet::triangle(a, c, b));
    }
  }
  for (int l = 0; l < layers; ++l) {
    for (int j = 0; j < K; ++j) quad(O[l][j], O[l][(j + 1) % K], O[l + 1][(j + 1) % K], O[l + 1][j]);
    for (int i = 0; i < N; ++i) quad(I[l][i], I[l + 1][i], I[l + 1][(i + 1) % N], I[l][(i + 1) % N]);
  }
  return s;
}

double block_with_hole_volume(const BlockWithHole& p) {
  // Block minus the regular N-gon prism inscribed in the hole circle.
  double polygon = 0.5 * p.segments * p.hole_radius * p.hole_radius * std::sin(2 * M_PI / p.segments);
  return (4 * p.half_x * p.half_y - polygon) * p.height;
}

}  // namespace hexgap
