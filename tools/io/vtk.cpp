// Legacy VTK (ASCII 2.0-5.1, binary 5.x with OFFSETS/CONNECTIVITY, as meshio
// and VTK 9 write it) UNSTRUCTURED_GRID and VTK XML
// .vtu with ASCII data. Cell types 1 vertex, 3 line, 5 triangle, 9 quad,
// 10 tet, 12 hex, 13 wedge, 14 pyramid. Refs come from the cell array
// CellEntityIds (gmsh's and HexMe's convention). Wedges are permuted
// (node_order.h: Format::Vtk).
#include <algorithm>
#include <cmath>

#include "kernel/quality.h"
#include "tools/io/binary.h"
#include "tools/io/formats.h"
#include "tools/io/node_order.h"
#include "tools/io/text_scanner.h"
#include "tools/io/text_writer.h"
#include "tools/io/vtu_binary.h"

namespace hexgap::io {
namespace {

int vtk_node_count(int type) {
  switch (type) {
    case 1:
      return 1;
    case 3:
      return 2;
    case 5:
      return 3;
    case 9:
      return 4;
    case 10:
      return 4;
    case 12:
      return 8;
    case 13:
      return 6;
    case 14:
      return 5;
    default:
      return -1;
  }
}

// A CellEntityIds value: an integer that fits a ref (int).
bool is_entity_id(double v) { return v == std::floor(v) && std::fabs(v) <= 2147483647.0; }

int vtk_type_of(CellType t) {
  return t == CellType::Tet ? 10 : t == CellType::Pyramid ? 14 : t == CellType::Prism ? 13 : 12;
}

// Builds the CellMesh from flat cell arrays; `fail` names the element at fault.
template <class Fail>
CellMesh assemble(std::vector<Vec3> points, const std::vector<long long>& conn, const std::vector<long long>& offsets,
                  const std::vector<long long>& types, const std::vector<long long>& refs, Fail fail) {
  CellMesh m;
  m.points = std::move(points);
  const long long np = static_cast<long long>(m.points.size());
  for (std::size_t c = 0; c < types.size(); ++c) {
    int type = static_cast<int>(types[c]);
    int nn = vtk_node_count(type);
    if (nn < 0) fail("cell " + std::to_string(c) + " has unsupported VTK cell type " + std::to_string(type));
    long long begin = offsets[c], end = offsets[c + 1];
    if (end - begin != nn)
      fail("cell " + std::to_string(c) + " of VTK type " + std::to_string(type) + " has " +
           std::to_string(end - begin) + " nodes, expected " + std::to_string(nn));
    long long v[8];
    for (int k = 0; k < nn; ++k) {
      v[k] = conn[static_cast<std::size_t>(begin + k)];
      if (v[k] < 0 || v[k] >= np)
        fail("cell " + std::to_string(c) + " refers to point " + std::to_string(v[k]) + ", out of range (" +
             std::to_string(np) + " points)");
    }
    int ref = refs.empty() ? 0 : static_cast<int>(refs[c]);
    auto I = [&](int k) { return static_cast<Index>(v[k]); };
    switch (type) {
      case 1:
        m.corners.push_back(I(0));
        m.corner_refs.push_back(ref);
        break;
      case 3:
        m.edges.push_back({I(0), I(1)});
        m.edge_refs.push_back(ref);
        break;
      case 5:
        m.triangles.push_back({I(0), I(1), I(2)});
        m.triangle_refs.push_back(ref);
        break;
      case 9:
        m.quads.push_back({I(0), I(1), I(2), I(3)});
        m.quad_refs.push_back(ref);
        break;
      default: {
        CellType t = type == 10   ? CellType::Tet
                     : type == 12 ? CellType::Hex
                     : type == 13 ? CellType::Prism
                                  : CellType::Pyramid;
        long long internal[8];
        permute_nodes(Format::Vtk, t, v, internal);
        Index ids[8];
        for (int k = 0; k < nn; ++k) ids[k] = static_cast<Index>(internal[k]);
        m.add_cell(t, ids, ref);
      }
    }
  }
  return m;
}

// Cells of the mesh in file order: corners, edges, triangles, quads, then volume cells by type.
struct FlatCells {
  std::vector<long long> conn, offsets{0}, types, refs;
};
FlatCells flatten(const CellMesh& m) {
  FlatCells f;
  auto push = [&](int type, const Index* v, int n, int ref) {
    for (int k = 0; k < n; ++k) f.conn.push_back(v[k]);
    f.offsets.push_back(static_cast<long long>(f.conn.size()));
    f.types.push_back(type);
    f.refs.push_back(ref);
  };
  auto r = [](const std::vector<int>& refs, std::size_t i) { return i < refs.size() ? refs[i] : 0; };
  for (std::size_t i = 0; i < m.corners.size(); ++i) push(1, &m.corners[i], 1, r(m.corner_refs, i));
  for (std::size_t i = 0; i < m.edges.size(); ++i) push(3, m.edges[i].data(), 2, r(m.edge_refs, i));
  for (std::size_t i = 0; i < m.triangles.size(); ++i) push(5, m.triangles[i].data(), 3, r(m.triangle_refs, i));
  for (std::size_t i = 0; i < m.quads.size(); ++i) push(9, m.quads[i].data(), 4, r(m.quad_refs, i));
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    CellType t = static_cast<CellType>(ti);
    for (std::size_t i = 0; i < m.block(t).size(); ++i) {
      long long in[8], file[8];
      const Index* v = m.cell(t, i);
      for (int k = 0; k < vertex_count(t); ++k) in[k] = v[k];
      permute_nodes(Format::Vtk, t, in, file);
      Index ids[8];
      for (int k = 0; k < vertex_count(t); ++k) ids[k] = static_cast<Index>(file[k]);
      push(vtk_type_of(t), ids, vertex_count(t), m.block(t).refs[i]);
    }
  }
  return f;
}

// Per-cell field value for the flattened order (0 for lower-dimensional cells).
std::vector<double> field_on_flat(const CellMesh& m, const CellField& f) {
  std::size_t lower = m.corners.size() + m.edges.size() + m.triangles.size() + m.quads.size();
  std::vector<double> out(lower, 0.0);
  out.insert(out.end(), f.values.begin(), f.values.end());
  return out;
}

}  // namespace

namespace {

// Binary legacy VTK: ASCII keyword lines, big-endian arrays right after them.
class BinaryVtk {
 public:
  BinaryVtk(const std::string& path, const std::string& data) : path_(path), data_(data) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ParseFailure(path_ + ": byte offset " + std::to_string(pos_) + ": " + what);
  }
  // Next keyword line (leading white space skipped), split into tokens; false at the end.
  bool header(std::vector<std::string>& tok) {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    if (pos_ >= data_.size()) return false;
    std::size_t end = data_.find('\n', pos_);
    if (end == std::string::npos) end = data_.size();
    std::string line = data_.substr(pos_, std::min<std::size_t>(end - pos_, 256));
    pos_ = end < data_.size() ? end + 1 : end;
    tok.clear();
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      std::size_t j = i;
      while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
      if (j > i) tok.push_back(line.substr(i, j - i));
      i = j;
    }
    if (tok.empty()) fail("an empty keyword line");
    return true;
  }
  long long count(const std::string& t, const char* what) const {
    long long v;
    if (!parse_integer(t, v) || v < 0 || v > 4000000000LL)
      fail(std::string("invalid ") + what + " '" + t.substr(0, 40) + "'");
    return v;
  }
  // n values of a VTK type name, as doubles (integers are exact below 2^53).
  std::vector<double> values(long long n, const std::string& type) {
    int size = 0;
    if (type == "float")
      size = -4;
    else if (type == "double")
      size = -8;
    else if (type == "char" || type == "unsigned_char")
      size = 1;
    else if (type == "short" || type == "unsigned_short")
      size = 2;
    else if (type == "int" || type == "unsigned_int" || type == "vtktypeint32" || type == "vtktypeuint32")
      size = 4;
    else if (type == "long" || type == "unsigned_long" || type == "vtktypeint64" || type == "vtktypeuint64" ||
             type == "vtkIdType")
      size = 8;
    else
      fail("unsupported data type '" + type.substr(0, 40) + "'");
    const std::size_t bytes = static_cast<std::size_t>(std::abs(size));
    if (static_cast<unsigned long long>(n) > (data_.size() - pos_) / bytes)
      fail(std::to_string(n) + " values of type " + type + " do not fit in the rest of the file (truncated?)");
    std::vector<double> out(static_cast<std::size_t>(n));
    BinaryCursor c(path_, data_, pos_, true);
    const bool is_signed = type.find("unsigned") == std::string::npos && type.find("uint") == std::string::npos;
    for (auto& v : out) {
      switch (size) {
        case -4:
          v = c.read<float>("float");
          break;
        case -8:
          v = c.read<double>("double");
          break;
        case 1:
          v = is_signed ? c.read<std::int8_t>("char") : c.read<std::uint8_t>("uchar");
          break;
        case 2:
          v = is_signed ? c.read<std::int16_t>("short") : c.read<std::uint16_t>("ushort");
          break;
        case 4:
          v = is_signed ? c.read<std::int32_t>("int") : c.read<std::uint32_t>("uint");
          break;
        default:
          v = is_signed ? static_cast<double>(c.read<std::int64_t>("long"))
                        : static_cast<double>(c.read<std::uint64_t>("ulong"));
      }
    }
    pos_ = c.offset();
    return out;
  }
  std::vector<long long> integers(long long n, const std::string& type, const char* what) {
    std::vector<long long> out;
    out.reserve(static_cast<std::size_t>(n));
    for (double v : values(n, type)) {
      if (!(v == std::floor(v)) || std::fabs(v) > 4e18)
        fail(std::string(what) + " holds a value that is not an integer in range");
      out.push_back(static_cast<long long>(v));
    }
    return out;
  }

 private:
  const std::string& path_;
  const std::string& data_;
  std::size_t pos_ = 0;
};

CellMesh read_vtk_legacy_binary(const std::string& path, const std::string& data) {
  BinaryVtk b(path, data);
  std::vector<std::string> tok;
  for (int i = 0; i < 3; ++i)  // "# vtk DataFile...", the title, "BINARY"
    if (!b.header(tok)) b.fail("truncated header");
  std::vector<Vec3> points;
  std::vector<long long> conn, offsets, types, refs;
  bool have_points = false, have_cells = false;
  long long cell_data = -1;
  bool in_cell_data = false;
  auto take_ids = [&](const std::vector<double>& v) {
    refs.clear();
    for (double x : v) {
      if (!is_entity_id(x)) b.fail("CellEntityIds holds a value that is not an integer");
      refs.push_back(static_cast<long long>(x));
    }
  };
  while (b.header(tok)) {
    const std::string& kw = tok[0];
    if (kw == "DATASET") {
      if (tok.size() < 2 || tok[1] != "UNSTRUCTURED_GRID") b.fail("only DATASET UNSTRUCTURED_GRID is supported");
    } else if (kw == "POINTS" && tok.size() >= 3) {
      const long long n = b.count(tok[1], "point count");
      std::vector<double> xyz = b.values(3 * n, tok[2]);
      points.resize(static_cast<std::size_t>(n));
      for (std::size_t i = 0; i < points.size(); ++i) {
        points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
        if (!is_finite(points[i]))
          b.fail("point " + std::to_string(i) + " has a coordinate that is not a finite number");
      }
      have_points = true;
    } else if (kw == "CELLS" && tok.size() >= 3) {
      const long long n = b.count(tok[1], "cell count"), size = b.count(tok[2], "cell list size");
      std::vector<std::string> sub;
      // 5.x: OFFSETS type / CONNECTIVITY type; older: counts and ids as int32.
      if (!b.header(sub)) b.fail("truncated CELLS");
      if (sub[0] == "OFFSETS" && sub.size() >= 2) {
        offsets = b.integers(n, sub[1], "OFFSETS");
        if (!b.header(sub) || sub[0] != "CONNECTIVITY" || sub.size() < 2) b.fail("expected CONNECTIVITY after OFFSETS");
        conn = b.integers(size, sub[1], "CONNECTIVITY");
        if (offsets.empty() || offsets.front() != 0 || offsets.back() != size ||
            !std::is_sorted(offsets.begin(), offsets.end()))
          b.fail("OFFSETS are not a non-decreasing list from 0 to the connectivity size");
      } else {
        b.fail("binary CELLS without OFFSETS (VTK files before version 5) are not supported; save as ASCII");
      }
      have_cells = true;
    } else if (kw == "CELL_TYPES" && tok.size() >= 2) {
      types = b.integers(b.count(tok[1], "cell type count"), "int", "CELL_TYPES");
    } else if ((kw == "CELL_DATA" || kw == "POINT_DATA") && tok.size() >= 2) {
      in_cell_data = kw == "CELL_DATA";
      if (in_cell_data)
        cell_data = b.count(tok[1], "cell data count");
      else
        b.count(tok[1], "point data count");  // point arrays are skipped below by size
    } else if (kw == "SCALARS" && tok.size() >= 3) {
      const long long ncomp = tok.size() >= 4 ? b.count(tok[3], "component count") : 1;
      std::vector<std::string> lut;
      if (!b.header(lut) || lut[0] != "LOOKUP_TABLE") b.fail("expected LOOKUP_TABLE");
      const long long n = in_cell_data ? cell_data : static_cast<long long>(points.size());
      std::vector<double> v = b.values(n * ncomp, tok[2]);
      if (in_cell_data && tok[1] == "CellEntityIds" && ncomp == 1) take_ids(v);
    } else if (kw == "FIELD" && tok.size() >= 3) {
      const long long arrays = b.count(tok[2], "array count");
      for (long long k = 0; k < arrays; ++k) {
        std::vector<std::string> a;
        if (!b.header(a) || a.size() < 4) b.fail("malformed FIELD array header");
        const long long ncomp = b.count(a[1], "component count"), ntup = b.count(a[2], "tuple count");
        std::vector<double> v = b.values(ncomp * ntup, a[3]);
        if (in_cell_data && a[0] == "CellEntityIds" && ncomp == 1) take_ids(v);
      }
    } else if (kw == "METADATA") {
      b.fail("METADATA blocks are not supported");
    } else {
      b.fail("unexpected keyword '" + kw.substr(0, 40) + "' in a binary unstructured grid");
    }
  }
  if (!have_points) throw ParseFailure(path + ": no POINTS section");
  if (!have_cells) throw ParseFailure(path + ": no CELLS section");
  if (types.size() + 1 != offsets.size())
    throw ParseFailure(path + ": CELL_TYPES has " + std::to_string(types.size()) + " entries for " +
                       std::to_string(offsets.size() - 1) + " cells");
  if (!refs.empty() && refs.size() != types.size())
    throw ParseFailure(path + ": CellEntityIds has " + std::to_string(refs.size()) + " values for " +
                       std::to_string(types.size()) + " cells");
  return assemble(std::move(points), conn, offsets, types, refs,
                  [&](const std::string& msg) { throw ParseFailure(path + ": " + msg); });
}

}  // namespace

CellMesh read_vtk_legacy(const std::string& path, const std::string& text) {
  TextScanner sc(path, text, 0);
  std::vector<std::string_view> tok;
  if (!sc.next_line(tok) || tok.size() < 2 || tok[0] != "#" || tok[1] != "vtk")
    sc.fail("not a legacy VTK file (missing '# vtk DataFile Version' header)");
  sc.next_line(tok);  // title (may be anything)
  if (!sc.next_line(tok)) sc.fail("missing ASCII/BINARY line");
  if (tok[0] == "BINARY") return read_vtk_legacy_binary(path, text);
  if (tok[0] != "ASCII") sc.fail("expected ASCII or BINARY, found '" + std::string(tok[0].substr(0, 40)) + "'");
  sc.expect("DATASET");
  if (sc.token("dataset type") != "UNSTRUCTURED_GRID") sc.fail("only DATASET UNSTRUCTURED_GRID is supported");
  std::vector<Vec3> points;
  std::vector<long long> conn, offsets, types, refs;
  bool have_points = false, have_cells = false;
  long long ncell_data = -1;
  while (!sc.at_end()) {
    std::string kw(sc.token("a section keyword"));
    if (kw == "POINTS") {
      long long n = sc.integer_in("point count", 0, 2000000000);
      sc.token("point data type");
      sc.check_count_fits(n, 6, "points");
      points.resize(static_cast<std::size_t>(n));
      for (auto& p : points) p = Vec3{sc.coordinate("x"), sc.coordinate("y"), sc.coordinate("z")};
      have_points = true;
    } else if (kw == "CELLS") {
      long long n = sc.integer_in("cell count", 0, 2000000000);
      long long size = sc.integer_in("cell list size", 0, 4000000000LL);
      if (sc.peek() == "OFFSETS") {  // DataFile Version 5.x
        sc.token("OFFSETS");
        sc.token("offset type");
        sc.check_count_fits(n, 2, "offsets");
        offsets.resize(static_cast<std::size_t>(n));
        for (auto& o : offsets) o = sc.integer_in("offset", 0, 4000000000LL);
        sc.expect("CONNECTIVITY");
        sc.token("connectivity type");
        sc.check_count_fits(size, 2, "connectivity entries");
        conn.resize(static_cast<std::size_t>(size));
        for (auto& c : conn) c = sc.integer("point index");
        if (offsets.empty() || offsets.front() != 0 || offsets.back() != size ||
            !std::is_sorted(offsets.begin(), offsets.end()))
          sc.fail("OFFSETS are not a non-decreasing list from 0 to the connectivity size");
        offsets.pop_back();  // n offsets describe n-1 cells
        n -= 1;
      } else {
        sc.check_count_fits(size, 2, "cell list entries");
        offsets.reserve(static_cast<std::size_t>(n) + 1);
        offsets.push_back(0);
        long long used = 0;
        for (long long c = 0; c < n; ++c) {
          long long k = sc.integer_in("cell node count", 0, 1000);
          used += k + 1;
          if (used > size) sc.fail("the CELLS list is longer than its declared size " + std::to_string(size));
          for (long long q = 0; q < k; ++q) conn.push_back(sc.integer("point index"));
          offsets.push_back(static_cast<long long>(conn.size()));
        }
        if (used != size)
          sc.fail("the CELLS list size is " + std::to_string(used) + ", the header says " + std::to_string(size));
        offsets.pop_back();
      }
      offsets.push_back(static_cast<long long>(conn.size()));
      have_cells = true;
    } else if (kw == "CELL_TYPES") {
      long long n = sc.integer_in("cell type count", 0, 2000000000);
      sc.check_count_fits(n, 2, "cell types");
      types.resize(static_cast<std::size_t>(n));
      for (auto& t : types) t = sc.integer("cell type");
    } else if (kw == "CELL_DATA" || kw == "POINT_DATA") {
      long long n = sc.integer_in("data count", 0, 2000000000);
      bool cell = kw == "CELL_DATA";
      if (cell) ncell_data = n;
      // Attribute arrays until the next section or the end.
      while (!sc.at_end()) {
        std::string_view a = sc.peek();
        if (a == "CELL_DATA" || a == "POINT_DATA") break;
        std::string attr(sc.token("attribute"));
        if (attr == "SCALARS") {
          std::string name(sc.token("array name"));
          sc.token("data type");
          long long ncomp = 1;
          if (sc.peek() != "LOOKUP_TABLE") ncomp = sc.integer_in("component count", 1, 4);
          sc.expect("LOOKUP_TABLE");
          sc.token("table name");
          sc.check_count_fits(n * ncomp, 2, "values");
          const bool ids = cell && name == "CellEntityIds" && ncomp == 1;
          if (ids) refs.resize(static_cast<std::size_t>(n));
          for (long long i = 0; i < n * ncomp; ++i) {
            double v = sc.real("data value");
            if (ids) {
              if (!is_entity_id(v)) sc.fail("CellEntityIds value " + std::to_string(v) + " is not an integer");
              refs[static_cast<std::size_t>(i)] = static_cast<long long>(v);
            }
          }
        } else if (attr == "FIELD") {
          sc.token("field name");
          long long arrays = sc.integer_in("array count", 0, 10000);
          for (long long k = 0; k < arrays; ++k) {
            std::string name(sc.token("array name"));
            long long ncomp = sc.integer_in("component count", 1, 100);
            long long ntup = sc.integer_in("tuple count", 0, 2000000000);
            sc.token("data type");
            sc.check_count_fits(ncomp * ntup, 2, "values");
            const bool ids = cell && name == "CellEntityIds" && ncomp == 1;
            if (ids) refs.resize(static_cast<std::size_t>(ntup));
            for (long long i = 0; i < ncomp * ntup; ++i) {
              double v = sc.real("data value");
              if (!ids) continue;
              if (!is_entity_id(v)) sc.fail("CellEntityIds value " + std::to_string(v) + " is not an integer");
              refs[static_cast<std::size_t>(i)] = static_cast<long long>(v);
            }
          }
        } else if (attr == "VECTORS" || attr == "NORMALS") {
          sc.token("array name");
          sc.token("data type");
          for (long long i = 0; i < 3 * n; ++i) sc.real("data value");
        } else if (attr == "METADATA") {
          while (sc.token("'INFORMATION' or the end of METADATA") != "INFORMATION") {}
          sc.fail("METADATA blocks are not supported");
        } else {
          sc.fail("unsupported data attribute '" + attr.substr(0, 40) + "'");
        }
      }
    } else {
      sc.fail("unexpected keyword '" + kw.substr(0, 40) + "' in an unstructured grid");
    }
  }
  if (!have_points) throw ParseFailure(path + ": no POINTS section");
  if (!have_cells) throw ParseFailure(path + ": no CELLS section");
  if (types.size() + 1 != offsets.size())
    throw ParseFailure(path + ": CELL_TYPES has " + std::to_string(types.size()) + " entries for " +
                       std::to_string(offsets.size() - 1) + " cells");
  if (!refs.empty() && (refs.size() != types.size() || ncell_data != static_cast<long long>(types.size())))
    throw ParseFailure(path + ": CellEntityIds has " + std::to_string(refs.size()) + " values for " +
                       std::to_string(types.size()) + " cells");
  return assemble(std::move(points), conn, offsets, types, refs,
                  [&](const std::string& msg) { throw ParseFailure(path + ": " + msg); });
}

std::string write_vtk_legacy(const CellMesh& m, const std::vector<CellField>& fields) {
  FlatCells f = flatten(m);
  std::string out;
  out.reserve(m.points.size() * 60 + f.conn.size() * 8);
  line(out, "# vtk DataFile Version 2.0");
  line(out, "hexgap mesh");
  line(out, "ASCII");
  line(out, "DATASET UNSTRUCTURED_GRID");
  line(out, "POINTS", static_cast<long long>(m.points.size()), "double");
  for (const Vec3& p : m.points) line(out, p.x, p.y, p.z);
  line(out, "CELLS", static_cast<long long>(f.types.size()), static_cast<long long>(f.conn.size() + f.types.size()));
  for (std::size_t c = 0; c < f.types.size(); ++c) {
    put(out, f.offsets[c + 1] - f.offsets[c]);
    for (long long k = f.offsets[c]; k < f.offsets[c + 1]; ++k) {
      out += ' ';
      put(out, f.conn[static_cast<std::size_t>(k)]);
    }
    out += '\n';
  }
  line(out, "CELL_TYPES", static_cast<long long>(f.types.size()));
  for (long long t : f.types) line(out, t);
  line(out, "CELL_DATA", static_cast<long long>(f.types.size()));
  line(out, "SCALARS CellEntityIds int 1");
  line(out, "LOOKUP_TABLE default");
  for (long long r : f.refs) line(out, r);
  for (const CellField& field : fields) {
    line(out, "SCALARS", field.name, "double 1");
    line(out, "LOOKUP_TABLE default");
    for (double v : field_on_flat(m, field)) line(out, v);
  }
  return out;
}

// ---- VTU (XML, ASCII data arrays) ----

namespace {

// Finds the DataArray with attribute Name="name" inside [from, to); returns its
// text content and format attribute.
// The DataArray whose start tag begins at `pos`: its start tag and its
// content (empty for an empty element, <DataArray .../>, as appended arrays
// may be written).
enum class DataArrayAt { Found, TagNotClosed, ElementNotClosed };
DataArrayAt data_array_at(const std::string& xml, std::size_t pos, std::string_view& head, std::string_view& content,
                          std::size_t& content_offset) {
  const std::size_t close = xml.find('>', pos);
  if (close == std::string::npos) return DataArrayAt::TagNotClosed;
  head = std::string_view(xml.data() + pos, close - pos);
  content = std::string_view();
  content_offset = close + 1;
  if (xml[close - 1] == '/') return DataArrayAt::Found;
  const std::size_t end = xml.find("</DataArray>", close);
  if (end == std::string::npos) return DataArrayAt::ElementNotClosed;
  content = std::string_view(xml.data() + close + 1, end - close - 1);
  return DataArrayAt::Found;
}

bool find_data_array(const std::string& xml, std::size_t from, std::size_t to, const std::string& name,
                     std::string_view& head, std::string_view& content, std::size_t& content_offset) {
  std::string key = "Name=\"" + name + "\"";
  for (std::size_t pos = xml.find("<DataArray", from); pos != std::string::npos && pos < to;
       pos = xml.find("<DataArray", pos + 1)) {
    const DataArrayAt at = data_array_at(xml, pos, head, content, content_offset);
    if (at == DataArrayAt::TagNotClosed) return false;
    if (head.find(key) == std::string_view::npos) continue;
    if (at == DataArrayAt::ElementNotClosed) throw ParseFailure("DataArray '" + name + "' is not closed");
    return true;
  }
  return false;
}

bool is_ascii(std::string_view head) { return head.find("format=\"ascii\"") != std::string_view::npos; }

long long xml_attribute(const std::string& xml, const std::string& tag, const std::string& attr) {
  std::size_t pos = xml.find("<" + tag);
  if (pos == std::string::npos) throw ParseFailure("no <" + tag + "> element");
  std::size_t close = xml.find('>', pos);
  std::string head = xml.substr(pos, close - pos);
  std::size_t a = head.find(attr + "=\"");
  if (a == std::string::npos) throw ParseFailure("<" + tag + "> has no " + attr);
  long long v;
  std::size_t start = a + attr.size() + 2, end = head.find('"', start);
  if (!parse_integer(std::string_view(head).substr(start, end - start), v) || v < 0)
    throw ParseFailure("<" + tag + "> has an invalid " + attr);
  return v;
}

int line_of(const std::string& text, std::size_t offset) {
  return 1 + static_cast<int>(
                 std::count(text.begin(), text.begin() + static_cast<long>(std::min(offset, text.size())), '\n'));
}

}  // namespace

CellMesh read_vtu(const std::string& path, const std::string& xml) {
  try {
    if (xml.find("<VTKFile") == std::string::npos || xml.find("UnstructuredGrid") == std::string::npos)
      throw ParseFailure("not a VTK XML UnstructuredGrid file");
    if (xml.find("<Piece", xml.find("<Piece") + 1) != std::string::npos)
      throw ParseFailure("only one <Piece> is supported");
    const VtuLayout layout = vtu_layout(xml);
    // Before <AppendedData> (its raw bytes may hold anything, tags included).
    const std::string prefix = layout.has_appended ? xml.substr(0, xml.find("<AppendedData")) : std::string();
    const std::string& markup = layout.has_appended ? prefix : xml;
    long long np = xml_attribute(markup, "Piece", "NumberOfPoints");
    long long nc = xml_attribute(markup, "Piece", "NumberOfCells");
    std::size_t points_at = markup.find("<Points"), cells_at = markup.find("<Cells");
    if (points_at == std::string::npos || cells_at == std::string::npos)
      throw ParseFailure("missing <Points> or <Cells>");
    // Points: the first DataArray inside <Points>, whatever its name.
    std::vector<Vec3> points(static_cast<std::size_t>(np));
    {
      const std::size_t pos = markup.find("<DataArray", points_at);
      std::string_view head, content;
      std::size_t off = 0;
      if (pos == std::string::npos || data_array_at(markup, pos, head, content, off) != DataArrayAt::Found)
        throw ParseFailure("malformed <Points>");
      if (is_ascii(head)) {
        TextScanner ps(path, content);
        for (auto& p : points) p = Vec3{ps.coordinate("x"), ps.coordinate("y"), ps.coordinate("z")};
        if (!ps.at_end())
          throw ParseFailure("more point coordinates than NumberOfPoints (line " + std::to_string(line_of(xml, off)) +
                             ")");
      } else {
        const std::vector<double> v = vtu_binary_values(xml, layout, head, content, "Points");
        if (v.size() != 3 * points.size())
          throw ParseFailure("Points hold " + std::to_string(v.size()) + " values, expected " +
                             std::to_string(3 * points.size()));
        for (std::size_t i = 0; i < points.size(); ++i) {
          points[i] = Vec3{v[3 * i], v[3 * i + 1], v[3 * i + 2]};
          if (!non_finite_coordinates_allowed() &&
              !(std::isfinite(points[i].x) && std::isfinite(points[i].y) && std::isfinite(points[i].z)))
            throw ParseFailure("point " + std::to_string(i) + " has a coordinate that is not a finite number");
        }
      }
    }
    auto read_ints = [&](const std::string& name, long long count, std::vector<long long>& out, bool required) {
      std::size_t o = 0;
      std::string_view head, c;
      if (!find_data_array(markup, name == "CellEntityIds" ? 0 : cells_at, markup.size(), name, head, c, o)) {
        if (required) throw ParseFailure("no DataArray named '" + name + "'");
        return;
      }
      std::vector<double> values;
      if (is_ascii(head)) {
        TextScanner s(path, c);
        while (!s.at_end()) values.push_back(s.real(name.c_str()));
      } else {
        values = vtu_binary_values(xml, layout, head, c, name);
      }
      out.clear();
      for (double v : values) {
        // A finite integer in the range every index and id lives in (fuzz finding:
        // casting 4e60 to long long was undefined behaviour).
        if (v != std::floor(v) || std::fabs(v) > 4e18)
          throw ParseFailure("DataArray '" + name + "' holds " + std::to_string(v) + ", not an integer in range");
        out.push_back(static_cast<long long>(v));
      }
      if (count >= 0 && static_cast<long long>(out.size()) != count)
        throw ParseFailure("DataArray '" + name + "' has " + std::to_string(out.size()) + " values, expected " +
                           std::to_string(count));
    };
    std::vector<long long> conn, offsets, types, refs;
    read_ints("connectivity", -1, conn, true);
    read_ints("offsets", nc, offsets, true);
    read_ints("types", nc, types, true);
    read_ints("CellEntityIds", nc, refs, false);
    offsets.insert(offsets.begin(), 0);
    for (std::size_t i = 1; i < offsets.size(); ++i)
      if (offsets[i] < offsets[i - 1] || offsets[i] > static_cast<long long>(conn.size()))
        throw ParseFailure("offsets are not increasing within the connectivity");
    if (offsets.back() != static_cast<long long>(conn.size()))
      throw ParseFailure("the last offset does not match the connectivity size");
    return assemble(std::move(points), conn, offsets, types, refs,
                    [&](const std::string& msg) { throw ParseFailure(msg); });
  } catch (const ParseFailure& e) {
    std::string what = e.what();
    if (what.compare(0, path.size(), path) == 0) throw;
    throw ParseFailure(path + ": " + what);
  }
}

namespace {

// Writes DataArrays in one encoding; appended arrays collect their bytes in
// `appended`, each at its offset.
struct VtuArrayWriter {
  Encoding encoding;
  bool zlib;
  int header_bytes;
  std::string appended;

  // One DataArray of `values` as T (ASCII: one value or row per line).
  template <class T, class V>
  void write(std::string& out, const char* type, const std::string& name, int components,
             const std::vector<V>& values) {
    out += std::string("<DataArray type=\"") + type + "\" Name=\"" + name + "\"";
    if (components > 1) out += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    if (encoding == Encoding::Ascii) {
      out += " format=\"ascii\">\n";
      for (std::size_t i = 0; i < values.size(); ++i) {
        put(out, values[i]);
        out += (i + 1) % static_cast<std::size_t>(components) == 0 ? '\n' : ' ';
      }
      line(out, "</DataArray>");
      return;
    }
    const std::vector<T> typed(values.begin(), values.end());
    const VtuArrayBytes bytes = vtu_array_bytes(typed.data(), typed.size() * sizeof(T), zlib, header_bytes);
    if (encoding == Encoding::Appended) {
      out += " format=\"appended\" offset=\"" + std::to_string(appended.size()) + "\"/>\n";
      appended += bytes.header;
      appended += bytes.payload;
      return;
    }
    out += " format=\"binary\">\n";
    out += vtu_inline_binary(bytes, zlib);
    out += '\n';
    line(out, "</DataArray>");
  }
};

}  // namespace

std::size_t vtu_largest_array_bytes(const CellMesh& m) {
  std::size_t conn = m.corners.size() + 2 * m.edges.size() + 3 * m.triangles.size() + 4 * m.quads.size();
  for (const auto& b : m.cells) conn += b.vertices.size();
  const std::size_t elements = m.corners.size() + m.edges.size() + m.triangles.size() + m.quads.size() + m.cell_count();
  return std::max({24 * m.points.size(), 8 * conn, 8 * elements});
}

std::string write_vtu(const CellMesh& m, const std::vector<CellField>& fields, Encoding encoding, bool zlib,
                      int header_bytes) {
  FlatCells f = flatten(m);
  VtuArrayWriter arrays{encoding, zlib && encoding != Encoding::Ascii, header_bytes, {}};
  std::string out;
  out.reserve(encoding == Encoding::Ascii ? m.points.size() * 60 + f.conn.size() * 8 : 1024);
  line(out, "<?xml version=\"1.0\"?>");
  out += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"";
  out += header_bytes == 4 ? "UInt32\"" : "UInt64\"";
  line(out, arrays.zlib ? " compressor=\"vtkZLibDataCompressor\">" : ">");
  line(out, "<UnstructuredGrid>");
  out += "<Piece NumberOfPoints=\"" + std::to_string(m.points.size()) + "\" NumberOfCells=\"" +
         std::to_string(f.types.size()) + "\">\n";
  std::vector<double> xyz;
  xyz.reserve(3 * m.points.size());
  for (const Vec3& p : m.points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
  line(out, "<Points>");
  arrays.write<double>(out, "Float64", "Points", 3, xyz);
  line(out, "</Points>");
  line(out, "<Cells>");
  arrays.write<std::int64_t>(out, "Int64", "connectivity", 1, f.conn);
  const std::vector<long long> ends(f.offsets.begin() + 1, f.offsets.end());
  arrays.write<std::int64_t>(out, "Int64", "offsets", 1, ends);
  arrays.write<std::uint8_t>(out, "UInt8", "types", 1, f.types);
  line(out, "</Cells>");
  line(out, "<CellData Scalars=\"CellEntityIds\">");
  arrays.write<std::int32_t>(out, "Int32", "CellEntityIds", 1, f.refs);
  for (const CellField& field : fields) arrays.write<double>(out, "Float64", field.name, 1, field_on_flat(m, field));
  line(out, "</CellData>");
  line(out, "</Piece>");
  line(out, "</UnstructuredGrid>");
  if (encoding == Encoding::Appended) {
    line(out, "<AppendedData encoding=\"raw\">");
    out += '_';
    out += arrays.appended;
    out += '\n';
    line(out, "</AppendedData>");
  }
  line(out, "</VTKFile>");
  return out;
}

}  // namespace hexgap::io
