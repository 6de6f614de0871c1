#include "algorithms/pipeline/hex_dominant.h"

#include <algorithm>
#include <map>

#include "algorithms/boundary/imprint.h"
#include "algorithms/boundary/paint_charts.h"
#include "algorithms/boundary/restrict.h"
#include "algorithms/boundary/simplify.h"
#include "algorithms/fill/void_optimise.h"
#include "algorithms/pipeline/hexes_and_fill.h"
#include "algorithms/pipeline/output_measures.h"
#include "kernel/check.h"
#include "kernel/exact_volume.h"

namespace hexgap {
namespace {

// The input's boundary triangles, each with the tag its file gave it (HexMe
// CellEntityIds; 0 when untagged).
PolySurface boundary_of(const TetMesh& tets) {
  std::map<std::array<Index, 3>, int> tag;
  for (std::size_t i = 0; i < tets.tags.triangles.size() && i < tets.tags.triangle_refs.size(); ++i) {
    std::array<Index, 3> k = tets.tags.triangles[i];
    std::sort(k.begin(), k.end());
    tag[k] = tets.tags.triangle_refs[i];
  }
  PolySurface b;
  b.points = tets.points;
  for (const auto& t : tet_boundary_triangles(tets)) {
    b.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
    std::array<Index, 3> k = t;
    std::sort(k.begin(), k.end());
    const auto it = tag.find(k);
    b.refs.push_back(it == tag.end() ? 0 : it->second);
  }
  return b;
}

// Each facet of the quad-dominant boundary takes the tag of the input
// triangle it descends from (store provenance; a facet across a tag border
// takes one of them).
void carry_tags(const PolySurface& input, PolySurface& q) {
  q.refs.assign(q.facets.size(), 0);
  for (std::size_t f = 0; f < q.facets.size() && f < q.origin.size(); ++f) {
    const Index o = q.origin[f];
    if (o >= 0 && o < static_cast<Index>(input.refs.size())) q.refs[f] = input.refs[o];
  }
}

void record_imprint(MeshRun::BoundaryStats& b, const ImprintResult& imp) {
  b.imprint_restarts = imp.restarts.restarts;
  b.imprint_bound = imp.restarts.bound;
  b.flagged_invalid = imp.flagged_invalid;
  b.vertices_added = imp.vertices_added;
}

void record_simplify(MeshRun::BoundaryStats& b, const QuadDominantBoundary& q, double eps) {
  b.quads = q.quads;
  b.demoted_quads = q.demoted_quads;
  b.removed_vertices = q.removed_vertices;
  b.rejected_removals = q.rejected_removals;
  b.screened_removals = q.screened_removals;
  b.flipped_edges = q.flipped_edges;
  b.simplify_restarts = q.restarts.restarts;
  b.simplify_bound = q.restarts.bound;
  b.hausdorff = eps;
  b.triangles = q.surface.triangle_count();
  const auto triangles = triangulate(q.surface);
  b.volume = enclosed_volume(q.surface.points, triangles);
  const auto area = [&](const std::array<Index, 3>& t) {
    const auto& p = q.surface.points;
    return 0.5 * norm(cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]));
  };
  double quad_area = 0, total = 0;
  for (const Facet& f : q.surface.facets)
    if (f.size() == 4)
      for (const auto& t : split_quad(f)) quad_area += area(t);
  for (const auto& t : triangles) total += area(t);
  b.quad_area_share = total > 0 ? quad_area / total : 0;
}

// §3: restrict, imprint, paint, simplify. The result is certified (closed,
// manifold, no self-intersection, Hausdorff <= eps), or `unresolved` when a
// conflict could not be mended.
QuadDominantBoundary quad_dominant_boundary(MeshRun& run, const HexStageInput& in, const PolySurface& boundary,
                                            double eps, StageClock& clock) {
  const std::vector<BoundaryParam> bp = restrict_to_boundary(in.tets, in.param);
  const BoundarySeams seams = boundary_seams(in.tets, in.transitions, bp);
  clock.finish("restrict to the boundary (section 3.1)");
  MeshStore store(boundary);
  const ImprintResult imp = imprint_isolines(store, bp, &seams);
  auto& b = run.boundary_stats;
  record_imprint(b, imp);
  clock.finish("imprint isolines (section 3.2)");
  const ChartPainting charts = paint_charts(store, bp, imp.facet_uv, in.options.quad_filter, &seams);
  b.quad_charts = charts.quads.size();
  b.inconsistent_charts = charts.inconsistent_charts;
  b.singular_corner_charts = charts.singular_corner_charts;
  b.filtered_quads = charts.filtered_quads;
  clock.finish("paint charts (section 3.3)");
  QuadDominantBoundary q = simplify_charts(store, charts, boundary, eps);
  carry_tags(boundary, q.surface);
  record_simplify(b, q, eps);
  clock.finish("simplify (section 3.4)");
  return q;
}

// Hexes inside the input boundary can hold more volume than against the
// quad-dominant one (the simplified boundary may cut cells the input one
// leaves whole): both are validated, the one with the higher output_score
// is kept. `before` is the run as it was before §3.
void keep_the_better_boundary(MeshRun& run, MeshRun inside, const HexStageInput& in, const PolySurface& boundary,
                              StageClock& clock) {
  // The input boundary's output has the input's triangles for its boundary,
  // so no boundary quad: its score is its hex share, at most 1. A quad-dominant
  // output scoring at least that cannot lose, and the second extraction is
  // not run (the same cells either way; an event says so).
  const double with_q = run.shares.hex_volume, quads_q = run.shares.boundary_quad_area;
  if (output_score(run.shares) >= 1.0) {
    run.events.push_back({EventKind::InputBoundarySkipped, {{"score", output_score(run.shares)}}});
    return;
  }
  inside.boundary_stats = run.boundary_stats;
  Status w = Error{"not run"};
  try {
    w = hexes_and_fill(inside, in, boundary, {}, clock);
  } catch (const InternalError& e) {
    w = Error{e.what(), Error::Kind::Internal};
  }
  if (!w) return;
  const double without = inside.shares.hex_volume, quads_in = inside.shares.boundary_quad_area;
  if (!(output_score(without, quads_in) > output_score(with_q, quads_q))) return;
  inside.stages = run.stages;
  inside.boundary_stats.used = false;
  inside.hausdorff_used = 0;
  inside.events.push_back({EventKind::InputBoundaryKept,
                           {{"quad_hex_share", with_q},
                            {"quad_boundary_share", quads_q},
                            {"input_hex_share", without},
                            {"input_boundary_share", quads_in}}});
  run = std::move(inside);
}

// Of the Hausdorff bound. The local certificate of a peel needs its faces
// subdivided below it where old and new faces cross: at 1e-9 of the bound
// the subdivision never got there (bunny: 0 of 12 proven), at 1e-3 every
// candidate was.
constexpr double kBoundarySlack = 1e-3;

// The first rung: hexes against the quad-dominant boundary. An Error says why
// the rung below is needed.
Status quad_dominant_rung(MeshRun& run, const MeshRun& before, const HexStageInput& in, const PolySurface& boundary,
                          double eps, StageClock& clock) {
  // Certified kBoundarySlack * eps inside the bound, so that §6 may peel a
  // flat tet off it and move it by that much (fill/boundary_peel.h).
  HexStageInput with_slack = in;
  with_slack.boundary_slack = kBoundarySlack * eps;
  QuadDominantBoundary q = quad_dominant_boundary(run, in, boundary, eps - with_slack.boundary_slack, clock);
  run.boundary_stats.hausdorff = eps;
  if (q.unresolved) return Error{"the quad-dominant boundary: " + q.unresolved_reason};
  if (q.quads == 0) return Error{"the quad-dominant boundary has no quad"};
  Status hexes = hexes_and_fill(run, with_slack, q.surface, q.anchors, clock);
  if (!hexes) return Error{"hexes against the quad-dominant boundary: " + hexes.error().message, hexes.error().kind};
  run.boundary_stats.used = true;
  run.hausdorff_used = eps;
  run.events.push_back(
      {EventKind::QuadDominantBoundaryUsed,
       {{"quads", double(q.quads)}, {"triangles", double(run.boundary_stats.triangles)}, {"hausdorff", eps}}});
  keep_the_better_boundary(run, before, in, boundary, clock);
  return ok_status();
}

// With no hex, the whole volume is the void: its tets get the void's
// optimiser too (the boundary and every tet's positivity kept exactly,
// void_optimise.h), so that the tetrahedral fallback has no interior sliver
// that a move can remove (measured: the reference's octopus map, whose one
// inner vertex stood in four tets at 2.9 to 8.2 degrees).
void optimise_baseline(MeshRun& run, const MeshOptions& options, StageClock& clock) {
  if (!options.optimise_void) return;
  run.void_optimisation = optimise_void_tets(run.mesh);
  clock.finish("optimise the tets (flips, smoothing)");
}

}  // namespace

void hex_dominant(MeshRun& run, const TetMesh& tets, const Parameterization& param, const MeshOptions& options,
                  StageClock& clock) {
  const PolySurface boundary = boundary_of(tets);
  BoundingBox box;
  for (const Vec3& p : boundary.points) box.add(p);
  const double eps = options.hausdorff >= 0 ? options.hausdorff : default_hausdorff(options.hex_size, box.diagonal());
  // One decision of every face's transition serves §3 and every extraction below.
  const Transitions transitions = compute_transitions(tets, param);
  run.transitions = transitions.counts;
  const HexStageInput in{tets, param, transitions, options};
  const MeshRun before = run;
  std::string why;
  try {
    Status quads = quad_dominant_rung(run, before, in, boundary, eps, clock);
    if (quads) return;
    why = quads.error().message;
  } catch (const InternalError& e) {
    why = std::string("internal error in section 3-6 (") + e.what() + ")";
  }
  run.boundary_stats.fallback = why;
  run.events.push_back({EventKind::QuadDominantBoundaryFailed, {}, {why}});
  std::string why_input;
  try {
    Status inside = hexes_and_fill(run, in, boundary, {}, clock);
    if (inside) return;
    why_input = inside.error().message;
  } catch (const InternalError& e) {
    why_input = std::string("internal error in sections 4-6 (") + e.what() + ")";
  }
  run.events.push_back({EventKind::BaselineKept, {}, {why_input}});
  optimise_baseline(run, options, clock);
}

}  // namespace hexgap
