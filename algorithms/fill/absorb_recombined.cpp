#include "algorithms/fill/absorb_recombined.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

#include "kernel/check.h"
#include "kernel/face_key.h"
#include "robust/self_intersection.h"
#include "robust/surface_topology.h"

namespace hexgap {
namespace {

// The facets of `vs` that make it no valid void boundary: topology problems,
// both facets of each crossing pair, and a hex quad whose three corners are
// also a triangle of the surface (a void of no thickness between them).
std::vector<Index> problem_facets(const VoidSurface& vs) {
  std::vector<Index> problems = analyse_surface_topology(vs.surface, 0).problem_facets;
  for (auto [a, b] : intersecting_facet_pairs(vs.surface)) {
    problems.push_back(a);
    problems.push_back(b);
  }
  for (auto [quad, triangle] : flat_hex_quad_triangles(vs)) {
    problems.push_back(quad);
    problems.push_back(triangle);
  }
  return problems;
}

}  // namespace

AbsorbedHexes absorb_recombined(const PolySurface& quad_boundary, const HexExtraction& extracted, const VoidBoundary& v,
                                const FilledMesh& filled) {
  AbsorbedHexes out;
  out.hexes = extracted;
  HexExtraction& ex = out.hexes;
  const std::size_t first = ex.hexes.size();
  ex.hex_ref.assign(first, 1);
  ex.boundary_vertex.resize(ex.points.size(), kNone);
  // Each corner as a hex point: v's hex points are the extracted ones, v's
  // other points are the quad-dominant boundary's (anchored there), and the
  // interior points are new.
  const Index n = static_cast<Index>(v.surface.points.size());
  std::unordered_map<Index, Index> point_of;
  auto hex_point = [&](Index c) {
    if (c >= v.hex_offset && c < n) return c - v.hex_offset;
    auto it = point_of.find(c);
    if (it != point_of.end()) return it->second;
    const Index id = static_cast<Index>(ex.points.size());
    ex.points.push_back(c < n ? v.surface.points[c] : filled.recombined_points[c - n]);
    ex.boundary_vertex.push_back(c < v.hex_offset ? c : kNone);
    point_of.emplace(c, id);
    return id;
  };
  for (const auto& h : filled.recombined) {
    std::array<Index, 8> w{};
    for (int k = 0; k < 8; ++k) w[k] = hex_point(h[k]);
    ex.hexes.push_back(w);
    ex.hex_ref.push_back(kRecombinedHexRef);
  }
  out.offered = filled.recombined.size();
  // Recombined hexes blamed by the new void's problems are removed, each
  // round at least one: rounds <= offered + 1.
  out.round_bound = out.offered + 1;
  for (;;) {
    ++out.rounds;
    HEXGAP_CHECK_MSG(out.rounds <= out.round_bound, "absorbed hex rounds exceeded their bound");
    const VoidSurface vs = combine_boundary_and_hexes(quad_boundary, ex.points, ex.boundary_vertex, ex.hexes);
    const std::vector<Index> problems = problem_facets(vs);
    if (problems.empty()) break;
    // As few as possible per round (a pinch between two hexes needs one of
    // them gone): one recombined owner per non-manifold edge; without such
    // edges, one per cluster of problem facets (facets sharing a vertex).
    auto recombined_owner = [&](Index f) {
      const Index h = vs.hex_owner[f];
      return h != kNone && static_cast<std::size_t>(h) >= first ? h : kNone;
    };
    std::set<Index> blamed;
    std::map<std::array<Index, 2>, std::vector<Index>> facets_of_edge;
    for (Index f = 0; f < static_cast<Index>(vs.surface.facets.size()); ++f) {
      const Facet& F = vs.surface.facets[f];
      for (int k = 0; k < F.size(); ++k) {
        const Index a = F.v[k], b = F.v[(k + 1) % F.size()];
        facets_of_edge[{std::min(a, b), std::max(a, b)}].push_back(f);
      }
    }
    for (const auto& [edge, facets] : facets_of_edge) {
      if (facets.size() <= 2) continue;
      Index worst = kNone;  // the last recombined, so the worst-shaped (recombine.h: best first); kNone < any index
      for (Index f : facets) worst = std::max(worst, recombined_owner(f));
      if (worst != kNone) blamed.insert(worst);
    }
    if (blamed.empty()) {
      std::set<Index> handled;
      for (Index f : problems) {
        const Index h = recombined_owner(f);
        if (h == kNone) continue;
        const Facet& F = vs.surface.facets[f];
        bool seen = false;
        for (int k = 0; k < F.size(); ++k) seen = seen || handled.count(F.v[k]);
        if (seen) continue;
        blamed.insert(h);
        for (int k = 0; k < F.size(); ++k) handled.insert(F.v[k]);
      }
    }
    if (blamed.empty()) {  // problems on facets no recombined hex owns: the hexes sharing a vertex with them
      std::set<Index> vertices;
      for (Index f : problems)
        for (int k = 0; k < vs.surface.facets[f].size(); ++k) vertices.insert(vs.surface.facets[f].v[k]);
      for (std::size_t h = first; h < ex.hexes.size(); ++h)
        for (Index p : ex.hexes[h])
          if (vertices.count(vs.hex_point_id[p])) blamed.insert(static_cast<Index>(h));
    }
    if (blamed.empty()) {  // not the recombined hexes' doing: give them all back
      for (std::size_t h = first; h < ex.hexes.size(); ++h) blamed.insert(static_cast<Index>(h));
      if (blamed.empty()) break;  // cannot happen: the extracted hexes' void was valid
    }
    std::vector<std::array<Index, 8>> kept(ex.hexes.begin(), ex.hexes.begin() + static_cast<std::ptrdiff_t>(first));
    for (std::size_t h = first; h < ex.hexes.size(); ++h)
      if (!blamed.count(static_cast<Index>(h))) kept.push_back(ex.hexes[h]);
    ex.hexes = std::move(kept);
    ex.hex_ref.assign(ex.hexes.size(), kRecombinedHexRef);
    std::fill(ex.hex_ref.begin(), ex.hex_ref.begin() + static_cast<std::ptrdiff_t>(first), 1);
  }
  out.kept = ex.hexes.size() - first;
  return out;
}

}  // namespace hexgap
