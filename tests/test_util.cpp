#include "tests/test_util.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>

#include "kernel/quality.h"

namespace hexgap::test {

std::string temp_dir() {
  char tmpl[] = "/tmp/hexgap-test-XXXXXX";
  char* d = mkdtemp(tmpl);
  if (!d) throw std::runtime_error("mkdtemp failed");
  return d;
}

void write_text(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

bool shared_required() {
  const char* v = std::getenv("HEXGAP_REQUIRE_SHARED");
  return v && std::string(v) == "1";
}

std::string shared_models_or_skip() {
  const char* env = std::getenv("HEXGAP_SHARED_MODELS");
  std::string dir = env && *env ? env : HEXGAP_SHARED_MODELS;
  return file_exists(dir + "/README.md") ? dir : std::string();
}

namespace {
const Vec3 kCube[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kCubeQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
}  // namespace

PolySurface unit_cube_quads() {
  PolySurface s;
  s.points.assign(kCube, kCube + 8);
  for (const auto& q : kCubeQuads) s.facets.push_back(Facet::quad(q[0], q[1], q[2], q[3]));
  return s;
}

PolySurface unit_cube_triangles() {
  PolySurface s;
  s.points.assign(kCube, kCube + 8);
  for (const auto& q : kCubeQuads) {
    s.facets.push_back(Facet::triangle(q[0], q[1], q[2]));
    s.facets.push_back(Facet::triangle(q[0], q[2], q[3]));
  }
  return s;
}

CellMesh hex_grid(int n) {
  CellMesh m;
  auto id = [n](int i, int j, int k) { return static_cast<Index>(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.points.push_back({double(i) / n, double(j) / n, double(k) / n});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Index v[8] = {id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
                      id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        m.add_cell(CellType::Hex, v, 1);
      }
  return m;
}

CellMesh tet_grid(int n) {
  CellMesh h = hex_grid(n), m;
  m.points = h.points;
  // Six tets around the diagonal 0-6 of each hex (conforming across hexes).
  const int split[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  for (std::size_t c = 0; c < h.block(CellType::Hex).size(); ++c) {
    const Index* v = h.cell(CellType::Hex, c);
    for (const auto& t : split) {
      Index tv[4] = {v[t[0]], v[t[1]], v[t[2]], v[t[3]]};
      m.add_cell(CellType::Tet, tv, 1);
    }
  }
  return m;
}

TetMesh box_tets(int n) {
  CellMesh c = tet_grid(n);
  for (Vec3& p : c.points) p = double(n) * p;
  return tet_mesh_from_cells(c);
}

PolySurface boundary_surface(const TetMesh& m) {
  PolySurface b;
  b.points = m.points;
  for (const auto& t : tet_boundary_triangles(m)) b.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
  return b;
}

Parameterization parameterization_of(const TetMesh& m, const std::function<UVW(Vec3)>& f) {
  Parameterization p;
  for (const auto& t : m.tets) {
    std::array<UVW, 4> c;
    for (int k = 0; k < 4; ++k) c[k] = f(m.points[t[k]]);
    p.corners.push_back(c);
    p.facet_valid.push_back({1, 1, 1, 1});
  }
  return p;
}

PolySurface perturbed(PolySurface s, unsigned seed, int moves, double amount) {
  std::mt19937 rng(seed);
  BoundingBox box;
  for (const Vec3& p : s.points) box.add(p);
  std::uniform_int_distribution<std::size_t> pick(0, s.points.size() - 1);
  std::normal_distribution<double> g(0.0, amount * box.diagonal());
  for (int i = 0; i < moves; ++i) {
    Vec3& p = s.points[pick(rng)];
    p = p + Vec3{g(rng), g(rng), g(rng)};
  }
  return s;
}

std::vector<std::pair<Index, Index>> pairs_only(std::vector<std::pair<Index, Index>> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](const auto& p) { return p.first == p.second; }), v.end());
  return v;
}

std::vector<std::pair<UVW, UVW>> face_value_pairs(const TetMesh& m, const Parameterization& p, Index t, int f, Index n,
                                                  int* g) {
  std::vector<std::pair<UVW, UVW>> pairs;
  for (int a = 0; a < 4; ++a) {
    if (a == f) continue;
    const int b = int(std::find(m.tets[n].begin(), m.tets[n].end(), m.tets[t][a]) - m.tets[n].begin());
    pairs.push_back({p.corners[n][b], p.corners[t][a]});
  }
  if (g) {
    *g = 0;
    while (std::find(m.tets[t].begin(), m.tets[t].end(), m.tets[n][*g]) != m.tets[t].end()) ++*g;
  }
  return pairs;
}

bool is_grid_map(const std::vector<std::pair<UVW, UVW>>& pairs, double tol) {
  if (pairs.empty()) return true;
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (int q = 0; q < 6; ++q)
    for (int sg = 0; sg < 8; ++sg) {
      bool fits = true;
      for (int k = 0; k < 3 && fits; ++k) {
        const double sign = (sg >> k) & 1 ? -1 : 1;
        const double shift = pairs[0].second[k] - sign * pairs[0].first[perms[q][k]];
        fits = std::fabs(shift - std::round(shift)) <= tol;
        for (const auto& pr : pairs)
          fits = fits && std::fabs(pr.second[k] - sign * pr.first[perms[q][k]] - shift) <= tol;
      }
      if (fits) return true;
    }
  return false;
}

PolySurface icosphere(int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  PolySurface s;
  s.points = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  const int faces[20][3] = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                            {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  std::vector<std::array<Index, 3>> tris;
  for (const auto& f : faces) tris.push_back({f[0], f[1], f[2]});
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<Index, Index>, Index> mid;
    auto midpoint = [&](Index a, Index b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      s.points.push_back(0.5 * (s.points[a] + s.points[b]));
      return mid[key] = static_cast<Index>(s.points.size() - 1);
    };
    std::vector<std::array<Index, 3>> next;
    for (const auto& f : tris) {
      const Index ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    tris = next;
  }
  for (Vec3& p : s.points) p = (1 / norm(p)) * p;
  for (const auto& f : tris) s.facets.push_back(Facet::triangle(f[0], f[1], f[2]));
  return s;
}

double coarse_hex_size(const std::vector<Vec3>& points) {
  BoundingBox box;
  for (const Vec3& p : points) box.add(p);
  return 0.03 * box.diagonal();
}

void expect_same_mesh(const CellMesh& a, const CellMesh& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(b.points[i].x, a.points[i].x);
    EXPECT_EQ(b.points[i].y, a.points[i].y);
    EXPECT_EQ(b.points[i].z, a.points[i].z);
  }
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    const CellType t = static_cast<CellType>(ti);
    EXPECT_EQ(a.block(t).vertices, b.block(t).vertices) << cell_type_name(t);
    EXPECT_EQ(a.block(t).refs, b.block(t).refs) << cell_type_name(t);
  }
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.quads, b.quads);
  EXPECT_EQ(a.quad_refs, b.quad_refs);
}

double worst_tet_dihedral(const CellMesh& m) {
  double worst = 180;
  for (std::size_t t = 0; t < m.block(CellType::Tet).size(); ++t) {
    const Index* q = m.cell(CellType::Tet, t);
    worst = std::min(worst, tet_min_dihedral_degrees(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]));
  }
  return worst;
}

}  // namespace hexgap::test
