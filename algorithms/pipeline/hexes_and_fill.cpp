#include "algorithms/pipeline/hexes_and_fill.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "algorithms/fill/absorb_recombined.h"
#include "algorithms/hexes/extract_hexes.h"
#include "algorithms/pipeline/void_fill_rounds.h"
#include "algorithms/void/void_boundary.h"

namespace hexgap {
namespace {

HexExtractionOptions extraction_options(const MeshOptions& options) {
  HexExtractionOptions eo;
  eo.min_dihedral_degrees = options.hex_min_dihedral;
  eo.push_to_boundary = std::isfinite(options.push_min_scaled_jacobian);
  if (eo.push_to_boundary) {
    eo.push.min_scaled_jacobian = options.push_min_scaled_jacobian;
    if (options.push_margin > 0) eo.push.margin = options.push_margin;
  }
  return eo;
}

// §4, its counts recorded in the run (those of any earlier attempt reset).
HexExtraction extract(MeshRun& run, const HexStageInput& in, const HexExtractionOptions& eo,
                      const PolySurface& boundary, const std::vector<BoundaryAnchor>& anchors, StageClock& clock) {
  HexExtraction ex = extract_hexes(in.tets, boundary, in.param, eo, anchors, &in.transitions);
  MeshRun::HexStats& h = run.hex_stats;
  h = MeshRun::HexStats{};
  h.usable_tets = ex.usable_tets;
  h.charts = ex.charts;
  h.candidates = ex.candidates;
  h.dropped_inverted = ex.dropped_inverted;
  h.dropped_shape = ex.dropped_shape;
  h.dropped_boundary = ex.dropped_boundary;
  h.dropped_conflict = ex.dropped_conflict;
  h.dropped_dihedral = ex.dropped_dihedral;
  h.shape_repaired = ex.shape_repaired;
  h.shape_repair_moves = ex.shape_repair_moves;
  h.kept = ex.hexes.size();
  h.rounds = ex.rounds;
  h.round_bound = ex.round_bound;
  h.later_sheet_points = ex.later_sheet_points;
  run.boundary_stats.anchored_points = ex.anchored_points;
  run.boundary_stats.snapped_points = ex.snapped_points;
  clock.finish("extract hexes (section 4)");
  h.pushed_points = ex.pushed_points;
  h.push_undone = ex.push_undone;
  h.push_left_band = ex.push_left_band;
  h.push_volume = ex.push_volume;
  return ex;
}

// TetGen on the void: the run's settings, with a wall-clock limit of its
// own (MeshOptions::void_fill_seconds).
TetgenOptions void_tetgen_options(const HexStageInput& in, const PolySurface& boundary) {
  TetgenOptions to = tetgen_options(in.options, boundary.points);
  const double derived = 30.0 + 1e-4 * static_cast<double>(in.tets.tets.size());
  to.limits.seconds =
      in.options.void_fill_seconds > 0 ? in.options.void_fill_seconds : std::min(in.options.limits.seconds, derived);
  return to;
}

// §6.1's request: the lattice at the hexes' mean edge, oriented by the frame
// field (measured better than the map's own frames: built-in part 73.1%
// against 65.5%, shared models 0.2-2.6 points). Every run but the
// axis-aligned one has the field; an empty sampler answers the axes, the
// axis-aligned map's frames.
std::unique_ptr<RecombineRequest> recombine_request(const MeshRun& run, const HexStageInput& in,
                                                    const HexExtraction& ex, const HexExtractionOptions& eo,
                                                    const TetgenOptions& to) {
  auto rec = std::make_unique<RecombineRequest>();
  rec->hex_edge = mean_hex_edge(ex);
  if (run.field_tet_frames.size() == in.tets.tets.size())
    rec->frames = FrameSampler(in.tets, run.field_tet_frames, rec->hex_edge);
  rec->max_condition = eo.max_condition;
  // An explicit limit (void_fill_seconds) holds for the lattice call too.
  if (in.options.void_fill_seconds <= 0)
    rec->tetgen_seconds = std::min(to.limits.seconds, 10.0 + 2e-5 * static_cast<double>(in.tets.tets.size()));
  return rec;
}

// A fill kept: the mesh and the hexes left in it.
struct Fill {
  FilledMesh filled;
  std::size_t extracted_hexes = 0;  // of §4's, the ones in the output
  bool recombined = false;          // §6.1 made it (else TetGen's tets alone)
  OutputShares shares;              // measured by its validation
};

Result<Fill> fill_and_check(HexExtraction& hexes, const VoidFillRequest& request, MeshRun& run, StageClock& clock) {
  Result<FilledMesh> filled = fill_void_in_rounds(hexes, request, run, clock);
  if (!filled) return filled.error();
  Result<OutputShares> shares = check_filled_mesh(filled.value());
  if (!shares) return shares.error();
  return Fill{std::move(filled).value(), hexes.hexes.size(), request.recombine != nullptr, shares.value()};
}

// --conforming with §6.1: the recombination runs on the first void without
// pyramids; its hexes then join the extracted ones (absorb_recombined.h)
// and the void left is filled again, with pyramids on every hex face.
Result<Fill> conforming_recombination(const HexExtraction& ex, VoidFillRequest request, MeshRun& run,
                                      StageClock& clock) {
  HexExtraction first = ex;
  request.conforming = false;
  Result<FilledMesh> recombined = fill_void_in_rounds(first, request, run, clock);
  if (!recombined) return recombined.error();
  RecombineStats stats = recombined.value().recombination;
  const PolySurface& q = *request.boundary;
  AbsorbedHexes joined = absorb_recombined(q, first, void_boundary(q, first), recombined.value());
  clock.finish("recombined hexes joined to the extracted ones (--conforming)");
  HexExtraction second = std::move(joined.hexes);
  request.recombine = nullptr;
  request.conforming = true;
  Result<Fill> fill = fill_and_check(second, request, run, clock);
  if (!fill) return fill;
  const auto kept =
      static_cast<std::size_t>(std::count(second.hex_ref.begin(), second.hex_ref.end(), kRecombinedHexRef));
  stats.given_back = stats.hexes - kept;
  stats.hexes = kept;
  fill.value().filled.recombination = stats;
  fill.value().extracted_hexes = second.hexes.size() - kept;
  fill.value().recombined = true;
  return fill;
}

// The fill ladder: with §6.1 when asked (and --conforming's second fill),
// else or on failure TetGen's tets alone.
Result<Fill> fill_ladder(HexExtraction& ex, VoidFillRequest request, MeshRun& run, StageClock& clock) {
  if (!request.recombine) return fill_and_check(ex, request, run, clock);
  Result<Fill> fill =
      request.conforming ? conforming_recombination(ex, request, run, clock) : fill_and_check(ex, request, run, clock);
  if (fill) return fill;
  // Recombination is an improvement only: without it, the §6 fill.
  run.events.push_back({EventKind::RecombinationAbandoned, {}, {fill.error().message}});
  request.recombine = nullptr;
  return fill_and_check(ex, request, run, clock);
}

// The kept fill's counts and events.
void record_fill(MeshRun& run, const FilledMesh& f, bool recombined, const MeshOptions& options) {
  run.output_volume = f.void_volume + f.hex_volume;
  run.boundary_volume = f.boundary_volume;
  if (f.plain_retry) run.events.push_back({EventKind::PlainTetgenFill});
  run.hybrid_interfaces = f.hybrid_interfaces;
  run.interface_warp_volume = f.interface_warp_volume;
  run.recombination = f.recombination;
  if (recombined) {
    const RecombineStats& r = f.recombination;
    if (!r.fallback.empty()) run.events.push_back({EventKind::RecombinationFallback, {}, {r.fallback}});
    run.events.push_back({EventKind::Recombination,
                          {{"lattice_points", double(r.lattice_points)},
                           {"lattice_points_used", double(r.lattice_points_used)},
                           {"seeds", double(r.seeds)},
                           {"capped", r.capped ? 1.0 : 0.0},
                           {"candidates", double(r.candidates)},
                           {"hexes", double(r.hexes)},
                           {"refused_tiling", double(r.refused_tiling)},
                           {"refused_shape", double(r.refused_shape)},
                           {"refused_boundary", double(r.refused_boundary)},
                           {"refused_conflict", double(r.refused_conflict)}}});
    if (options.conforming)
      run.events.push_back(
          {EventKind::ConformingRecombination, {{"hexes", double(r.hexes)}, {"given_back", double(r.given_back)}}});
  }
  if (options.conforming)
    run.events.push_back(
        {EventKind::ConformingPyramids,
         {{"pyramids", double(f.pyramids - f.paired_pyramids)}, {"hybrid_quads", double(f.hybrid_interfaces)}}});
  if (f.paired_pyramids > 0) run.events.push_back({EventKind::PairedPyramids, {{"pairs", double(f.paired_pyramids)}}});
  run.paired_pyramids = f.paired_pyramids;
  run.warp_tets_removed = f.warp_tets_removed;
  run.boundary_warp_tets_removed = f.boundary_warp_tets_removed;
  run.boundary_peeled = f.boundary_peeled;
  run.void_optimisation = f.void_optimisation;
  run.events.push_back({EventKind::HybridInterfaces,
                        {{"quads", double(f.hybrid_interfaces)}, {"warp_volume", run.interface_warp_volume}}});
}

// One pass of §4-§6 with the options' push.
Status hexes_and_fill_once(MeshRun& run, const HexStageInput& in, const PolySurface& boundary,
                           const std::vector<BoundaryAnchor>& anchors, StageClock& clock) {
  const HexExtractionOptions eo = extraction_options(in.options);
  HexExtraction ex = extract(run, in, eo, boundary, anchors, clock);
  if (ex.hexes.empty()) return Error{"the parameterization yields no valid hex inside the boundary"};
  VoidFillRequest request;
  request.boundary = &boundary;
  request.tetgen = void_tetgen_options(in, boundary);
  request.conforming = in.options.conforming;
  request.optimise_void = in.options.optimise_void;
  request.boundary_slack = in.boundary_slack;
  std::unique_ptr<RecombineRequest> recombine;
  if (in.options.fill == MeshOptions::Fill::Recombine) {
    recombine = recombine_request(run, in, ex, eo, request.tetgen);
    request.recombine = recombine.get();
    clock.finish("frames for the void's lattice (section 6.1)");
  }
  Result<Fill> fill = fill_ladder(ex, request, run, clock);
  run.hex_stats.kept = fill ? fill.value().extracted_hexes : ex.hexes.size();
  if (!fill) return fill.error();
  record_fill(run, fill.value().filled, fill.value().recombined, in.options);
  run.shares = fill.value().shares;
  run.mesh = std::move(fill.value().filled.mesh);
  clock.finish("validate");
  return ok_status();
}

}  // namespace

// The push is an improvement only: a thin void layer is where TetGen's
// regions have been seen to mix or to miss the input's facets (measured on
// the bunny and on the HexMe i14c model at 3%).
Status hexes_and_fill(MeshRun& run, const HexStageInput& in, const PolySurface& boundary,
                      const std::vector<BoundaryAnchor>& anchors, StageClock& clock) {
  const std::size_t events = run.events.size();
  Status pushed = hexes_and_fill_once(run, in, boundary, anchors, clock);
  if (pushed || !std::isfinite(in.options.push_min_scaled_jacobian) || run.hex_stats.pushed_points == 0) return pushed;
  std::vector<std::string> failures = {pushed.error().message};
  MeshOptions retry = in.options;
  const HexStageInput again{in.tets, in.param, in.transitions, retry};
  Status status = pushed;
  for (const bool wider : {true, false}) {
    if (wider)
      retry.push_margin = kRetryPushMargin;
    else
      retry.push_min_scaled_jacobian = std::nan("");
    run.events.erase(run.events.begin() + static_cast<std::ptrdiff_t>(events), run.events.end());
    status = hexes_and_fill_once(run, again, boundary, anchors, clock);
    if (wider && !status && run.hex_stats.pushed_points > 0) {
      failures.push_back(status.error().message);
      continue;
    }
    run.events.push_back({EventKind::PushRetracted, {{"wider_kept", wider ? 1.0 : 0.0}}, failures});
    break;
  }
  run.hex_stats.push_retracted = true;
  return status;
}

}  // namespace hexgap
