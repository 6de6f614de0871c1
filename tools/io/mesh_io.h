// hexgap's file formats. Every reader returns a Result whose error names the
// file and the line, byte offset or element at fault; no exception escapes.
// Every writer is atomic: it writes a temporary file beside the target and
// renames it, so a failed run leaves no partial output.
//
// Node orders are converted to and from kernel/cells.h in exactly one place
// per format (see node_order.h).
#pragma once
#include <string>
#include <vector>

#include "kernel/cell_mesh.h"
#include "kernel/result.h"
#include "kernel/surface.h"
#include "kernel/tet_mesh.h"

namespace hexgap::io {

// Surfaces: .obj .off .stl (ASCII/binary) .ply (ASCII/binary).
Result<PolySurface> read_surface(const std::string& path);
// The same from bytes in memory; `name` gives the format (extension) and names
// the source in messages (used by the fuzz targets).
Result<PolySurface> parse_surface(const std::string& name, const std::string& bytes);
bool is_surface_format(const std::string& path);

// Volume meshes: .mesh (MEDIT), .msh (Gmsh 2.2 ASCII, 4.1 ASCII or binary),
// .vtk (legacy ASCII unstructured grid), .vtu (VTK XML: ASCII, base64 or
// appended data, raw or zlib), .node/.ele (TetGen,
// either name). Cell references / CellEntityIds / physical tags become refs.
// With allow_non_finite_points, vertex coordinates may be nan or inf (the
// validator's reading: such a mesh is invalid, not unreadable).
struct CellMeshReadOptions {
  bool allow_non_finite_points = false;
};
Result<CellMesh> read_cell_mesh(const std::string& path, const CellMeshReadOptions& options = {});
// The same from bytes in memory (.mesh .msh .vtk .vtu; not the two-file TetGen format).
Result<CellMesh> parse_cell_mesh(const std::string& name, const std::string& bytes);
bool is_volume_format(const std::string& path);

// A tet mesh: read_cell_mesh, then every volume cell must be a tet.
Result<TetMesh> read_tet_mesh(const std::string& path);

// Per-cell scalar fields written alongside the cells (.vtu, .vtk), in the
// order: tets, pyramids, prisms, hexes.
struct CellField {
  std::string name;
  std::vector<double> values;
};

// How .vtu and .msh files store their numbers. Auto: ASCII below
// kBinaryCells cells, binary from there on, where text would be several times
// larger and slower to read. Binary: .vtu base64 inside each DataArray, .msh
// the Gmsh 4.1 binary form. Appended: .vtu only, raw bytes in one
// <AppendedData> block (the most compact; what ParaView writes).
enum class Encoding { Auto, Ascii, Binary, Appended };
constexpr std::size_t kBinaryCells = 100000;
struct CellMeshWriteOptions {
  Encoding encoding = Encoding::Auto;
  bool zlib = false;  // .vtu only: zlib-compressed blocks (with Auto, always binary)
  // .vtu only: UInt32 array headers (VTK's older default, for readers that
  // know no other) instead of UInt64; an array of 4 GiB or more is an Error.
  bool vtu_uint32_headers = false;
};
// The encoding named by "auto", "ascii", "binary" or "appended"; an Error naming the word otherwise.
Result<Encoding> encoding_named(const std::string& name);

// Ok when the file `path` names can be written with `options`; else an Error
// naming the file and what its format lacks (the CLI checks before any work).
Status check_write_options(const std::string& path, const CellMeshWriteOptions& options);

// Writers by extension: .mesh .msh .vtu .vtk .inp (Abaqus / CalculiX; no
// reader). Options check_write_options refuses give its Error, and nothing
// is written.
Status write_cell_mesh(const CellMesh& mesh, const std::string& path, const std::vector<CellField>& fields = {},
                       const CellMeshWriteOptions& options = {});
// Surfaces: .obj .off .mesh (Triangles/Quadrilaterals only).
Status write_surface(const PolySurface& s, const std::string& path);

// Lower-case extension with the dot ("a/b.VTK" -> ".vtk"), "" when none.
std::string extension_of(const std::string& path);

// Writes `content` to `path` atomically (temporary file in the same folder + rename).
Status write_file_atomically(const std::string& path, const std::string& content);

}  // namespace hexgap::io
