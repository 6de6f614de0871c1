// Abaqus / CalculiX input (.inp), written only: nodes, elements by type, and
// the sets a solver deck needs (docs/formats.md). Combinatorial; no geometry
// is decided here.
#include <algorithm>
#include <charconv>
#include <map>
#include <optional>
#include <set>

#include "tools/io/formats.h"
#include "tools/io/text_writer.h"

namespace hexgap::io {
namespace {

// The element type and, per internal local vertex k, the Abaqus node it
// becomes. A pyramid is a C3D8 whose top face collapses onto the apex
// (nodes 5-8 all the apex), the convention Abaqus and CalculiX accept.
struct AbaqusElement {
  const char* type;
  const char* set;
  int nodes;                                // nodes written
  std::array<int, 8> from;                  // Abaqus node j (0-based) is internal vertex from[j]
  std::array<std::array<int, 4>, 6> faces;  // Abaqus face Sj: its Abaqus nodes (0-based), -1 padded
  int face_count;
};

// Indexed by CellType. The face lists are the Abaqus manual's S1..S6 for
// C3D4, C3D6 and C3D8.
const AbaqusElement kElements[kCellTypeCount] = {
    {"C3D4",
     "E_TET",
     4,
     {0, 1, 2, 3, -1, -1, -1, -1},
     {{{0, 1, 2, -1}, {0, 3, 1, -1}, {1, 3, 2, -1}, {2, 3, 0, -1}}},
     4},
    {"C3D8",
     "E_PYRAMID",
     8,
     {0, 1, 2, 3, 4, 4, 4, 4},
     {{{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}},
     6},
    {"C3D6",
     "E_PRISM",
     6,
     {0, 1, 2, 3, 4, 5, -1, -1},
     {{{0, 1, 2, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}},
     5},
    {"C3D8",
     "E_HEX",
     8,
     {0, 1, 2, 3, 4, 5, 6, 7},
     {{{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}},
     6}};

const AbaqusElement& element_of(CellType t) { return kElements[static_cast<int>(t)]; }

using FaceKey = std::vector<Index>;  // sorted distinct vertices

struct ElementFace {
  long long element;  // 1-based element number
  int face;           // 1-based Abaqus face number
};

// Every element face by its vertex set (faces collapsed to a point or an
// edge, a pyramid's top, are skipped); the quads' vertex cycles beside.
std::map<FaceKey, std::vector<ElementFace>> element_faces(const CellMesh& m,
                                                          std::map<FaceKey, std::array<Index, 4>>& quad_cycle) {
  std::map<FaceKey, std::vector<ElementFace>> faces;
  long long number = 0;
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    const CellType t = static_cast<CellType>(ti);
    const AbaqusElement& e = element_of(t);
    for (std::size_t i = 0; i < m.block(t).size(); ++i) {
      ++number;
      const Index* v = m.cell(t, i);
      for (int f = 0; f < e.face_count; ++f) {
        FaceKey key;
        for (int j : e.faces[f])
          if (j >= 0) key.push_back(v[e.from[j]]);
        const FaceKey cycle = key;
        std::sort(key.begin(), key.end());
        key.erase(std::unique(key.begin(), key.end()), key.end());
        if (key.size() < 3) continue;
        faces[key].push_back({number, f + 1});
        if (key.size() == 4 && cycle.size() == 4) quad_cycle[key] = {cycle[0], cycle[1], cycle[2], cycle[3]};
      }
    }
  }
  return faces;
}

// A coordinate in at most 20 characters (CalculiX reads no longer field):
// the shortest round-trip form when it fits, else as many digits as fit.
void put_field(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  for (int digits = 16; r.ptr - buf > 20 && digits > 1; --digits)
    r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  out.append(buf, r.ptr);
}

// A set name for a ref (Abaqus names take no '-').
std::string ref_name(const char* prefix, int ref) {
  return prefix + (ref < 0 ? "M" + std::to_string(-static_cast<long long>(ref)) : std::to_string(ref));
}

// Up to 16 numbers per line, as Abaqus asks for set data.
void write_list(std::string& out, const std::vector<long long>& items) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    put(out, items[i]);
    out += (i + 1) % 16 == 0 || i + 1 == items.size() ? "\n" : ", ";
  }
}

void write_surface(std::string& out, const std::string& name, const std::vector<ElementFace>& faces) {
  if (faces.empty()) return;
  line(out, "*SURFACE, NAME=" + name + ", TYPE=ELEMENT");
  for (const ElementFace& f : faces) {
    put(out, f.element);
    out += ", S";
    put(out, f.face);
    out += '\n';
  }
}

void write_node_set(std::string& out, const std::string& name, const std::set<Index>& nodes) {
  if (nodes.empty()) return;
  line(out, "*NSET, NSET=" + name);
  std::vector<long long> items;
  for (Index v : nodes) items.push_back(static_cast<long long>(v) + 1);
  write_list(out, items);
}

void write_elements(std::string& out, const CellMesh& m, std::map<int, std::vector<long long>>& by_ref) {
  long long number = 0;
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    const CellType t = static_cast<CellType>(ti);
    const CellBlock& b = m.block(t);
    if (b.size() == 0) continue;
    const AbaqusElement& e = element_of(t);
    line(out, std::string("*ELEMENT, TYPE=") + e.type + ", ELSET=" + e.set);
    for (std::size_t i = 0; i < b.size(); ++i) {
      put(out, ++number);
      const Index* v = m.cell(t, i);
      for (int j = 0; j < e.nodes; ++j) {
        out += ", ";
        put(out, static_cast<long long>(v[e.from[j]]) + 1);
      }
      out += '\n';
      by_ref[b.refs[i]].push_back(number);
    }
  }
}

// A quad face of one element that two triangle faces of other elements
// cover (a hybrid interface: a hex quad against two tets) is inside, and so
// are those triangles.
std::set<FaceKey> interface_faces(const std::map<FaceKey, std::vector<ElementFace>>& faces,
                                  const std::map<FaceKey, std::array<Index, 4>>& quad_cycle) {
  std::set<FaceKey> inside;
  auto single = [&](FaceKey k) {
    std::sort(k.begin(), k.end());
    const auto it = faces.find(k);
    return it != faces.end() && it->second.size() == 1 ? std::optional<FaceKey>(k) : std::nullopt;
  };
  for (const auto& [key, q] : quad_cycle)
    for (int d = 0; d < 2; ++d) {
      const auto t1 = single({q[d], q[d + 1], q[(d + 2) % 4]});
      const auto t2 = single({q[d], q[(d + 2) % 4], q[(d + 3) % 4]});
      if (t1 && t2) inside.insert({key, *t1, *t2});
    }
  return inside;
}

// The boundary (faces of one element only, hybrid interfaces aside) and the
// tagged triangles and quads on it, by ref: surface and node sets.
void write_face_sets(std::string& out, const CellMesh& m) {
  std::map<FaceKey, std::array<Index, 4>> quad_cycle;
  const auto faces = element_faces(m, quad_cycle);
  const std::set<FaceKey> inside = interface_faces(faces, quad_cycle);
  std::vector<ElementFace> boundary;
  std::set<Index> boundary_nodes;
  for (const auto& [key, list] : faces)
    if (list.size() == 1 && !inside.count(key)) {
      boundary.push_back(list.front());
      boundary_nodes.insert(key.begin(), key.end());
    }
  write_node_set(out, "N_BOUNDARY", boundary_nodes);
  write_surface(out, "S_BOUNDARY", boundary);
  std::map<int, std::vector<ElementFace>> tagged;
  std::map<int, std::set<Index>> tagged_nodes;
  auto add_tagged = [&](FaceKey key, int ref) {
    if (ref == 0) return;
    std::sort(key.begin(), key.end());
    const auto it = faces.find(key);
    if (it == faces.end() || it->second.size() != 1 || inside.count(key)) return;
    tagged[ref].push_back(it->second.front());
    tagged_nodes[ref].insert(key.begin(), key.end());
  };
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    add_tagged({m.triangles[i].begin(), m.triangles[i].end()}, i < m.triangle_refs.size() ? m.triangle_refs[i] : 0);
  for (std::size_t i = 0; i < m.quads.size(); ++i)
    add_tagged({m.quads[i].begin(), m.quads[i].end()}, i < m.quad_refs.size() ? m.quad_refs[i] : 0);
  for (const auto& [ref, list] : tagged) {
    write_node_set(out, ref_name("N_TAG", ref), tagged_nodes[ref]);
    write_surface(out, ref_name("S_TAG", ref), list);
  }
}

}  // namespace

std::string write_abaqus(const CellMesh& m) {
  std::string out;
  out.reserve(m.points.size() * 60 + m.cell_count() * 60);
  line(out, "*HEADING");
  line(out, "hexgap hex-dominant mesh: C3D8 hexes, C3D6 prisms, C3D4 tets, pyramids as C3D8 collapsed to the apex");
  line(out, "*NODE, NSET=N_ALL");
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const Vec3& p = m.points[i];
    put(out, static_cast<long long>(i) + 1);
    for (double c : {p.x, p.y, p.z}) {
      out += ", ";
      put_field(out, c);
    }
    out += '\n';
  }
  std::map<int, std::vector<long long>> by_ref;
  write_elements(out, m, by_ref);
  std::vector<std::string> sets;
  for (int ti = 0; ti < kCellTypeCount; ++ti)
    if (m.block(static_cast<CellType>(ti)).size() > 0) sets.push_back(element_of(static_cast<CellType>(ti)).set);
  if (!sets.empty()) {
    line(out, "*ELSET, ELSET=E_ALL");
    for (std::size_t i = 0; i < sets.size(); ++i) out += sets[i] + (i + 1 == sets.size() ? "\n" : ", ");
  }
  for (const auto& [ref, elements] : by_ref) {
    line(out, std::string("*ELSET, ELSET=") + ref_name("E_REF", ref));
    write_list(out, elements);
  }
  write_face_sets(out, m);
  return out;
}

}  // namespace hexgap::io
