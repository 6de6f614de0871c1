#include "algorithms/pipeline/void_fill_rounds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "algorithms/fill/boundary_peel.h"
#include "algorithms/fill/pyramids.h"
#include "algorithms/hexes/void_conflicts.h"
#include "algorithms/void/void_boundary.h"
#include "kernel/cells.h"
#include "kernel/exact_volume.h"
#include "kernel/quality.h"
#include "robust/cell_mesh_checks.h"

namespace hexgap {
namespace {

// Drops the hexes of `ex` for which `drop(hex)` holds, their refs with
// them; returns how many.
template <class Predicate>
std::size_t drop_hexes_if(HexExtraction& ex, Predicate drop) {
  std::vector<std::array<Index, 8>> kept;
  std::vector<int> kept_refs;
  for (std::size_t i = 0; i < ex.hexes.size(); ++i) {
    if (drop(ex.hexes[i])) continue;
    kept.push_back(ex.hexes[i]);
    if (i < ex.hex_ref.size()) kept_refs.push_back(ex.hex_ref[i]);
  }
  const std::size_t dropped = ex.hexes.size() - kept.size();
  ex.hexes = std::move(kept);
  ex.hex_ref = std::move(kept_refs);
  return dropped;
}

// Drops the hexes whose bounding box, grown by its largest extent, holds one
// of `points`; returns how many (floating point: a choice of which hexes to
// give back to the void, never a decision of validity).
std::size_t drop_hexes_near(HexExtraction& ex, const std::vector<Vec3>& points) {
  return drop_hexes_if(ex, [&](const std::array<Index, 8>& h) {
    BoundingBox box;
    for (Index v : h) box.add(ex.points[v]);
    const Vec3 size = box.max - box.min;
    const double grow = std::max({size.x, size.y, size.z});
    for (const Vec3& p : points) {
      bool inside = true;
      for (int c = 0; c < 3; ++c) inside = inside && p[c] >= box.min[c] - grow && p[c] <= box.max[c] + grow;
      if (inside) return true;
    }
    return false;
  });
}

using Key = std::array<double, 3>;
Key key_of(const Vec3& p) { return {p.x, p.y, p.z}; }

// What the fill left that giving hexes back to the void can mend: tets
// flatter than kFlatTetScaledJacobian with a corner at a hex corner (those
// corners: the fill copies the hexes' coordinates), and tets on the four
// corners of a hex face (the warp between the quad's two diagonals where
// the void optimiser found no move; measured on fandisk's 200k-tet PGP map:
// 3, each between its quad and the output boundary). Floating point: it
// only picks hexes to give back, never decides validity.
constexpr double kFlatTetScaledJacobian = 1e-6;
using QuadKey = std::array<Key, 4>;  // a face's corner coordinates, sorted
struct FillFaults {
  std::vector<Vec3> flat_corners;
  std::set<QuadKey> quad_faces;
  std::size_t size() const { return flat_corners.size() + quad_faces.size(); }
};

template <class Corner>
QuadKey quad_key(Corner corner) {
  QuadKey q{corner(0), corner(1), corner(2), corner(3)};
  std::sort(q.begin(), q.end());
  return q;
}

// Face f of hex h of `ex`, by its corners' coordinates.
QuadKey hex_face_key(const HexExtraction& ex, const std::array<Index, 8>& h, int f) {
  const CellTopology& ht = topology(CellType::Hex);
  return quad_key([&](int k) { return key_of(ex.points[h[ht.faces[f].v[k]]]); });
}

FillFaults fill_faults(const CellMesh& filled, const HexExtraction& ex) {
  std::set<Key> corners;
  std::set<QuadKey> faces;
  for (const auto& h : ex.hexes) {
    for (Index v : h) corners.insert(key_of(ex.points[v]));
    for (int f = 0; f < 6; ++f) faces.insert(hex_face_key(ex, h, f));
  }
  std::set<Key> found;
  FillFaults out;
  for (std::size_t t = 0; t < filled.block(CellType::Tet).size(); ++t) {
    const Index* c = filled.cell(CellType::Tet, t);
    const QuadKey q = quad_key([&](int k) { return key_of(filled.points[c[k]]); });
    if (faces.count(q)) out.quad_faces.insert(q);
    if (!(scaled_jacobian(filled, CellType::Tet, t) < kFlatTetScaledJacobian)) continue;
    for (int k = 0; k < 4; ++k)
      if (corners.count(key_of(filled.points[c[k]]))) found.insert(key_of(filled.points[c[k]]));
  }
  for (const auto& c : found) out.flat_corners.push_back({c[0], c[1], c[2]});
  return out;
}

// Drops the hexes with a corner at one of the flat tets' corners or a face
// under a tet on its four corners (exact coordinates); returns how many.
std::size_t drop_hexes_for(HexExtraction& ex, const FillFaults& faults) {
  std::set<Key> at;
  for (const Vec3& p : faults.flat_corners) at.insert(key_of(p));
  return drop_hexes_if(ex, [&](const std::array<Index, 8>& h) {
    for (Index v : h)
      if (at.count(key_of(ex.points[v]))) return true;
    for (int f = 0; f < 6; ++f)
      if (faults.quad_faces.count(hex_face_key(ex, h, f))) return true;
    return false;
  });
}

// §4's conflict rounds again on a subset of the hexes (dropping some can
// pinch the void: two of the rest meeting along an edge only); returns how
// many went. The hexes' refs follow them.
std::size_t drop_pinching_hexes(HexExtraction& ex, const PolySurface& boundary) {
  std::map<std::array<Index, 8>, int> ref;
  for (std::size_t i = 0; i < ex.hex_ref.size() && i < ex.hexes.size(); ++i) ref[ex.hexes[i]] = ex.hex_ref[i];
  const ConflictStats st =
      drop_conflicting_hexes(boundary, ex.points, ex.boundary_vertex, std::vector<char>(ex.points.size(), 0), ex.hexes);
  if (!ex.hex_ref.empty()) {
    ex.hex_ref.clear();
    for (const auto& h : ex.hexes) ex.hex_ref.push_back(ref[h]);
  }
  return st.dropped;
}

// One fill: the void's boundary, its pyramids (--conforming), TetGen.
Result<FilledMesh> fill_once(const HexExtraction& hexes, const VoidFillRequest& request, std::vector<Vec3>* steiner,
                             StageClock& clock) {
  const PolySurface& q = *request.boundary;
  VoidBoundary v = void_boundary(q, hexes);
  clock.finish("void boundary (section 5)");
  PyramidLayer layer;
  if (request.conforming) {
    layer = add_pyramids(v);
    v = layer.void_surface;
    clock.finish("pyramids (--conforming)");
  }
  auto r = fill_void(v, hexes, q, request.tetgen, request.conforming ? &layer.pyramids : nullptr, steiner,
                     request.recombine);
  clock.finish(request.recombine ? "fill the void (lattice, TetGen, recombination: section 6.1)"
                                 : "fill the void (TetGen, section 6)");
  if (!r) return r;
  FilledMesh& f = r.value();
  if (request.optimise_void) {
    f.void_optimisation = optimise_void_tets(f.mesh);
    // The tets tile the same region; their floating sum is taken again.
    f.void_volume = 0;
    const CellBlock& tets = f.mesh.block(CellType::Tet);
    for (std::size_t t = 0; t < tets.size(); ++t) {
      const Index* c = f.mesh.cell(CellType::Tet, t);
      f.void_volume += tet_volume(f.mesh.points[c[0]], f.mesh.points[c[1]], f.mesh.points[c[2]], f.mesh.points[c[3]]);
    }
    clock.finish("optimise the void's tets (flips, smoothing)");
  }
  const PeelStats peel = peel_flat_boundary_tets(f.mesh, request.boundary_slack);
  if (peel.peeled > 0) {
    f.boundary_peeled = peel.peeled;
    f.void_tets -= peel.peeled;
    f.void_volume -= peel.volume;
    f.boundary_volume -= peel.volume;
    remove_unused_points(f.mesh);
  }
  clock.finish("peel flat tets off the boundary");
  return r;
}

// Where TetGen cannot recover the void's boundary it puts a Steiner point
// on it (refused: the hex faces and the boundary must stay as they are).
// The hexes near those points are given back to the void and TetGen runs
// again (after §4's conflict rounds on the hexes left).
Result<FilledMesh> fill_with_steiner_rounds(HexExtraction& hexes, const VoidFillRequest& request, MeshRun& run,
                                            StageClock& clock) {
  for (int round = 0;; ++round) {
    std::vector<Vec3> steiner;
    Result<FilledMesh> filled = fill_once(hexes, request, &steiner, clock);
    if (filled || steiner.empty() || round == kFillRounds) return filled;
    std::size_t dropped = drop_hexes_near(hexes, steiner);
    if (dropped == 0) return filled;
    // The hexes left may meet along an edge or at a corner only where
    // those went (measured: the octopus with the push reaching 3 cells,
    // "edge shared by 4 facets" on the next fill): the conflict rounds
    // again, as after the flat-tet drops.
    dropped += drop_pinching_hexes(hexes, *request.boundary);
    run.hex_stats.dropped_for_tetgen += dropped;
    if (hexes.hexes.empty()) return filled;
    run.events.push_back(
        {EventKind::SteinerRetry, {{"steiner_points", double(steiner.size())}, {"hexes_dropped", double(dropped)}}});
  }
}

// A tet of the fill flat to rounding against an extracted hex (a hex corner
// on the plane of a boundary triangle next to it, or four corners of the
// void's surface nearly coplanar), or on a hex quad's four corners: the
// hexes there are given back to the void and it is filled again, each round
// kept only when it succeeds with fewer such faults (measured at the default
// size: tets with scaled Jacobians of 2.6e-15 to -6e-18 in floating point on
// 6 of the 25 shared models; HexMe s11c 16 -> 4 tets below 1e-6).
void flat_tet_rounds(HexExtraction& hexes, FilledMesh& filled, const VoidFillRequest& request, MeshRun& run,
                     StageClock& clock) {
  FillFaults faults = fill_faults(filled.mesh, hexes);
  clock.finish("flat tets at hex corners (section 6)");
  for (int round = 0; round < kFillRounds && faults.size() > 0; ++round) {
    HexExtraction fewer = hexes;
    std::size_t dropped = drop_hexes_for(fewer, faults);
    if (dropped == 0) break;
    dropped += drop_pinching_hexes(fewer, *request.boundary);
    clock.finish("hexes given back for flat tets (section 6)");
    if (fewer.hexes.empty()) break;
    Result<FilledMesh> again = fill_once(fewer, request, nullptr, clock);
    if (!again) break;
    FillFaults left = fill_faults(again.value().mesh, fewer);
    clock.finish("flat tets at hex corners (section 6)");
    if (left.size() >= faults.size()) break;
    run.hex_stats.dropped_for_flat_tets += dropped;
    run.events.push_back({EventKind::FlatTetRetry,
                          {{"corners", double(faults.flat_corners.size())},
                           {"quad_tets", double(faults.quad_faces.size())},
                           {"hexes_dropped", double(dropped)}}});
    hexes = std::move(fewer);
    filled = std::move(again).value();
    faults = std::move(left);
  }
}

}  // namespace

Result<FilledMesh> fill_void_in_rounds(HexExtraction& hexes, const VoidFillRequest& request, MeshRun& run,
                                       StageClock& clock) {
  Result<FilledMesh> filled = fill_with_steiner_rounds(hexes, request, run, clock);
  if (filled) flat_tet_rounds(hexes, filled.value(), request, run, clock);
  return filled;
}

Result<OutputShares> check_filled_mesh(const FilledMesh& f) {
  ValidationOptions vo;
  vo.allow_hybrid = f.hybrid_interfaces > 0;  // the documented interface, and only if present
  const CellMeshValidation check = validate_cell_mesh(f.mesh, vo);
  const double total = f.void_volume + f.hex_volume;
  const double rel = std::fabs(total - f.boundary_volume) / std::max(std::fabs(f.boundary_volume), 1e-300);
  if (check.valid() && rel <= 1e-9) return output_shares(check);
  std::string failed;
  for (const auto& c : check.checks)
    if (!c.passed) failed += " " + c.id;
  return Error{
      "internal: the hex-dominant mesh failed its own validation (" + (failed.empty() ? " volume" : failed) + ")",
      Error::Kind::Internal};
}

double mean_hex_edge(const HexExtraction& ex) {
  static const int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                    {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  double sum = 0;
  std::size_t n = 0;
  for (const auto& h : ex.hexes)
    for (const auto& e : kEdges) {
      sum += norm(ex.points[h[e[0]]] - ex.points[h[e[1]]]);
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 0;
}

}  // namespace hexgap
