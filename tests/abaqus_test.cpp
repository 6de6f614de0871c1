// The Abaqus / CalculiX writer: element types and sets checked on meshes
// built by hand, and a CalculiX patch test (uniaxial stress, whose exact
// solution is linear, so every element type must reproduce it at every node).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "robust/cell_mesh_checks.h"
#include "tests/test_util.h"
#include "tools/io/mesh_io.h"

namespace hexgap {
namespace {

double signed_volume(const CellMesh& m, Index a, Index b, Index c, Index d) {
  return dot(cross(m.points[b] - m.points[a], m.points[c] - m.points[a]), m.points[d] - m.points[a]);
}

// A bar [0,3] x [0,1] x [0,1] of three unit cubes: one hex; two prisms; five
// pyramids on the last cube's faces with its centre as apex, and two tets
// where the sixth pyramid would stand on y = 0. Conforming everywhere.
// Tags: 4 on x = 0, 5 on y = 0, 6 on z = 0, 7 on x = 3.
CellMesh bar_of_every_type() {
  CellMesh m;
  auto p = [](int x, int y, int z) { return static_cast<Index>(x * 4 + y * 2 + z); };
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z) m.points.push_back({double(x), double(y), double(z)});
  const Index centre = static_cast<Index>(m.points.size());
  m.points.push_back({2.5, 0.5, 0.5});
  const Index hex[8] = {p(0, 0, 0), p(1, 0, 0), p(1, 1, 0), p(0, 1, 0), p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1)};
  m.add_cell(CellType::Hex, hex, 1);
  // Triangles in the x-z plane, extruded along +y.
  const Index prism_a[6] = {p(1, 0, 0), p(1, 0, 1), p(2, 0, 0), p(1, 1, 0), p(1, 1, 1), p(2, 1, 0)};
  const Index prism_b[6] = {p(2, 0, 0), p(1, 0, 1), p(2, 0, 1), p(2, 1, 0), p(1, 1, 1), p(2, 1, 1)};
  m.add_cell(CellType::Prism, prism_a, 2);
  m.add_cell(CellType::Prism, prism_b, 2);
  auto pyramid = [&](std::array<Index, 4> base) {
    if (signed_volume(m, base[0], base[1], base[3], centre) < 0) std::swap(base[1], base[3]);
    const Index v[5] = {base[0], base[1], base[2], base[3], centre};
    m.add_cell(CellType::Pyramid, v, 3);
  };
  pyramid({p(2, 0, 0), p(2, 1, 0), p(2, 1, 1), p(2, 0, 1)});  // x = 2
  pyramid({p(3, 0, 0), p(3, 1, 0), p(3, 1, 1), p(3, 0, 1)});  // x = 3
  pyramid({p(2, 1, 0), p(3, 1, 0), p(3, 1, 1), p(2, 1, 1)});  // y = 1
  pyramid({p(2, 0, 0), p(3, 0, 0), p(3, 1, 0), p(2, 1, 0)});  // z = 0
  pyramid({p(2, 0, 1), p(3, 0, 1), p(3, 1, 1), p(2, 1, 1)});  // z = 1
  auto tet = [&](Index a, Index b, Index c) {
    if (signed_volume(m, a, b, c, centre) < 0) std::swap(b, c);
    const Index v[4] = {a, b, c, centre};
    m.add_cell(CellType::Tet, v, 0);
  };
  tet(p(2, 0, 0), p(3, 0, 0), p(3, 0, 1));
  tet(p(2, 0, 0), p(3, 0, 1), p(2, 0, 1));
  auto quad = [&](std::array<Index, 4> q, int ref) {
    m.quads.push_back(q);
    m.quad_refs.push_back(ref);
  };
  auto tri = [&](std::array<Index, 3> t, int ref) {
    m.triangles.push_back(t);
    m.triangle_refs.push_back(ref);
  };
  quad({p(0, 0, 0), p(0, 1, 0), p(0, 1, 1), p(0, 0, 1)}, 4);
  quad({p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1)}, 5);
  tri({p(1, 0, 0), p(1, 0, 1), p(2, 0, 0)}, 5);
  tri({p(2, 0, 0), p(1, 0, 1), p(2, 0, 1)}, 5);
  tri({p(2, 0, 0), p(3, 0, 0), p(3, 0, 1)}, 5);
  tri({p(2, 0, 0), p(3, 0, 1), p(2, 0, 1)}, 5);
  quad({p(0, 0, 0), p(1, 0, 0), p(1, 1, 0), p(0, 1, 0)}, 6);
  quad({p(1, 0, 0), p(2, 0, 0), p(2, 1, 0), p(1, 1, 0)}, 6);
  quad({p(2, 0, 0), p(3, 0, 0), p(3, 1, 0), p(2, 1, 0)}, 6);
  quad({p(3, 0, 0), p(3, 1, 0), p(3, 1, 1), p(3, 0, 1)}, 7);
  return m;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The data lines of one keyword block ("*SURFACE, NAME=S_BOUNDARY" ...), up to the next keyword.
std::vector<std::string> block_lines(const std::string& text, const std::string& header) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '*') {
      inside = line.rfind(header, 0) == 0;
      continue;
    }
    if (inside) out.push_back(line);
  }
  return out;
}

TEST(Abaqus, EveryCellTypeWithItsSetsAndTheBoundary) {
  const CellMesh bar = bar_of_every_type();
  ASSERT_TRUE(validate_cell_mesh(bar).valid());  // the hand-built cells are positive and conforming
  const std::string path = test::temp_dir() + "/bar.inp";
  ASSERT_TRUE(io::write_cell_mesh(bar, path).ok());
  const std::string text = read_all(path);
  EXPECT_EQ(block_lines(text, "*NODE").size(), bar.points.size());
  EXPECT_EQ(block_lines(text, "*ELEMENT, TYPE=C3D8, ELSET=E_HEX").size(), 1u);
  EXPECT_EQ(block_lines(text, "*ELEMENT, TYPE=C3D6, ELSET=E_PRISM").size(), 2u);
  EXPECT_EQ(block_lines(text, "*ELEMENT, TYPE=C3D8, ELSET=E_PYRAMID").size(), 5u);
  EXPECT_EQ(block_lines(text, "*ELEMENT, TYPE=C3D4, ELSET=E_TET").size(), 2u);
  // A pyramid's last four nodes are its apex (node 17).
  EXPECT_NE(text.find(", 17, 17, 17, 17\n"), std::string::npos);
  // The bar's boundary, counted by hand: the hex 5 quads, the prisms' cube
  // 4 triangles and 2 quads, the last cube 4 pyramid bases and 2 triangles.
  EXPECT_EQ(block_lines(text, "*SURFACE, NAME=S_BOUNDARY").size(), 17u);
  EXPECT_EQ(block_lines(text, "*SURFACE, NAME=S_TAG5").size(), 5u);
  EXPECT_EQ(block_lines(text, "*SURFACE, NAME=S_TAG7").size(), 1u);
  // Elements are numbered tets, pyramids, prisms, hexes: the x = 3 pyramid
  // is element 4, its base its face 1.
  EXPECT_EQ(block_lines(text, "*SURFACE, NAME=S_TAG7")[0], "4, S1");
  EXPECT_EQ(block_lines(text, "*NSET, NSET=N_TAG4")[0], "1, 2, 3, 4");
}

TEST(Abaqus, HybridInterfaceQuadsAreNotBoundary) {
  // A unit hex under a unit cube of 6 tets: the hex's top quad meets two tet
  // triangles. The boundary is 5 quads and 10 triangles.
  CellMesh m = test::hex_grid(1);
  const CellMesh tets = test::tet_grid(1);
  std::map<std::array<double, 3>, Index> index;
  for (std::size_t i = 0; i < m.points.size(); ++i) index[{m.points[i].x, m.points[i].y, m.points[i].z}] = Index(i);
  std::vector<Index> moved;
  for (const Vec3& q : tets.points) {
    const std::array<double, 3> key{q.x, q.y, q.z + 1};
    if (!index.count(key)) {
      index[key] = static_cast<Index>(m.points.size());
      m.points.push_back({key[0], key[1], key[2]});
    }
    moved.push_back(index[key]);
  }
  for (std::size_t i = 0; i < tets.block(CellType::Tet).size(); ++i) {
    Index v[4];
    for (int k = 0; k < 4; ++k) v[k] = moved[tets.cell(CellType::Tet, i)[k]];
    m.add_cell(CellType::Tet, v, 0);
  }
  const std::string path = test::temp_dir() + "/hybrid.inp";
  ASSERT_TRUE(io::write_cell_mesh(m, path).ok());
  EXPECT_EQ(block_lines(read_all(path), "*SURFACE, NAME=S_BOUNDARY").size(), 15u);
}

// Node number -> displacement, from CalculiX's .dat (*NODE PRINT ... U).
std::map<int, Vec3> displacements(const std::string& dat) {
  std::map<int, Vec3> u;
  std::istringstream in(dat);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.find("displacements") != std::string::npos) {
      inside = true;
      continue;
    }
    std::istringstream fields(line);
    int node;
    Vec3 d;
    if (inside && fields >> node >> d.x >> d.y >> d.z) u[node] = d;
  }
  return u;
}

TEST(Abaqus, CalculixReproducesUniaxialStressOnEveryElementType) {
  if (std::system("command -v ccx > /dev/null 2>&1") != 0) GTEST_SKIP() << "CalculiX (ccx) not installed";
  const CellMesh bar = bar_of_every_type();
  const std::string dir = test::temp_dir();
  ASSERT_TRUE(io::write_cell_mesh(bar, dir + "/bar.inp").ok());
  // Symmetry planes x = 0, y = 0, z = 0; a unit traction pulling x = 3.
  test::write_text(dir + "/job.inp",
                   "*INCLUDE, INPUT=bar.inp\n*MATERIAL, NAME=M\n*ELASTIC\n1000., 0.3\n"
                   "*SOLID SECTION, ELSET=E_ALL, MATERIAL=M\n*STEP\n*STATIC\n*BOUNDARY\n"
                   "N_TAG4, 1, 1\nN_TAG5, 2, 2\nN_TAG6, 3, 3\n*DSLOAD\nS_TAG7, P, -1.\n"
                   "*NODE PRINT, NSET=N_ALL\nU\n*END STEP\n");
  ASSERT_EQ(std::system(("cd '" + dir + "' && ccx -i job > ccx.log 2>&1").c_str()), 0) << read_all(dir + "/ccx.log");
  ASSERT_EQ(read_all(dir + "/ccx.log").find("ERROR"), std::string::npos) << read_all(dir + "/ccx.log");
  const std::map<int, Vec3> u = displacements(read_all(dir + "/job.dat"));
  ASSERT_EQ(u.size(), bar.points.size());
  const double E = 1000, nu = 0.3;
  for (const auto& [node, d] : u) {
    const Vec3 x = bar.points[node - 1];
    EXPECT_NEAR(d.x, x.x / E, 1e-9) << "node " << node;
    EXPECT_NEAR(d.y, -nu * x.y / E, 1e-9) << "node " << node;
    EXPECT_NEAR(d.z, -nu * x.z / E, 1e-9) << "node " << node;
  }
}

}  // namespace
}  // namespace hexgap
