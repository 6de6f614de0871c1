#include "algorithms/fill/pyramids.h"

#include <algorithm>
#include <set>
#include <unordered_map>

#include "kernel/cells.h"
#include "kernel/check.h"
#include "kernel/exact_volume.h"
#include "kernel/face_key.h"
#include "kernel/predicates.h"
#include "robust/self_intersection.h"

namespace hexgap {

bool positive_pyramid(const std::vector<Vec3>& p, const std::array<Index, 5>& y) {
  const CellTopology& topo = topology(CellType::Pyramid);
  for (int c = 0; c < topo.corner_tet_count; ++c) {
    const auto& ct = topo.corner_tets[c];
    if (orient3d(p[y[ct[0]]], p[y[ct[1]]], p[y[ct[2]]], p[y[ct[3]]]) != Sign::Positive) return false;
  }
  return true;
}

TetPairPyramids pyramids_from_tet_pairs(CellMesh& m, int hybrid_ref) {
  TetPairPyramids out;
  CellBlock& tets = m.block(CellType::Tet);
  const std::size_t nt = tets.size();
  // Each triangle face of a tet: the tet and its opposite vertex.
  std::unordered_map<FaceKey, std::vector<std::pair<Index, Index>>, FaceKeyHash> tets_on;
  const CellTopology& tt = topology(CellType::Tet);
  for (std::size_t t = 0; t < nt; ++t) {
    const Index* v = m.cell(CellType::Tet, t);
    for (int f = 0; f < 4; ++f) {
      std::array<Index, 3> tri{};
      for (int k = 0; k < 3; ++k) tri[k] = v[tt.faces[f].v[k]];
      Index opposite = kNone;
      for (int k = 0; k < 4; ++k)
        if (std::find(tri.begin(), tri.end(), v[k]) == tri.end()) opposite = v[k];
      tets_on[make_key(tri)].push_back({static_cast<Index>(t), opposite});
    }
  }
  auto only_tet = [&](const std::array<Index, 3>& tri, std::pair<Index, Index>& found) {
    auto it = tets_on.find(make_key(tri));
    if (it == tets_on.end() || it->second.size() != 1) return false;
    found = it->second[0];
    return true;
  };
  std::vector<char> gone(nt, 0), quad_gone(m.quads.size(), 0);
  std::vector<std::array<Index, 5>> made;
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    if (m.quad_refs[q] != hybrid_ref) continue;
    const auto& b = m.quads[q];
    // Either diagonal: the void's tets use one of them.
    for (int d = 0; d < 2; ++d) {
      const std::array<Index, 3> t1 =
          d == 0 ? std::array<Index, 3>{b[0], b[1], b[2]} : std::array<Index, 3>{b[0], b[1], b[3]};
      const std::array<Index, 3> t2 =
          d == 0 ? std::array<Index, 3>{b[0], b[2], b[3]} : std::array<Index, 3>{b[1], b[2], b[3]};
      std::pair<Index, Index> a, c;
      if (!only_tet(t1, a) || !only_tet(t2, c)) continue;
      if (a.first == c.first || a.second != c.second || gone[a.first] || gone[c.first]) continue;
      const std::array<Index, 5> y{b[0], b[1], b[2], b[3], a.second};
      if (!positive_pyramid(m.points, y)) continue;
      gone[a.first] = gone[c.first] = 1;
      quad_gone[q] = 1;
      made.push_back(y);
      for (Index t : {a.first, c.first}) {
        const Index* v = m.cell(CellType::Tet, t);
        out.volume += tet_volume(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]);
      }
      break;
    }
  }
  if (made.empty()) return out;
  CellBlock kept;
  for (std::size_t t = 0; t < nt; ++t) {
    if (gone[t]) continue;
    const Index* v = m.cell(CellType::Tet, t);
    kept.vertices.insert(kept.vertices.end(), v, v + 4);
    kept.refs.push_back(tets.refs[t]);
  }
  tets = std::move(kept);
  for (const auto& y : made) m.add_cell(CellType::Pyramid, y.data(), 1);
  std::vector<std::array<Index, 4>> quads;
  std::vector<int> refs;
  for (std::size_t q = 0; q < m.quads.size(); ++q)
    if (!quad_gone[q]) {
      quads.push_back(m.quads[q]);
      refs.push_back(m.quad_refs[q]);
    }
  m.quads = std::move(quads);
  m.quad_refs = std::move(refs);
  out.pyramids = made.size();
  return out;
}

PyramidLayer add_pyramids(const VoidBoundary& v) {
  PyramidLayer out;
  const PolySurface& s = v.surface;
  // Candidates: one pyramid per interface quad. The void's quads are reversed
  // hex faces, so the hex-side quad (its base, apex on the void side) is the reverse.
  std::vector<std::size_t> quad_facets;
  std::vector<std::array<Index, 5>> cand;
  std::vector<Vec3> points = s.points;
  std::vector<Vec3> centre, step;  // apex = centre + step / 2^level
  for (std::size_t f = 0; f < s.facets.size(); ++f) {
    const Facet& F = s.facets[f];
    if (F.size() != 4 || v.hex_owner[f] == kNone) continue;           // only hex faces of the interface
    const std::array<Index, 4> base{F.v[3], F.v[2], F.v[1], F.v[0]};  // outward from the hex
    Vec3 c{0, 0, 0};
    double edge = 0;
    for (int k = 0; k < 4; ++k) {
      c = c + 0.25 * points[base[k]];
      edge += 0.25 * norm(points[base[(k + 1) % 4]] - points[base[k]]);
    }
    Vec3 n = cross(points[base[2]] - points[base[0]], points[base[3]] - points[base[1]]);
    const double len = norm(n);
    if (!(len > 0)) continue;
    const Vec3 apex = c + (edge / (3.0 * len)) * n;
    if (!is_finite(apex)) continue;
    centre.push_back(c);
    step.push_back((edge / (3.0 * len)) * n);
    const Index a = static_cast<Index>(points.size());
    points.push_back(apex);
    const std::array<Index, 5> y{base[0], base[1], base[2], base[3], a};
    if (!positive_pyramid(points, y)) {
      centre.pop_back();
      step.pop_back();
      continue;
    }
    quad_facets.push_back(f);
    cand.push_back(y);
  }
  // A blamed pyramid is first flattened (apex height halved, up to kLevels
  // times), then removed: each round changes at least one pyramid for good.
  constexpr int kLevels = 3;
  std::vector<int> level(cand.size(), 0);
  // Remove conflicting pyramids until the void boundary has no crossing.
  std::vector<char> alive(cand.size(), 1);
  const std::size_t bound = (kLevels + 1) * cand.size() + 2;
  for (;;) {
    ++out.rounds;
    HEXGAP_CHECK_MSG(out.rounds <= bound, "pyramid conflict rounds exceeded their bound");
    PolySurface t;
    t.points = points;
    std::vector<Index> owner;      // pyramid of each facet, kNone for others
    std::vector<Index> hex_owner;  // as VoidSurface::hex_owner
    std::set<std::size_t> replaced;
    for (std::size_t p = 0; p < cand.size(); ++p)
      if (alive[p]) replaced.insert(quad_facets[p]);
    for (std::size_t f = 0; f < s.facets.size(); ++f)
      if (!replaced.count(f)) {
        t.facets.push_back(s.facets[f]);
        owner.push_back(kNone);
        hex_owner.push_back(v.hex_owner[f]);
      }
    for (std::size_t p = 0; p < cand.size(); ++p) {
      if (!alive[p]) continue;
      const auto& y = cand[p];
      for (int k = 0; k < 4; ++k) {  // side triangles, oriented out of the void (into the pyramid)
        t.facets.push_back(Facet::triangle(y[(k + 1) % 4], y[k], y[4]));
        owner.push_back(static_cast<Index>(p));
        hex_owner.push_back(v.hex_owner[quad_facets[p]]);
      }
    }
    std::set<Index> blamed;
    const auto pairs = intersecting_facet_pairs(t);
    for (auto [a, b] : pairs) {
      for (Index f : {a, b})
        if (owner[f] != kNone) blamed.insert(owner[f]);
    }
    if (pairs.empty()) {
      out.void_surface = v;
      out.void_surface.surface = std::move(t);
      out.void_surface.hex_owner = std::move(hex_owner);
      break;
    }
    if (blamed.empty()) {  // not caused by a pyramid: drop them all (the bare void was checked)
      std::fill(alive.begin(), alive.end(), 0);
      continue;
    }
    for (Index p : blamed) {
      if (level[p] < kLevels) {
        ++level[p];
        points[cand[p][4]] = centre[p] + std::ldexp(1.0, -level[p]) * step[p];
        if (positive_pyramid(points, cand[p])) continue;
      }
      alive[p] = 0;
    }
  }
  for (std::size_t p = 0; p < cand.size(); ++p)
    if (alive[p]) out.pyramids.push_back(cand[p]);
  out.kept_hybrid = v.interface_quads - out.pyramids.size();
  out.void_surface.interface_quads = out.kept_hybrid;
  return out;
}

}  // namespace hexgap
