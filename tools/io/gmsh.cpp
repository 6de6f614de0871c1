// Gmsh .msh ASCII, versions 2.2 and 4.1 (read), 4.1 (write; every block has a
// physical tag named "hexgap ref R", mapped back to R on reading). Element types
// 1 line, 2 triangle, 3 quad, 4 tet, 5 hex, 6 prism, 7 pyramid, 15 point;
// first-order only. Refs: the physical tag when there is one, else the
// elementary (entity) tag. Node orders equal kernel/cells.h.
#include <algorithm>
#include <map>
#include <unordered_map>

#include "tools/io/formats.h"
#include "tools/io/node_order.h"
#include "tools/io/text_scanner.h"
#include "tools/io/text_writer.h"

namespace hexgap::io {
namespace {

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

struct NodeTable {
  std::unordered_map<long long, Index> index_of;
  Index find(TextScanner& sc, long long tag) const {
    auto it = index_of.find(tag);
    if (it == index_of.end()) sc.fail("element refers to node " + std::to_string(tag) + ", which is not defined");
    return it->second;
  }
};

void add_element(TextScanner& sc, CellMesh& m, int type, const std::vector<Index>& v, int ref) {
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
      CellType t = type == 4   ? CellType::Tet
                   : type == 5 ? CellType::Hex
                   : type == 6 ? CellType::Prism
                               : CellType::Pyramid;
      long long in[8] = {}, out[8] = {};
      for (int k = 0; k < vertex_count(t); ++k) in[k] = v[k];
      permute_nodes(Format::Gmsh, t, in, out);
      Index c[8];
      for (int k = 0; k < vertex_count(t); ++k) c[k] = static_cast<Index>(out[k]);
      m.add_cell(t, c, ref);
      (void)sc;
    }
  }
}

// hexgap writes every block with a physical tag (meshio needs all or none)
// and names it "hexgap ref R" so that any ref, 0 and negative included, reads back.
void read_physical_names(TextScanner& sc, std::map<std::pair<int, int>, int>& named) {
  long long n = sc.integer_in("physical name count", 0, 100000000);
  for (long long i = 0; i < n; ++i) {
    int dim = static_cast<int>(sc.integer_in("physical dimension", 0, 3));
    int tag = static_cast<int>(sc.integer("physical tag"));
    std::vector<std::string_view> rest = sc.rest_of_line();
    std::string name;
    for (auto t : rest) name += (name.empty() ? "" : " ") + std::string(t);
    const std::string prefix = "\"hexgap ref ";
    long long ref;
    if (name.size() > prefix.size() + 1 && name.compare(0, prefix.size(), prefix) == 0 && name.back() == '"' &&
        parse_integer(std::string_view(name).substr(prefix.size(), name.size() - prefix.size() - 1), ref) &&
        ref >= -2147483647LL && ref <= 2147483647LL)
      named[{dim, tag}] = static_cast<int>(ref);
  }
  sc.expect("$EndPhysicalNames");
}

// Refs read as physical tags are mapped through the "hexgap ref R" names.
void apply_named_refs(CellMesh& m, const std::map<std::pair<int, int>, int>& named) {
  auto map = [&](int dim, std::vector<int>& refs) {
    for (int& r : refs) {
      auto it = named.find({dim, r});
      if (it != named.end()) r = it->second;
    }
  };
  map(0, m.corner_refs);
  map(1, m.edge_refs);
  map(2, m.triangle_refs);
  map(2, m.quad_refs);
  for (auto& b : m.cells) map(3, b.refs);
}

void skip_section(TextScanner& sc, const std::string& name) {
  std::string end = "$End" + name.substr(1);
  while (sc.token(("'" + end + "'").c_str()) != end) {}
}

void read_nodes_22(TextScanner& sc, CellMesh& m, NodeTable& nodes) {
  long long n = sc.integer_in("node count", 0, 2000000000);
  sc.check_count_fits(n, 8, "nodes");
  m.points.reserve(static_cast<std::size_t>(n));
  for (long long i = 0; i < n; ++i) {
    long long tag = sc.integer("node tag");
    Vec3 p{sc.coordinate("x"), sc.coordinate("y"), sc.coordinate("z")};
    if (!nodes.index_of.emplace(tag, static_cast<Index>(m.points.size())).second)
      sc.fail("node " + std::to_string(tag) + " is defined twice");
    m.points.push_back(p);
  }
  sc.expect("$EndNodes");
}

void read_elements_22(TextScanner& sc, CellMesh& m, const NodeTable& nodes) {
  long long n = sc.integer_in("element count", 0, 2000000000);
  sc.check_count_fits(n, 8, "elements");
  std::vector<Index> v;
  for (long long i = 0; i < n; ++i) {
    sc.integer("element tag");
    int type = static_cast<int>(sc.integer("element type"));
    int nn = gmsh_node_count(type);
    if (nn < 0)
      sc.fail("unsupported element type " + std::to_string(type) +
              " (only first-order points, lines, triangles, quads, tets, hexes, prisms, pyramids)");
    long long ntags = sc.integer_in("tag count", 0, 100);
    int ref = 0;
    for (long long k = 0; k < ntags; ++k) {
      long long t = sc.integer("tag");
      if (k == 0) ref = static_cast<int>(t);
    }
    v.resize(static_cast<std::size_t>(nn));
    for (int k = 0; k < nn; ++k) v[k] = nodes.find(sc, sc.integer("node tag"));
    add_element(sc, m, type, v, ref);
  }
  sc.expect("$EndElements");
}

// $Entities of 4.1: map (dim, tag) -> first physical tag.
void read_entities_41(TextScanner& sc, std::map<std::pair<int, int>, int>& physical) {
  long long counts[4];
  for (auto& c : counts) c = sc.integer_in("entity count", 0, 100000000);
  for (int dim = 0; dim < 4; ++dim) {
    for (long long e = 0; e < counts[dim]; ++e) {
      int tag = static_cast<int>(sc.integer("entity tag"));
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) sc.real("bounding box");
      long long np = sc.integer_in("physical tag count", 0, 100000);
      for (long long k = 0; k < np; ++k) {
        int ph = static_cast<int>(sc.integer("physical tag"));
        if (k == 0) physical[{dim, tag}] = ph;
      }
      if (dim > 0) {
        long long nb = sc.integer_in("bounding entity count", 0, 100000000);
        for (long long k = 0; k < nb; ++k) sc.integer("bounding entity");
      }
    }
  }
  sc.expect("$EndEntities");
}

void read_nodes_41(TextScanner& sc, CellMesh& m, NodeTable& nodes) {
  long long blocks = sc.integer_in("node block count", 0, 2000000000);
  long long n = sc.integer_in("node count", 0, 2000000000);
  sc.integer("min node tag");
  sc.integer("max node tag");
  sc.check_count_fits(n, 8, "nodes");
  m.points.reserve(static_cast<std::size_t>(n));
  std::vector<long long> tags;
  for (long long b = 0; b < blocks; ++b) {
    sc.integer("entity dimension");
    sc.integer("entity tag");
    long long parametric = sc.integer_in("parametric flag", 0, 1);
    long long k = sc.integer_in("nodes in block", 0, n);
    tags.resize(static_cast<std::size_t>(k));
    for (auto& t : tags) t = sc.integer("node tag");
    for (long long t : tags) {
      Vec3 p{sc.coordinate("x"), sc.coordinate("y"), sc.coordinate("z")};
      if (parametric) sc.fail("parametric node coordinates are not supported");
      if (!nodes.index_of.emplace(t, static_cast<Index>(m.points.size())).second)
        sc.fail("node " + std::to_string(t) + " is defined twice");
      m.points.push_back(p);
    }
  }
  if (static_cast<long long>(m.points.size()) != n)
    sc.fail("the node blocks hold " + std::to_string(m.points.size()) + " nodes, the header says " + std::to_string(n));
  sc.expect("$EndNodes");
}

void read_elements_41(TextScanner& sc, CellMesh& m, const NodeTable& nodes,
                      const std::map<std::pair<int, int>, int>& physical) {
  long long blocks = sc.integer_in("element block count", 0, 2000000000);
  long long n = sc.integer_in("element count", 0, 2000000000);
  sc.integer("min element tag");
  sc.integer("max element tag");
  sc.check_count_fits(n, 4, "elements");
  std::vector<Index> v;
  long long seen = 0;
  for (long long b = 0; b < blocks; ++b) {
    int dim = static_cast<int>(sc.integer_in("entity dimension", 0, 3));
    int tag = static_cast<int>(sc.integer("entity tag"));
    int type = static_cast<int>(sc.integer("element type"));
    int nn = gmsh_node_count(type);
    if (nn < 0)
      sc.fail("unsupported element type " + std::to_string(type) +
              " (only first-order points, lines, triangles, quads, tets, hexes, prisms, pyramids)");
    long long k = sc.integer_in("elements in block", 0, n);
    auto ph = physical.find({dim, tag});
    int ref = ph != physical.end() ? ph->second : tag;
    v.resize(static_cast<std::size_t>(nn));
    for (long long e = 0; e < k; ++e) {
      sc.integer("element tag");
      for (int q = 0; q < nn; ++q) v[q] = nodes.find(sc, sc.integer("node tag"));
      add_element(sc, m, type, v, ref);
    }
    seen += k;
  }
  if (seen != n)
    sc.fail("the element blocks hold " + std::to_string(seen) + " elements, the header says " + std::to_string(n));
  sc.expect("$EndElements");
}

}  // namespace

CellMesh read_gmsh(const std::string& path, const std::string& text) {
  TextScanner sc(path, text, 0);
  sc.expect("$MeshFormat");
  std::string_view version = sc.token("format version");
  long long file_type = sc.integer("file type");
  sc.integer("data size");
  if (file_type != 0) sc.fail("binary .msh files are not supported (save as ASCII)");
  const bool v4 = version == "4.1";
  if (!v4 && version != "2.2")
    sc.fail("unsupported .msh version " + std::string(version.substr(0, 10)) + " (2.2 and 4.1 are supported)");
  sc.expect("$EndMeshFormat");
  CellMesh m;
  NodeTable nodes;
  std::map<std::pair<int, int>, int> physical;
  std::map<std::pair<int, int>, int> named_refs;  // (dim, physical tag) -> ref, from names "hexgap ref R"
  bool have_nodes = false, have_elements = false;
  while (!sc.at_end()) {
    std::string sec(sc.token("a section name"));
    if (sec == "$Nodes") {
      if (have_nodes) sc.fail("a second $Nodes section");
      v4 ? read_nodes_41(sc, m, nodes) : read_nodes_22(sc, m, nodes);
      have_nodes = true;
    } else if (sec == "$Elements") {
      if (!have_nodes) sc.fail("$Elements before $Nodes");
      if (have_elements) sc.fail("a second $Elements section");
      v4 ? read_elements_41(sc, m, nodes, physical) : read_elements_22(sc, m, nodes);
      have_elements = true;
    } else if (sec == "$Entities" && v4) {
      read_entities_41(sc, physical);
    } else if (sec == "$PhysicalNames") {
      read_physical_names(sc, named_refs);
    } else if (!sec.empty() && sec[0] == '$' && sec.compare(0, 4, "$End") != 0) {
      skip_section(sc, sec);  // $PhysicalNames, $NodeData, ...
    } else {
      sc.fail("unexpected '" + sec.substr(0, 40) + "' between sections");
    }
  }
  if (!have_nodes) throw ParseFailure(path + ": no $Nodes section");
  if (!named_refs.empty()) apply_named_refs(m, named_refs);
  return m;
}

std::string write_gmsh41(const CellMesh& m) {
  // One entity per (dimension, ref); the ref is stored as the entity's physical tag
  // (refs <= 0 have none) so that it reads back.
  struct Block {
    int dim, type, ref;
    std::vector<const Index*> elems;
  };
  std::vector<Block> blocks;
  std::map<std::tuple<int, int, int>, std::size_t> find;
  auto block_for = [&](int dim, int type, int ref) -> Block& {
    auto key = std::make_tuple(dim, type, ref);
    auto it = find.find(key);
    if (it != find.end()) return blocks[it->second];
    find[key] = blocks.size();
    blocks.push_back({dim, type, ref, {}});
    return blocks.back();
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
    CellType t = static_cast<CellType>(ti);
    for (std::size_t i = 0; i < m.block(t).size(); ++i)
      block_for(3, gtype[ti], m.block(t).refs[i]).elems.push_back(m.cell(t, i));
  }
  // Entity tags, and physical tags, per dimension: one per distinct ref. Every
  // block gets a physical tag named "hexgap ref R" (any R reads back).
  std::map<std::pair<int, int>, int> entity;  // (dim, ref) -> tag (entity tag = physical tag)
  int next[4] = {1, 1, 1, 1};
  for (const Block& b : blocks)
    if (!entity.count({b.dim, b.ref})) entity[{b.dim, b.ref}] = next[b.dim]++;
  BoundingBox box;
  for (const Vec3& p : m.points) box.add(p);
  if (box.empty()) box.add(Vec3{0, 0, 0});

  std::string out;
  out.reserve(m.points.size() * 60 + m.cell_count() * 50);
  line(out, "$MeshFormat");
  line(out, "4.1 0 8");
  line(out, "$EndMeshFormat");
  line(out, "$PhysicalNames");
  line(out, static_cast<long long>(entity.size()));
  for (const auto& [key, tag] : entity) line(out, key.first, tag, "\"hexgap ref " + std::to_string(key.second) + "\"");
  line(out, "$EndPhysicalNames");
  line(out, "$Entities");
  line(out, next[0] - 1, next[1] - 1, next[2] - 1, next[3] - 1);
  for (int dim = 0; dim < 4; ++dim)
    for (const auto& [key, tag] : entity) {
      if (key.first != dim) continue;
      put(out, tag);
      if (dim == 0) {
        out += ' ';
        line(out, box.min.x, box.min.y, box.min.z, 1, tag);
      } else {
        out += ' ';
        line(out, box.min.x, box.min.y, box.min.z, box.max.x, box.max.y, box.max.z, 1, tag, 0);
      }
    }
  line(out, "$EndEntities");
  line(out, "$Nodes");
  const long long np = static_cast<long long>(m.points.size());
  line(out, 1, np, np > 0 ? 1 : 0, np);
  line(out, 3, 1, 0, np);
  for (long long i = 1; i <= np; ++i) line(out, i);
  for (const Vec3& p : m.points) line(out, p.x, p.y, p.z);
  line(out, "$EndNodes");
  long long total = 0;
  for (const Block& b : blocks) total += static_cast<long long>(b.elems.size());
  line(out, "$Elements");
  line(out, static_cast<long long>(blocks.size()), total, total > 0 ? 1 : 0, total);
  long long tag = 1;
  for (const Block& b : blocks) {
    line(out, b.dim, entity[{b.dim, b.ref}], b.type, static_cast<long long>(b.elems.size()));
    int nn = gmsh_node_count(b.type);
    CellType t = b.type == 4   ? CellType::Tet
                 : b.type == 5 ? CellType::Hex
                 : b.type == 6 ? CellType::Prism
                               : CellType::Pyramid;
    for (const Index* e : b.elems) {
      long long in[8], file[8];
      for (int k = 0; k < nn; ++k) in[k] = e[k];
      if (b.dim == 3)
        permute_nodes(Format::Gmsh, t, in, file);
      else
        std::copy(in, in + nn, file);
      put(out, tag++);
      for (int k = 0; k < nn; ++k) {
        out += ' ';
        put(out, file[k] + 1);
      }
      out += '\n';
    }
  }
  line(out, "$EndElements");
  return out;
}

}  // namespace hexgap::io
