#include "algorithms/void/void_surface.h"

#include <algorithm>
#include <unordered_map>

#include "kernel/cells.h"
#include "kernel/face_key.h"

namespace hexgap {

std::vector<std::pair<Index, Index>> flat_hex_quad_triangles(const VoidSurface& vs) {
  std::vector<std::pair<Index, Index>> out;
  std::unordered_map<FaceKey, Index, FaceKeyHash> hex_face_corners;
  for (Index f = 0; f < static_cast<Index>(vs.surface.facets.size()); ++f) {
    const Facet& F = vs.surface.facets[f];
    if (vs.hex_owner[f] == kNone || F.size() != 4) continue;
    for (int skip = 0; skip < 4; ++skip) {
      std::array<Index, 3> t{};
      for (int k = 0, m = 0; k < 4; ++k)
        if (k != skip) t[m++] = F.v[k];
      hex_face_corners.emplace(make_key(t), f);
    }
  }
  if (hex_face_corners.empty()) return out;
  for (Index f = 0; f < static_cast<Index>(vs.surface.facets.size()); ++f) {
    const Facet& F = vs.surface.facets[f];
    if (F.size() != 3) continue;
    auto it = hex_face_corners.find(make_key(std::array<Index, 3>{F.v[0], F.v[1], F.v[2]}));
    if (it != hex_face_corners.end()) out.push_back({it->second, f});
  }
  return out;
}

VoidSurface combine_boundary_and_hexes(const PolySurface& q, const std::vector<Vec3>& hex_points,
                                       const std::vector<Index>& boundary_vertex,
                                       const std::vector<std::array<Index, 8>>& hexes) {
  VoidSurface out;
  out.surface.points = q.points;
  out.hex_offset = static_cast<Index>(q.points.size());
  out.surface.points.insert(out.surface.points.end(), hex_points.begin(), hex_points.end());
  out.hex_point_id.resize(hex_points.size());
  for (std::size_t i = 0; i < hex_points.size(); ++i) {
    const Index b = i < boundary_vertex.size() ? boundary_vertex[i] : kNone;
    out.hex_point_id[i] = b != kNone ? b : out.hex_offset + static_cast<Index>(i);
  }
  // Hex faces used once, in surface ids, in the order of their keys (every
  // face sorted once: cheaper than a map, and the same order).
  struct HexFace {
    FaceKey key;
    Index hex;
    std::array<Index, 4> ids;
  };
  const auto& topo = topology(CellType::Hex);
  std::vector<HexFace> all;
  all.reserve(6 * hexes.size());
  for (Index h = 0; h < static_cast<Index>(hexes.size()); ++h)
    for (int f = 0; f < 6; ++f) {
      std::array<Index, 4> ids{};
      for (int k = 0; k < 4; ++k) ids[k] = out.hex_point_id[hexes[h][topo.faces[f].v[k]]];
      all.push_back({make_key(ids), h, ids});
    }
  std::sort(all.begin(), all.end(), [](const HexFace& a, const HexFace& b) { return a.key < b.key; });
  std::vector<const HexFace*> once;
  out.hex_shared_faces.assign(hexes.size(), 6);
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i + 1;
    while (j < all.size() && all[j].key == all[i].key) ++j;
    if (j == i + 1) {
      once.push_back(&all[i]);
      --out.hex_shared_faces[all[i].hex];
    }
    i = j;
  }
  std::unordered_map<FaceKey, Index, FaceKeyHash> q_quads;
  for (Index f = 0; f < static_cast<Index>(q.facets.size()); ++f)
    if (q.facets[f].size() == 4) {
      const Facet& F = q.facets[f];
      q_quads[make_key(std::array<Index, 4>{F.v[0], F.v[1], F.v[2], F.v[3]})] = f;
    }
  out.covered_quad.assign(q.facets.size(), 0);
  std::vector<const HexFace*> interface_faces;  // used once, and no quad of Q cancels them
  for (const HexFace* e : once) {
    auto it = q_quads.find(e->key);
    if (it != q_quads.end())
      out.covered_quad[it->second] = 1;
    else
      interface_faces.push_back(e);
  }
  for (Index f = 0; f < static_cast<Index>(q.facets.size()); ++f)
    if (!out.covered_quad[f]) {
      out.surface.facets.push_back(q.facets[f]);
      out.hex_owner.push_back(kNone);
    }
  for (const HexFace* e : interface_faces) {
    const auto& v = e->ids;
    out.surface.facets.push_back(Facet::quad(v[3], v[2], v[1], v[0]));
    out.hex_owner.push_back(e->hex);
    ++out.interface_quads;
  }
  return out;
}

}  // namespace hexgap
