#include "algorithms/pipeline/mesh_pipeline.h"

#include <memory>

#include <sys/resource.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "algorithms/boundary/imprint.h"
#include "algorithms/boundary/paint_charts.h"
#include "algorithms/boundary/restrict.h"
#include "algorithms/boundary/simplify.h"
#include "algorithms/fill/absorb_recombined.h"
#include "algorithms/fill/pyramids.h"
#include "algorithms/fill/tetgen_fill.h"
#include "algorithms/frame_field/frame_field.h"
#include "algorithms/hexes/extract_hexes.h"
#include "algorithms/hexes/void_conflicts.h"
#include "algorithms/parameterization/axis_aligned.h"
#include "algorithms/parameterization/frame_aligned.h"
#include "algorithms/parameterization/pgp.h"
#include "algorithms/tetrahedralize/tetgen_contained.h"
#include "algorithms/void/void_boundary.h"
#include "kernel/check.h"
#include "kernel/exact_volume.h"
#include "kernel/quality.h"
#include "robust/cell_mesh_checks.h"
#include "robust/surface_checks.h"
#include "robust/tet_mesh_checks.h"

namespace hexgap {
namespace {

class StageClock {
 public:
  StageClock(MeshRun& run, const ProgressFn& progress) : run_(run), progress_(progress) {}
  void start() { t0_ = std::chrono::steady_clock::now(); }
  void finish(const std::string& name) {
    StageRecord r;
    r.name = name;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    struct rusage self {
    }, children{};
    getrusage(RUSAGE_SELF, &self);
    getrusage(RUSAGE_CHILDREN, &children);
    r.peak_rss_kib = self.ru_maxrss;
    r.peak_child_rss_kib = children.ru_maxrss;
    run_.stages.push_back(r);
    if (progress_) progress_(r);
    start();
  }

 private:
  MeshRun& run_;
  const ProgressFn& progress_;
  std::chrono::steady_clock::time_point t0_;
};

// TetGen settings from the options. The default target edge is 4% of the
// bounding-box diagonal of `points`, or 4/3 of the hex edge when that is
// smaller (the same at the default hex edge of 3%): tets much coarser than
// the cells bend the map near the boundary (measured, bunny at --size 1.2%:
// 85.1% of the volume in hexes with 4% tets, 91.1% with 1.6%, 91.2% with
// 1.2%; docs/decisions/014-default-sizes.md).
TetgenOptions tetgen_options(const MeshOptions& options, const std::vector<Vec3>& points) {
  BoundingBox box;
  for (const Vec3& p : points) box.add(p);
  TetgenOptions to;
  // (Within 0.1% of the 4% the default stays exactly diagonal / 25, so that
  // --size 3% and the default give one TetGen call.)
  const double coarse = box.diagonal() / 25.0, follow = 4.0 / 3.0 * options.hex_size;
  to.max_edge =
      options.tet_size > 0 ? options.tet_size : (options.hex_size > 0 && follow < 0.999 * coarse ? follow : coarse);
  to.radius_edge = options.radius_edge;
  to.limits = options.limits;
  return to;
}

PolySurface boundary_of(const TetMesh& tets) {
  PolySurface b;
  b.points = tets.points;
  for (const auto& t : tet_boundary_triangles(tets)) b.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
  return b;
}

// §4-§6 against `q` (the quad-dominant boundary with its anchors, or the
// input boundary without): hexes, the void filled by TetGen, the result
// checked by the validator. Returns "" on success (run.mesh replaced), else
// the reason (run.mesh untouched).
double hex_volume_share(const CellMesh& m);
double boundary_quad_area_share(const CellMesh& m);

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

// The fill's tets flatter than kFlatTetScaledJacobian: their corners that
// are corners of `ex`'s hexes (same coordinates: the fill copies them).
// Floating point: it only picks hexes to give back, never decides validity.
constexpr double kFlatTetScaledJacobian = 1e-6;
std::vector<Vec3> flat_tet_hex_corners(const CellMesh& filled, const HexExtraction& ex) {
  std::set<std::array<double, 3>> corners;
  for (const auto& h : ex.hexes)
    for (Index v : h) corners.insert({ex.points[v].x, ex.points[v].y, ex.points[v].z});
  std::set<std::array<double, 3>> found;
  for (std::size_t t = 0; t < filled.block(CellType::Tet).size(); ++t) {
    if (!(scaled_jacobian(filled, CellType::Tet, t) < kFlatTetScaledJacobian)) continue;
    for (int k = 0; k < 4; ++k) {
      const Vec3& p = filled.points[filled.cell(CellType::Tet, t)[k]];
      if (corners.count({p.x, p.y, p.z})) found.insert({p.x, p.y, p.z});
    }
  }
  std::vector<Vec3> out;
  for (const auto& c : found) out.push_back({c[0], c[1], c[2]});
  return out;
}

// Drops the hexes with a corner at one of `points` (exact coordinates);
// returns how many.
std::size_t drop_hexes_at(HexExtraction& ex, const std::vector<Vec3>& points) {
  std::set<std::array<double, 3>> at;
  for (const Vec3& p : points) at.insert({p.x, p.y, p.z});
  return drop_hexes_if(ex, [&](const std::array<Index, 8>& h) {
    for (Index v : h)
      if (at.count({ex.points[v].x, ex.points[v].y, ex.points[v].z})) return true;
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

// The mean edge of the extracted hexes (the lattice's step), 0 without hexes.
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

FrameFieldOptions frame_field_options(const MeshOptions& options) {
  FrameFieldOptions fo;
  fo.nonlinear = options.ff_nonlinear;
  fo.feature_angle_degrees = options.feature_angle_degrees;
  return fo;
}

// --fill recombine with a parameterization read from a file: the frame
// field (the run's options), whose frames steer the void's lattice as when
// the map is computed here, so a saved map read back gives the same mesh.
void frame_field_for_lattice(MeshRun& run, const TetMesh& tets, const MeshOptions& options, StageClock& clock) {
  const FrameField field = compute_frame_field(tets, frame_field_options(options));
  run.field_tet_frames.assign(field.tet_frames.begin(), field.tet_frames.end());
  clock.finish("frame field for the void's lattice (section 6.1)");
}

std::string hexes_and_fill_once(MeshRun& run, const TetMesh& tets, const Parameterization& param,
                                const Transitions& transitions, const PolySurface& q,
                                const std::vector<BoundaryAnchor>& anchors, const MeshOptions& options,
                                StageClock& clock) {
  HexExtractionOptions eo;
  eo.min_dihedral_degrees = options.hex_min_dihedral;
  eo.push_to_boundary = std::isfinite(options.push_min_scaled_jacobian);
  if (eo.push_to_boundary) {
    eo.push.min_scaled_jacobian = options.push_min_scaled_jacobian;
    if (options.push_margin > 0) eo.push.margin = options.push_margin;
  }
  HexExtraction ex = extract_hexes(tets, q, param, eo, anchors, &transitions);
  run.hex_stats = {ex.usable_tets,   ex.charts,           ex.candidates,       ex.dropped_inverted,
                   ex.dropped_shape, ex.dropped_boundary, ex.dropped_conflict, ex.hexes.size(),
                   ex.rounds,        ex.round_bound,      ex.dropped_dihedral};
  run.hex_stats.later_sheet_points = ex.later_sheet_points;
  run.boundary_stats.anchored_points = ex.anchored_points;
  run.boundary_stats.snapped_points = ex.snapped_points;
  clock.finish("extract hexes (section 4)");
  run.hex_stats.pushed_points = ex.pushed_points;
  run.hex_stats.push_undone = ex.push_undone;
  run.hex_stats.push_left_band = ex.push_left_band;
  run.hex_stats.push_volume = ex.push_volume;
  if (ex.hexes.empty()) return "the parameterization yields no valid hex inside the boundary";
  TetgenOptions to = tetgen_options(options, q.points);
  to.limits.seconds = options.void_fill_seconds > 0
                          ? options.void_fill_seconds
                          : std::min(options.limits.seconds, 30.0 + 1e-4 * static_cast<double>(tets.tets.size()));
  // Where TetGen cannot recover the void's boundary it puts a Steiner point
  // on it (refused: the hex faces and the boundary must stay as they are).
  // The hexes near those points are then given back to the void and TetGen
  // runs again, at most kSteinerRounds times (after §4's conflict rounds on
  // the hexes left); each round drops at least one hex or stops, and a
  // subset of valid hexes stays valid once the conflict rounds pass.
  constexpr int kSteinerRounds = 4;
  std::unique_ptr<RecombineRequest> recombine;
  if (options.fill == MeshOptions::Fill::Recombine) {
    recombine = std::make_unique<RecombineRequest>();
    recombine->hex_edge = mean_hex_edge(ex);
    // The lattice follows the frame field (measured better than the map's
    // own frames: built-in part 73.1% against 65.5%, shared models 0.2-2.6
    // points). Every run but the axis-aligned one has it; an empty sampler
    // answers the axes, the axis-aligned map's frames.
    if (run.field_tet_frames.size() == tets.tets.size())
      recombine->frames = FrameSampler(tets, run.field_tet_frames, recombine->hex_edge);
    recombine->max_condition = eo.max_condition;
    // An explicit limit (void_fill_seconds) holds for the lattice call too.
    if (options.void_fill_seconds <= 0)
      recombine->tetgen_seconds = std::min(to.limits.seconds, 10.0 + 2e-5 * static_cast<double>(tets.tets.size()));
    clock.finish("frames for the void's lattice (section 6.1)");
  }
  // The void filled (Steiner rounds included), then validated with the
  // volume invariant: void tets + hexes (+ pyramids), their shared quads
  // split the same way, = the volume inside the output's boundary. "" when
  // valid, else the reason.
  Result<FilledMesh> filled = Error{"not run"};
  // `validate` false: the fill only (a first pass whose result is not output).
  auto fill_once = [&](const HexExtraction& hexes, const RecombineRequest* rec, bool conforming,
                       std::vector<Vec3>* steiner) -> Result<FilledMesh> {
    VoidBoundary v = void_boundary(q, hexes);
    clock.finish("void boundary (section 5)");
    PyramidLayer layer;
    if (conforming) {
      layer = add_pyramids(v);
      v = layer.void_surface;
      clock.finish("pyramids (--conforming)");
    }
    auto r = fill_void(v, hexes, q, to, conforming ? &layer.pyramids : nullptr, steiner, rec);
    clock.finish(rec ? "fill the void (lattice, TetGen, recombination: section 6.1)"
                     : "fill the void (TetGen, section 6)");
    return r;
  };
  auto fill_and_validate = [&](HexExtraction& hexes, const RecombineRequest* rec, bool conforming,
                               bool validate) -> std::string {
    filled = Error{"not run"};
    for (int round = 0;; ++round) {
      std::vector<Vec3> steiner;
      filled = fill_once(hexes, rec, conforming, &steiner);
      if (filled || steiner.empty() || round == kSteinerRounds) break;
      std::size_t dropped = drop_hexes_near(hexes, steiner);
      if (dropped == 0) break;
      // The hexes left may meet along an edge or at a corner only where
      // those went (measured: the octopus with the push reaching 3 cells,
      // "edge shared by 4 facets" on the next fill): the conflict rounds
      // again, as after the flat-tet drops below.
      dropped += drop_pinching_hexes(hexes, q);
      run.hex_stats.dropped_for_tetgen += dropped;
      if (hexes.hexes.empty()) break;
      run.notes.push_back("TetGen put " + std::to_string(steiner.size()) +
                          " Steiner point(s) on the void's boundary; the " + std::to_string(dropped) +
                          " hexes around them were given back to the void and it was filled again");
    }
    if (!filled) return filled.error().message;
    // A tet of the fill flat to rounding against an extracted hex (a hex
    // corner on the plane of a boundary triangle next to it, or four
    // corners of the void's surface nearly coplanar): the hexes at its
    // corners are given back to the void and it is filled again, at most
    // kSteinerRounds times, each round keeping its result only when it
    // succeeds with fewer such corners (measured at the default size:
    // tets with scaled Jacobians of 2.6e-15 to -6e-18 in floating point on 6
    // of the 25 shared models; HexMe s11c 16 -> 4 tets below 1e-6).
    std::vector<Vec3> corners = flat_tet_hex_corners(filled.value().mesh, hexes);
    for (int round = 0; round < kSteinerRounds && !corners.empty(); ++round) {
      HexExtraction fewer = hexes;
      std::size_t dropped = drop_hexes_at(fewer, corners);
      if (dropped == 0) break;
      dropped += drop_pinching_hexes(fewer, q);
      if (fewer.hexes.empty()) break;
      Result<FilledMesh> again = fill_once(fewer, rec, conforming, nullptr);
      if (!again) break;
      std::vector<Vec3> left = flat_tet_hex_corners(again.value().mesh, fewer);
      if (left.size() >= corners.size()) break;
      run.hex_stats.dropped_for_flat_tets += dropped;
      run.notes.push_back("the fill had tets flat to rounding at " + std::to_string(corners.size()) +
                          " hex corner(s); the " + std::to_string(dropped) +
                          " hexes there were given back to the void and it was filled again");
      hexes = std::move(fewer);
      filled = std::move(again);
      corners = std::move(left);
    }
    if (!validate) return "";
    ValidationOptions vo;
    vo.allow_hybrid = filled.value().hybrid_interfaces > 0;  // the documented interface, and only if present
    CellMeshValidation check = validate_cell_mesh(filled.value().mesh, vo);
    const FilledMesh& f = filled.value();
    const double total = f.void_volume + f.hex_volume;
    const double rel = std::fabs(total - f.boundary_volume) / std::max(std::fabs(f.boundary_volume), 1e-300);
    if (!check.valid() || !(rel <= 1e-9)) {
      std::string failed;
      for (const auto& c : check.checks)
        if (!c.passed) failed += " " + c.id;
      return "internal: the hex-dominant mesh failed its own validation (" + (failed.empty() ? " volume" : failed) +
             ")";
    }
    return "";
  };
  // --conforming with §6.1: the recombination runs on the first void without
  // pyramids; its hexes then join the extracted ones (absorb_recombined.h)
  // and the void left is filled again, with pyramids on every hex face.
  std::size_t extracted_kept = 0;  // the --conforming recombination's extracted hexes, when it is the result
  bool absorbed = false;
  auto conforming_recombination = [&]() -> std::string {
    HexExtraction first = ex;
    std::string failed = fill_and_validate(first, recombine.get(), false, false);
    if (!failed.empty()) return failed;
    RecombineStats stats = filled.value().recombination;
    AbsorbedHexes joined = absorb_recombined(q, first, void_boundary(q, first), filled.value());
    clock.finish("recombined hexes joined to the extracted ones (--conforming)");
    HexExtraction second = std::move(joined.hexes);
    failed = fill_and_validate(second, nullptr, true, true);
    if (!failed.empty()) return failed;
    const std::size_t kept =
        static_cast<std::size_t>(std::count(second.hex_ref.begin(), second.hex_ref.end(), kRecombinedHexRef));
    stats.given_back = stats.hexes - kept;
    stats.hexes = kept;
    filled.value().recombination = stats;
    extracted_kept = second.hexes.size() - kept;
    absorbed = true;
    return "";
  };
  std::string why = recombine && options.conforming ? conforming_recombination()
                                                    : fill_and_validate(ex, recombine.get(), options.conforming, true);
  if (!why.empty() && recombine) {
    // Recombination is an improvement only: without it, the §6 fill.
    run.notes.push_back("--fill recombine: " + why + "; the void was filled by TetGen alone");
    recombine.reset();
    why = fill_and_validate(ex, nullptr, options.conforming, true);
  }
  run.hex_stats.kept = absorbed ? extracted_kept : ex.hexes.size();
  if (!why.empty()) return why;
  const FilledMesh& f = filled.value();
  const double total = f.void_volume + f.hex_volume;
  run.output_volume = total;
  run.boundary_volume = f.boundary_volume;
  if (f.plain_retry)
    run.notes.push_back("TetGen with quality refinement failed on the void; it was filled without refinement (-pY)");
  run.hybrid_interfaces = f.hybrid_interfaces;
  run.interface_warp_volume = f.interface_warp_volume;
  run.recombination = f.recombination;
  if (recombine) {
    const RecombineStats& r = f.recombination;
    if (!r.fallback.empty()) run.notes.push_back("--fill recombine: " + r.fallback);
    char line[300];
    std::snprintf(
        line, sizeof line,
        "--fill recombine: %zu lattice points (%zu of them inside the void; %zu seeds%s), %zu hex candidates, %zu "
        "hexes recombined from void tets (refused: %zu not tiled by their tets, %zu shape, %zu boundary, %zu "
        "conflicts)",
        r.lattice_points, r.lattice_points_used, r.seeds, r.capped ? ", budget reached" : "", r.candidates, r.hexes,
        r.refused_tiling, r.refused_shape, r.refused_boundary, r.refused_conflict);
    run.notes.push_back(line);
    if (options.conforming)
      run.notes.push_back("--fill recombine --conforming: " + std::to_string(r.hexes) + " recombined hexes kept, " +
                          std::to_string(r.given_back) + " given back to the void so that it stays a valid boundary");
  }
  if (options.conforming)
    run.notes.push_back("--conforming: " + std::to_string(f.pyramids - f.paired_pyramids) +
                        " pyramids on the hex faces of the void; " + std::to_string(f.hybrid_interfaces) +
                        " quads left hybrid (no safe pyramid)");
  if (f.paired_pyramids > 0)
    run.notes.push_back(
        std::to_string(f.paired_pyramids) +
        " pairs of void tets on a hybrid quad closed a pyramid on it and became one (its face now matches)");
  run.paired_pyramids = f.paired_pyramids;
  run.notes.push_back(std::to_string(f.hybrid_interfaces) +
                      " hex quads face two void triangles (hybrid interface; "
                      "volume between their two triangulations " +
                      std::to_string(run.interface_warp_volume) + ")");
  run.mesh = std::move(filled.value().mesh);
  clock.finish("validate");
  return "";
}

// §4-§6 with the push of the outer hexes; when the void cannot be filled
// after it, again with the push stopping farther from the boundary (a
// quarter cell, the inset's layer), then without it (the push is an
// improvement only: a thin void layer is where TetGen's regions have been
// seen to mix or to miss the input's facets, measured on the bunny and on
// the HexMe i14c model at 3%).
std::string hexes_and_fill(MeshRun& run, const TetMesh& tets, const Parameterization& param,
                           const Transitions& transitions, const PolySurface& q,
                           const std::vector<BoundaryAnchor>& anchors, const MeshOptions& options, StageClock& clock) {
  const std::size_t notes = run.notes.size();
  std::string why = hexes_and_fill_once(run, tets, param, transitions, q, anchors, options, clock);
  if (why.empty() || !std::isfinite(options.push_min_scaled_jacobian) || run.hex_stats.pushed_points == 0) return why;
  std::string failures = "with the outer hexes pushed towards the boundary: " + why;
  MeshOptions retry = options;
  for (const bool wider : {true, false}) {
    if (wider)
      retry.push_margin = kRetryPushMargin;
    else
      retry.push_min_scaled_jacobian = std::nan("");
    run.notes.resize(notes);
    why = hexes_and_fill_once(run, tets, param, transitions, q, anchors, retry, clock);
    if (wider && !why.empty() && run.hex_stats.pushed_points > 0) {
      failures += "; and a quarter cell from it: " + why;
      continue;
    }
    run.notes.push_back(failures + (wider ? "; hexes extracted again with the push stopping a quarter cell from it"
                                          : "; hexes extracted again without the push"));
    break;
  }
  run.hex_stats.push_retracted = true;
  return why;
}

// §3: restrict, imprint, paint, simplify. The result is certified (closed,
// manifold, no self-intersection, Hausdorff <= eps); `ok` false when a
// conflict could not be mended.
QuadDominantBoundary quad_dominant_boundary(MeshRun& run, const TetMesh& tets, const Parameterization& param,
                                            const Transitions& transitions, const PolySurface& boundary, double eps,
                                            const MeshOptions& options, StageClock& clock) {
  const std::vector<BoundaryParam> bp = restrict_to_boundary(tets, param);
  const BoundarySeams seams = boundary_seams(tets, transitions, bp);
  clock.finish("restrict to the boundary (section 3.1)");
  MeshStore store(boundary);
  const ImprintResult imp = imprint_isolines(store, bp, &seams);
  auto& b = run.boundary_stats;
  b.imprint_restarts = imp.restarts.restarts;
  b.imprint_bound = imp.restarts.bound;
  b.flagged_invalid = imp.flagged_invalid;
  b.vertices_added = imp.vertices_added;
  clock.finish("imprint isolines (section 3.2)");
  const ChartPainting charts = paint_charts(store, bp, imp.facet_uv, options.quad_filter, &seams);
  b.quad_charts = charts.quads.size();
  b.inconsistent_charts = charts.inconsistent_charts;
  b.singular_corner_charts = charts.singular_corner_charts;
  b.filtered_quads = charts.filtered_quads;
  clock.finish("paint charts (section 3.3)");
  QuadDominantBoundary q = simplify_charts(store, charts, boundary, eps);
  b.quads = q.quads;
  b.demoted_quads = q.demoted_quads;
  b.removed_vertices = q.removed_vertices;
  b.rejected_removals = q.rejected_removals;
  b.screened_removals = q.screened_removals;
  b.simplify_restarts = q.restarts.restarts;
  b.simplify_bound = q.restarts.bound;
  b.hausdorff = eps;
  b.triangles = q.surface.triangle_count();
  b.volume = enclosed_volume(q.surface.points, triangulate(q.surface));
  clock.finish("simplify (section 3.4)");
  return q;
}

// §3-§6 from a parameterization. The hexes are first extracted against the
// quad-dominant boundary (so they may reach it); if that cannot be made or
// fails, against the input boundary; if that fails too, the baseline stays,
// with the reasons in the notes (never a lost volume, never an invalid mesh).
void hex_dominant(MeshRun& run, const TetMesh& tets, const Parameterization& param, const MeshOptions& options,
                  StageClock& clock) {
  const PolySurface boundary = boundary_of(tets);
  BoundingBox box;
  for (const Vec3& p : boundary.points) box.add(p);
  const double eps = options.hausdorff >= 0 ? options.hausdorff : kDefaultHausdorff * box.diagonal();
  std::string why;
  // One decision of every face's transition serves §3 and every extraction below.
  const Transitions transitions = compute_transitions(tets, param);
  run.transitions = transitions.counts;
  const MeshRun before = run;
  try {
    QuadDominantBoundary q = quad_dominant_boundary(run, tets, param, transitions, boundary, eps, options, clock);
    if (q.unresolved) {
      why = "the quad-dominant boundary: " + q.unresolved_reason;
    } else if (q.quads == 0) {
      why = "the quad-dominant boundary has no quad";
    } else {
      why = hexes_and_fill(run, tets, param, transitions, q.surface, q.anchors, options, clock);
      if (why.empty()) {
        run.boundary_stats.used = true;
        run.hausdorff_used = eps;
        run.notes.push_back("boundary: quad-dominant (" + std::to_string(q.quads) + " quads, " +
                            std::to_string(run.boundary_stats.triangles) + " triangles), certified within " +
                            std::to_string(eps) + " of the input boundary (Hausdorff)");
        // Hexes inside the input boundary can hold more volume (the
        // simplified boundary may cut cells the input one leaves whole): both
        // are validated, the one with the higher output_score is kept.
        MeshRun inside = before;
        inside.boundary_stats = run.boundary_stats;
        std::string w;
        try {
          w = hexes_and_fill(inside, tets, param, transitions, boundary, {}, options, clock);
        } catch (const InternalError& e) {
          w = e.what();
        }
        const double with_q = hex_volume_share(run.mesh), without = w.empty() ? hex_volume_share(inside.mesh) : -1;
        const double quads_q = boundary_quad_area_share(run.mesh),
                     quads_in = w.empty() ? boundary_quad_area_share(inside.mesh) : 0;
        if (w.empty() && output_score(without, quads_in) > output_score(with_q, quads_q)) {
          char line[240];
          std::snprintf(
              line, sizeof line,
              "the quad-dominant boundary gave %.1f%% of the volume in hexes and %.1f%% of the boundary in quads, "
              "the input boundary %.1f%% and %.1f%%: kept the latter (boundary = input)",
              100 * with_q, 100 * quads_q, 100 * without, 100 * quads_in);
          inside.stages = run.stages;
          inside.boundary_stats.used = false;
          inside.boundary_stats.fallback = line;
          inside.hausdorff_used = 0;
          inside.notes.push_back(line);
          run = std::move(inside);
        }
        return;
      }
      why = "hexes against the quad-dominant boundary: " + why;
    }
  } catch (const InternalError& e) {
    why = std::string("internal error in section 3-6 (") + e.what() + ")";
  }
  run.boundary_stats.fallback = why;
  run.notes.push_back(why + "; hexes are extracted inside the input boundary instead (hexes touching it are dropped)");
  std::string why_input;
  try {
    why_input = hexes_and_fill(run, tets, param, transitions, boundary, {}, options, clock);
  } catch (const InternalError& e) {
    why_input = std::string("internal error in sections 4-6 (") + e.what() + ")";
  }
  if (!why_input.empty())
    run.notes.push_back(why_input + ": the output is the tetrahedral baseline, 0% of the volume in hexes");
}

// What every frame-field parameterization reports alike (a distortion of
// HUGE_VAL, a singular map, is reported as -1).
void record_map_measures(MeshRun::FrameStats& f, std::size_t invalid_tets, double distortion_median,
                         double distortion_max, std::size_t tets) {
  f.invalid_tets = invalid_tets;
  f.distortion_median = distortion_median;
  f.distortion_max = std::isfinite(distortion_max) ? distortion_max : -1;
  f.valid_tet_share = tets == 0 ? 0 : 1.0 - double(invalid_tets) / double(tets);
}

// The integer-grid maps' options from the run's (unset: their defaults).
FrameAlignedOptions integer_grid_options(const MeshOptions& options) {
  FrameAlignedOptions pa;
  pa.glue_seams = options.glue_seams;
  if (options.patch_angle_degrees > 0) pa.patch_angle_degrees = options.patch_angle_degrees;
  if (options.patch_inset >= 0) pa.patch_inset = options.patch_inset;
  return pa;
}

// --param global: the integer-grid map of the boundary's dominant frame,
// which the void's lattice follows too (no frame field is computed).
Parameterization global_parameterization(MeshRun& run, const TetMesh& tets, const MeshOptions& options, double h,
                                         StageClock& clock) {
  const Frame g = boundary_aligned_frame(tets);
  if (options.fill == MeshOptions::Fill::Recombine) run.field_tet_frames.assign(tets.tets.size(), g);
  FrameAlignedStats st;
  const FrameAlignedOptions pa = integer_grid_options(options);
  Parameterization p = global_frame_parameterization(tets, g, h, pa, &st);
  clock.finish("parameterization (integer-grid map of the boundary's frame)");
  auto& f = run.frame_stats;
  f.method = "integer-grid map, global frame";
  f.patches = st.patches;
  f.max_rounding = st.max_rounding;
  record_map_measures(f, st.invalid_tets, st.distortion_median, st.distortion_max, tets.tets.size());
  char line[300];
  std::snprintf(line, sizeof line,
                "parameterization: integer-grid map of one frame, the boundary's dominant one (axes %.3f %.3f %.3f / "
                "%.3f %.3f %.3f), hex edge %g: one chart, %zu boundary patches (normals within %g degrees of an axis) "
                "%g cells beyond integer isovalues, %zu tets inverted or flat",
                g[0].x, g[0].y, g[0].z, g[1].x, g[1].y, g[1].z, h, st.patches, pa.patch_angle_degrees, pa.patch_inset,
                st.invalid_tets);
  run.notes.push_back(line);
  return p;
}

// The parameterization named by options.param_source (hex edge: hex_size,
// which mesh_surface and mesh_tet_mesh have set: with_hex_size).
Parameterization computed_parameterization(MeshRun& run, const TetMesh& tets, const MeshOptions& options,
                                           StageClock& clock) {
  HEXGAP_CHECK_MSG(options.hex_size > 0, "the hex edge is set before any parameterization");
  const double h = options.hex_size;
  run.hex_size_used = h;
  run.parameterization_used = true;
  if (options.param_source == MeshOptions::ParamSource::Axis) {
    run.notes.push_back("parameterization: axis-aligned (analytic, whole cells across the bounding box), hex edge " +
                        std::to_string(h));
    Parameterization p = axis_aligned_parameterization(tets, h);
    clock.finish("parameterization (axis-aligned)");
    return p;
  }
  if (options.param_source == MeshOptions::ParamSource::Global)
    return global_parameterization(run, tets, options, h, clock);
  const FrameFieldOptions fo = frame_field_options(options);
  const FrameField field = compute_frame_field(tets, fo);
  clock.finish(std::string("frame field (") + (fo.nonlinear ? "non-linear" : "linear") + ")");
  if (options.fill == MeshOptions::Fill::Recombine)
    run.field_tet_frames.assign(field.tet_frames.begin(), field.tet_frames.end());
  auto& f = run.frame_stats;
  f.used = true;
  f.relaxed_energy = field.relaxed_energy;
  f.energy = field.energy;
  f.boundary_vertices = field.boundary_vertices;
  f.feature_vertices = field.feature_vertices;
  f.tagged_feature_vertices = field.tagged_feature_vertices;
  f.singular_edges = field.singular_edges.size();
  f.singular_length = field.singular_length;
  f.nonlinear_sweeps = field.nonlinear_sweeps_done;
  if (options.param_source == MeshOptions::ParamSource::Pgp ||
      options.param_source == MeshOptions::ParamSource::PgpNoCurl) {
    PgpOptions po;
    po.curl_correction = options.param_source == MeshOptions::ParamSource::Pgp;
    PgpStats st;
    Parameterization p = pgp_parameterization(tets, field, h, po, &st);
    f.method = po.curl_correction ? "pgp" : "pgp-nocurl";
    clock.finish(std::string("parameterization (PGP3D") +
                 (po.curl_correction ? ", curl corrected)" : ", no curl correction)"));
    f.matching_failures = st.unmatched_edges;
    f.fixed_phases = st.fixed_phases;
    f.weak_tets = st.weak_tets;
    f.inconsistent_tets = st.inconsistent_tets;
    f.cut_faces = st.cut_faces;
    f.curl_rms_before = st.curl_rms_before;
    f.curl_rms_after = st.curl_rms_after;
    record_map_measures(f, st.invalid_tets, st.distortion_median, st.distortion_max, tets.tets.size());
    char line[300];
    std::snprintf(
        line, sizeof line,
        "parameterization: PGP3D (%s), hex edge %g; %zu boundary phases fixed; triangle curl %.3g -> %.3g cells "
        "(rms); %zu tets invalid (%zu where the phases disagree, %zu with matchings that do not compose); %zu faces "
        "cut (phase slips)",
        po.curl_correction ? "curl corrected" : "no curl correction", h, st.fixed_phases, st.curl_rms_before,
        st.curl_rms_after, st.invalid_tets, st.weak_tets, st.inconsistent_tets, st.cut_faces);
    run.notes.push_back(line);
    return p;
  }
  FrameAlignedStats st;
  const FrameAlignedOptions pa = integer_grid_options(options);
  Parameterization p = frame_aligned_parameterization(tets, field, h, pa, &st);
  clock.finish("parameterization (frame-aligned integer-grid map)");
  f.method = "integer-grid map";
  f.patches = st.patches;
  f.matching_failures = st.matching_failures;
  f.seam_faces = st.seam_faces;
  f.seams_glued = st.seams_glued;
  f.relations_refused = st.relations_refused;
  f.max_rounding = st.max_rounding;
  record_map_measures(f, st.invalid_tets, st.distortion_median, st.distortion_max, tets.tets.size());
  run.notes.push_back(
      "parameterization: frame-aligned integer-grid map (CubeCover-style, greedy rounding), hex edge " +
      std::to_string(h) + "; " + std::to_string(st.seams_glued) + " of " + std::to_string(st.seam_faces) +
      " seam faces glued by integer grid maps; " + std::to_string(field.singular_edges.size()) +
      " singular edges; facets on them flagged invalid, and inverted tets (" + std::to_string(st.invalid_tets) + ")");
  return p;
}

// The share of the output boundary's area in quads, as `hexgap validate`
// measures it (hybrid interfaces are inside, not on the boundary).
double boundary_quad_area_share(const CellMesh& m) {
  ValidationOptions vo;
  vo.allow_hybrid = true;
  vo.check_self_intersection = false;
  return validate_cell_mesh(m, vo).boundary_quad_area_share();
}

double hex_volume_share(const CellMesh& m) {
  double hex = 0, total = 0;
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    const CellType t = static_cast<CellType>(ti);
    for (std::size_t i = 0; i < m.block(t).size(); ++i) {
      const double v = cell_volume(m, t, i);
      total += v;
      if (t == CellType::Hex) hex += v;
    }
  }
  return total > 0 ? hex / total : 0;
}

void hex_dominant(MeshRun& run, const TetMesh& tets, const Parameterization& param, const MeshOptions& options,
                  StageClock& clock);

// §2 + §3-§6 with the parameterization the options name. Auto runs its
// candidates and keeps the validated output with the highest output_score
// (every candidate's figures are in the notes and the report).
void computed_hex_dominant(MeshRun& run, const TetMesh& tets, const MeshOptions& options, const ProgressFn& progress,
                           StageClock& clock) {
  if (options.param_source != MeshOptions::ParamSource::Auto) {
    run.parameterization = computed_parameterization(run, tets, options, clock);
    hex_dominant(run, tets, run.parameterization, options, clock);
    return;
  }
  // The global frame with and without inset patches unless the patches
  // are set (measured: neither wins on every shared model, frame_aligned.h);
  // inset at 35 and at 40 degrees (40 wins at 3% on most shared models, 35
  // at the finer sizes: bunny 84.4 against 80.9% at 161k tets).
  struct Candidate {
    MeshOptions::ParamSource source;
    double patch_angle, patch_inset;  // as in MeshOptions (0, -1: the map's defaults)
    const char* name;
  };
  const double angle = options.patch_angle_degrees, inset = options.patch_inset;
  std::vector<Candidate> candidates = {{MeshOptions::ParamSource::FrameField, angle, inset, "frame-field"},
                                       {MeshOptions::ParamSource::Axis, 0, -1, "axis-aligned"},
                                       {MeshOptions::ParamSource::Global, angle, inset, "global-frame"}};
  if (angle <= 0 && inset < 0) {
    candidates.back().name = "global-frame (30 degrees)";
    candidates.push_back({MeshOptions::ParamSource::Global, 35, 0.25, "global-frame (35 degrees, inset 0.25)"});
    candidates.push_back({MeshOptions::ParamSource::Global, 40, 0.25, "global-frame (40 degrees, inset 0.25)"});
  }
  // Only the best run so far is kept (memory: one candidate's mesh besides
  // the one being made).
  std::vector<double> share(candidates.size(), 0), quads(candidates.size(), 0);
  std::size_t keep = 0;
  MeshRun best;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    MeshOptions o = options;
    o.param_source = candidates[k].source;
    o.patch_angle_degrees = candidates[k].patch_angle;
    o.patch_inset = candidates[k].patch_inset;
    MeshRun current = run;
    StageClock c(current, progress);
    c.start();
    current.parameterization = computed_parameterization(current, tets, o, c);
    hex_dominant(current, tets, current.parameterization, o, c);
    share[k] = hex_volume_share(current.mesh);
    quads[k] = boundary_quad_area_share(current.mesh);
    if (k == 0 || output_score(share[k], quads[k]) > output_score(share[keep], quads[keep])) {  // ties: the earlier
      keep = k;
      best = std::move(current);
    }
  }
  run = std::move(best);
  for (std::size_t k = 0; k < candidates.size(); ++k)
    run.auto_candidates.push_back({candidates[k].name, share[k], quads[k]});
  run.auto_kept = candidates[keep].name;
  std::string line = "--param auto, share of the volume in hexes (of the boundary's area in quads):";
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    char part[120];
    std::snprintf(part, sizeof part, "%s %s %.1f%% (%.1f%%)", k ? "," : "", candidates[k].name, 100 * share[k],
                  100 * quads[k]);
    line += part;
  }
  run.notes.push_back(line + "; kept the " + candidates[keep].name + " one");
  clock.start();
}

// The guaranteed output: the checked tet mesh. The hex stages replace it only
// with a mesh that passed their own validation.
void finish_baseline(MeshRun& run, const TetMesh& tets) {
  run.mesh = cell_mesh_from_tets(tets, true);
  run.output_volume = tet_mesh_volume(tets);
  run.boundary_volume = run.output_volume;
  run.hausdorff_used = 0;
}

const char* kNoParameterization =
    "no parameterization (--param none): the output is the guaranteed tetrahedral baseline, 0% of the volume in hexes";

}  // namespace

namespace {
// The report's feature-curve measure, within the output boundary's certified
// bound (or a millionth of the diagonal when the boundary is the input's).
void measure_feature_alignment(MeshRun& run, const TetMesh& tets, const MeshOptions& options) {
  BoundingBox box;
  for (const Vec3& p : tets.points) box.add(p);
  const double tolerance = std::max(run.hausdorff_used, 1e-6 * box.diagonal());
  run.feature_alignment = feature_alignment(tets, run.mesh, options.feature_angle_degrees, tolerance);
  const FeatureAlignment& f = run.feature_alignment;
  if (f.curves > 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "feature curves (%s): %zu of %zu followed by hex edges, %.1f%% of their length",
                  f.tagged ? "tagged" : "sharp edges", f.curves_followed, f.curves,
                  f.length > 0 ? 100 * f.length_followed / f.length : 0.0);
    run.notes.push_back(buf);
  }
}
}  // namespace

double default_hex_size(double volume, double diagonal) {
  const double h = std::cbrt(std::fabs(volume) / kDefaultCells);
  return std::isfinite(h) ? std::max(h, kMinDefaultHexSize * diagonal) : kMinDefaultHexSize * diagonal;
}

namespace {
// `options` with the default hex edge filled in (and said in the notes) when
// none was given.
MeshOptions with_hex_size(const MeshOptions& options, double volume, double diagonal, MeshRun& run) {
  MeshOptions o = options;
  if (o.hex_size > 0) return o;
  o.hex_size = default_hex_size(volume, diagonal);
  run.hex_size_used = o.hex_size;
  char buf[200];
  if (o.hex_size > kMinDefaultHexSize * diagonal)
    std::snprintf(buf, sizeof buf,
                  "hex edge %.6g, the default: the edge of %.0f cubes holding the volume (%.3g%% of "
                  "the bounding-box diagonal)",
                  o.hex_size, kDefaultCells, 100 * o.hex_size / diagonal);
  else
    std::snprintf(buf, sizeof buf,
                  "hex edge %.6g, the default's floor: %.3g%% of the bounding-box diagonal (%.0f cubes "
                  "of that edge would hold more than the volume)",
                  o.hex_size, 100 * kMinDefaultHexSize, kDefaultCells);
  run.notes.push_back(buf);
  return o;
}
}  // namespace

Result<MeshRun> mesh_surface(PolySurface surface, const std::string& source, const MeshOptions& given,
                             const ProgressFn& progress) {
  MeshRun run;
  run.input_was_surface = true;
  StageClock clock(run, progress);
  clock.start();
  auto check = check_and_normalise_surface(surface, source);
  if (!check) return check.error();
  for (const auto& w : check.value().warnings) run.notes.push_back(source + ": " + w);
  run.input_volume = enclosed_volume(surface.points, triangulate(surface));
  clock.finish("check input surface");

  BoundingBox box;
  for (const Vec3& p : surface.points) box.add(p);
  const MeshOptions options = with_hex_size(given, run.input_volume, box.diagonal(), run);
  const TetgenOptions to = tetgen_options(options, surface.points);
  run.tet_size_used = to.max_edge;
  auto tg = tetrahedralize_surface(surface, to);
  if (!tg) return Error{source + ": tetrahedralization failed: " + tg.error().message};
  run.tetgen_switches = tg.value().switches;
  TetMesh tets = std::move(tg.value().mesh);
  clock.finish("tetrahedralize (TetGen)");

  auto tcheck = check_and_normalise_tet_mesh(tets, source + " (tetrahedralized)");
  if (!tcheck)
    return Error{"internal: TetGen's output failed the tet-mesh checks: " + tcheck.error().message,
                 Error::Kind::Internal};
  clock.finish("check tet mesh");
  finish_baseline(run, tets);
  if (options.param_source != MeshOptions::ParamSource::None) {
    computed_hex_dominant(run, tets, options, progress, clock);
  } else {
    run.notes.push_back(kNoParameterization);
  }
  measure_feature_alignment(run, tets, options);
  clock.finish("assemble");
  return run;
}

Result<MeshRun> mesh_tet_mesh(TetMesh tets, const std::string& source, const MeshOptions& given,
                              const Parameterization* param, const ProgressFn& progress) {
  MeshRun run;
  StageClock clock(run, progress);
  clock.start();
  auto check = check_and_normalise_tet_mesh(tets, source);
  if (!check) return check.error();
  for (const auto& w : check.value().warnings) run.notes.push_back(source + ": " + w);
  run.input_volume = tet_mesh_volume(tets);
  BoundingBox box;
  for (const Vec3& p : tets.points) box.add(p);
  const MeshOptions options = param ? given : with_hex_size(given, run.input_volume, box.diagonal(), run);
  clock.finish("check input tet mesh");
  finish_baseline(run, tets);
  if (!param && options.param_source != MeshOptions::ParamSource::None) {
    computed_hex_dominant(run, tets, options, progress, clock);
    measure_feature_alignment(run, tets, options);
    clock.finish("assemble");
    return run;
  }
  if (param) {
    if (param->size() != tets.tets.size())
      return Error{"the parameterization has " + std::to_string(param->size()) + " tets, the mesh " +
                   std::to_string(tets.tets.size())};
    run.parameterization_used = true;
    if (check.value().reoriented) {
      // The check flipped every tet by swapping its corners 2 and 3: the
      // parameterization follows (corner k and the facet opposite it).
      Parameterization flipped = *param;
      for (std::size_t t = 0; t < flipped.size(); ++t) {
        std::swap(flipped.corners[t][2], flipped.corners[t][3]);
        std::swap(flipped.facet_valid[t][2], flipped.facet_valid[t][3]);
      }
      run.notes.push_back("the parameterization's corners were re-ordered with the flipped tets");
      run.parameterization = flipped;
    } else {
      run.parameterization = *param;
    }
    if (options.fill == MeshOptions::Fill::Recombine) frame_field_for_lattice(run, tets, options, clock);
    hex_dominant(run, tets, run.parameterization, options, clock);
  } else {
    run.notes.push_back(kNoParameterization);
  }
  measure_feature_alignment(run, tets, options);
  clock.finish("assemble");
  return run;
}

}  // namespace hexgap
