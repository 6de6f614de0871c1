// MEDIT .mesh (ASCII): Vertices, Edges, Triangles, Quadrilaterals, Tetrahedra,
// Pyramids, Prisms, Hexahedra, Corners; 1-based indices; one reference per
// entity. Node orders equal kernel/cells.h (node_order.h: Format::Medit).
#include "tools/io/formats.h"

#include "tools/io/node_order.h"
#include "tools/io/text_scanner.h"
#include "tools/io/text_writer.h"

namespace hexgap::io {
namespace {

struct Section {
  const char* name;
  int nodes;  // index columns
  int kind;   // 0 cell, 1 triangle, 2 quad, 3 edge, 4 corner, 5 skip-ints, 6 skip-reals
  CellType type;
};

const Section kSections[] = {
    {"Tetrahedra", 4, 0, CellType::Tet},
    {"Pyramids", 5, 0, CellType::Pyramid},
    {"Prisms", 6, 0, CellType::Prism},
    {"Hexahedra", 8, 0, CellType::Hex},
    {"Triangles", 3, 1, CellType::Tet},
    {"Quadrilaterals", 4, 2, CellType::Tet},
    {"Edges", 2, 3, CellType::Tet},
    {"Corners", 1, 4, CellType::Tet},
    {"RequiredVertices", 1, 5, CellType::Tet},
    {"Ridges", 1, 5, CellType::Tet},
    {"RequiredEdges", 1, 5, CellType::Tet},
    {"RequiredTriangles", 1, 5, CellType::Tet},
    {"NormalAtVertices", 2, 5, CellType::Tet},
    {"TangentAtVertices", 2, 5, CellType::Tet},
    {"Normals", 3, 6, CellType::Tet},
    {"Tangents", 3, 6, CellType::Tet},
};

}  // namespace

CellMesh read_medit(const std::string& path, const std::string& text) {
  TextScanner sc(path, text);
  CellMesh m;
  bool have_vertices = false;
  long long nv = 0;
  while (!sc.at_end()) {
    std::string kw(sc.token("a section keyword"));
    if (kw == "End") break;
    if (kw == "MeshVersionFormatted") {
      sc.integer_in("format version", 1, 4);
      continue;
    }
    if (kw == "Dimension") {
      if (sc.integer("dimension") != 3) sc.fail("only 3D meshes are supported (Dimension 3)");
      continue;
    }
    if (kw == "Vertices") {
      if (have_vertices) sc.fail("a second Vertices section");
      nv = sc.integer_in("vertex count", 0, 2000000000);
      sc.check_count_fits(nv, 8, "vertices");
      m.points.resize(static_cast<std::size_t>(nv));
      for (long long i = 0; i < nv; ++i) {
        Vec3& p = m.points[static_cast<std::size_t>(i)];
        p.x = sc.coordinate("x");
        p.y = sc.coordinate("y");
        p.z = sc.coordinate("z");
        sc.integer("vertex reference");
      }
      have_vertices = true;
      continue;
    }
    const Section* sec = nullptr;
    for (const Section& s : kSections)
      if (kw == s.name) sec = &s;
    if (!sec) sc.fail("unknown MEDIT section '" + kw.substr(0, 40) + "'");
    if (sec->kind <= 4 && !have_vertices) sc.fail(kw + " before the Vertices section");
    long long n = sc.integer_in("entity count", 0, 2000000000);
    sc.check_count_fits(n, 2 * static_cast<std::size_t>(sec->nodes), kw.c_str());
    long long ids[8], internal[8];
    for (long long i = 0; i < n; ++i) {
      if (sec->kind == 6) {
        for (int k = 0; k < sec->nodes; ++k) sc.real("value");
        continue;
      }
      for (int k = 0; k < sec->nodes; ++k)
        ids[k] = sec->kind == 5 ? sc.integer("value") : sc.integer_in("vertex index", 1, nv) - 1;
      if (sec->kind == 5) continue;
      int ref = sec->kind == 4 ? 0 : static_cast<int>(sc.integer_in("reference", -2147483647LL, 2147483647LL));
      switch (sec->kind) {
        case 0: {
          permute_nodes(Format::Medit, sec->type, ids, internal);
          Index v[8];
          for (int k = 0; k < sec->nodes; ++k) v[k] = static_cast<Index>(internal[k]);
          m.add_cell(sec->type, v, ref);
          break;
        }
        case 1:
          m.triangles.push_back({static_cast<Index>(ids[0]), static_cast<Index>(ids[1]), static_cast<Index>(ids[2])});
          m.triangle_refs.push_back(ref);
          break;
        case 2:
          m.quads.push_back({static_cast<Index>(ids[0]), static_cast<Index>(ids[1]), static_cast<Index>(ids[2]),
                             static_cast<Index>(ids[3])});
          m.quad_refs.push_back(ref);
          break;
        case 3:
          m.edges.push_back({static_cast<Index>(ids[0]), static_cast<Index>(ids[1])});
          m.edge_refs.push_back(ref);
          break;
        case 4:
          m.corners.push_back(static_cast<Index>(ids[0]));
          m.corner_refs.push_back(0);
          break;
      }
    }
  }
  if (!have_vertices) throw ParseFailure(path + ": no Vertices section (not a MEDIT mesh?)");
  return m;
}

std::string write_medit(const CellMesh& m) {
  std::string out;
  out.reserve(m.points.size() * 60 + m.cell_count() * 40);
  line(out, "MeshVersionFormatted 2");
  line(out, "Dimension 3");
  line(out, "Vertices");
  line(out, static_cast<long long>(m.points.size()));
  for (const Vec3& p : m.points) line(out, p.x, p.y, p.z, 0);
  auto ref = [](const std::vector<int>& refs, std::size_t i) { return i < refs.size() ? refs[i] : 0; };
  if (!m.edges.empty()) {
    line(out, "Edges");
    line(out, static_cast<long long>(m.edges.size()));
    for (std::size_t i = 0; i < m.edges.size(); ++i)
      line(out, m.edges[i][0] + 1, m.edges[i][1] + 1, ref(m.edge_refs, i));
  }
  if (!m.triangles.empty()) {
    line(out, "Triangles");
    line(out, static_cast<long long>(m.triangles.size()));
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      const auto& t = m.triangles[i];
      line(out, t[0] + 1, t[1] + 1, t[2] + 1, ref(m.triangle_refs, i));
    }
  }
  if (!m.quads.empty()) {
    line(out, "Quadrilaterals");
    line(out, static_cast<long long>(m.quads.size()));
    for (std::size_t i = 0; i < m.quads.size(); ++i) {
      const auto& q = m.quads[i];
      line(out, q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1, ref(m.quad_refs, i));
    }
  }
  const char* names[kCellTypeCount] = {"Tetrahedra", "Pyramids", "Prisms", "Hexahedra"};
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    CellType t = static_cast<CellType>(ti);
    const CellBlock& b = m.block(t);
    if (b.size() == 0) continue;
    line(out, names[ti]);
    line(out, static_cast<long long>(b.size()));
    const int nv = vertex_count(t);
    for (std::size_t i = 0; i < b.size(); ++i) {
      long long in[8], file[8];
      for (int k = 0; k < nv; ++k) in[k] = b.vertices[i * nv + k];
      permute_nodes(Format::Medit, t, in, file);
      for (int k = 0; k < nv; ++k) {
        put(out, file[k] + 1);
        out += ' ';
      }
      put(out, b.refs[i]);
      out += '\n';
    }
  }
  if (!m.corners.empty()) {
    line(out, "Corners");
    line(out, static_cast<long long>(m.corners.size()));
    for (Index c : m.corners) line(out, c + 1);
  }
  line(out, "End");
  return out;
}

}  // namespace hexgap::io
