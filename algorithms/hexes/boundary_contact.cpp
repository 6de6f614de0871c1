#include "algorithms/hexes/boundary_contact.h"

#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>

#include "kernel/cells.h"
#include "kernel/contact.h"
#include "kernel/face_key.h"
#include "robust/self_intersection.h"

namespace hexgap {
namespace {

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

}  // namespace

bool hex_touches_facet(const std::vector<Vec3>& pts, const std::array<Index, 8>& hex, const std::vector<Index>& id_of,
                       const PolySurface& boundary, Index facet) {
  const auto& topo = topology(CellType::Hex);
  const Facet& bf = boundary.facets[facet];
  const IndexedFacet g = indexed_facet(boundary, facet);
  for (int f = 0; f < 6; ++f) {
    IndexedFacet q;
    std::array<Index, 4> ids{};
    for (int k = 0; k < 4; ++k) {
      const Index v = hex[topo.faces[f].v[k]];
      q.p[k] = pts[v];
      q.id[k] = ids[k] = id_of[v];
    }
    if (bf.size() == 4 && make_key(ids) == make_key(std::array<Index, 4>{bf.v[0], bf.v[1], bf.v[2], bf.v[3]}))
      continue;  // the boundary quad itself
    if (facets_cross(q, g)) return true;
  }
  return false;
}

std::vector<char> touching_boundary(const std::vector<Vec3>& pts, const std::vector<std::array<Index, 8>>& hexes,
                                    const PolySurface& boundary, const std::vector<Index>& id_of) {
  std::vector<BoxD> hb, bb;
  for (std::size_t h = 0; h < hexes.size(); ++h) hb.push_back(box_of(pts, hexes[h].data(), 8, h));
  for (std::size_t f = 0; f < boundary.facets.size(); ++f)
    bb.push_back(box_of(boundary.points, boundary.facets[f].v.data(), boundary.facets[f].size(), f));
  std::vector<char> touch(hexes.size(), 0);
  CGAL::box_intersection_d(hb.begin(), hb.end(), bb.begin(), bb.end(), [&](const BoxD& a, const BoxD& b) {
    const std::size_t h = a.info();
    if (!touch[h] && hex_touches_facet(pts, hexes[h], id_of, boundary, static_cast<Index>(b.info()))) touch[h] = 1;
  });
  return touch;
}

template <class F>
void BoundaryContacts::for_cells(double x0, double y0, double z0, double x1, double y1, double z1, F&& f) const {
  auto at = [&](double x, double o) { return static_cast<long long>(std::floor((x - o) / cell_)); };
  const long long i0 = at(x0, origin_.x), i1 = at(x1, origin_.x), j0 = at(y0, origin_.y), j1 = at(y1, origin_.y),
                  k0 = at(z0, origin_.z), k1 = at(z1, origin_.z);
  // Beyond the grid's range (a box far larger than the cells): every facet.
  const double cells = double(i1 - i0 + 1) * double(j1 - j0 + 1) * double(k1 - k0 + 1);
  const long long lim = 1LL << 19;
  if (!(cells <= 1e6) || i0 < -lim || j0 < -lim || k0 < -lim || i1 > lim || j1 > lim || k1 > lim) {
    f(-1);
    return;
  }
  for (long long i = i0; i <= i1; ++i)
    for (long long j = j0; j <= j1; ++j)
      for (long long k = k0; k <= k1; ++k) f(((i + (1LL << 20)) << 42) | ((j + (1LL << 20)) << 21) | (k + (1LL << 20)));
}

BoundaryContacts::BoundaryContacts(const PolySurface& boundary, double cell) : boundary_(boundary) {
  BoundingBox box;
  for (const Vec3& p : boundary.points) box.add(p);
  origin_ = box.min;
  // At most 256 cells along the diagonal, so a large facet covers few.
  cell_ = std::max(cell, box.diagonal() / 256);
  if (!(cell_ > 0) || !std::isfinite(cell_)) cell_ = 1;
  for (Index f = 0; f < static_cast<Index>(boundary.facets.size()); ++f) {
    const BoxD b = box_of(boundary.points, boundary.facets[f].v.data(), boundary.facets[f].size(), f);
    for (int c = 0; c < 3; ++c) {
      lo_.push_back(b.min_coord(c));
      hi_.push_back(b.max_coord(c));
    }
    for_cells(b.min_coord(0), b.min_coord(1), b.min_coord(2), b.max_coord(0), b.max_coord(1), b.max_coord(2),
              [&](long long key) { grid_[key].push_back(f); });  // key -1: the facets too large to bin
  }
}

std::vector<char> BoundaryContacts::touching(const std::vector<Vec3>& pts,
                                             const std::vector<std::array<Index, 8>>& hexes,
                                             const std::vector<Index>& id_of) const {
  std::vector<char> touch(hexes.size(), 0);
  std::vector<Index> near;
  for (std::size_t h = 0; h < hexes.size(); ++h) {
    const BoxD b = box_of(pts, hexes[h].data(), 8, h);
    near.clear();
    for_cells(b.min_coord(0), b.min_coord(1), b.min_coord(2), b.max_coord(0), b.max_coord(1), b.max_coord(2),
              [&](long long key) {
                if (key == -1) {
                  for (Index f = 0; f < static_cast<Index>(boundary_.facets.size()); ++f) near.push_back(f);
                  return;
                }
                auto it = grid_.find(key);
                if (it != grid_.end()) near.insert(near.end(), it->second.begin(), it->second.end());
              });
    if (auto big = grid_.find(-1); big != grid_.end()) near.insert(near.end(), big->second.begin(), big->second.end());
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    auto overlaps = [&](Index f) {
      for (int c = 0; c < 3; ++c)
        if (lo_[3 * f + c] > b.max_coord(c) || hi_[3 * f + c] < b.min_coord(c)) return false;
      return true;
    };
    for (Index f : near)
      if (overlaps(f) && hex_touches_facet(pts, hexes[h], id_of, boundary_, f)) {
        touch[h] = 1;
        break;
      }
  }
  return touch;
}

}  // namespace hexgap
