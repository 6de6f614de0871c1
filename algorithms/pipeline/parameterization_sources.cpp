#include "algorithms/pipeline/parameterization_sources.h"

#include <cmath>
#include <string>

#include "algorithms/frame_field/frame_field.h"
#include "algorithms/parameterization/axis_aligned.h"
#include "algorithms/parameterization/frame_aligned.h"
#include "algorithms/parameterization/pgp.h"
#include "kernel/check.h"

namespace hexgap {
namespace {

// A cap, not the usual count: the bunny at the default size converges in
// about 200 iterations.
constexpr int kFieldLbfgsIterations = 1000;

FrameFieldOptions frame_field_options(const MeshOptions& options) {
  FrameFieldOptions fo;
  fo.nonlinear = options.ff_solve == MeshOptions::FieldSolve::Sweeps;
  fo.lbfgs_iterations = options.ff_solve == MeshOptions::FieldSolve::Lbfgs ? kFieldLbfgsIterations : 0;
  fo.feature_angle_degrees = options.feature_angle_degrees;
  fo.free_spread_degrees = options.ff_free_spread_degrees;
  return fo;
}

// The integer-grid maps' options from the run's (unset: their defaults).
FrameAlignedOptions integer_grid_options(const MeshOptions& options) {
  FrameAlignedOptions pa;
  pa.glue_seams = options.glue_seams;
  if (options.patch_angle_degrees > 0) pa.patch_angle_degrees = options.patch_angle_degrees;
  if (options.patch_inset >= 0) pa.patch_inset = options.patch_inset;
  pa.completion_angle_degrees = options.patch_completion_degrees;
  pa.untangle = options.untangle_map;
  return pa;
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

Parameterization axis_parameterization(MeshRun& run, const TetMesh& tets, double h, StageClock& clock) {
  run.events.push_back({EventKind::AxisParameterization, {{"hex_size", h}}});
  Parameterization p = axis_aligned_parameterization(tets, h);
  clock.finish("parameterization (axis-aligned)");
  return p;
}

// What both integer-grid maps report alike.
void record_integer_grid_measures(MeshRun::FrameStats& f, const FrameAlignedStats& st, std::size_t tets) {
  f.patches = st.patches;
  f.completed_triangles = st.completed_triangles;
  f.max_rounding = st.max_rounding;
  f.untangle_inverted_before = st.untangle_inverted_before;
  f.untangle_inverted_after = st.untangle_inverted_after;
  f.untangle_region_tets = st.untangle_region_tets;
  f.untangle_iterations = st.untangle_iterations;
  record_map_measures(f, st.invalid_tets, st.distortion_median, st.distortion_max, tets);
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
  record_integer_grid_measures(f, st, tets.tets.size());
  run.events.push_back({EventKind::GlobalParameterization,
                        {{"axis0_x", g[0].x},
                         {"axis0_y", g[0].y},
                         {"axis0_z", g[0].z},
                         {"axis1_x", g[1].x},
                         {"axis1_y", g[1].y},
                         {"axis1_z", g[1].z},
                         {"hex_size", h},
                         {"patches", double(st.patches)},
                         {"patch_angle", pa.patch_angle_degrees},
                         {"patch_inset", pa.patch_inset},
                         {"invalid_tets", double(st.invalid_tets)}}});
  return p;
}

void record_frame_field(MeshRun::FrameStats& f, const FrameField& field) {
  f.used = true;
  f.relaxed_energy = field.relaxed_energy;
  f.energy = field.energy;
  f.boundary_vertices = field.boundary_vertices;
  f.feature_vertices = field.feature_vertices;
  f.tagged_feature_vertices = field.tagged_feature_vertices;
  f.singular_edges = field.singular_edges.size();
  f.singular_length = field.singular_length;
  f.singular_length_diagonals = field.singular_length_diagonals;
  f.singular_edges_on_boundary = field.singular_edges_on_boundary;
  f.boundary_rotation_p90_degrees = field.boundary_rotation_p90_degrees;
  f.nonlinear_sweeps = field.nonlinear_sweeps_done;
  f.lbfgs_iterations = field.lbfgs_iterations_done;
}

Parameterization pgp_from_field(MeshRun& run, const TetMesh& tets, const FrameField& field, const MeshOptions& options,
                                double h, StageClock& clock) {
  const bool curl_correction = options.param_source == MeshOptions::ParamSource::Pgp;
  PgpOptions po;
  po.curl_correction = curl_correction;
  po.guide_options = integer_grid_options(options);
  PgpStats st;
  Parameterization p = pgp_parameterization(tets, field, h, po, &st);
  auto& f = run.frame_stats;
  f.method = curl_correction ? "pgp" : "pgp-nocurl";
  clock.finish(std::string("parameterization (PGP3D") +
               (curl_correction ? ", curl corrected by the integer-grid map)" : ", no curl correction)"));
  f.matching_failures = st.unmatched_edges;
  f.fixed_phases = st.fixed_phases;
  f.weak_tets = st.weak_tets;
  f.inconsistent_tets = st.inconsistent_tets;
  f.cut_faces = st.cut_faces;
  f.curl_rms_before = st.curl_rms_before;
  f.curl_rms_after = st.curl_rms_after;
  record_map_measures(f, st.invalid_tets, st.distortion_median, st.distortion_max, tets.tets.size());
  run.events.push_back({EventKind::PgpParameterization,
                        {{"curl_corrected", curl_correction ? 1.0 : 0.0},
                         {"hex_size", h},
                         {"fixed_phases", double(st.fixed_phases)},
                         {"curl_rms_before", st.curl_rms_before},
                         {"curl_rms_after", st.curl_rms_after},
                         {"invalid_tets", double(st.invalid_tets)},
                         {"weak_tets", double(st.weak_tets)},
                         {"inconsistent_tets", double(st.inconsistent_tets)},
                         {"cut_faces", double(st.cut_faces)}}});
  return p;
}

Parameterization integer_grid_from_field(MeshRun& run, const TetMesh& tets, const FrameField& field,
                                         const MeshOptions& options, double h, StageClock& clock) {
  FrameAlignedStats st;
  Parameterization p = frame_aligned_parameterization(tets, field, h, integer_grid_options(options), &st);
  clock.finish("parameterization (frame-aligned integer-grid map)");
  auto& f = run.frame_stats;
  f.method = "integer-grid map";
  f.matching_failures = st.matching_failures;
  f.seam_faces = st.seam_faces;
  f.seams_glued = st.seams_glued;
  f.period_faces = st.period_faces;
  f.periods_glued = st.periods_glued;
  f.relations_refused = st.relations_refused;
  record_integer_grid_measures(f, st, tets.tets.size());
  run.events.push_back({EventKind::IntegerGridParameterization,
                        {{"hex_size", h},
                         {"seams_glued", double(st.seams_glued)},
                         {"seam_faces", double(st.seam_faces)},
                         {"periods_glued", double(st.periods_glued)},
                         {"period_faces", double(st.period_faces)},
                         {"singular_edges", double(field.singular_edges.size())},
                         {"invalid_tets", double(st.invalid_tets)},
                         {"untangle_inverted_before", double(st.untangle_inverted_before)},
                         {"untangle_inverted_after", double(st.untangle_inverted_after)}}});
  return p;
}

}  // namespace

Parameterization computed_parameterization(MeshRun& run, const TetMesh& tets, const MeshOptions& options,
                                           StageClock& clock) {
  HEXGAP_CHECK_MSG(options.hex_size > 0, "the hex edge is set before any parameterization");
  const double h = options.hex_size;
  run.hex_size_used = h;
  run.parameterization_used = true;
  using Source = MeshOptions::ParamSource;
  if (options.param_source == Source::Axis) return axis_parameterization(run, tets, h, clock);
  if (options.param_source == Source::Global) return global_parameterization(run, tets, options, h, clock);
  const FrameFieldOptions fo = frame_field_options(options);
  const FrameField field = compute_frame_field(tets, fo);
  clock.finish(std::string("frame field (") +
               (fo.lbfgs_iterations > 0 ? "L-BFGS"
                : fo.nonlinear          ? "sweeps"
                                        : "linear") +
               ")");
  if (options.fill == MeshOptions::Fill::Recombine)
    run.field_tet_frames.assign(field.tet_frames.begin(), field.tet_frames.end());
  record_frame_field(run.frame_stats, field);
  if (options.param_source == Source::Pgp || options.param_source == Source::PgpNoCurl)
    return pgp_from_field(run, tets, field, options, h, clock);
  return integer_grid_from_field(run, tets, field, options, h, clock);
}

void frame_field_for_lattice(MeshRun& run, const TetMesh& tets, const MeshOptions& options, StageClock& clock) {
  const FrameField field = compute_frame_field(tets, frame_field_options(options));
  run.field_tet_frames.assign(field.tet_frames.begin(), field.tet_frames.end());
  clock.finish("frame field for the void's lattice (section 6.1)");
}

}  // namespace hexgap
