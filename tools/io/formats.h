// Internal to tools/io: per-format entry points used by mesh_io.cpp.
#pragma once
#include <string>
#include <vector>

#include "kernel/cell_mesh.h"
#include "tools/io/mesh_io.h"

namespace hexgap::io {

CellMesh read_medit(const std::string& path, const std::string& text);
std::string write_medit(const CellMesh& mesh);

CellMesh read_gmsh(const std::string& path, const std::string& text);
std::string write_gmsh41(const CellMesh& mesh, bool binary);

CellMesh read_vtk_legacy(const std::string& path, const std::string& text);
std::string write_vtk_legacy(const CellMesh& mesh, const std::vector<CellField>& fields);

CellMesh read_vtu(const std::string& path, const std::string& text);
// `encoding` is resolved already (not Auto); `header_bytes` 4 (UInt32) or 8
// (UInt64), and with 4 no array may reach 4 GiB (vtu_largest_array_bytes).
std::string write_vtu(const CellMesh& mesh, const std::vector<CellField>& fields, Encoding encoding, bool zlib,
                      int header_bytes = 8);
// The bytes of the largest array write_vtu writes for `mesh`, uncompressed.
std::size_t vtu_largest_array_bytes(const CellMesh& mesh);

// Abaqus / CalculiX .inp (written only).
std::string write_abaqus(const CellMesh& mesh);

// TetGen .node + .ele (either path given; the other is found beside it).
CellMesh read_tetgen_files(const std::string& path);

}  // namespace hexgap::io
