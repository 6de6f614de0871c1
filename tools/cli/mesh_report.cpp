#include "tools/cli/mesh_report.h"

#include "robust/cell_mesh_checks.h"
#include "tools/cli/event_text.h"
#include "tools/cli/report.h"

namespace hexgap::cli {
namespace {

// --param auto's candidates ({"kept": name, "candidates": [{name, share}]}),
// null for any other --param.
nlohmann::json auto_report(const MeshRun& r) {
  if (r.auto_candidates.empty()) return nullptr;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : r.auto_candidates)
    list.push_back({{"name", c.name},
                    {"hex_volume_share", c.hex_volume_share},
                    {"boundary_quad_area_share", c.boundary_quad_area_share}});
  return {{"kept", r.auto_kept}, {"candidates", list}};
}

// Why the hexes were not extracted against the quad-dominant boundary: its
// failure, or the input boundary's higher score ("" when it was used).
std::string boundary_fallback(const MeshRun& r) {
  if (!r.boundary_stats.fallback.empty()) return r.boundary_stats.fallback;
  for (const Event& e : r.events)
    if (e.kind == EventKind::InputBoundaryKept) return event_sentence(e);
  return "";
}

nlohmann::json options_report(const MeshArgs& a, const MeshRun& r) {
  return {{"size", a.size},
          {"tet_size", a.tet_size},
          {"tet_size_used", r.tet_size_used},
          {"hausdorff", a.hausdorff},
          {"param", a.param},
          {"patch_angle", a.patch_angle},
          {"patch_inset", a.patch_inset},
          {"patch_completion", a.patch_completion},
          {"push", a.push},
          {"conforming", a.conforming},
          {"void_optimise", !a.no_void_optimise},
          {"untangle", !a.no_untangle},
          {"fill", a.fill.empty() ? std::string("recombine") : a.fill},
          {"hex_size_used", r.hex_size_used},
          {"tetgen_switches", r.tetgen_switches},
          {"bridging_edges_split", r.bridge_split.edges_split},
          {"bridging_edges_kept", r.bridge_split.edges_kept},
          {"tetgen_seconds", a.tetgen_seconds},
          {"tetgen_memory_gib", a.tetgen_memory_gib}};
}

nlohmann::json transitions_report(const MeshRun& r) {
  return {{"identity", r.transitions.identity},
          {"translation", r.transitions.translation},
          {"rotation", r.transitions.rotation},
          {"singular", r.transitions.singular},
          {"exact", r.transitions.exact},
          {"within_tolerance", r.transitions.within_tolerance},
          {"unusable_tets", r.transitions.unusable_tets},
          {"singular_edges", r.transitions.singular_edges}};
}

nlohmann::json hex_extraction_report(const MeshRun& r) {
  return {{"usable_tets", r.hex_stats.usable_tets},
          {"charts", r.hex_stats.charts},
          {"candidates", r.hex_stats.candidates},
          {"dropped_inverted", r.hex_stats.dropped_inverted},
          {"shape_repaired", r.hex_stats.shape_repaired},
          {"shape_repair_moves", r.hex_stats.shape_repair_moves},
          {"dropped_shape", r.hex_stats.dropped_shape},
          {"dropped_touching_boundary", r.hex_stats.dropped_boundary},
          {"dropped_conflict", r.hex_stats.dropped_conflict},
          {"dropped_dihedral", r.hex_stats.dropped_dihedral},
          {"dropped_for_tetgen", r.hex_stats.dropped_for_tetgen},
          {"dropped_for_flat_tets", r.hex_stats.dropped_for_flat_tets},
          {"later_sheet_points", r.hex_stats.later_sheet_points},
          {"pushed_points", r.hex_stats.pushed_points},
          {"push_undone", r.hex_stats.push_undone},
          {"push_left_band", r.hex_stats.push_left_band},
          {"push_volume", r.hex_stats.push_volume},
          {"push_retracted", r.hex_stats.push_retracted},
          {"kept", r.hex_stats.kept},
          {"conflict_rounds", r.hex_stats.rounds},
          {"conflict_round_bound", r.hex_stats.round_bound}};
}

nlohmann::json frame_field_report(const MeshArgs& a, const MeshRun& r) {
  return {{"used", r.frame_stats.used},
          {"mode", a.ff},
          {"seams", a.seams},
          {"relaxed_energy", r.frame_stats.relaxed_energy},
          {"energy", r.frame_stats.energy},
          {"boundary_vertices", r.frame_stats.boundary_vertices},
          {"feature_vertices", r.frame_stats.feature_vertices},
          {"tagged_feature_vertices", r.frame_stats.tagged_feature_vertices},
          {"singular_edges", r.frame_stats.singular_edges},
          {"singular_length", r.frame_stats.singular_length},
          {"singular_length_diagonals", r.frame_stats.singular_length_diagonals},
          {"singular_edges_on_boundary", r.frame_stats.singular_edges_on_boundary},
          {"boundary_rotation_p90_degrees", r.frame_stats.boundary_rotation_p90_degrees},
          {"nonlinear_sweeps", r.frame_stats.nonlinear_sweeps},
          {"lbfgs_iterations", r.frame_stats.lbfgs_iterations}};
}

nlohmann::json parameterization_report(const MeshRun& r) {
  return {{"method", r.frame_stats.method},
          {"fixed_phases", r.frame_stats.fixed_phases},
          {"weak_tets", r.frame_stats.weak_tets},
          {"inconsistent_tets", r.frame_stats.inconsistent_tets},
          {"cut_faces", r.frame_stats.cut_faces},
          {"curl_rms_before", r.frame_stats.curl_rms_before},
          {"curl_rms_after", r.frame_stats.curl_rms_after},
          {"boundary_patches", r.frame_stats.patches},
          {"patch_completed_triangles", r.frame_stats.completed_triangles},
          {"invalid_tets", r.frame_stats.invalid_tets},
          {"valid_tet_share", r.frame_stats.valid_tet_share},
          {"matching_failures", r.frame_stats.matching_failures},
          {"seam_faces", r.frame_stats.seam_faces},
          {"seams_glued", r.frame_stats.seams_glued},
          {"period_faces", r.frame_stats.period_faces},
          {"periods_glued", r.frame_stats.periods_glued},
          {"relations_refused", r.frame_stats.relations_refused},
          {"max_rounding", r.frame_stats.max_rounding},
          {"untangle_inverted_before", r.frame_stats.untangle_inverted_before},
          {"untangle_inverted_after", r.frame_stats.untangle_inverted_after},
          {"untangle_region_tets", r.frame_stats.untangle_region_tets},
          {"untangle_iterations", r.frame_stats.untangle_iterations},
          {"distortion_median", r.frame_stats.distortion_median},
          {"distortion_max", r.frame_stats.distortion_max}};
}

nlohmann::json feature_alignment_report(const MeshRun& r) {
  return {{"source", r.feature_alignment.tagged ? "tags" : "feature angle"},
          {"curves", r.feature_alignment.curves},
          {"curves_followed", r.feature_alignment.curves_followed},
          {"length", r.feature_alignment.length},
          {"length_followed", r.feature_alignment.length_followed}};
}

nlohmann::json quad_dominant_boundary_report(const MeshRun& r) {
  return {{"used", r.boundary_stats.used},
          {"fallback", boundary_fallback(r)},
          {"hausdorff_certified", r.boundary_stats.hausdorff},
          {"filtered_quads", r.boundary_stats.filtered_quads},
          {"imprint_restarts", r.boundary_stats.imprint_restarts},
          {"imprint_restart_bound", r.boundary_stats.imprint_bound},
          {"flagged_invalid", r.boundary_stats.flagged_invalid},
          {"vertices_added", r.boundary_stats.vertices_added},
          {"quad_charts", r.boundary_stats.quad_charts},
          {"inconsistent_charts", r.boundary_stats.inconsistent_charts},
          {"singular_corner_charts", r.boundary_stats.singular_corner_charts},
          {"quads", r.boundary_stats.quads},
          {"demoted_quads", r.boundary_stats.demoted_quads},
          {"triangles", r.boundary_stats.triangles},
          {"quad_area_share", r.boundary_stats.quad_area_share},
          {"removed_vertices", r.boundary_stats.removed_vertices},
          {"rejected_removals", r.boundary_stats.rejected_removals},
          {"screened_removals", r.boundary_stats.screened_removals},
          {"flipped_edges", r.boundary_stats.flipped_edges},
          {"simplify_restarts", r.boundary_stats.simplify_restarts},
          {"simplify_restart_bound", r.boundary_stats.simplify_bound},
          {"anchored_hex_points", r.boundary_stats.anchored_points},
          {"snapped_hex_points", r.boundary_stats.snapped_points},
          {"volume", r.boundary_stats.volume}};
}

nlohmann::json recombination_report(const MeshRun& r) {
  return {{"lattice_points", r.recombination.lattice_points},
          {"lattice_points_used", r.recombination.lattice_points_used},
          {"seeds", r.recombination.seeds},
          {"budget_reached", r.recombination.capped},
          {"steps_near_surface", r.recombination.points_near_surface},
          {"steps_near_point", r.recombination.points_near_point},
          {"steps_crossing", r.recombination.points_crossing},
          {"candidates", r.recombination.candidates},
          {"hexes", r.recombination.hexes},
          {"given_back", r.recombination.given_back},
          {"refused_tiling", r.recombination.refused_tiling},
          {"refused_shape", r.recombination.refused_shape},
          {"refused_boundary", r.recombination.refused_boundary},
          {"refused_conflict", r.recombination.refused_conflict},
          {"fallback", r.recombination.fallback}};
}

nlohmann::json void_optimisation_report(const MeshRun& r) {
  const VoidOptimiseStats& s = r.void_optimisation;
  return {{"tets_before", s.tets_before},
          {"tets_after", s.tets_after},
          {"below_10_before", s.below_target_before},
          {"below_10_after", s.below_target_after},
          {"min_dihedral_before", s.min_dihedral_before},
          {"min_dihedral_after", s.min_dihedral_after},
          {"edge_removals", s.edge_removals},
          {"flips_23", s.flips_23},
          {"smoothing_moves", s.smoothing_moves},
          {"relaxations", s.relaxations},
          {"joint_moves", s.joint_moves},
          {"vertex_removals", s.vertex_removals},
          {"refused_exact", s.refused_exact},
          {"passes", s.passes},
          {"below_10_left",
           {{"with_inner_vertex", s.below_with_inner_vertex},
            {"at_a_sharp_boundary_edge", s.below_boundary_angle},
            {"two_faces_on_the_boundary", s.below_boundary_faces},
            {"no_move_improves", s.below_no_move}}}};
}

nlohmann::json events_report(const MeshRun& r) {
  nlohmann::json list = nlohmann::json::array();
  for (const Event& e : r.events) list.push_back(event_json(e));
  return list;
}

}  // namespace

nlohmann::json output_summary(const CellMesh& mesh) {
  nlohmann::json summary = cell_summary(mesh);
  ValidationOptions vo;
  vo.allow_hybrid = true;
  vo.check_self_intersection = false;
  const CellMeshValidation bv = validate_cell_mesh(mesh, vo);
  summary["boundary_quad_area_share"] = bv.boundary_quad_area_share();
  summary["hexes_on_boundary"] = bv.hexes_on_boundary;
  return summary;
}

nlohmann::json mesh_report(const MeshArgs& a, const MeshRun& r, const std::string& source,
                           const nlohmann::json& input_info, const std::vector<std::string>& outputs,
                           const nlohmann::json& summary, const nlohmann::json& quality, double total_seconds) {
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : r.stages)
    stages.push_back({{"name", s.name},
                      {"seconds", s.seconds},
                      {"peak_rss_kib", s.peak_rss_kib},
                      {"peak_child_rss_kib", s.peak_child_rss_kib}});
  return {{"hexgap_version", HEXGAP_VERSION},
          {"command", "mesh"},
          {"input", source},
          {"input_info", input_info},
          {"options", options_report(a, r)},
          {"outputs", outputs},
          {"stages", stages},
          {"total_seconds", total_seconds},
          {"peak_rss_kib", peak_rss_kib()},
          {"input_volume", r.input_volume},
          {"output_volume", r.output_volume},
          {"summary", summary},
          {"quality", quality},
          {"counts", summary["cells"]},
          {"hex_volume_share", summary["hex_volume_share"]},
          {"boundary_quad_area_share", summary["boundary_quad_area_share"]},
          {"hexes_on_boundary", summary["hexes_on_boundary"]},
          {"parameterization_used", r.parameterization_used},
          {"transitions", transitions_report(r)},
          {"hex_extraction", hex_extraction_report(r)},
          {"frame_field", frame_field_report(a, r)},
          {"parameterization", parameterization_report(r)},
          {"feature_alignment", feature_alignment_report(r)},
          {"quad_dominant_boundary", quad_dominant_boundary_report(r)},
          {"recombination", recombination_report(r)},
          {"hybrid_interfaces", r.hybrid_interfaces},
          {"paired_pyramids", r.paired_pyramids},
          {"warp_tets_removed", r.warp_tets_removed},
          {"boundary_warp_tets_removed", r.boundary_warp_tets_removed},
          {"flat_tets_peeled_off_the_boundary", r.boundary_peeled},
          {"void_optimisation", void_optimisation_report(r)},
          {"interface_warp_volume", r.interface_warp_volume},
          {"auto", auto_report(r)},
          {"notes", event_sentences(r.events)},
          {"events", events_report(r)}};
}

}  // namespace hexgap::cli
