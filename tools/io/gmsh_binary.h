// Internal to tools/io: the binary sections of Gmsh 4.1 files ("4.1 1 8":
// 4-byte ints, 8-byte size_t and doubles, either byte order as the file's
// first int says). Each reader starts at the first byte after its section's
// name line and leaves the cursor after its last binary value; every count is
// checked against the bytes left before anything is allocated.
#pragma once
#include <string>

#include "kernel/cell_mesh.h"
#include "tools/io/binary.h"
#include "tools/io/gmsh_blocks.h"

namespace hexgap::io {

// $Entities: (dim, entity tag) -> its first physical tag.
void read_entities_41_binary(BinaryCursor& in, GmshTagMap& physical);
void read_nodes_41_binary(BinaryCursor& in, CellMesh& m, GmshNodeTable& nodes);
void read_elements_41_binary(BinaryCursor& in, CellMesh& m, const GmshNodeTable& nodes, const GmshTagMap& physical);

// The $Entities, $Nodes and $Elements sections of `plan`, little endian,
// each with its name lines.
std::string write_gmsh41_binary_sections(const CellMesh& m, const GmshPlan& plan);

}  // namespace hexgap::io
