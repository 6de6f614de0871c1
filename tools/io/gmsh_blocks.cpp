#include "tools/io/gmsh_blocks.h"

#include <algorithm>
#include <tuple>

#include "tools/io/node_order.h"

namespace hexgap::io {

int gmsh_node_count(int type) {
  switch (type) {
    case 1:
      return 2;
    case 2:
      return 3;
    case 3:
      return 4;
    case 4:
      return 4;
    case 5:
      return 8;
    case 6:
      return 6;
    case 7:
      return 5;
    case 15:
      return 1;
    default:
      return -1;
  }
}

std::string unsupported_gmsh_type(int type) {
  return "unsupported element type " + std::to_string(type) +
         " (only first-order points, lines, triangles, quads, tets, hexes, prisms, pyramids)";
}

namespace {
CellType cell_type_of(int gmsh_type) {
  return gmsh_type == 4   ? CellType::Tet
         : gmsh_type == 5 ? CellType::Hex
         : gmsh_type == 6 ? CellType::Prism
                          : CellType::Pyramid;
}
}  // namespace

void add_gmsh_element(CellMesh& m, int type, const std::vector<Index>& v, int ref) {
  switch (type) {
    case 15:
      m.corners.push_back(v[0]);
      m.corner_refs.push_back(ref);
      break;
    case 1:
      m.edges.push_back({v[0], v[1]});
      m.edge_refs.push_back(ref);
      break;
    case 2:
      m.triangles.push_back({v[0], v[1], v[2]});
      m.triangle_refs.push_back(ref);
      break;
    case 3:
      m.quads.push_back({v[0], v[1], v[2], v[3]});
      m.quad_refs.push_back(ref);
      break;
    default: {
      const CellType t = cell_type_of(type);
      long long in[8] = {}, out[8] = {};
      for (int k = 0; k < vertex_count(t); ++k) in[k] = v[k];
      permute_nodes(Format::Gmsh, t, in, out);
      Index c[8];
      for (int k = 0; k < vertex_count(t); ++k) c[k] = static_cast<Index>(out[k]);
      m.add_cell(t, c, ref);
    }
  }
}

GmshPlan plan_gmsh_blocks(const CellMesh& m) {
  GmshPlan plan;
  std::map<std::tuple<int, int, int>, std::size_t> find;
  auto block_for = [&](int dim, int type, int ref) -> GmshBlock& {
    const auto key = std::make_tuple(dim, type, ref);
    auto it = find.find(key);
    if (it != find.end()) return plan.blocks[it->second];
    find[key] = plan.blocks.size();
    plan.blocks.push_back({dim, type, ref, {}});
    return plan.blocks.back();
  };
  auto ref_at = [](const std::vector<int>& r, std::size_t i) { return i < r.size() ? r[i] : 0; };
  for (std::size_t i = 0; i < m.corners.size(); ++i)
    block_for(0, 15, ref_at(m.corner_refs, i)).elems.push_back(&m.corners[i]);
  for (std::size_t i = 0; i < m.edges.size(); ++i)
    block_for(1, 1, ref_at(m.edge_refs, i)).elems.push_back(m.edges[i].data());
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    block_for(2, 2, ref_at(m.triangle_refs, i)).elems.push_back(m.triangles[i].data());
  for (std::size_t i = 0; i < m.quads.size(); ++i)
    block_for(2, 3, ref_at(m.quad_refs, i)).elems.push_back(m.quads[i].data());
  const int gtype[kCellTypeCount] = {4, 7, 6, 5};
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    const CellType t = static_cast<CellType>(ti);
    for (std::size_t i = 0; i < m.block(t).size(); ++i)
      block_for(3, gtype[ti], m.block(t).refs[i]).elems.push_back(m.cell(t, i));
  }
  for (const GmshBlock& b : plan.blocks) {
    if (!plan.entity.count({b.dim, b.ref})) plan.entity[{b.dim, b.ref}] = ++plan.entity_count[b.dim];
    plan.element_count += static_cast<long long>(b.elems.size());
  }
  for (const Vec3& p : m.points) plan.box.add(p);
  if (plan.box.empty()) plan.box.add(Vec3{0, 0, 0});
  return plan;
}

void gmsh_element_nodes(const GmshBlock& b, const Index* e, long long* out) {
  const int nn = gmsh_node_count(b.type);
  long long in[8];
  for (int k = 0; k < nn; ++k) in[k] = e[k];
  if (b.dim == 3)
    permute_nodes(Format::Gmsh, cell_type_of(b.type), in, out);
  else
    std::copy(in, in + nn, out);
}

}  // namespace hexgap::io
