// Internal to tools/io: what the ASCII and binary Gmsh 4.1 codes share. The
// element types hexgap reads and writes (first order only), the node table,
// and the writer's plan: one element block per (dimension, type, ref), one
// entity per (dimension, ref) whose physical tag is named "hexgap ref R".
#pragma once
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "kernel/cell_mesh.h"
#include "kernel/vec3.h"

namespace hexgap::io {

// Nodes of a Gmsh element type: 1 line, 2 triangle, 3 quad, 4 tet, 5 hex,
// 6 prism, 7 pyramid, 15 point; -1 for any other type.
int gmsh_node_count(int type);
// The message for a type gmsh_node_count refuses.
std::string unsupported_gmsh_type(int type);

// Adds one element whose nodes `v` are in Gmsh's order (types as above).
void add_gmsh_element(CellMesh& m, int type, const std::vector<Index>& v, int ref);

// (dimension, entity or physical tag) -> tag or ref.
using GmshTagMap = std::map<std::pair<int, int>, int>;

struct GmshNodeTable {
  std::unordered_map<long long, Index> index_of;
  // The vertex of node `tag`, -1 when no node has it.
  Index find(long long tag) const {
    auto it = index_of.find(tag);
    return it == index_of.end() ? -1 : it->second;
  }
};

struct GmshBlock {
  int dim, type, ref;
  std::vector<const Index*> elems;  // into the mesh, hexgap's node order
};
struct GmshPlan {
  std::vector<GmshBlock> blocks;
  GmshTagMap entity;  // (dim, ref) -> entity tag, equal to its physical tag
  int entity_count[4] = {0, 0, 0, 0};
  BoundingBox box;
  long long element_count = 0;
};
GmshPlan plan_gmsh_blocks(const CellMesh& m);

// An element's 0-based vertex numbers in Gmsh's order.
void gmsh_element_nodes(const GmshBlock& b, const Index* e, long long* out);

}  // namespace hexgap::io
