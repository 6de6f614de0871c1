// tools/io: round trips per cell type per format, every surface reader on a
// known cube, parameterization files. Oracle: bit-identical data back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "robust/cell_mesh_checks.h"
#include "tests/test_util.h"
#include "tools/io/formats.h"
#include "tools/io/mesh_io.h"
#include "tools/io/param_io.h"

namespace hexgap {
namespace {

// One cell of each type, sharing nothing, plus boundary faces and tags.
CellMesh one_of_each() {
  CellMesh m;
  const Vec3 tet[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Vec3 pyr[5] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
  const Vec3 pri[6] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  const Vec3 hex[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  auto add = [&](CellType t, const Vec3* p, double dx, int ref) {
    std::vector<Index> v;
    for (int k = 0; k < vertex_count(t); ++k) {
      v.push_back(static_cast<Index>(m.points.size()));
      m.points.push_back(p[k] + Vec3{dx, 0.1 * dx, 1.0 / 3.0});
    }
    m.add_cell(t, v.data(), ref);
  };
  add(CellType::Tet, tet, 0, 0);  // refs 0 and negative must survive every format
  add(CellType::Pyramid, pyr, 2, -3);
  add(CellType::Prism, pri, 4, 9);
  add(CellType::Hex, hex, 6, 10);
  m.triangles.push_back({0, 1, 2});
  m.triangle_refs.push_back(3);
  m.quads.push_back({4, 5, 6, 7});
  m.quad_refs.push_back(4);
  m.edges.push_back({0, 1});
  m.edge_refs.push_back(5);
  m.corners.push_back(3);
  m.corner_refs.push_back(6);
  return m;
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, EveryCellTypeComesBackIdentical) {
  const std::string ext = GetParam();
  CellMesh m = one_of_each();
  std::string path = test::temp_dir() + "/m" + ext;
  ASSERT_TRUE(io::write_cell_mesh(m, path).ok());
  auto back = io::read_cell_mesh(path);
  ASSERT_TRUE(back.ok()) << back.error_message();
  const CellMesh& r = back.value();
  ASSERT_EQ(r.points.size(), m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i) EXPECT_TRUE(same_coordinates(r.points[i], m.points[i])) << i;
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    CellType t = static_cast<CellType>(ti);
    EXPECT_EQ(r.block(t).vertices, m.block(t).vertices) << cell_type_name(t);
    EXPECT_EQ(r.block(t).refs, m.block(t).refs) << cell_type_name(t);
  }
  EXPECT_EQ(r.triangles, m.triangles);
  EXPECT_EQ(r.triangle_refs, m.triangle_refs);
  EXPECT_EQ(r.quads, m.quads);
  EXPECT_EQ(r.quad_refs, m.quad_refs);
  EXPECT_EQ(r.edges, m.edges);
  EXPECT_EQ(r.edge_refs, m.edge_refs);
  EXPECT_EQ(r.corners, m.corners);
  // no temporary file left beside the output
  std::ifstream probe(path + ".tmp");
  EXPECT_FALSE(probe.good());
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::Values(".mesh", ".msh", ".vtu", ".vtk"),
                         [](const auto& p) { return p.param.substr(1); });

// Every binary .vtu encoding (base64 inline or raw appended, zlib or not)
// holds exactly what the ASCII one does: the same points bit for bit, cells
// and refs; the file says which encoding it is.
TEST(VtuBinary, EveryEncodingReadsBackAsTheAsciiDoes) {
  const CellMesh m = one_of_each();
  auto a = io::parse_cell_mesh("a.vtu", io::write_vtu(m, {}, io::Encoding::Ascii, false));
  ASSERT_TRUE(a.ok()) << a.error_message();
  test::expect_same_mesh(m, a.value());
  for (io::Encoding e : {io::Encoding::Binary, io::Encoding::Appended})
    for (bool zlib : {false, true})
      for (int header : {4, 8}) {
        const std::string text = io::write_vtu(m, {}, e, zlib, header);
        const char* format = e == io::Encoding::Binary ? "format=\"binary\"" : "format=\"appended\"";
        EXPECT_NE(text.find(format), std::string::npos);
        EXPECT_EQ(text.find("format=\"ascii\""), std::string::npos);
        EXPECT_EQ(text.find("vtkZLibDataCompressor") != std::string::npos, zlib);
        EXPECT_NE(text.find(header == 4 ? "header_type=\"UInt32\"" : "header_type=\"UInt64\""), std::string::npos);
        auto b = io::parse_cell_mesh("b.vtu", text);
        ASSERT_TRUE(b.ok()) << b.error_message();
        SCOPED_TRACE(std::string(format) + (zlib ? " zlib " : " ") + std::to_string(header));
        test::expect_same_mesh(a.value(), b.value());
      }
}

// zlib blocks of kVtuZlibBlock bytes: an array of several blocks, and the
// compressed file smaller than the raw one for regular data.
TEST(VtuBinary, ZlibSplitsLargeArraysIntoBlocks) {
  CellMesh m;
  for (int i = 0; i < 20000; ++i) m.points.push_back({double(i % 100), double(i / 100), 0.5});
  for (int i = 0; i + 3 < 20000; i += 4) {
    Index v[4] = {i, i + 1, i + 2, i + 3};
    m.add_cell(CellType::Tet, v);
  }
  const std::string raw = io::write_vtu(m, {}, io::Encoding::Appended, false);
  const std::string packed = io::write_vtu(m, {}, io::Encoding::Appended, true);
  EXPECT_LT(packed.size(), raw.size() / 2);
  auto a = io::parse_cell_mesh("a.vtu", raw), b = io::parse_cell_mesh("b.vtu", packed);
  ASSERT_TRUE(a.ok()) << a.error_message();
  ASSERT_TRUE(b.ok()) << b.error_message();
  test::expect_same_mesh(a.value(), b.value());
}

// The largest array of a .vtu (what a UInt32 header must hold) against its
// count by hand: 10 points (240 bytes of coordinates) and 20 tets (80
// connectivity entries, 640 bytes).
TEST(VtuBinary, LargestArrayIsCountedByHand) {
  CellMesh m;
  for (int i = 0; i < 10; ++i) m.points.push_back({double(i), 0, 0});
  for (int t = 0; t < 20; ++t) {
    Index v[4] = {0, 1, 2, 3};
    m.add_cell(CellType::Tet, v);
  }
  EXPECT_EQ(io::vtu_largest_array_bytes(m), 640u);
  m.cells[0] = {};
  EXPECT_EQ(io::vtu_largest_array_bytes(m), 240u);
}

// Gmsh 4.1 binary holds what the ASCII file does, refs included.
TEST(GmshBinary, ReadsBackAsTheAsciiDoes) {
  CellMesh m = one_of_each();
  const std::string binary = io::write_gmsh41(m, true);
  EXPECT_EQ(binary.compare(0, 20, "$MeshFormat\n4.1 1 8\n"), 0);
  auto a = io::parse_cell_mesh("a.msh", io::write_gmsh41(m, false)), b = io::parse_cell_mesh("b.msh", binary);
  ASSERT_TRUE(a.ok()) << a.error_message();
  ASSERT_TRUE(b.ok()) << b.error_message();
  test::expect_same_mesh(m, a.value());
  test::expect_same_mesh(a.value(), b.value());
}

// Cut anywhere, a binary .msh is refused with a message naming the file, and
// never read past its end.
TEST(GmshBinary, EveryTruncationIsAClearError) {
  const std::string binary = io::write_gmsh41(one_of_each(), true);
  const std::size_t body = binary.find("$Entities");
  for (std::size_t n = body; n + 14 < binary.size(); n += 7) {
    auto r = io::parse_cell_mesh("cut.msh", binary.substr(0, n));
    ASSERT_FALSE(r.ok()) << n;
    EXPECT_EQ(r.error_message().compare(0, 8, "cut.msh:"), 0) << r.error_message();
  }
}

// The header's promises are checked: the byte-order int, the data size, and
// binary files of version 2.2 (not read) are each named.
TEST(GmshBinary, HeaderFaultsAreNamed) {
  std::string binary = io::write_gmsh41(one_of_each(), true);
  std::string bad_marker = binary;
  bad_marker[20] = 7;
  std::string bad_size = binary;
  bad_size[18] = '4';
  const std::string v22 = "$MeshFormat\n2.2 1 8\n\x01\0\0\0\n$EndMeshFormat\n";
  for (const auto& [text, words] :
       {std::pair{bad_marker, "byte order"}, std::pair{bad_size, "data size 4"}, std::pair{v22, "4.1 only"}}) {
    auto r = io::parse_cell_mesh("h.msh", text);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error_message().find(words), std::string::npos) << r.error_message();
  }
}

// An encoding a format has not is refused before anything is written.
TEST(WriteOptions, EncodingsAFormatHasNotAreRefused) {
  const std::string d = test::temp_dir();
  const CellMesh m = one_of_each();
  EXPECT_FALSE(io::write_cell_mesh(m, d + "/a.mesh", {}, {io::Encoding::Binary, false}).ok());
  EXPECT_FALSE(io::write_cell_mesh(m, d + "/a.msh", {}, {io::Encoding::Appended, false}).ok());
  EXPECT_FALSE(io::write_cell_mesh(m, d + "/a.msh", {}, {io::Encoding::Auto, true}).ok());
  EXPECT_FALSE(io::write_cell_mesh(m, d + "/a.vtu", {}, {io::Encoding::Ascii, true}).ok());
  EXPECT_FALSE(io::write_cell_mesh(m, d + "/a.msh", {}, {io::Encoding::Binary, false, true}).ok());
  for (const char* f : {"/a.mesh", "/a.msh", "/a.vtu"}) EXPECT_FALSE(std::ifstream(d + f).good()) << f;
  EXPECT_TRUE(io::write_cell_mesh(m, d + "/b.vtu", {}, {io::Encoding::Auto, true}).ok());
  EXPECT_FALSE(io::encoding_named("base64").ok());
}

TEST(VtkOrder, WedgeIsPermutedInTheFile) {
  // VTK's wedge lists the bottom triangle the other way round: the file must hold (0,2,1,3,5,4).
  CellMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  Index v[6] = {0, 1, 2, 3, 4, 5};
  m.add_cell(CellType::Prism, v);
  std::string path = test::temp_dir() + "/w.vtk";
  ASSERT_TRUE(io::write_cell_mesh(m, path).ok());
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\n6 0 2 1 3 5 4\n"), std::string::npos);
}

PolySurface expect_cube(const std::string& path) {
  auto s = io::read_surface(path);
  EXPECT_TRUE(s.ok()) << s.error_message();
  if (!s.ok()) return {};
  EXPECT_EQ(s.value().points.size(), 8u);
  EXPECT_EQ(s.value().triangle_count(), 12u);
  return s.value();
}

TEST(SurfaceReaders, ObjOffAndTheirWritersAgree) {
  std::string d = test::temp_dir();
  PolySurface cube = test::unit_cube_triangles();
  for (const char* ext : {".obj", ".off"}) {
    std::string p = d + "/c" + ext;
    ASSERT_TRUE(io::write_surface(cube, p).ok());
    PolySurface back = expect_cube(p);
    for (std::size_t i = 0; i < back.facets.size(); ++i) EXPECT_EQ(back.facets[i].v, cube.facets[i].v);
  }
}

TEST(SurfaceReaders, ObjSlashesNegativeIndicesAndQuads) {
  std::string p = test::temp_dir() + "/q.obj";
  test::write_text(
      p,
      "# a quad cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "vn 0 0 1\ng cube\nf 1/1/1 4/1/1 3//1 2\nf -4 -3 -2 -1\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  auto s = io::read_surface(p);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(s.value().quad_count(), 6u);
  EXPECT_EQ(s.value().facets[1].v, (std::array<Index, 4>{4, 5, 6, 7}));
}

std::string stl_ascii(const PolySurface& s) {
  std::string out = "solid cube\n";
  for (const Facet& f : s.facets) {
    out += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = s.points[f.v[k]];
      out += "   vertex " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    }
    out += "  endloop\n endfacet\n";
  }
  return out + "endsolid cube\n";
}

std::string stl_binary(const PolySurface& s) {
  std::string out(80, ' ');
  std::uint32_t n = static_cast<std::uint32_t>(s.facets.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const Facet& f : s.facets) {
    float rec[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) rec[3 + 3 * k + c] = static_cast<float>(s.points[f.v[k]][c]);
    out.append(reinterpret_cast<const char*>(rec), 48);
    out.append(2, '\0');
  }
  return out;
}

TEST(SurfaceReaders, StlAsciiAndBinaryMergeCorners) {
  std::string d = test::temp_dir();
  PolySurface cube = test::unit_cube_triangles();
  test::write_text(d + "/a.stl", stl_ascii(cube));
  test::write_text(d + "/b.stl", stl_binary(cube));
  expect_cube(d + "/a.stl");
  expect_cube(d + "/b.stl");
}

std::string ply_header(const std::string& format, bool extra) {
  std::string h = "ply\nformat " + format +
                  " 1.0\ncomment test\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n";
  if (extra) h += "property uchar red\n";
  return h + "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
}

TEST(SurfaceReaders, PlyAsciiAndBinary) {
  std::string d = test::temp_dir();
  PolySurface cube = test::unit_cube_triangles();
  std::string ascii = ply_header("ascii", true);
  for (const Vec3& p : cube.points)
    ascii += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + " 255\n";
  for (const Facet& f : cube.facets)
    ascii += "3 " + std::to_string(f.v[0]) + " " + std::to_string(f.v[1]) + " " + std::to_string(f.v[2]) + "\n";
  test::write_text(d + "/a.ply", ascii);
  expect_cube(d + "/a.ply");
  std::string bin = ply_header("binary_little_endian", false);
  for (const Vec3& p : cube.points)
    for (int c = 0; c < 3; ++c) {
      float x = static_cast<float>(p[c]);
      bin.append(reinterpret_cast<const char*>(&x), 4);
    }
  for (const Facet& f : cube.facets) {
    bin += static_cast<char>(3);
    for (int k = 0; k < 3; ++k) {
      std::int32_t i = f.v[k];
      bin.append(reinterpret_cast<const char*>(&i), 4);
    }
  }
  test::write_text(d + "/b.ply", bin);
  PolySurface b = expect_cube(d + "/b.ply");
  for (std::size_t i = 0; i < b.facets.size(); ++i) EXPECT_EQ(b.facets[i].v, cube.facets[i].v);
}

TEST(TetgenFiles, NodeAndEleWithOneBasedNumbering) {
  std::string d = test::temp_dir();
  test::write_text(d + "/t.node", "# nodes\n4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n");
  test::write_text(d + "/t.ele", "1 4 1\n1 1 2 3 4 5\n");
  auto m = io::read_tet_mesh(d + "/t.ele");
  ASSERT_TRUE(m.ok()) << m.error_message();
  EXPECT_EQ(m.value().tets[0], (std::array<Index, 4>{0, 1, 2, 3}));
  EXPECT_EQ(m.value().tet_refs[0], 5);
}

// A non-finite vertex: refused by default (the mesher's input), read on
// request (the validator's), in every cell-mesh format with coordinates in
// text; the validator then fails vertices.finite, naming the vertex, and
// runs no check that would need finite coordinates.
TEST(NonFiniteVertices, RefusedByDefaultReadForTheValidator) {
  const std::string d = test::temp_dir();
  const std::string files[][2] = {
      {"t.mesh",
       "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 nan 0 0\n0 0 1 0\n"
       "Tetrahedra\n1\n1 2 3 4 0\nEnd\n"},
      {"t.msh",
       "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 inf 0\n4 0 0 1\n"
       "$EndNodes\n$Elements\n1\n1 4 0 1 2 3 4\n$EndElements\n"},
      {"t.vtk",
       "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0\n1 0 0\n"
       "0 -nan 0\n0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"}};
  for (const auto& [name, text] : files) {
    SCOPED_TRACE(name);
    test::write_text(d + "/" + name, text);
    auto refused = io::read_cell_mesh(d + "/" + name);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error_message().find(name), std::string::npos) << refused.error_message();
    io::CellMeshReadOptions options;
    options.allow_non_finite_points = true;
    auto read = io::read_cell_mesh(d + "/" + name, options);
    ASSERT_TRUE(read.ok()) << read.error_message();
    const CellMeshValidation v = validate_cell_mesh(read.value());
    EXPECT_FALSE(v.valid());
    ASSERT_EQ(v.checks.size(), 1u);
    EXPECT_EQ(v.checks[0].id, "vertices.finite");
    ASSERT_EQ(v.checks[0].examples.size(), 1u);
    EXPECT_EQ(v.checks[0].examples[0].rfind("vertex 2 ", 0), 0u) << v.checks[0].examples[0];
    // Finite again: every check runs.
    CellMesh fixed = read.value();
    fixed.points[2] = {0, 1, 0};
    EXPECT_GT(validate_cell_mesh(fixed).checks.size(), 1u);
  }
}

TEST(Gmsh, Version22IsRead) {
  std::string p = test::temp_dir() + "/t.msh";
  test::write_text(p,
                   "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 4 \"vol\"\n$EndPhysicalNames\n"
                   "$Nodes\n4\n10 0 0 0\n20 1 0 0\n30 0 1 0\n40 0 0 1\n$EndNodes\n"
                   "$Elements\n2\n1 2 2 6 1 10 20 30\n2 4 2 4 1 10 20 30 40\n$EndElements\n");
  auto m = io::read_cell_mesh(p);
  ASSERT_TRUE(m.ok()) << m.error_message();
  EXPECT_EQ(m.value().block(CellType::Tet).refs, std::vector<int>{4});
  EXPECT_EQ(m.value().triangle_refs, std::vector<int>{6});
  EXPECT_EQ(m.value().block(CellType::Tet).vertices, (std::vector<Index>{0, 1, 2, 3}));
}

TEST(Parameterization, RoundTripKeepsNanAndInfinities) {
  Parameterization p;
  p.corners.push_back({{{0, 0.5, 1e300}, {NAN, 1, 2}, {HUGE_VAL, -HUGE_VAL, 3}, {-0.0, 1.0 / 3.0, 7}}});
  p.facet_valid.push_back({1, 0, 1, 1});
  std::string path = test::temp_dir() + "/p.txt";
  ASSERT_TRUE(io::write_parameterization(p, path).ok());
  auto back = io::read_parameterization(path, 1);
  ASSERT_TRUE(back.ok()) << back.error_message();
  const auto& c = back.value().corners[0];
  EXPECT_EQ(c[0][2], 1e300);
  EXPECT_TRUE(std::isnan(c[1][0]));
  EXPECT_EQ(c[2][0], HUGE_VAL);
  EXPECT_EQ(c[2][1], -HUGE_VAL);
  EXPECT_EQ(c[3][1], 1.0 / 3.0);
  EXPECT_EQ(back.value().facet_valid[0], (std::array<unsigned char, 4>{1, 0, 1, 1}));
  // The tet count must match the mesh.
  auto wrong = io::read_parameterization(path, 2);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().message.find("1 tets"), std::string::npos);
}

TEST(Parameterization, SharedPlainLayoutIsDetected) {
  std::string path = test::temp_dir() + "/shared.uvw.txt";
  test::write_text(path, "# comment\n# another\n1\n0 0 0 1 0 0 0 1 0 0 0 1 1 1 0 1\n");
  auto p = io::read_parameterization(path);
  ASSERT_TRUE(p.ok()) << p.error_message();
  EXPECT_EQ(p.value().corners[0][3][2], 1.0);
  EXPECT_EQ(p.value().facet_valid[0][2], 0);
}

TEST(AtomicWrite, FailureLeavesNothingBehind) {
  std::string d = test::temp_dir();
  Status st = io::write_file_atomically(d + "/no/such/dir/out.mesh", "x");
  EXPECT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("out.mesh"), std::string::npos);
}

}  // namespace
}  // namespace hexgap
