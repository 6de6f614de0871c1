// §6.1: lattice points in the void and hexes recombined from its tets,
// against analytic answers on a box whose void is an exact grid.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "algorithms/fill/absorb_recombined.h"
#include "algorithms/fill/lattice_points.h"
#include "algorithms/fill/recombine.h"
#include "algorithms/hexes/extract_hexes.h"
#include "algorithms/models/builtin_part.h"
#include "algorithms/tetrahedralize/tetgen_contained.h"
#include "algorithms/void/void_boundary.h"
#include "kernel/distance.h"
#include "kernel/exact_volume.h"
#include "kernel/face_key.h"
#include "pipeline_expect.h"
#include "robust/cell_mesh_checks.h"
#include "robust/surface_topology.h"
#include "test_util.h"

namespace hexgap {
namespace {

// A box of n^3 cells of edge 1/n, optionally rotated: its boundary (quads,
// outward; only the boundary's points) and the interior grid points.
struct GridBox {
  PolySurface quads;
  std::vector<Vec3> interior;
  LatticeFrame frame;
};

Vec3 rotate(const LatticeFrame& r, Vec3 p) { return p.x * r[0] + p.y * r[1] + p.z * r[2]; }

GridBox grid_box(int n, const LatticeFrame& frame) {
  const CellMesh g = test::hex_grid(n);
  std::vector<std::array<Index, 8>> hexes;
  for (std::size_t c = 0; c < g.block(CellType::Hex).size(); ++c) {
    const Index* v = g.cell(CellType::Hex, c);
    hexes.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]});
  }
  PolySurface all = hex_union_boundary(g.points, hexes);
  GridBox box;
  box.frame = frame;
  std::vector<Index> id(g.points.size(), kNone);
  for (const Facet& f : all.facets)
    for (int k = 0; k < 4; ++k)
      if (id[f.v[k]] == kNone) {
        id[f.v[k]] = static_cast<Index>(box.quads.points.size());
        box.quads.points.push_back(rotate(frame, g.points[f.v[k]]));
      }
  for (const Facet& f : all.facets)
    box.quads.facets.push_back(Facet::quad(id[f.v[0]], id[f.v[1]], id[f.v[2]], id[f.v[3]]));
  for (std::size_t i = 0; i < g.points.size(); ++i)
    if (id[i] == kNone) box.interior.push_back(rotate(frame, g.points[i]));
  return box;
}

const LatticeFrame kIdentity{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};

// A rotation by 0.5 rad about (1, 2, 3)/|.| (Rodrigues), as its columns.
LatticeFrame some_rotation() {
  const double c = std::cos(0.5), s = std::sin(0.5), l = std::sqrt(14.0);
  const Vec3 k{1 / l, 2 / l, 3 / l};
  LatticeFrame r;
  const Vec3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 3; ++i) r[i] = c * e[i] + s * cross(k, e[i]) + (1 - c) * dot(k, e[i]) * k;
  return r;
}

struct Filled {
  LatticeFrame frame;
  TetMesh tets;
  Recombination rec;
};

// TetGen on the box's boundary (given as quads, or as the quads' triangles)
// with the interior grid points, then recombination with the box's frame.
Filled fill_and_recombine(const GridBox& box, bool boundary_as_quads, int n) {
  PolySurface triangles;
  triangles.points = box.quads.points;
  std::vector<Index> facet_of;
  for (const auto& t : triangulate(box.quads, &facet_of)) triangles.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
  // No quality refinement: on the rotated grid (rounded, so no longer
  // exactly cospherical) -q adds Steiner points inside cells next to the
  // boundary; the recombination is what is tested here.
  TetgenOptions to;
  to.radius_edge = 0;
  auto tg = tetrahedralize_surface(triangles, to, nullptr, &box.interior);
  EXPECT_TRUE(tg.ok()) << tg.error_message();
  Filled out;
  if (!tg.ok()) return out;
  out.tets = tg.value().mesh;
  out.frame = box.frame;
  std::unordered_map<FaceKey, Index, FaceKeyHash> facet_of_triangle;
  std::vector<char> is_quad;
  const auto split = triangulate(box.quads);
  for (std::size_t t = 0; t < split.size(); ++t)
    facet_of_triangle[make_key(split[t])] = boundary_as_quads ? facet_of[t] : static_cast<Index>(t);
  is_quad.assign(boundary_as_quads ? box.quads.facets.size() : split.size(), boundary_as_quads ? 1 : 0);
  const std::vector<LatticeFrame> frames(out.tets.tets.size(), box.frame);
  const FrameSampler sampler(out.tets, frames, 1.0 / n);
  RecombineOptions ro;
  ro.hex_edge = 1.0 / n;
  out.rec = recombine_hexes(out.tets, facet_of_triangle, is_quad, sampler, ro);
  return out;
}

// Every recombined hex is a whole grid cell: its tets' volumes add up to the
// cell's (1/n^3). With `all`, every cell is one and they use all tets.
void expect_cells_recombined(const Filled& f, int n, bool all) {
  if (all) {
    ASSERT_EQ(f.rec.hexes.size(), static_cast<std::size_t>(n * n * n));
  }
  std::vector<double> volume(f.rec.hexes.size(), 0.0);
  for (std::size_t t = 0; t < f.tets.tets.size(); ++t) {
    if (!all && f.rec.hex_of_tet[t] == kNone) continue;
    ASSERT_NE(f.rec.hex_of_tet[t], kNone) << "tet " << t << " is in no hex";
    const auto& q = f.tets.tets[t];
    volume[f.rec.hex_of_tet[t]] +=
        tet_volume(f.tets.points[q[0]], f.tets.points[q[1]], f.tets.points[q[2]], f.tets.points[q[3]]);
  }
  for (double v : volume) EXPECT_NEAR(v, 1.0 / (n * n * n), 1e-12);
}

TEST(Recombine, EveryCellOfAnExactGridVoidBecomesAHex) {
  const int n = 3;
  expect_cells_recombined(fill_and_recombine(grid_box(n, kIdentity), true, n), n, true);
}

TEST(Recombine, TheSameUpToRotationWhereTetGenAddsNoPoint) {
  // Rotated, the grid's points are rounded: its cells are no longer exactly
  // cospherical and TetGen's boundary recovery adds a few Steiner points
  // inside cells next to the boundary (measured: 4, in 3 cells); those cells
  // cannot be recombined, every other one is.
  const int n = 3;
  const Filled f = fill_and_recombine(grid_box(n, some_rotation()), true, n);
  const std::size_t grid_points = static_cast<std::size_t>((n + 1) * (n + 1) * (n + 1));
  std::set<std::size_t> cells_with_steiner;
  for (std::size_t p = grid_points; p < f.tets.points.size(); ++p) {
    const Vec3 x = f.tets.points[p];
    const LatticeFrame& r = f.frame;
    const long i = static_cast<long>(std::floor(dot(x, r[0]) * n)), j = static_cast<long>(std::floor(dot(x, r[1]) * n)),
               k = static_cast<long>(std::floor(dot(x, r[2]) * n));
    cells_with_steiner.insert(static_cast<std::size_t>(i + n * (j + n * k)));
  }
  EXPECT_LE(cells_with_steiner.size(), 6u);
  EXPECT_GE(f.rec.hexes.size() + cells_with_steiner.size(), static_cast<std::size_t>(n * n * n));
  expect_cells_recombined(f, n, false);
}

TEST(Recombine, AHexFaceOnTheBoundaryMustBeOneOfItsQuads) {
  // The same box whose boundary is triangles: only the centre cell (no face
  // on the boundary) may become a hex.
  const int n = 3;
  const Filled f = fill_and_recombine(grid_box(n, kIdentity), false, n);
  ASSERT_EQ(f.rec.hexes.size(), 1u);
  EXPECT_GT(f.rec.refused_boundary, 0u);
  for (Index v : f.rec.hexes[0]) {
    const Vec3 p = f.tets.points[v];
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(p[c], 0.2);
      EXPECT_LT(p[c], 0.8);
    }
  }
}

TEST(Recombine, AJitteredLatticeStillGivesValidHexesOnly) {
  // Interior points moved by up to 0.12 cell: fewer cells may tile; the
  // hexes kept and the tets left form a valid mesh (hybrid faces allowed).
  const int n = 4;
  GridBox box = grid_box(n, kIdentity);
  unsigned state = 12345;
  auto next = [&] {
    state = state * 1103515245u + 12345u;
    return (static_cast<double>((state >> 8) & 0xFFFF) / 65535.0 - 0.5) * 0.24 / n;
  };
  for (Vec3& p : box.interior) p = p + Vec3{next(), next(), next()};
  const Filled f = fill_and_recombine(box, true, n);
  // Measured: 36 of the 64 cells.
  EXPECT_GE(f.rec.hexes.size(), 16u);
  // The hexes and the tets left make one valid mesh of the unit box.
  CellMesh m;
  m.points = f.tets.points;
  for (std::size_t t = 0; t < f.tets.tets.size(); ++t)
    if (f.rec.hex_of_tet[t] == kNone) m.add_cell(CellType::Tet, f.tets.tets[t].data(), 0);
  for (const auto& h : f.rec.hexes) m.add_cell(CellType::Hex, h.data(), 3);
  remove_unused_points(m);
  ValidationOptions vo;
  vo.allow_hybrid = true;
  const CellMeshValidation v = validate_cell_mesh(m, vo);
  for (const auto& c : v.checks) EXPECT_TRUE(c.passed) << c.id;
  double tets_volume = 0;
  for (std::size_t t = 0; t < f.tets.tets.size(); ++t) {
    const auto& q = f.tets.tets[t];
    tets_volume += tet_volume(f.tets.points[q[0]], f.tets.points[q[1]], f.tets.points[q[2]], f.tets.points[q[3]]);
  }
  EXPECT_NEAR(tets_volume, 1.0, 1e-12);
  EXPECT_EQ(v.boundary_euler_characteristic, 2);
}

TEST(LatticePoints, FillTheGridInsideAndKeepTheirDistances) {
  // One seed one cell above the box's bottom face: the front reaches every
  // interior grid point and nothing else (the boundary's points are within
  // the spacing, the boundary itself within the margin).
  const int n = 4;
  const double h = 1.0 / n;
  const GridBox box = grid_box(n, kIdentity);
  const FrameSampler frames;  // empty: the identity everywhere
  // From the centre of a bottom quad (facet 0 is one of them: z = 0).
  Index bottom = kNone;
  for (Index f = 0; f < static_cast<Index>(box.quads.facets.size()) && bottom == kNone; ++f) {
    bool flat = true;
    for (int k = 0; k < 4; ++k) flat = flat && box.quads.points[box.quads.facets[f].v[k]].z == 0;
    if (flat) bottom = f;
  }
  ASSERT_NE(bottom, kNone);
  Vec3 centre{0, 0, 0};
  for (int k = 0; k < 4; ++k) centre = centre + 0.25 * box.quads.points[box.quads.facets[bottom].v[k]];
  const Vec3 target = centre + Vec3{0, 0, h};
  const std::vector<LatticeSeed> seeds = {
      {centre, Vec3{std::floor(target.x / h + 0.5) * h, std::floor(target.y / h + 0.5) * h, h}, bottom}};
  const LatticePoints lp = frontal_lattice_points(box.quads, seeds, frames, h, 1000);
  EXPECT_EQ(lp.points.size(), box.interior.size());
  EXPECT_FALSE(lp.capped);
  for (std::size_t i = 0; i < lp.points.size(); ++i) {
    double nearest = HUGE_VAL;
    for (const Vec3& q : box.interior) nearest = std::min(nearest, norm(q - lp.points[i]));
    EXPECT_LT(nearest, 1e-12);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE(norm(lp.points[i] - lp.points[j]), kPointSpacing * h);
    for (const auto& t : triangulate(box.quads))
      EXPECT_GE(
          point_triangle_distance(lp.points[i], box.quads.points[t[0]], box.quads.points[t[1]], box.quads.points[t[2]]),
          kSurfaceMargin * h);
  }
  // The budget bounds the front.
  const LatticePoints few = frontal_lattice_points(box.quads, seeds, frames, h, 5);
  EXPECT_EQ(few.points.size(), 5u);
  EXPECT_TRUE(few.capped);
}

// The built-in part with the frame field, its void filled by TetGen alone
// and recombined (each run valid with its volume kept), and their shares.
struct PlainAndRecombined {
  Result<MeshRun> plain = Error{"not run"}, recombined = Error{"not run"};
  double plain_share = 0, recombined_share = 0;
};

PlainAndRecombined plain_and_recombined(bool conforming) {
  PlainAndRecombined out;
  MeshOptions o = test::plain_options();
  o.param_source = MeshOptions::ParamSource::FrameField;
  o.conforming = conforming;
  o.hex_size = test::coarse_hex_size(make_block_with_hole().points);
  out.plain = mesh_surface(make_block_with_hole(), "part", o, nullptr);
  EXPECT_TRUE(out.plain.ok()) << out.plain.error_message();
  o.fill = MeshOptions::Fill::Recombine;
  out.recombined = mesh_surface(make_block_with_hole(), "part", o, nullptr);
  EXPECT_TRUE(out.recombined.ok()) << out.recombined.error_message();
  if (!out.plain.ok() || !out.recombined.ok()) return out;
  out.plain_share = test::hex_volume_share(test::expect_valid_with_volume_kept(out.plain.value()));
  out.recombined_share = test::hex_volume_share(test::expect_valid_with_volume_kept(out.recombined.value()));
  return out;
}

TEST(Recombine, CurvedPartWithTheFrameFieldGainsHexesAndStaysValid) {
  // End to end on the built-in part with the frame field: recombination
  // keeps the mesh valid and the volume, and puts more of it in hexes
  // (measured 78.6% -> 82.3%: the push fills most of the layer the
  // recombination would; docs/decisions/013-recombination.md).
  const PlainAndRecombined runs = plain_and_recombined(false);
  ASSERT_TRUE(runs.plain.ok() && runs.recombined.ok());
  const auto& rec = runs.recombined;
  const double before = runs.plain_share, after = runs.recombined_share;
  EXPECT_GT(rec.value().recombination.hexes, 0u);
  EXPECT_TRUE(rec.value().recombination.fallback.empty()) << rec.value().recombination.fallback;
  EXPECT_GE(after, before + 0.02);
  EXPECT_EQ(test::recombined_hex_count(rec.value().mesh), rec.value().recombination.hexes);
}

// The void's warp slivers (a tet on the four corners of a hex quad) are
// removed where their other two faces meet void tets, and where one lies
// on the output boundary the hex is given back to the void (void fill
// rounds): on the built-in part with the frame field, both fills, none is
// left. Oracle: an independent count of the output's tets on a hex face's
// or pyramid base's corners (measured: 85 and 67 removed).
TEST(WarpTets, EveryTetOnAHexQuadIsRemovedOrItsHexGivenBack) {
  for (const bool recombine : {false, true}) {
    SCOPED_TRACE(recombine ? "recombine" : "tetgen");
    MeshOptions o = test::plain_options();
    o.param_source = MeshOptions::ParamSource::FrameField;
    o.hex_size = test::coarse_hex_size(make_block_with_hole().points);
    if (recombine) o.fill = MeshOptions::Fill::Recombine;
    auto run = mesh_surface(make_block_with_hole(), "part", o, nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    test::expect_valid_with_volume_kept(run.value());
    const std::size_t left = test::tets_on_hex_quads(run.value().mesh);
    EXPECT_GT(run.value().warp_tets_removed, 20u);
    EXPECT_EQ(left, 0u);
  }
}

TEST(AbsorbRecombined, AWholeGridOfRecombinedHexesIsKept) {
  // Every cell recombined: the void left is empty, nothing is given back.
  const int n = 3;
  const GridBox box = grid_box(n, kIdentity);
  const HexExtraction none;
  const VoidBoundary v = void_boundary(box.quads, none);
  const Filled f = fill_and_recombine(box, true, n);
  ASSERT_EQ(f.rec.hexes.size(), 27u);
  // The recombined hexes in v's ids: the tet mesh's first points are v's.
  FilledMesh filled;
  const Index np = static_cast<Index>(v.surface.points.size());
  std::map<Index, Index> interior;
  for (const auto& h : f.rec.hexes) {
    std::array<Index, 8> w{};
    for (int k = 0; k < 8; ++k) {
      if (h[k] < np) {
        w[k] = h[k];
        continue;
      }
      auto it = interior.emplace(h[k], static_cast<Index>(filled.recombined_points.size())).first;
      if (it->second == static_cast<Index>(filled.recombined_points.size()))
        filled.recombined_points.push_back(f.tets.points[h[k]]);
      w[k] = np + it->second;
    }
    filled.recombined.push_back(w);
  }
  const AbsorbedHexes a = absorb_recombined(box.quads, none, v, filled);
  EXPECT_EQ(a.offered, 27u);
  EXPECT_EQ(a.kept, 27u);
  EXPECT_EQ(a.rounds, 1u);
  ASSERT_EQ(a.hexes.hex_ref.size(), 27u);
  for (int r : a.hexes.hex_ref) EXPECT_EQ(r, kRecombinedHexRef);
  const VoidBoundary left = void_boundary(box.quads, a.hexes);
  EXPECT_TRUE(left.surface.facets.empty());  // the hexes cover the box
}

TEST(AbsorbRecombined, TwoHexesOnOneEdgeOnlyLoseOne) {
  // Cells (0,0,k) and (1,1,k) of a 2x2x1 block share only an edge: the void
  // left (the two other cells) is pinched along it, so one is given back.
  HexExtraction none;
  PolySurface q;
  // The 2x2x1 block [0,2]x[0,2]x[0,1]: its grid points and boundary quads.
  const CellMesh g = test::hex_grid(2);
  std::vector<std::array<Index, 8>> cells;
  for (std::size_t c = 0; c < g.block(CellType::Hex).size(); ++c) {
    const Index* w = g.cell(CellType::Hex, c);
    std::array<Index, 8> h{w[0], w[1], w[2], w[3], w[4], w[5], w[6], w[7]};
    Vec3 centre{0, 0, 0};
    for (Index p : h) centre = centre + 0.125 * g.points[p];
    if (centre.z < 0.5) cells.push_back(h);  // the bottom layer: 4 cells
  }
  ASSERT_EQ(cells.size(), 4u);
  q = hex_union_boundary(g.points, cells);
  const VoidBoundary v = void_boundary(q, none);
  FilledMesh filled;
  for (const auto& h : cells) {
    Vec3 centre{0, 0, 0};
    for (Index p : h) centre = centre + 0.125 * g.points[p];
    if ((centre.x < 0.5) == (centre.y < 0.5)) filled.recombined.push_back(h);  // the two diagonal cells
  }
  ASSERT_EQ(filled.recombined.size(), 2u);
  const AbsorbedHexes a = absorb_recombined(q, none, v, filled);
  EXPECT_EQ(a.offered, 2u);
  EXPECT_EQ(a.kept, 1u);
  EXPECT_EQ(a.rounds, 2u);
  const VoidBoundary left = void_boundary(q, a.hexes);
  EXPECT_TRUE(analyse_surface_topology(left.surface).is_solid_boundary());
}

TEST(Recombine, ConformingRunKeepsRecombinedHexesAndMatchesEveryFace) {
  // --fill recombine --conforming on the built-in part with the frame field:
  // the recombined hexes get pyramids like the extracted ones; the result
  // is valid with no hybrid face left but those without a safe pyramid,
  // keeps the volume, and has more in hexes than the conforming TetGen fill
  // (measured 75.2% -> 77.1%: the better the extraction, the less void is
  // left to recombine).
  const PlainAndRecombined runs = plain_and_recombined(true);
  ASSERT_TRUE(runs.plain.ok() && runs.recombined.ok());
  const auto& plain = runs.plain;
  const double before = runs.plain_share, after = runs.recombined_share;
  const MeshRun& r = runs.recombined.value();
  EXPECT_TRUE(r.recombination.fallback.empty()) << r.recombination.fallback;
  EXPECT_GT(r.recombination.hexes, 0u);
  EXPECT_GE(after, before + 0.01);
  EXPECT_EQ(test::recombined_hex_count(r.mesh), r.recombination.hexes);
  // The recombined hexes get pyramids too: some pyramid stands on a face of one.
  std::set<FaceKey> recombined_faces;
  const CellBlock& hexes = r.mesh.block(CellType::Hex);
  const auto& hex_faces = topology(CellType::Hex).faces;
  for (std::size_t h = 0; h < hexes.size(); ++h) {
    if (hexes.refs[h] != kRecombinedHexRef) continue;
    for (int f = 0; f < 6; ++f) {
      std::array<Index, 4> q;
      for (int i = 0; i < 4; ++i) q[i] = hexes.vertices[8 * h + hex_faces[f].v[i]];
      recombined_faces.insert(make_key(q));
    }
  }
  const CellBlock& pyramids = r.mesh.block(CellType::Pyramid);
  std::size_t on_recombined = 0;
  for (std::size_t p = 0; p < pyramids.size(); ++p) {
    const std::array<Index, 4> base{pyramids.vertices[5 * p], pyramids.vertices[5 * p + 1],
                                    pyramids.vertices[5 * p + 2], pyramids.vertices[5 * p + 3]};
    on_recombined += recombined_faces.count(make_key(base));
  }
  EXPECT_GT(on_recombined, 0u);
  EXPECT_GT(plain.value().mesh.block(CellType::Pyramid).size(), 0u);
  // Only the quads without a safe pyramid stay hybrid; with none, the strict check passes.
  std::size_t hybrid_quads = 0;
  for (int ref : r.mesh.quad_refs) hybrid_quads += ref == 2;
  EXPECT_EQ(hybrid_quads, r.hybrid_interfaces);
  if (r.hybrid_interfaces == 0) {
    const CellMeshValidation strict = validate_cell_mesh(r.mesh);
    for (const auto& c : strict.checks) EXPECT_TRUE(c.passed) << c.id;
  }
}

}  // namespace
}  // namespace hexgap
