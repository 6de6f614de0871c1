#include "tools/io/mesh_io.h"

#include "tools/io/text_scanner.h"

#include "tools/io/formats.h"
#include "tools/io/parse_failure.h"
#include "tools/io/text_writer.h"

namespace hexgap::io {

bool is_surface_format(const std::string& path) {
  std::string e = extension_of(path);
  return e == ".obj" || e == ".off" || e == ".stl" || e == ".ply";
}

bool is_volume_format(const std::string& path) {
  std::string e = extension_of(path);
  return e == ".mesh" || e == ".msh" || e == ".vtk" || e == ".vtu" || e == ".node" || e == ".ele";
}

namespace {
Result<CellMesh> finish_cell_mesh(CellMesh m, const std::string& path);
}  // namespace

Result<CellMesh> read_cell_mesh(const std::string& path, const CellMeshReadOptions& options) {
  const NonFiniteCoordinates scope(options.allow_non_finite_points);
  try {
    std::string ext = extension_of(path);
    if (ext == ".node" || ext == ".ele") return finish_cell_mesh(read_tetgen_files(path), path);
    if (!is_volume_format(path))
      return Error{path + ": unknown volume mesh format '" + ext +
                   "' (expected .mesh, .msh, .vtk, .vtu, .node or .ele)"};
    return parse_cell_mesh(path, read_file_bytes(path));
  } catch (const ParseFailure& e) {
    return Error{e.what()};
  } catch (const std::bad_alloc&) {
    return Error{path + ": out of memory while reading"};
  }
}

Result<CellMesh> parse_cell_mesh(const std::string& path, const std::string& text) {
  try {
    std::string ext = extension_of(path);
    CellMesh m;
    if (ext == ".mesh")
      m = read_medit(path, text);
    else if (ext == ".msh")
      m = read_gmsh(path, text);
    else if (ext == ".vtk")
      m = read_vtk_legacy(path, text);
    else if (ext == ".vtu")
      m = read_vtu(path, text);
    else
      return Error{path + ": unknown volume mesh format '" + ext + "' (expected .mesh, .msh, .vtk or .vtu)"};
    return finish_cell_mesh(std::move(m), path);
  } catch (const ParseFailure& e) {
    return Error{e.what()};
  } catch (const std::bad_alloc&) {
    return Error{path + ": out of memory while reading"};
  }
}

namespace {
// A last structural check common to all formats (each reader checks its own
// indices already; this keeps the promise if one ever forgets).
Result<CellMesh> finish_cell_mesh(CellMesh m, const std::string& path) {
  const Index np = static_cast<Index>(m.points.size());
  auto in_range = [&](Index v) { return v >= 0 && v < np; };
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (Index v : m.triangles[i])
      if (!in_range(v)) return Error{path + ": triangle " + std::to_string(i) + " refers to a vertex out of range"};
  for (std::size_t i = 0; i < m.quads.size(); ++i)
    for (Index v : m.quads[i])
      if (!in_range(v)) return Error{path + ": quad " + std::to_string(i) + " refers to a vertex out of range"};
  for (int ti = 0; ti < kCellTypeCount; ++ti)
    for (Index v : m.cells[ti].vertices)
      if (!in_range(v))
        return Error{path + ": a " + std::string(cell_type_name(static_cast<CellType>(ti))) +
                     " refers to a vertex out of range"};
  return m;
}
}  // namespace

Result<TetMesh> read_tet_mesh(const std::string& path) {
  auto m = read_cell_mesh(path);
  if (!m) return m.error();
  const CellMesh& c = m.value();
  for (CellType t : {CellType::Pyramid, CellType::Prism, CellType::Hex})
    if (c.block(t).size() > 0)
      return Error{path + ": holds " + std::to_string(c.block(t).size()) + " " + cell_type_name(t) +
                   " cells; a tetrahedral mesh was expected"};
  if (c.block(CellType::Tet).size() == 0) return Error{path + ": holds no tetrahedra"};
  return tet_mesh_from_cells(c);
}

Result<Encoding> encoding_named(const std::string& name) {
  if (name == "auto") return Encoding::Auto;
  if (name == "ascii") return Encoding::Ascii;
  if (name == "binary") return Encoding::Binary;
  if (name == "appended") return Encoding::Appended;
  return Error{"unknown encoding '" + name + "' (expected auto, ascii, binary or appended)"};
}

Status check_write_options(const std::string& path, const CellMeshWriteOptions& o) {
  const std::string ext = extension_of(path);
  const bool vtu = ext == ".vtu", msh = ext == ".msh";
  if (o.zlib && !vtu) return Error{path + ": zlib compression is for .vtu outputs only"};
  if (o.vtu_uint32_headers && !vtu) return Error{path + ": UInt32 headers are for .vtu outputs only"};
  if (o.zlib && o.encoding == Encoding::Ascii) return Error{path + ": zlib compression needs a binary encoding"};
  if (o.encoding == Encoding::Appended && !vtu) return Error{path + ": the appended encoding is for .vtu outputs only"};
  if (o.encoding == Encoding::Binary && !vtu && !msh)
    return Error{path + ": " + ext + " has no binary encoding (.vtu and .msh have)"};
  return ok_status();
}

namespace {
// The encoding of a checked output: Auto resolved by the format and the cell count.
Encoding resolve_encoding(const CellMesh& mesh, const std::string& ext, const CellMeshWriteOptions& o) {
  if (o.encoding != Encoding::Auto) return o.encoding;
  if (ext != ".vtu" && ext != ".msh") return Encoding::Ascii;
  return o.zlib || mesh.cell_count() >= kBinaryCells ? Encoding::Binary : Encoding::Ascii;
}
}  // namespace

Status write_cell_mesh(const CellMesh& mesh, const std::string& path, const std::vector<CellField>& fields,
                       const CellMeshWriteOptions& options) {
  std::string ext = extension_of(path);
  if (Status st = check_write_options(path, options); !st) return st;
  const Encoding encoding = resolve_encoding(mesh, ext, options);
  if (ext == ".vtu" && options.vtu_uint32_headers && encoding != Encoding::Ascii &&
      vtu_largest_array_bytes(mesh) > 0xffffffffULL)
    return Error{path + ": an array of " + std::to_string(vtu_largest_array_bytes(mesh)) +
                 " bytes does not fit a UInt32 header (write UInt64 headers)"};
  std::string content;
  if (ext == ".mesh")
    content = write_medit(mesh);
  else if (ext == ".msh")
    content = write_gmsh41(mesh, encoding == Encoding::Binary);
  else if (ext == ".vtu")
    content = write_vtu(mesh, fields, encoding, options.zlib, options.vtu_uint32_headers ? 4 : 8);
  else if (ext == ".vtk")
    content = write_vtk_legacy(mesh, fields);
  else if (ext == ".inp")
    content = write_abaqus(mesh);
  else
    return Error{path + ": unknown output format '" + ext + "' (expected .mesh, .msh, .vtu, .vtk or .inp)"};
  return write_file_atomically(path, content);
}

Status write_surface(const PolySurface& s, const std::string& path) {
  std::string ext = extension_of(path);
  std::string out;
  if (ext == ".obj") {
    for (const Vec3& p : s.points) line(out, 'v', p.x, p.y, p.z);
    for (const Facet& f : s.facets) {
      out += 'f';
      for (int k = 0; k < f.size(); ++k) {
        out += ' ';
        put(out, f.v[k] + 1);
      }
      out += '\n';
    }
  } else if (ext == ".off") {
    line(out, "OFF");
    line(out, static_cast<long long>(s.points.size()), static_cast<long long>(s.facets.size()), 0);
    for (const Vec3& p : s.points) line(out, p.x, p.y, p.z);
    for (const Facet& f : s.facets) {
      put(out, f.size());
      for (int k = 0; k < f.size(); ++k) {
        out += ' ';
        put(out, f.v[k]);
      }
      out += '\n';
    }
  } else if (ext == ".mesh") {
    CellMesh m;
    m.points = s.points;
    for (std::size_t i = 0; i < s.facets.size(); ++i) {
      const Facet& f = s.facets[i];
      int ref = i < s.refs.size() ? s.refs[i] : 0;
      if (f.size() == 3) {
        m.triangles.push_back({f.v[0], f.v[1], f.v[2]});
        m.triangle_refs.push_back(ref);
      } else {
        m.quads.push_back(f.v);
        m.quad_refs.push_back(ref);
      }
    }
    out = write_medit(m);
  } else {
    return Error{path + ": unknown surface output format '" + ext + "' (expected .obj, .off or .mesh)"};
  }
  return write_file_atomically(path, out);
}

}  // namespace hexgap::io
