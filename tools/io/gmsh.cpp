// Gmsh .msh: versions 2.2 (ASCII) and 4.1 (ASCII or binary) read, 4.1 written
// (every block has a physical tag named "hexgap ref R", mapped back to R on
// reading). First-order element types only (gmsh_blocks.h). Refs: the
// physical tag when there is one, else the elementary (entity) tag. Node
// orders equal kernel/cells.h.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>

#include "tools/io/formats.h"
#include "tools/io/gmsh_binary.h"
#include "tools/io/gmsh_blocks.h"
#include "tools/io/text_scanner.h"
#include "tools/io/text_writer.h"

namespace hexgap::io {
namespace {

Index node_of(TextScanner& sc, const GmshNodeTable& nodes, long long tag) {
  const Index v = nodes.find(tag);
  if (v < 0) sc.fail("element refers to node " + std::to_string(tag) + ", which is not defined");
  return v;
}

// hexgap writes every block with a physical tag (meshio needs all or none)
// and names it "hexgap ref R" so that any ref, 0 and negative included, reads back.
void read_physical_names(TextScanner& sc, GmshTagMap& named) {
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
void apply_named_refs(CellMesh& m, const GmshTagMap& named) {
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

void read_nodes_22(TextScanner& sc, CellMesh& m, GmshNodeTable& nodes) {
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

void read_elements_22(TextScanner& sc, CellMesh& m, const GmshNodeTable& nodes) {
  long long n = sc.integer_in("element count", 0, 2000000000);
  sc.check_count_fits(n, 8, "elements");
  std::vector<Index> v;
  for (long long i = 0; i < n; ++i) {
    sc.integer("element tag");
    int type = static_cast<int>(sc.integer("element type"));
    int nn = gmsh_node_count(type);
    if (nn < 0) sc.fail(unsupported_gmsh_type(type));
    long long ntags = sc.integer_in("tag count", 0, 100);
    int ref = 0;
    for (long long k = 0; k < ntags; ++k) {
      long long t = sc.integer("tag");
      if (k == 0) ref = static_cast<int>(t);
    }
    v.resize(static_cast<std::size_t>(nn));
    for (int k = 0; k < nn; ++k) v[k] = node_of(sc, nodes, sc.integer("node tag"));
    add_gmsh_element(m, type, v, ref);
  }
  sc.expect("$EndElements");
}

// $Entities of 4.1: map (dim, tag) -> first physical tag.
void read_entities_41(TextScanner& sc, GmshTagMap& physical) {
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

void read_nodes_41(TextScanner& sc, CellMesh& m, GmshNodeTable& nodes) {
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

void read_elements_41(TextScanner& sc, CellMesh& m, const GmshNodeTable& nodes, const GmshTagMap& physical) {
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
    if (nn < 0) sc.fail(unsupported_gmsh_type(type));
    long long k = sc.integer_in("elements in block", 0, n);
    auto ph = physical.find({dim, tag});
    int ref = ph != physical.end() ? ph->second : tag;
    v.resize(static_cast<std::size_t>(nn));
    for (long long e = 0; e < k; ++e) {
      sc.integer("element tag");
      for (int q = 0; q < nn; ++q) v[q] = node_of(sc, nodes, sc.integer("node tag"));
      add_gmsh_element(m, type, v, ref);
    }
    seen += k;
  }
  if (seen != n)
    sc.fail("the element blocks hold " + std::to_string(seen) + " elements, the header says " + std::to_string(n));
  sc.expect("$EndElements");
}

}  // namespace

namespace {

// The first byte of a binary section body: the one after the section name's line end.
std::size_t binary_body(TextScanner& sc, const std::string& text) {
  std::size_t at = sc.offset();
  if (at < text.size() && text[at] == '\r') ++at;
  if (at >= text.size() || text[at] != '\n') sc.fail("a section name must end its line in a binary file");
  return at + 1;
}

// "4.1 1 8": the int 1 that follows gives the byte order.
bool big_endian_marker(TextScanner& sc, const std::string& text) {
  const std::size_t at = binary_body(sc, text);
  if (at + 4 > text.size()) sc.fail("the binary file's byte order marker is missing");
  unsigned char b[4];
  std::memcpy(b, text.data() + at, 4);
  sc.seek(at + 4);
  if (b[0] == 1 && b[1] == 0 && b[2] == 0 && b[3] == 0) return false;
  if (b[0] == 0 && b[1] == 0 && b[2] == 0 && b[3] == 1) return true;
  sc.fail("the binary file's byte order marker is not the int 1");
}

}  // namespace

CellMesh read_gmsh(const std::string& path, const std::string& text) {
  TextScanner sc(path, text, 0);
  sc.expect("$MeshFormat");
  std::string_view version = sc.token("format version");
  const long long file_type = sc.integer_in("file type (0 ASCII, 1 binary)", 0, 1);
  const long long data_size = sc.integer("data size");
  const bool v4 = version == "4.1";
  if (!v4 && version != "2.2")
    sc.fail("unsupported .msh version " + std::string(version.substr(0, 10)) + " (2.2 and 4.1 are supported)");
  const bool binary = file_type == 1;
  if (binary && !v4) sc.fail("binary .msh files are read in version 4.1 only (save 2.2 files as ASCII)");
  if (binary && data_size != 8)
    sc.fail("binary .msh files with data size " + std::to_string(data_size) + " (8 is read)");
  const bool big_endian = binary && big_endian_marker(sc, text);
  sc.expect("$EndMeshFormat");
  CellMesh m;
  GmshNodeTable nodes;
  GmshTagMap physical;
  GmshTagMap named_refs;  // (dim, physical tag) -> ref, from names "hexgap ref R"
  bool have_nodes = false, have_elements = false;
  // Runs `read` on the binary body of the current section, then expects its end.
  auto binary_section = [&](const std::string& name, auto read) {
    BinaryCursor in(path, text, binary_body(sc, text), big_endian);
    read(in);
    sc.seek(in.offset());
    sc.expect("$End" + name.substr(1));
  };
  while (!sc.at_end()) {
    std::string sec(sc.token("a section name"));
    if (sec == "$Nodes") {
      if (have_nodes) sc.fail("a second $Nodes section");
      if (binary)
        binary_section(sec, [&](BinaryCursor& in) { read_nodes_41_binary(in, m, nodes); });
      else
        v4 ? read_nodes_41(sc, m, nodes) : read_nodes_22(sc, m, nodes);
      have_nodes = true;
    } else if (sec == "$Elements") {
      if (!have_nodes) sc.fail("$Elements before $Nodes");
      if (have_elements) sc.fail("a second $Elements section");
      if (binary)
        binary_section(sec, [&](BinaryCursor& in) { read_elements_41_binary(in, m, nodes, physical); });
      else
        v4 ? read_elements_41(sc, m, nodes, physical) : read_elements_22(sc, m, nodes);
      have_elements = true;
    } else if (sec == "$Entities" && v4) {
      if (binary)
        binary_section(sec, [&](BinaryCursor& in) { read_entities_41_binary(in, physical); });
      else
        read_entities_41(sc, physical);
    } else if (sec == "$PhysicalNames") {
      read_physical_names(sc, named_refs);  // ASCII in binary files too
    } else if (!sec.empty() && sec[0] == '$' && sec.compare(0, 4, "$End") != 0) {
      skip_section(sc, sec);  // $NodeData, $Periodic, ...
    } else {
      sc.fail("unexpected '" + sec.substr(0, 40) + "' between sections");
    }
  }
  if (!have_nodes) throw ParseFailure(path + ": no $Nodes section");
  if (!named_refs.empty()) apply_named_refs(m, named_refs);
  return m;
}

namespace {

void write_entities_ascii(std::string& out, const GmshPlan& plan) {
  line(out, "$Entities");
  line(out, plan.entity_count[0], plan.entity_count[1], plan.entity_count[2], plan.entity_count[3]);
  const BoundingBox& box = plan.box;
  for (int dim = 0; dim < 4; ++dim)
    for (const auto& [key, tag] : plan.entity) {
      if (key.first != dim) continue;
      put(out, tag);
      out += ' ';
      if (dim == 0)
        line(out, box.min.x, box.min.y, box.min.z, 1, tag);
      else
        line(out, box.min.x, box.min.y, box.min.z, box.max.x, box.max.y, box.max.z, 1, tag, 0);
    }
  line(out, "$EndEntities");
}

void write_nodes_and_elements_ascii(std::string& out, const CellMesh& m, const GmshPlan& plan) {
  line(out, "$Nodes");
  const long long np = static_cast<long long>(m.points.size());
  line(out, 1, np, np > 0 ? 1 : 0, np);
  line(out, 3, 1, 0, np);
  for (long long i = 1; i <= np; ++i) line(out, i);
  for (const Vec3& p : m.points) line(out, p.x, p.y, p.z);
  line(out, "$EndNodes");
  const long long total = plan.element_count;
  line(out, "$Elements");
  line(out, static_cast<long long>(plan.blocks.size()), total, total > 0 ? 1 : 0, total);
  long long tag = 1;
  long long file[8];
  for (const GmshBlock& b : plan.blocks) {
    line(out, b.dim, plan.entity.at({b.dim, b.ref}), b.type, static_cast<long long>(b.elems.size()));
    const int nn = gmsh_node_count(b.type);
    for (const Index* e : b.elems) {
      gmsh_element_nodes(b, e, file);
      put(out, tag++);
      for (int k = 0; k < nn; ++k) {
        out += ' ';
        put(out, file[k] + 1);
      }
      out += '\n';
    }
  }
  line(out, "$EndElements");
}

}  // namespace

std::string write_gmsh41(const CellMesh& m, bool binary) {
  const GmshPlan plan = plan_gmsh_blocks(m);
  std::string out;
  if (!binary) out.reserve(m.points.size() * 60 + m.cell_count() * 50);
  line(out, "$MeshFormat");
  if (binary) {
    out += "4.1 1 8\n";
    const std::int32_t one = 1;
    out.append(reinterpret_cast<const char*>(&one), 4);  // little endian, as every machine hexgap builds for
    out += '\n';
  } else {
    line(out, "4.1 0 8");
  }
  line(out, "$EndMeshFormat");
  line(out, "$PhysicalNames");
  line(out, static_cast<long long>(plan.entity.size()));
  for (const auto& [key, tag] : plan.entity)
    line(out, key.first, tag, "\"hexgap ref " + std::to_string(key.second) + "\"");
  line(out, "$EndPhysicalNames");
  if (binary) {
    out += write_gmsh41_binary_sections(m, plan);
  } else {
    write_entities_ascii(out, plan);
    write_nodes_and_elements_ascii(out, m, plan);
  }
  return out;
}

}  // namespace hexgap::io
