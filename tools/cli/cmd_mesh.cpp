// hexgap mesh [IN] -o OUT...: surface or tet mesh in, volume mesh out.
#include <chrono>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "algorithms/models/builtin_part.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "kernel/quality.h"
#include "robust/cell_mesh_checks.h"
#include "tools/cli/commands.h"
#include "tools/cli/report.h"
#include "tools/io/mesh_io.h"
#include "tools/io/param_io.h"

namespace hexgap::cli {
namespace {

// --param auto's candidates ({"kept": name, "candidates": [{name, share}]}),
// null for any other --param.
nlohmann::json auto_report(const MeshRun& r) {
  if (r.auto_candidates.empty()) return nullptr;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : r.auto_candidates)
    list.push_back({{"name", c.name}, {"hex_volume_share", c.hex_volume_share}, {"boundary_quad_area_share", c.boundary_quad_area_share}});
  return {{"kept", r.auto_kept}, {"candidates", list}};
}

struct MeshArgs {
  std::string input;
  std::vector<std::string> outputs;
  std::string size, tet_size, param, report, ff = "nonlinear", seams = "glue", save_param, fill;
  double hausdorff = -1;
  double feature_angle = 60;
  double patch_angle = 0;   // 0: the maps' default (30)
  double patch_inset = -1;  // < 0: the maps' default (0); auto also runs 'global' inset by 0.25 at 35 and 40 degrees
  double quad_max_fold = 180, quad_min_angle = 0, hex_min_dihedral = 0;
  std::string push = "0.7";  // the outer hexes' scaled-Jacobian floor, or "off"
  bool conforming = false;
  double tetgen_seconds = 600;
  bool tetgen_seconds_given = false;
  double tetgen_memory_gib = 8;
};

// "--size 0.1" (model units) or "--size 2%" (of the bounding-box diagonal).
bool parse_size(const std::string& text, double diagonal, double& out) {
  if (text.empty()) {
    out = 0;
    return true;
  }
  try {
    std::size_t used = 0;
    bool percent = text.back() == '%';
    double v = std::stod(percent ? text.substr(0, text.size() - 1) : text, &used);
    if (used != text.size() - (percent ? 1 : 0) || !(v > 0) || !std::isfinite(v)) return false;
    out = percent ? v / 100.0 * diagonal : v;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// The parameterizations named on the command line ("" is auto); false for
// anything else, which is a file name.
bool named_param_source(const std::string& name, MeshOptions::ParamSource& out) {
  if (name.empty() || name == "auto") out = MeshOptions::ParamSource::Auto;
  else if (name == "ff" || name == "cubecover") out = MeshOptions::ParamSource::FrameField;
  else if (name == "pgp") out = MeshOptions::ParamSource::Pgp;
  else if (name == "pgp-nocurl") out = MeshOptions::ParamSource::PgpNoCurl;
  else if (name == "axis") out = MeshOptions::ParamSource::Axis;
  else if (name == "global") out = MeshOptions::ParamSource::Global;
  else if (name == "none") out = MeshOptions::ParamSource::None;
  else return false;
  return true;
}

std::vector<io::CellField> quality_fields(const CellMesh& m) {
  io::CellField sj{"scaled_jacobian", {}}, type{"hexgap_cell_type", {}};
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    CellType t = static_cast<CellType>(ti);
    for (std::size_t i = 0; i < m.block(t).size(); ++i) {
      sj.values.push_back(scaled_jacobian(m, t, i));
      type.values.push_back(ti);
    }
  }
  return {sj, type};
}

int run_mesh(const MeshArgs& a, const GlobalOptions& g) {
  const auto t0 = std::chrono::steady_clock::now();
  ProgressFn progress = [&](const StageRecord& r) {
    if (!g.quiet) std::fprintf(stderr, "[hexgap] %-28s %8.3f s  (peak %ld MiB)\n", r.name.c_str(), r.seconds, r.peak_rss_kib / 1024);
  };
  std::vector<std::string> outputs = a.outputs;
  const std::string source = a.input.empty() ? std::string("builtin:block_with_hole") : a.input;
  if (outputs.empty()) {
    std::string stem = a.input.empty() ? "builtin_part" : a.input.substr(a.input.find_last_of('/') + 1);
    if (!a.input.empty()) stem = stem.substr(0, stem.find_last_of('.'));
    outputs.push_back(stem + ".hexgap.mesh");
  }
  for (const auto& o : outputs) {
    std::string e = io::extension_of(o);
    if (e != ".mesh" && e != ".msh" && e != ".vtu" && e != ".vtk")
      return bad_input(o + ": unknown output format '" + e + "' (expected .mesh, .msh, .vtu or .vtk)");
  }

  // Fail before any work when an output cannot be written (nothing half-done).
  std::vector<std::string> targets = outputs;
  if (!a.report.empty()) targets.push_back(a.report);
  for (const auto& o : targets) {
    auto slash = o.find_last_of('/');
    std::string folder = slash == std::string::npos ? "." : (slash == 0 ? "/" : o.substr(0, slash));
    if (::access(folder.c_str(), W_OK) != 0) return bad_input(o + ": cannot write there (folder '" + folder + "' is missing or read-only)");
  }

  if (a.ff != "linear" && a.ff != "nonlinear") return bad_input("--ff '" + a.ff + "': expected linear or nonlinear");
  if (a.seams != "glue" && a.seams != "cut") return bad_input("--seams '" + a.seams + "': expected glue or cut");
  if (!a.fill.empty() && a.fill != "tetgen" && a.fill != "recombine")
    return bad_input("--fill '" + a.fill + "': expected tetgen or recombine");
  const std::string fill = !a.fill.empty() ? a.fill : "recombine";
  if (!(a.feature_angle > 0 && a.feature_angle < 180))
    return bad_input("--feature-angle " + std::to_string(a.feature_angle) + ": expected degrees strictly between 0 and 180");
  if (!(a.patch_angle >= 0 && a.patch_angle < 90))
    return bad_input("--patch-angle " + std::to_string(a.patch_angle) + ": expected degrees in [0, 90) (0: the default)");
  if (a.patch_inset != -1 && !(a.patch_inset >= 0 && a.patch_inset < 0.5))
    return bad_input("--patch-inset " + std::to_string(a.patch_inset) + ": expected a fraction of a cell in [0, 0.5)");
  if (!(a.quad_max_fold > 0 && a.quad_max_fold <= 180))
    return bad_input("--quad-max-fold " + std::to_string(a.quad_max_fold) + ": expected degrees in (0, 180]");
  if (!(a.quad_min_angle >= 0 && a.quad_min_angle < 90))
    return bad_input("--quad-min-angle " + std::to_string(a.quad_min_angle) + ": expected degrees in [0, 90)");
  if (!(a.hex_min_dihedral >= 0 && a.hex_min_dihedral < 90))
    return bad_input("--hex-min-dihedral " + std::to_string(a.hex_min_dihedral) + ": expected degrees in [0, 90)");
  double push_floor = std::nan("");
  if (a.push != "off") {
    char* end = nullptr;
    push_floor = std::strtod(a.push.c_str(), &end);
    if (a.push.empty() || *end != '\0' || !(push_floor >= 0 && push_floor <= 1))
      return bad_input("--push '" + a.push + "': expected a scaled Jacobian in [0, 1] or off");
  }
  if (!a.save_param.empty()) {
    auto slash = a.save_param.find_last_of('/');
    std::string folder = slash == std::string::npos ? "." : (slash == 0 ? "/" : a.save_param.substr(0, slash));
    if (::access(folder.c_str(), W_OK) != 0) return bad_input(a.save_param + ": cannot write there");
  }
  MeshOptions opt;
  opt.ff_nonlinear = a.ff == "nonlinear";
  opt.glue_seams = a.seams == "glue";
  opt.feature_angle_degrees = a.feature_angle;
  opt.patch_angle_degrees = a.patch_angle;
  opt.patch_inset = a.patch_inset;
  opt.quad_filter.max_fold_degrees = a.quad_max_fold;
  opt.quad_filter.min_corner_degrees = a.quad_min_angle;
  opt.hex_min_dihedral = a.hex_min_dihedral;
  opt.push_min_scaled_jacobian = push_floor;
  opt.hausdorff = a.hausdorff;
  opt.conforming = a.conforming;
  opt.fill = fill == "recombine" ? MeshOptions::Fill::Recombine : MeshOptions::Fill::Tetgen;
  opt.limits.seconds = a.tetgen_seconds;
  if (a.tetgen_seconds_given) opt.void_fill_seconds = a.tetgen_seconds;  // the user's limit for every call
  opt.limits.memory_bytes = static_cast<std::size_t>(a.tetgen_memory_gib * double(1ull << 30));
  Result<MeshRun> run = Error{""};
  nlohmann::json input_info;
  if (a.input.empty() || io::is_surface_format(a.input)) {
    PolySurface surface;
    if (a.input.empty()) {
      surface = make_block_with_hole();
    } else {
      auto s = io::read_surface(a.input);
      if (!s) return bad_input(s.error().message);
      surface = std::move(s).value();
    }
    if (a.input.empty() && a.param.empty()) {
      opt.param_source = MeshOptions::ParamSource::Axis;  // the built-in part is axis-aligned: its default
    } else if (!named_param_source(a.param, opt.param_source)) {
      return bad_input("--param FILE needs a tet mesh input (the parameterization refers to its tets); for a surface use "
                       "--param auto, ff (cubecover), pgp, pgp-nocurl, global, axis or none");
    }
    BoundingBox box;
    for (const Vec3& p : surface.points) box.add(p);
    if (!parse_size(a.tet_size, box.diagonal(), opt.tet_size)) return bad_input("--tet-size '" + a.tet_size + "' is not a positive length or percentage");
    if (!parse_size(a.size, box.diagonal(), opt.hex_size)) return bad_input("--size '" + a.size + "' is not a positive length or percentage");
    input_info = {{"kind", "surface"}, {"facets", surface.facets.size()}, {"vertices", surface.points.size()}};
    run = mesh_surface(std::move(surface), source, opt, progress);
  } else if (io::is_volume_format(a.input)) {
    auto t = io::read_tet_mesh(a.input);
    if (!t) return bad_input(t.error().message);
    TetMesh tets = std::move(t).value();
    BoundingBox box;
    for (const Vec3& p : tets.points) box.add(p);
    if (!parse_size(a.size, box.diagonal(), opt.hex_size)) return bad_input("--size '" + a.size + "' is not a positive length or percentage");
    input_info = {{"kind", "tet mesh"}, {"tets", tets.tets.size()}, {"vertices", tets.points.size()}};
    Parameterization param;
    bool from_file = false;
    if (!named_param_source(a.param, opt.param_source)) {
      auto p = io::read_parameterization(a.param, static_cast<long long>(tets.tets.size()));
      if (!p) return bad_input(p.error().message);
      param = std::move(p).value();
      from_file = true;
    }
    run = mesh_tet_mesh(std::move(tets), source, opt, from_file ? &param : nullptr, progress);
  } else {
    return bad_input(a.input + ": unknown input format '" + io::extension_of(a.input) +
                     "' (surfaces: .obj .off .stl .ply; tet meshes: .mesh .msh .vtk .vtu .node .ele)");
  }
  if (!run) return bad_input(run.error().message);
  MeshRun& r = run.value();
  if (!a.save_param.empty()) {
    if (r.parameterization.size() == 0) return bad_input("--save-param: no parameterization was used (--param none)");
    Status st = io::write_parameterization(r.parameterization, a.save_param);
    if (!st) return bad_input(st.error().message);
    if (!g.quiet) std::fprintf(stderr, "[hexgap] wrote %s\n", a.save_param.c_str());
  }

  const auto tw = std::chrono::steady_clock::now();
  std::vector<io::CellField> fields = quality_fields(r.mesh);
  for (const auto& o : outputs) {
    Status st = io::write_cell_mesh(r.mesh, o, fields);
    if (!st) return bad_input(st.error().message);
  }
  StageRecord wr{"write output", std::chrono::duration<double>(std::chrono::steady_clock::now() - tw).count(), peak_rss_kib(), 0};
  r.stages.push_back(wr);
  progress(wr);

  nlohmann::json summary = cell_summary(r.mesh);
  {
    // The boundary's share in hex faces, measured as `hexgap validate` does.
    ValidationOptions vo;
    vo.allow_hybrid = true;
    vo.check_self_intersection = false;
    const CellMeshValidation bv = validate_cell_mesh(r.mesh, vo);
    summary["boundary_quad_area_share"] = bv.boundary_quad_area_share();
    summary["hexes_on_boundary"] = bv.hexes_on_boundary;
  }
  const nlohmann::json quality = a.report.empty() && g.quiet ? nlohmann::json::object() : quality_summary(r.mesh);
  if (!a.report.empty()) {
    nlohmann::json stages = nlohmann::json::array();
    for (const auto& s : r.stages)
      stages.push_back({{"name", s.name}, {"seconds", s.seconds}, {"peak_rss_kib", s.peak_rss_kib}, {"peak_child_rss_kib", s.peak_child_rss_kib}});
    nlohmann::json j = {
        {"hexgap_version", HEXGAP_VERSION},
        {"command", "mesh"},
        {"input", source},
        {"input_info", input_info},
        {"options",
         {{"size", a.size}, {"tet_size", a.tet_size}, {"tet_size_used", r.tet_size_used}, {"hausdorff", a.hausdorff},
          {"param", a.param}, {"patch_angle", a.patch_angle}, {"patch_inset", a.patch_inset}, {"push", a.push}, {"conforming", a.conforming}, {"fill", fill}, {"hex_size_used", r.hex_size_used}, {"tetgen_switches", r.tetgen_switches}, {"tetgen_seconds", a.tetgen_seconds},
          {"tetgen_memory_gib", a.tetgen_memory_gib}}},
        {"outputs", outputs},
        {"stages", stages},
        {"total_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()},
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
        {"transitions",
         {{"identity", r.transitions.identity}, {"translation", r.transitions.translation}, {"rotation", r.transitions.rotation},
          {"singular", r.transitions.singular}, {"exact", r.transitions.exact}, {"within_tolerance", r.transitions.within_tolerance},
          {"unusable_tets", r.transitions.unusable_tets}, {"singular_edges", r.transitions.singular_edges}}},
        {"hex_extraction",
         {{"usable_tets", r.hex_stats.usable_tets}, {"charts", r.hex_stats.charts}, {"candidates", r.hex_stats.candidates},
          {"dropped_inverted", r.hex_stats.dropped_inverted}, {"dropped_shape", r.hex_stats.dropped_shape},
          {"dropped_touching_boundary", r.hex_stats.dropped_boundary}, {"dropped_conflict", r.hex_stats.dropped_conflict},
          {"dropped_dihedral", r.hex_stats.dropped_dihedral}, {"dropped_for_tetgen", r.hex_stats.dropped_for_tetgen}, {"dropped_for_flat_tets", r.hex_stats.dropped_for_flat_tets}, {"later_sheet_points", r.hex_stats.later_sheet_points}, {"pushed_points", r.hex_stats.pushed_points}, {"push_undone", r.hex_stats.push_undone}, {"push_left_band", r.hex_stats.push_left_band}, {"push_volume", r.hex_stats.push_volume}, {"push_retracted", r.hex_stats.push_retracted}, {"kept", r.hex_stats.kept}, {"conflict_rounds", r.hex_stats.rounds}, {"conflict_round_bound", r.hex_stats.round_bound}}},
        {"frame_field",
         {{"used", r.frame_stats.used}, {"mode", a.ff}, {"seams", a.seams}, {"relaxed_energy", r.frame_stats.relaxed_energy},
          {"energy", r.frame_stats.energy}, {"boundary_vertices", r.frame_stats.boundary_vertices},
          {"feature_vertices", r.frame_stats.feature_vertices}, {"tagged_feature_vertices", r.frame_stats.tagged_feature_vertices}, {"singular_edges", r.frame_stats.singular_edges},
          {"singular_length", r.frame_stats.singular_length}, {"nonlinear_sweeps", r.frame_stats.nonlinear_sweeps}}},
        {"parameterization",
         {{"method", r.frame_stats.method}, {"fixed_phases", r.frame_stats.fixed_phases},
          {"weak_tets", r.frame_stats.weak_tets}, {"inconsistent_tets", r.frame_stats.inconsistent_tets}, {"cut_faces", r.frame_stats.cut_faces},
          {"curl_rms_before", r.frame_stats.curl_rms_before}, {"curl_rms_after", r.frame_stats.curl_rms_after},
          {"boundary_patches", r.frame_stats.patches}, {"invalid_tets", r.frame_stats.invalid_tets},
          {"valid_tet_share", r.frame_stats.valid_tet_share}, {"matching_failures", r.frame_stats.matching_failures}, {"seam_faces", r.frame_stats.seam_faces}, {"seams_glued", r.frame_stats.seams_glued}, {"relations_refused", r.frame_stats.relations_refused},
          {"max_rounding", r.frame_stats.max_rounding}, {"distortion_median", r.frame_stats.distortion_median},
          {"distortion_max", r.frame_stats.distortion_max}}},
        {"feature_alignment",
         {{"source", r.feature_alignment.tagged ? "tags" : "feature angle"}, {"curves", r.feature_alignment.curves},
          {"curves_followed", r.feature_alignment.curves_followed}, {"length", r.feature_alignment.length},
          {"length_followed", r.feature_alignment.length_followed}}},
        {"quad_dominant_boundary",
         {{"used", r.boundary_stats.used}, {"fallback", r.boundary_stats.fallback},
          {"hausdorff_certified", r.boundary_stats.hausdorff}, {"filtered_quads", r.boundary_stats.filtered_quads}, {"imprint_restarts", r.boundary_stats.imprint_restarts},
          {"imprint_restart_bound", r.boundary_stats.imprint_bound}, {"flagged_invalid", r.boundary_stats.flagged_invalid},
          {"vertices_added", r.boundary_stats.vertices_added}, {"quad_charts", r.boundary_stats.quad_charts},
          {"inconsistent_charts", r.boundary_stats.inconsistent_charts}, {"singular_corner_charts", r.boundary_stats.singular_corner_charts},
          {"quads", r.boundary_stats.quads}, {"demoted_quads", r.boundary_stats.demoted_quads},
          {"triangles", r.boundary_stats.triangles}, {"removed_vertices", r.boundary_stats.removed_vertices}, {"rejected_removals", r.boundary_stats.rejected_removals}, {"screened_removals", r.boundary_stats.screened_removals},
          {"simplify_restarts", r.boundary_stats.simplify_restarts}, {"simplify_restart_bound", r.boundary_stats.simplify_bound},
          {"anchored_hex_points", r.boundary_stats.anchored_points}, {"snapped_hex_points", r.boundary_stats.snapped_points}, {"volume", r.boundary_stats.volume}}},
        {"recombination",
         {{"lattice_points", r.recombination.lattice_points}, {"lattice_points_used", r.recombination.lattice_points_used}, {"seeds", r.recombination.seeds},
          {"budget_reached", r.recombination.capped}, {"steps_near_surface", r.recombination.points_near_surface},
          {"steps_near_point", r.recombination.points_near_point}, {"steps_crossing", r.recombination.points_crossing}, {"candidates", r.recombination.candidates},
          {"hexes", r.recombination.hexes}, {"given_back", r.recombination.given_back}, {"refused_tiling", r.recombination.refused_tiling},
          {"refused_shape", r.recombination.refused_shape}, {"refused_boundary", r.recombination.refused_boundary},
          {"refused_conflict", r.recombination.refused_conflict}, {"fallback", r.recombination.fallback}}},
        {"hybrid_interfaces", r.hybrid_interfaces},
        {"paired_pyramids", r.paired_pyramids},
        {"interface_warp_volume", r.interface_warp_volume},
        {"auto", auto_report(r)},
        {"notes", r.notes}};
    Status st = write_json(j, a.report);
    if (!st) return bad_input(st.error().message);
  }
  if (!g.quiet) {
    for (const auto& n : r.notes) std::fprintf(stderr, "[hexgap] note: %s\n", n.c_str());
    std::fprintf(stderr,
                 "[hexgap] %s: %zu tets, %zu pyramids, %zu prisms, %zu hexes; %.1f%% of the volume in hexes, %.1f%% of the "
                 "boundary's area in quads, %zu hexes on the boundary\n",
                 source.c_str(), r.mesh.block(CellType::Tet).size(), r.mesh.block(CellType::Pyramid).size(),
                 r.mesh.block(CellType::Prism).size(), r.mesh.block(CellType::Hex).size(),
                 100.0 * summary["hex_volume_share"].get<double>(), 100.0 * summary["boundary_quad_area_share"].get<double>(),
                 summary["hexes_on_boundary"].get<std::size_t>());
    // Shape quality per type, so that poor cells (the thin layer's flat tets
    // among them) are stated, not only counted.
    std::string shapes;
    const char* types[4][2] = {{"hex", "hexes"}, {"prism", "prisms"}, {"pyramid", "pyramids"}, {"tet", "tets"}};
    for (const auto& [type, plural] : types) {
      if (!quality.contains(type)) continue;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s%s min %.3g / 1st percentile %.3g / median %.3g", shapes.empty() ? "" : "; ", plural,
                    quality[type]["scaled_jacobian_min"].get<double>(), quality[type]["scaled_jacobian_p01"].get<double>(),
                    quality[type]["scaled_jacobian_median"].get<double>());
      shapes += buf;
    }
    if (!shapes.empty()) std::fprintf(stderr, "[hexgap] scaled Jacobian: %s\n", shapes.c_str());
    for (const auto& o : outputs) std::fprintf(stderr, "[hexgap] wrote %s\n", o.c_str());
    if (!a.report.empty()) std::fprintf(stderr, "[hexgap] wrote %s\n", a.report.c_str());
  }
  return kOk;
}

}  // namespace

void add_mesh_command(CLI::App& app, GlobalOptions& g, std::function<int()>& run) {
  auto a = std::make_shared<MeshArgs>();
  CLI::App* c = app.add_subcommand("mesh", "Mesh a closed surface or a tet mesh (default input: the built-in part)");
  c->add_option("input", a->input, "Surface (.obj .off .stl .ply) or tet mesh (.mesh .msh .vtk .vtu .node/.ele); omit for the built-in part");
  c->add_option("-o,--output", a->outputs, "Output file(s); format from the extension: .mesh .msh .vtu .vtk (repeatable)");
  c->add_option("--size", a->size, "Target hex edge length, in model units or as a percentage of the bounding-box diagonal (e.g. 2%; default: the "
                "edge of 12,000 cubes holding the model's volume, at least 0.5% of the diagonal)");
  c->add_option("--tet-size", a->tet_size, "Target tet edge length for surface inputs (default: 4/3 of the hex edge, at most 4% of the bounding-box diagonal)");
  c->add_option("--hausdorff", a->hausdorff,
                 "Certified bound on the distance between the output's boundary and the input's (default 0.1% of the "
                 "bounding-box diagonal; 0 keeps the input boundary wherever it would move)");
  c->add_option("--param", a->param,
                 "Parameterization: 'auto' (default: runs 'ff', 'axis' and 'global', keeps the output with the most volume in "
                 "hexes), 'ff' or 'cubecover' (frame field, then a CubeCover-style integer-grid map: seams glued, boundary "
                 "on integer isovalues; singular edges not constrained to grid lines), 'pgp' / 'pgp-nocurl' (frame "
                 "field, then PGP3D with / without curl correction), 'global' (the same integer-grid map for one "
                 "frame everywhere, the one the boundary is most aligned with: one chart, no singular edge), 'axis' (analytic, "
                 "axis-aligned; the built-in part's default), 'none' (tetrahedral baseline), or a file "
                 "(docs/formats.md, tet mesh inputs)");
  c->add_option("--ff", a->ff, "Frame field: nonlinear (default: the projected field improved by energy-lowering sweeps) or linear");
  c->add_option("--quad-max-fold", a->quad_max_fold,
                 "Section 3.3 filter: a quad chart folding by more than DEG (between the normals of the triangles of "
                 "either diagonal) is painted as triangles (default 180: off)");
  c->add_option("--quad-min-angle", a->quad_min_angle,
                 "Section 3.3 filter: a quad chart with a corner angle outside [DEG, 180-DEG] is painted as triangles "
                 "(default 0: off)");
  c->add_option("--hex-min-dihedral", a->hex_min_dihedral,
                 "Section 4 filter: hexes with a dihedral angle outside [DEG, 180-DEG] are dropped (default 0: off)");
  c->add_option("--push", a->push,
                "Section 4: the outer hexes stretched towards the boundary in small steps (the void between them and "
                "the boundary thinner, more of the volume in hexes), or 'off'. A hex at scaled Jacobian 0.95 or more stays "
                "there, except that some may fall to FLOOR (default 0.7) as long as 60% of all the hexes stay at 0.95 or "
                "more; a hex below 0.95 loses at most 0.15, and none falls below 0.5");
  c->add_option("--feature-angle", a->feature_angle,
                "Frame field: boundary normals more than this many degrees apart at a vertex make it a sharp feature "
                "(default 60)");
  c->add_option("--patch-angle", a->patch_angle,
                "Integer-grid maps (ff, global): boundary triangles whose normal is within DEG of a grid axis lie on "
                "one isovalue (default 30)");
  c->add_option("--patch-inset", a->patch_inset,
                "Integer-grid maps (ff, global): those isovalues lie F cells beyond an integer on the outward side, in "
                "[0, 0.5) (default 0: on integers, so boundary cells may become boundary quads; an inset keeps them whole "
                "and inside, a thin layer of tets between them and the input boundary). Without --patch-angle or "
                "--patch-inset, --param auto runs 'global' both at the defaults and inset by 0.25 at 35 and at 40 degrees");
  c->add_option("--seams", a->seams, "Frame-aligned map: 'glue' (default: seams glued by integer grid maps, so hexes cross "
                                     "them) or 'cut' (seams left cut and invalid)");
  c->add_option("--save-param", a->save_param, "Write the parameterization used (docs/formats.md), to read back with --param");
  c->add_option("--report", a->report, "Write a JSON report");
  c->add_option("--fill", a->fill,
                 "How the void is filled: 'recombine' (default; section 6.1: points on the local hex grid inside the "
                 "void, TetGen, then hexes recombined from its tets; with --conforming they get pyramids like the "
                 "extracted hexes) or 'tetgen' (TetGen's tets only)");
  c->add_flag("--conforming", a->conforming, "Pyramids on the hex faces of the void, so that every face matches");
  c->add_option("--tetgen-timeout", a->tetgen_seconds,
                "Wall-clock limit of each TetGen call, seconds (default 600; the void's fills: 30 s + 0.1 ms per tet, "
                "at most 600)")
      ->check(CLI::PositiveNumber)
      ->each([a](const std::string&) { a->tetgen_seconds_given = true; });
  c->add_option("--tetgen-memory", a->tetgen_memory_gib, "Memory limit of each TetGen call, GiB")->check(CLI::PositiveNumber);
  c->add_flag("-q,--quiet", g.quiet, "No progress on stderr");
  c->callback([a, &g, &run] { run = [a, &g] { return run_mesh(*a, g); }; });
}

}  // namespace hexgap::cli
