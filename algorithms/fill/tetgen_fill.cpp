#include "algorithms/fill/tetgen_fill.h"

#include <cmath>

#include <map>
#include <set>
#include <unordered_map>

#include "algorithms/fill/pyramids.h"
#include "algorithms/fill/recombine.h"
#include "kernel/cells.h"
#include "kernel/exact_volume.h"
#include "kernel/face_key.h"
#include "robust/surface_checks.h"

namespace hexgap {

namespace {

// Seeds of the lattice: for each hex face of the void, each of its corners
// continued one hex edge beyond it (the next layer of the hex's grid).
std::vector<LatticeSeed> lattice_seeds(const VoidBoundary& v, const HexExtraction& hexes) {
  std::vector<LatticeSeed> seeds;
  const CellTopology& ht = topology(CellType::Hex);
  for (std::size_t f = 0; f < v.surface.facets.size(); ++f) {
    const Facet& F = v.surface.facets[f];
    if (F.size() != 4) continue;
    Vec3 centre{0, 0, 0};
    for (int c = 0; c < 4; ++c) centre = centre + 0.25 * v.surface.points[F.v[c]];
    if (f >= v.hex_owner.size() || v.hex_owner[f] == kNone) {
      // A quad of the quad-dominant boundary: the layer below it, one mean
      // edge deep along its inward normal.
      const Vec3 a = v.surface.points[F.v[0]], b = v.surface.points[F.v[1]], c = v.surface.points[F.v[2]],
                 d = v.surface.points[F.v[3]];
      const Vec3 n = cross(c - a, d - b);
      const double len = norm(n);
      if (!(len > 0)) continue;
      const double edge = 0.25 * (norm(b - a) + norm(c - b) + norm(d - c) + norm(a - d));
      const Vec3 step = (-edge / len) * n;
      for (int k = 0; k < 4; ++k) seeds.push_back({centre, v.surface.points[F.v[k]] + step, static_cast<Index>(f)});
      continue;
    }
    const auto& h = hexes.hexes[v.hex_owner[f]];
    std::array<Index, 8> ids{};
    for (int k = 0; k < 8; ++k) ids[k] = v.hex_point_id[h[k]];
    // The front starts from the quad's centre (a corner may sit on the
    // domain's boundary, where a step from it could leave the domain).
    for (int c = 0; c < 4; ++c) {
      int corner = -1;
      for (int k = 0; k < 8; ++k)
        if (ids[k] == F.v[c]) corner = k;
      if (corner < 0) continue;
      // The hex edge at this corner that leaves the face (a corner tet's
      // other three vertices are the corner's neighbours along the edges).
      for (int e = 1; e < 4; ++e) {
        const Index b = ids[ht.corner_tets[corner][e]];
        if (std::find(F.v.begin(), F.v.end(), b) != F.v.end()) continue;
        const Vec3 p = v.surface.points[F.v[c]], step = p - v.surface.points[b];
        seeds.push_back({centre, p + step, static_cast<Index>(f)});
      }
    }
  }
  return seeds;
}

// §6.1's points for the void (lattice_points.h), with the front's budget:
// at most four points per hex-edge cube of the void, plus a floor for tiny
// voids (a checked bound whatever the frames do).
// `split`: the surface's triangles (triangulate).
std::vector<Vec3> void_lattice(const PolySurface& surface, const std::vector<std::array<Index, 3>>& split,
                               const VoidBoundary& v, const HexExtraction& hexes, const RecombineRequest& request,
                               RecombineStats& stats) {
  const double h = request.hex_edge;
  const double volume = enclosed_volume(surface.points, split);
  const double cubes = h > 0 ? std::fabs(volume) / (h * h * h) : 0;
  const std::size_t budget = std::isfinite(cubes) && cubes < 1e8 ? static_cast<std::size_t>(4 * cubes) + 1000 : 0;
  LatticePoints lp = frontal_lattice_points(surface, lattice_seeds(v, hexes), request.frames, h, budget);
  stats.lattice_points = lp.points.size();
  stats.seeds = lp.seeds;
  stats.capped = lp.capped;
  stats.points_near_surface = lp.refused_near_surface;
  stats.points_near_point = lp.refused_near_point;
  stats.points_crossing = lp.refused_crossing;
  return std::move(lp.points);
}

// How many lattice points became vertices of the void's tets (TetGen drops
// those that fell outside it; its other points follow the surface's).
std::size_t lattice_points_used(const TetMesh& tets, std::size_t surface_points, const std::vector<Vec3>& lattice) {
  std::set<std::array<double, 3>> wanted;
  for (const Vec3& p : lattice) wanted.insert({p.x, p.y, p.z});
  std::vector<char> used(tets.points.size(), 0);
  for (const auto& t : tets.tets)
    for (Index v : t) used[v] = 1;
  std::size_t count = 0;
  for (std::size_t i = surface_points; i < tets.points.size(); ++i)
    count += used[i] && wanted.count({tets.points[i].x, tets.points[i].y, tets.points[i].z});
  return count;
}

// recombine_hexes on the void's tets, whose boundary is `surface`, given to
// TetGen as `split` (triangulate; facet_of: each triangle's facet).
Recombination recombine_void(const TetMesh& tets, const PolySurface& surface,
                             const std::vector<std::array<Index, 3>>& split, const std::vector<Index>& facet_of,
                             const RecombineRequest& request, RecombineStats& stats) {
  std::unordered_map<FaceKey, Index, FaceKeyHash> boundary_facet_of;
  for (std::size_t t = 0; t < split.size(); ++t) boundary_facet_of[make_key(split[t])] = facet_of[t];
  std::vector<char> is_quad(surface.facets.size());
  for (std::size_t f = 0; f < surface.facets.size(); ++f) is_quad[f] = surface.facets[f].size() == 4;
  RecombineOptions ro;
  ro.hex_edge = request.hex_edge;
  ro.max_condition = request.max_condition;
  Recombination rec = recombine_hexes(tets, boundary_facet_of, is_quad, request.frames, ro);
  stats.candidates = rec.candidates;
  stats.hexes = rec.hexes.size();
  stats.refused_tiling = rec.refused_tiling;
  stats.refused_shape = rec.refused_shape;
  stats.refused_boundary = rec.refused_boundary;
  stats.refused_conflict = rec.refused_conflict;
  return rec;
}

// The recombined hexes as cells, and their faces against tets that stay as
// hybrid interface quads (outward from the hex; faces shared by two of them
// or on the void's boundary, its facets rec.covered_facets, are not).
void add_recombined_hexes(const Recombination& rec, const PolySurface& surface, FilledMesh& out) {
  CellMesh& m = out.mesh;
  const auto& hexes = rec.hexes;
  const CellTopology& ht = topology(CellType::Hex);
  auto face = [&](const std::array<Index, 8>& h, int f) {
    std::array<Index, 4> q{};
    for (int k = 0; k < 4; ++k) q[k] = h[ht.faces[f].v[k]];
    return q;
  };
  std::map<FaceKey, int> face_uses;
  for (const auto& h : hexes) {
    m.add_cell(CellType::Hex, h.data(), kRecombinedHexRef);
    for (int f = 0; f < 6; ++f) ++face_uses[make_key(face(h, f))];
  }
  std::set<FaceKey> on_boundary;
  for (Index f : rec.covered_facets) on_boundary.insert(make_key(surface.facets[f].v, 4));
  for (const auto& h : hexes)
    for (int f = 0; f < 6; ++f) {
      const std::array<Index, 4> q = face(h, f);
      const FaceKey key = make_key(q);
      if (face_uses[key] > 1 || on_boundary.count(key)) continue;
      m.quads.push_back(q);
      m.quad_refs.push_back(kHybridInterfaceRef);
      ++out.hybrid_interfaces;
      out.interface_warp_volume +=
          std::fabs(tet_volume(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]));
    }
}

// TetGen on the void's triangles: with §6.1's lattice points when asked,
// else or when that fails without them, then (the next safer call) without
// quality or size refinement (-pY only), which measured here survives void
// boundaries that crash -q. `lattice` is emptied when it was not used.
Result<TetgenResult> void_tetgen(const PolySurface& triangles, const TetgenOptions& options,
                                 std::vector<Vec3>* boundary_steiner, const RecombineRequest* recombine,
                                 std::vector<Vec3>& lattice, FilledMesh& out) {
  TetgenOptions first = options;
  if (recombine) {
    // The lattice's cubes must not be split for size: tets of the 5-tet
    // cube split reach h^3/3, the bound's volume (1.5 h)^3/(6 sqrt 2) ~ 0.4 h^3.
    first.max_edge = std::max(first.max_edge, 1.5 * recombine->hex_edge);
    if (recombine->tetgen_seconds > 0) first.limits.seconds = std::min(first.limits.seconds, recombine->tetgen_seconds);
    if (first.radius_edge > 0) first.radius_edge = std::max(first.radius_edge, recombine->radius_edge);
  }
  auto tg = tetrahedralize_surface(triangles, first, boundary_steiner, lattice.empty() ? nullptr : &lattice);
  if (!tg && !lattice.empty()) {
    out.recombination.fallback =
        "TetGen failed with the lattice points (" + tg.error().message + "): filled without them";
    lattice.clear();
    if (boundary_steiner) boundary_steiner->clear();
    tg = tetrahedralize_surface(triangles, options, boundary_steiner);
  }
  if (tg) return tg;
  TetgenOptions plain = options;
  plain.radius_edge = 0;
  plain.max_edge = 0;
  auto retry = tetrahedralize_surface(triangles, plain, boundary_steiner);
  if (!retry)
    return Error{"filling the void failed: " + tg.error().message + "; without refinement: " + retry.error().message};
  out.plain_retry = true;
  return retry;
}

// The void's tets as cells (those a recombined hex tiles count as its volume).
void add_void_tets(const TetMesh& tets, const Recombination& rec, FilledMesh& out) {
  for (std::size_t t = 0; t < tets.tets.size(); ++t) {
    const auto& q = tets.tets[t];
    const double vol = tet_volume(tets.points[q[0]], tets.points[q[1]], tets.points[q[2]], tets.points[q[3]]);
    if (!rec.hex_of_tet.empty() && rec.hex_of_tet[t] != kNone) {
      out.hex_volume += vol;  // the recombined hex, as the tets that tile it
      continue;
    }
    out.mesh.add_cell(CellType::Tet, q.data(), 0);
    out.void_volume += vol;
    ++out.void_tets;
  }
}

// The recombined hexes in v's ids (for --conforming's second fill): the
// first points of the void's tets are v's used ones, in order (`renumber`).
void recombined_in_void_ids(const Recombination& rec, const VoidBoundary& v, const TetMesh& tets,
                            const std::vector<Index>& renumber, FilledMesh& out) {
  std::vector<Index> surface_id(tets.points.size(), kNone);
  for (std::size_t s = 0; s < renumber.size(); ++s)
    if (renumber[s] != kNone) surface_id[renumber[s]] = static_cast<Index>(s);
  std::unordered_map<Index, Index> interior_id;
  for (const auto& h : rec.hexes) {
    std::array<Index, 8> w{};
    for (int k = 0; k < 8; ++k) {
      if (surface_id[h[k]] != kNone) {
        w[k] = surface_id[h[k]];
        continue;
      }
      auto it = interior_id.find(h[k]);
      if (it == interior_id.end()) {
        it = interior_id.emplace(h[k], static_cast<Index>(out.recombined_points.size())).first;
        out.recombined_points.push_back(tets.points[h[k]]);
      }
      w[k] = static_cast<Index>(v.surface.points.size()) + it->second;
    }
    out.recombined.push_back(w);
  }
}

// The output's point ids of the void surface's points: those its facets use
// keep their order (a monotone renumbering, so split_quad picks the same
// diagonal before and after); the others (inside hexes, or boundary vertices
// covered by hex quads only) are appended when first used.
class PointIds {
 public:
  PointIds(const VoidBoundary& v, CellMesh& m) : v_(v), m_(m), renumber_(v.surface.points.size(), kNone) {
    std::vector<char> used(v.surface.points.size(), 0);
    for (const Facet& f : v.surface.facets)
      for (int k = 0; k < f.size(); ++k) used[f.v[k]] = 1;
    Index next = 0;
    for (std::size_t i = 0; i < used.size(); ++i)
      if (used[i]) renumber_[i] = next++;
  }
  const std::vector<Index>& renumber() const { return renumber_; }
  Index on_surface(Index s) const { return renumber_[s]; }  // kNone when not on the void's surface
  Index operator()(Index s) {
    if (renumber_[s] == kNone) {
      renumber_[s] = static_cast<Index>(m_.points.size());
      m_.points.push_back(v_.surface.points[s]);
    }
    return renumber_[s];
  }

 private:
  const VoidBoundary& v_;
  CellMesh& m_;
  std::vector<Index> renumber_;
};

// TetGen's tets of the void (and §6.1's recombined hexes when asked); the
// recombined void-surface quads go to `recombined_quads` (v.surface ids).
Status tetrahedralize_void(const VoidBoundary& v, const HexExtraction& hexes, const TetgenOptions& options,
                           std::vector<Vec3>* boundary_steiner, const RecombineRequest* recombine, const PointIds& ids,
                           std::set<FaceKey>& recombined_quads, FilledMesh& out) {
  PolySurface surface = v.surface;
  auto check = check_and_normalise_surface(surface, "void boundary");
  if (!check) return Error{"the void boundary is not valid: " + check.error().message};
  if (check.value().reoriented) return Error{"internal: the void boundary was oriented inwards"};
  // TetGen gets triangles, quads split by split_quad (both diagonals were
  // proven intersection-free; a non-planar quad handed over as one polygon
  // confuses TetGen's facet recovery, measured).
  std::vector<Index> facet_of;
  const auto split = triangulate(surface, &facet_of);
  PolySurface triangles;
  triangles.points = surface.points;
  for (const auto& t : split) triangles.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
  std::vector<Vec3> lattice;
  if (recombine) lattice = void_lattice(surface, split, v, hexes, *recombine, out.recombination);
  auto tg = void_tetgen(triangles, options, boundary_steiner, recombine, lattice, out);
  if (!tg) return tg.error();
  const TetMesh& tets = tg.value().mesh;
  if (!lattice.empty())
    out.recombination.lattice_points_used = lattice_points_used(tets, surface.points.size(), lattice);
  out.mesh.points =
      tets.points;  // void surface points first (renumbered), then the lattice's, then TetGen's Steiner points
  Recombination rec;
  if (recombine) {
    rec = recombine_void(tets, surface, split, facet_of, *recombine, out.recombination);
    for (Index f : rec.covered_facets) recombined_quads.insert(make_key(v.surface.facets[f].v, 4));
  }
  add_void_tets(tets, rec, out);
  add_recombined_hexes(rec, surface, out);
  recombined_in_void_ids(rec, v, tets, ids.renumber(), out);
  return ok_status();
}

// A void tet on the four corners of a quad of the void's surface: two of
// its faces are the quad's triangles, so it only fills the warp between the
// quad's two diagonals (flat, a scaled Jacobian near zero). It is removed,
// and the quad is then met from the void by its other diagonal's two
// triangles:
//  - a hex's quad: the validator's hybrid interface accepts either, and the
//    tet's volume moves from the void to the hexes, whose face is now split
//    as the void's;
//  - a quad of the output boundary that no hex covers: its output triangles
//    take the other diagonal (`resplit`, output ids), which the boundary's
//    certificates cover (robust/hausdorff.h and the self-intersection check
//    test quads with both diagonals); the volume goes with the tet.
// Combinatorial (sorted vertex ids); the volume bookkeeping is floating.
void drop_warp_tets(const VoidBoundary& v, const std::set<FaceKey>& recombined_quads, const PointIds& ids,
                    std::set<FaceKey>& resplit, FilledMesh& out) {
  std::set<FaceKey> hex_quads, boundary_quads;
  for (std::size_t f = 0; f < v.surface.facets.size(); ++f) {
    const Facet& F = v.surface.facets[f];
    if (F.size() != 4 || recombined_quads.count(make_key(F.v, 4))) continue;
    const FaceKey key = make_key(std::array<Index, 4>{ids.on_surface(F.v[0]), ids.on_surface(F.v[1]),
                                                      ids.on_surface(F.v[2]), ids.on_surface(F.v[3])});
    (v.hex_owner[f] == kNone ? boundary_quads : hex_quads).insert(key);
  }
  if (hex_quads.empty() && boundary_quads.empty()) return;
  CellMesh& m = out.mesh;
  CellBlock& tets = m.block(CellType::Tet);
  // Faces of the void's tets (those a recombined hex tiles are not here): a
  // warp tet goes only when its other diagonal's two triangles are shared
  // with void tets, so that they meet the hex quad once it is gone (not a
  // recombined hex's face, nor the void's boundary: a sliver between a hex
  // quad and the output boundary stays, counted by the report's quality).
  std::unordered_map<FaceKey, int, FaceKeyHash> face_uses;
  auto face = [&](const Index* q, int k) {
    return make_key(std::array<Index, 3>{q[(k + 1) % 4], q[(k + 2) % 4], q[(k + 3) % 4]});
  };
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 4; ++k) ++face_uses[face(m.cell(CellType::Tet, t), k)];
  auto removable = [&](const Index* q) {
    const FaceKey key = make_key(std::array<Index, 4>{q[0], q[1], q[2], q[3]});
    if (!hex_quads.count(key) && !boundary_quads.count(key)) return false;
    int shared = 0;
    for (int k = 0; k < 4; ++k) shared += face_uses[face(q, k)] == 2;
    return shared == 2;
  };
  CellBlock kept;
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const Index* q = m.cell(CellType::Tet, t);
    if (removable(q)) {
      const double vol = tet_volume(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]);
      const FaceKey key = make_key(std::array<Index, 4>{q[0], q[1], q[2], q[3]});
      out.void_volume -= vol;
      if (hex_quads.count(key)) {
        out.hex_volume += vol;
        ++out.warp_tets_removed;
      } else {
        resplit.insert(key);
        ++out.boundary_warp_tets_removed;
      }
      --out.void_tets;
      continue;
    }
    kept.vertices.insert(kept.vertices.end(), q, q + 4);
    kept.refs.push_back(tets.refs[t]);
  }
  tets = std::move(kept);
}

// --conforming's pyramids on the void's hex faces.
Status add_pyramid_cells(const std::vector<std::array<Index, 5>>& pyramids, const PointIds& ids, FilledMesh& out) {
  CellMesh& m = out.mesh;
  for (const auto& y : pyramids) {
    Index w[5];
    for (int k = 0; k < 5; ++k) {
      w[k] = ids.on_surface(y[k]);
      if (w[k] == kNone) return Error{"internal: a pyramid corner is not on the void boundary"};
    }
    m.add_cell(CellType::Pyramid, w, 1);
    // Its base is a hex face: the pyramid's split of it and the hex's
    // bilinear face differ by at most the tet on the 4 base corners.
    out.interface_warp_volume += std::fabs(tet_volume(m.points[w[0]], m.points[w[1]], m.points[w[2]], m.points[w[3]]));
    double vol = 0;
    for (const auto& t : split_quad(Facet::quad(w[0], w[1], w[2], w[3])))
      vol += tet_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[w[4]]);
    out.hex_volume += std::fabs(vol);
  }
  out.pyramids = pyramids.size();
  return ok_status();
}

// The extracted hexes, and their volume as polyhedra bounded by their
// union's faces, split like the void's.
void add_extracted_hexes(const HexExtraction& hexes, const VoidBoundary& v, PointIds& ids, FilledMesh& out) {
  CellMesh& m = out.mesh;
  std::vector<std::array<Index, 8>> cells;
  for (std::size_t i = 0; i < hexes.hexes.size(); ++i) {
    const auto& h = hexes.hexes[i];
    std::array<Index, 8> w{};
    for (int k = 0; k < 8; ++k) w[k] = ids(v.hex_point_id[h[k]]);
    m.add_cell(CellType::Hex, w.data(), i < hexes.hex_ref.size() ? hexes.hex_ref[i] : 1);
    cells.push_back(w);
  }
  out.hex_volume += enclosed_volume(m.points, triangulate(hex_union_boundary(m.points, cells)));
}

// The boundary: the quad-dominant boundary's triangles, its quads that are
// hex faces, and its other quads as the two triangles TetGen kept.
// `resplit`: quads (output ids) split along their other diagonal (drop_warp_tets).
void add_output_boundary(const PolySurface& quad_boundary, const VoidBoundary& v,
                         const std::set<FaceKey>& recombined_quads, const std::set<FaceKey>& resplit, PointIds& ids,
                         FilledMesh& out) {
  CellMesh& m = out.mesh;
  PolySurface outer;
  for (Index f = 0; f < static_cast<Index>(quad_boundary.facets.size()); ++f) {
    const Facet& F = quad_boundary.facets[f];
    const int tag = f < static_cast<Index>(quad_boundary.refs.size()) ? quad_boundary.refs[f] : 0;
    Facet g = F;
    for (int k = 0; k < F.size(); ++k) g.v[k] = ids(F.v[k]);
    if (F.size() == 3) {
      m.triangles.push_back({g.v[0], g.v[1], g.v[2]});
      m.triangle_refs.push_back(tag);
    } else if (v.covered_quad[f] || recombined_quads.count(make_key(F.v, 4))) {
      m.quads.push_back({g.v[0], g.v[1], g.v[2], g.v[3]});
      m.quad_refs.push_back(tag);
    } else {
      // The two triangles TetGen kept: the other diagonal's where a warp tet
      // went (`outer` gets them too, in the place triangulate would put them).
      for (const auto& t : resplit.count(make_key(g.v, 4)) ? split_quad_other_diagonal(g) : split_quad(g)) {
        m.triangles.push_back(t);
        m.triangle_refs.push_back(tag);
        outer.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
      }
      continue;
    }
    outer.facets.push_back(g);
  }
  outer.points = m.points;
  out.boundary_volume = enclosed_volume(m.points, triangulate(outer));
}

// The hybrid interface is recorded as quads with ref kHybridInterfaceRef
// (oriented out of the hexes), so a solver or a later pass can find it.
void add_hybrid_interface(const VoidBoundary& v, const std::set<FaceKey>& recombined_quads, const PointIds& ids,
                          FilledMesh& out) {
  CellMesh& m = out.mesh;
  for (std::size_t f = 0; f < v.surface.facets.size(); ++f) {
    const Facet& F = v.surface.facets[f];
    if (F.size() != 4 || v.hex_owner[f] == kNone || recombined_quads.count(make_key(F.v, 4))) continue;
    const Index a = ids.on_surface(F.v[0]), b = ids.on_surface(F.v[1]), c = ids.on_surface(F.v[2]),
                d = ids.on_surface(F.v[3]);
    m.quads.push_back({d, c, b, a});
    m.quad_refs.push_back(kHybridInterfaceRef);
    ++out.hybrid_interfaces;
    out.interface_warp_volume += std::fabs(tet_volume(m.points[a], m.points[b], m.points[c], m.points[d]));
  }
}

// Hybrid quads whose two void tets close a pyramid on them become matching faces.
void pair_pyramids(FilledMesh& out) {
  const TetPairPyramids paired = pyramids_from_tet_pairs(out.mesh, kHybridInterfaceRef);
  out.paired_pyramids = paired.pyramids;
  out.pyramids += paired.pyramids;
  out.void_tets -= 2 * paired.pyramids;
  out.hybrid_interfaces -= paired.pyramids;
  out.void_volume -= paired.volume;
  out.hex_volume += paired.volume;
}

}  // namespace

Result<FilledMesh> fill_void(const VoidBoundary& v, const HexExtraction& hexes, const PolySurface& quad_boundary,
                             const TetgenOptions& options, const std::vector<std::array<Index, 5>>* pyramids,
                             std::vector<Vec3>* boundary_steiner, const RecombineRequest* recombine) {
  FilledMesh out;
  PointIds ids(v, out.mesh);
  std::set<FaceKey> recombined_quads;  // void-surface quads (v.surface ids) that are recombined hex faces
  std::set<FaceKey> resplit;           // output-boundary quads split along their other diagonal
  if (!v.surface.facets.empty()) {
    Status tets = tetrahedralize_void(v, hexes, options, boundary_steiner, recombine, ids, recombined_quads, out);
    if (!tets) return tets.error();
    drop_warp_tets(v, recombined_quads, ids, resplit, out);
  }
  if (pyramids) {
    if (Status st = add_pyramid_cells(*pyramids, ids, out); !st) return st.error();
  }
  add_extracted_hexes(hexes, v, ids, out);
  add_output_boundary(quad_boundary, v, recombined_quads, resplit, ids, out);
  add_hybrid_interface(v, recombined_quads, ids, out);
  pair_pyramids(out);
  remove_unused_points(out.mesh);
  return out;
}

}  // namespace hexgap
