// Every reader on files made broken on purpose: each must return an Error
// whose one-line message names the file and says what is wrong (and where).
#include <gtest/gtest.h>

#include <limits>

#include "tests/test_util.h"
#include "tools/io/mesh_io.h"
#include "tools/io/param_io.h"

namespace hexgap {
namespace {

struct Broken {
  const char* name;  // file name (extension picks the reader)
  std::string content;
  const char* expect;  // substring of the message
};

const std::string kTet = "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";

std::vector<Broken> broken_files() {
  return {
      {"nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", ":2: vertex coordinate 'nan' is not a finite number"},
      {"inf.obj", "v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n", ":2:"},
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", ":4: face index 4 is out of range"},
      {"zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "face index 0 is out of range"},
      {"text.obj", "v 0 0 0\nv 1 zero 0\n", ":2: vertex coordinate 'zero'"},
      {"penta.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 2 0\nf 1 2 3 4 5\n", "5 vertices"},
      {"short.obj", "v 0 0\n", ":1: a vertex needs three coordinates"},
      {"unknown.obj", "v 0 0 0\nxyz 1\n", ":2: unknown OBJ statement 'xyz'"},
      {"empty.obj", "", "no facets"},
      {"header.off", "FOO\n", "expected the header 'OFF'"},
      {"truncated.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n", "declares 4 vertices but the file is too short"},
      {"truncated2.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "unexpected end of file"},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "vertex index 3 is out of range"},
      {"huge.off", "OFF\n999999999999 1 0\n", "out of range"},
      {"negative.off", "OFF\n-3 1 0\n", "out of range"},
      {"trailing.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n7 7 7\n", "unexpected data"},
      {"nan.off", "OFF\n3 1 0\n0 0 0\nNaN 0 0\n0 1 0\n3 0 1 2\n", "expected x (a finite number), found 'NaN'"},
      {"short.stl", "abc", "too short"},
      {"bad.stl", "solid x\n facet normal 0 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0\n", "expected"},
      {"count.stl", std::string(80, ' ') + std::string("\x05\x00\x00\x00", 4) + std::string(60, '\0'),
       "declares 5 triangles"},
      {"magic.ply", "plx\n", "not a PLY file"},
      {"noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\n", "no 'end_header'"},
      {"range.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n",
       "face 0: vertex index 9"},
      {"trunc.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 1\nproperty list uchar int vertex_indices\nend_header\n" +
           std::string(20, '\0'),
       "unexpected end of file"},
      // MEDIT
      {"unknown.mesh", kTet + "Bogus\n1\n", "unknown MEDIT section 'Bogus'"},
      {"range.mesh", kTet + "Tetrahedra\n1\n1 2 3 5 0\n", "vertex index 5 is out of range"},
      {"trunc.mesh", kTet + "Tetrahedra\n1\n1 2 3\n", "unexpected end of file"},
      {"nan.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 nan 0 0\n", ":5: expected y"},
      {"dim.mesh", "MeshVersionFormatted 2\nDimension 2\n", "only 3D meshes"},
      {"count.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n100000\n0 0 0 0\n", "too short"},
      {"order.mesh", "MeshVersionFormatted 2\nDimension 3\nTetrahedra\n1\n1 2 3 4 0\n", "before the Vertices section"},
      // Gmsh
      {"binary.msh", "$MeshFormat\n4.1 1 8\n$EndMeshFormat\n", "byte order marker"},
      {"version.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", "unsupported .msh version 3.0"},
      {"node.msh",
       "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 4 0 1 2 3 "
       "4\n$EndElements\n",
       "refers to node 2, which is not defined"},
      {"type.msh",
       "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 11 0 1 1 1 1 1 1 1 1 1 "
       "1\n$EndElements\n",
       "unsupported element type 11"},
      {"count41.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 2\n3 1 0 1\n1\n0 0 0\n$EndNodes\n",
       "the node blocks hold 1 nodes, the header says 2"},
      {"dup.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n",
       "node 1 is defined twice"},
      // VTK
      {"header.vtk", "hello\n", "not a legacy VTK file"},
      {"binary.vtk", "# vtk DataFile Version 2.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n\x01\x02",
       "do not fit in the rest of the file"},
      {"poly.vtk", "# vtk DataFile Version 2.0\nx\nASCII\nDATASET POLYDATA\n", "only DATASET UNSTRUCTURED_GRID"},
      {"count.vtk",
       "# vtk DataFile Version 2.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\n"
       "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n10\n",
       "has 3 nodes, expected 4"},
      {"range.vtk",
       "# vtk DataFile Version 2.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\n"
       "CELLS 1 5\n4 0 1 2 4\nCELL_TYPES 1\n10\n",
       "refers to point 4, out of range"},
      {"celltype.vtk",
       "# vtk DataFile Version 2.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\n"
       "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n42\n",
       "unsupported VTK cell type 42"},
      {"types.vtk",
       "# vtk DataFile Version 2.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\n"
       "CELLS 1 5\n4 0 1 2 3\n",
       "CELL_TYPES has 0 entries for 1 cells"},
      {"inf.vtk", "# vtk DataFile Version 2.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 1 double\n0 inf 0\n",
       ":6: expected y"},
      // VTU
      {"binary.vtu",  // "AAAA" is three bytes: not even the four of the header
       "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"1\" NumberOfCells=\"0\"><Points>"
       "<DataArray type=\"Float64\" "
       "format=\"binary\">AAAA</DataArray></Points><Cells></Cells></Piece></UnstructuredGrid></VTKFile>",
       "its binary data is truncated"},
      {"notvtu.vtu", "<xml/>", "not a VTK XML UnstructuredGrid"},
      // TetGen
      {"seq.node", "2 3 0 0\n1 0 0 0\n3 1 0 0\n", "node number 3 out of sequence"},
  };
}

TEST(MalformedInput, EveryReaderNamesFileAndFault) {
  std::string dir = test::temp_dir();
  for (const Broken& b : broken_files()) {
    std::string path = dir + "/" + b.name;
    test::write_text(path, b.content);
    std::string ext = io::extension_of(path);
    std::string message;
    if (io::is_surface_format(path)) {
      auto r = io::read_surface(path);
      ASSERT_FALSE(r.ok()) << b.name << " was accepted";
      message = r.error().message;
    } else {
      if (ext == ".node") test::write_text(dir + "/seq.ele", "0 4 0\n");
      auto r = io::read_cell_mesh(path);
      ASSERT_FALSE(r.ok()) << b.name << " was accepted";
      message = r.error().message;
    }
    EXPECT_NE(message.find(b.name), std::string::npos) << b.name << ": " << message;
    EXPECT_NE(message.find(b.expect), std::string::npos)
        << b.name << ": '" << message << "' lacks '" << b.expect << "'";
    EXPECT_EQ(message.find('\n'), std::string::npos) << b.name << ": message is not one line";
  }
}

// Fuzz finding (fuzz_read_surface, replay, 2026-12-12): a form feed inside a
// PLY header line made TextScanner::rest_of_line loop forever, allocating.
TEST(FuzzFindings, FormFeedInAHeaderLineIsWhiteSpace) {
  const std::string bytes(
      "ply\nfoist uchar int vertex_in\x0c"
      "dices\nend_header\n\0\0\0\0rmat binary_little_\x1bndian \x05"
      "1.0\nelem",
      84);
  auto r = io::parse_surface("ff.ply", bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("ff.ply:2: unknown PLY header line 'foist'"), std::string::npos)
      << r.error().message;
  // And in OBJ, a form feed between tokens is a separator.
  auto obj = io::parse_surface("ff.obj",
                               "v 0 0 0\nv 1\x0c"
                               "0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  ASSERT_TRUE(obj.ok()) << obj.error_message();
  EXPECT_EQ(obj.value().points[1].x, 1.0);
}

// Fuzz finding (libFuzzer + UBSan, fuzz_read_surface, 2026-12-12): a binary
// PLY list length stored as a float NaN passed the range test and was cast
// to int (undefined behaviour).
TEST(FuzzFindings, PlyListLengthThatIsNotANumber) {
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list float int vertex_indices\nend_header\n";
  bytes.append(24, '\0');
  const float nan = std::numeric_limits<float>::quiet_NaN();
  bytes.append(reinterpret_cast<const char*>(&nan), 4);
  auto r = io::parse_surface("nan.ply", bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("list length out of range"), std::string::npos) << r.error().message;
}

// Fuzz finding (libFuzzer + UBSan, fuzz_read_mesh, 2026-12-12): a .vtu
// connectivity value of 4.4e60 was cast to long long (undefined behaviour).
TEST(FuzzFindings, VtuIndexBeyondAnyInteger) {
  const std::string xml =
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"1\"><Points>"
      "<DataArray type=\"Float64\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points><Cells>"
      "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 "
      "4444444444444444444444444444444444444444444444444444444444444</DataArray>"
      "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>"
      "<DataArray type=\"UInt8\" Name=\"types\" "
      "format=\"ascii\">10</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>";
  auto r = io::parse_cell_mesh("huge.vtu", xml);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("not an integer in range"), std::string::npos) << r.error().message;
}

TEST(MalformedInput, MissingFileAndUnknownExtension) {
  auto a = io::read_surface("/nonexistent/x.obj");
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("cannot open"), std::string::npos);
  auto b = io::read_cell_mesh("/tmp/x.xyz");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message.find("unknown volume mesh format"), std::string::npos);
}

TEST(MalformedInput, TetMeshReaderRejectsOtherCells) {
  std::string p = test::temp_dir() + "/h.mesh";
  test::write_text(p,
                   "MeshVersionFormatted 2\nDimension 3\nVertices\n8\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 "
                   "1 0\n1 1 1 0\n0 1 1 0\n"
                   "Hexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n");
  auto r = io::read_tet_mesh(p);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("1 hex cells"), std::string::npos) << r.error().message;
}

TEST(MalformedInput, ParameterizationFiles) {
  std::string d = test::temp_dir();
  const std::pair<std::string, std::string> cases[] = {
      {"hexgap-parameterization 2\ntets 0\n", "format version 2 is out of range"},
      {"1\n0 0 0 1 0 0 0 1 0 0 0 1 1 1 0\n", "unexpected end of file"},
      {"1\n0 0 0 1 0 0 0 1 0 0 0 1 1 1 0 2\n", "facet validity flag 2 is out of range"},
      {"1\n0 0 zz 1 0 0 0 1 0 0 0 1 1 1 0 1\n", ":2: expected a parameter value, found 'zz'"},
      {"1\n0 0 0 1 0 0 0 1 0 0 0 1 1 1 0 1 5\n", "unexpected data after the last tet"},
  };
  for (const auto& [content, expect] : cases) {
    std::string path = d + "/p.txt";
    test::write_text(path, content);
    auto r = io::read_parameterization(path);
    ASSERT_FALSE(r.ok()) << content;
    EXPECT_NE(r.error().message.find(expect), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("p.txt"), std::string::npos);
  }
}

}  // namespace
}  // namespace hexgap
