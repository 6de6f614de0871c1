// hexgap mesh [IN] -o OUT...: surface or tet mesh in, volume mesh out.
#include <unistd.h>
#include <chrono>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "algorithms/models/builtin_part.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "kernel/quality.h"
#include "robust/cell_mesh_checks.h"
#include "tools/cli/commands.h"
#include "tools/cli/event_text.h"
#include "tools/cli/html_report.h"
#include "tools/cli/mesh_args.h"
#include "tools/cli/mesh_report.h"
#include "tools/cli/progress_line.h"
#include "tools/cli/report.h"
#include "tools/io/mesh_io.h"
#include "tools/io/param_io.h"

namespace hexgap::cli {
namespace {

// The output files: the ones asked for, else STEM.hexgap.mesh beside the
// working folder (builtin_part.hexgap.mesh for the built-in part).
std::vector<std::string> output_paths(const MeshArgs& a) {
  if (!a.outputs.empty()) return a.outputs;
  std::string stem = a.input.empty() ? "builtin_part" : a.input.substr(a.input.find_last_of('/') + 1);
  if (!a.input.empty()) stem = stem.substr(0, stem.find_last_of('.'));
  return {stem + ".hexgap.mesh"};
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

// The writers' options from the arguments (--encoding checked by check_outputs).
io::CellMeshWriteOptions write_options(const MeshArgs& a) {
  const auto encoding = io::encoding_named(a.encoding);
  return {encoding ? encoding.value() : io::Encoding::Auto, a.zlib, a.vtu_header == "uint32"};
}

// Fails before any work when an output cannot be written (nothing half-done).
Status check_outputs(const MeshArgs& a, const std::vector<std::string>& outputs) {
  for (const auto& o : outputs) {
    const std::string e = io::extension_of(o);
    if (e != ".mesh" && e != ".msh" && e != ".vtu" && e != ".vtk" && e != ".inp")
      return Error{o + ": unknown output format '" + e + "' (expected .mesh, .msh, .vtu, .vtk or .inp)"};
  }
  auto encoding = io::encoding_named(a.encoding);
  if (!encoding) return Error{"--encoding: " + encoding.error().message};
  if (a.vtu_header != "uint64" && a.vtu_header != "uint32")
    return Error{"--vtu-header '" + a.vtu_header + "': expected uint64 or uint32"};
  for (const auto& o : outputs)
    if (Status st = io::check_write_options(o, write_options(a)); !st) return st;
  std::vector<std::string> targets = outputs;
  if (!a.report.empty()) targets.push_back(a.report);
  if (!a.html.empty()) targets.push_back(a.html);
  for (const auto& o : targets)
    if (::access(folder_of(o).c_str(), W_OK) != 0)
      return Error{o + ": cannot write there (folder '" + folder_of(o) + "' is missing or read-only)"};
  if (!a.save_param.empty() && ::access(folder_of(a.save_param).c_str(), W_OK) != 0)
    return Error{a.save_param + ": cannot write there"};
  return ok_status();
}

Result<MeshRun> mesh_surface_input(const MeshArgs& a, MeshOptions opt, const std::string& source,
                                   const ProgressFn& progress, nlohmann::json& info) {
  PolySurface surface;
  if (a.input.empty()) {
    surface = make_block_with_hole();
  } else {
    auto s = io::read_surface(a.input);
    if (!s) return s.error();
    surface = std::move(s).value();
  }
  if (a.input.empty() && a.param.empty()) {
    opt.param_source = MeshOptions::ParamSource::Axis;  // the built-in part is axis-aligned: its default
  } else if (!named_param_source(a.param, opt.param_source)) {
    return Error{
        "--param FILE needs a tet mesh input (the parameterization refers to its tets); for a surface use "
        "--param auto, ff (cubecover), pgp, pgp-nocurl, global, axis or none"};
  }
  BoundingBox box;
  for (const Vec3& p : surface.points) box.add(p);
  if (Status st = apply_sizes(a, box.diagonal(), true, opt); !st) return st.error();
  info = {{"kind", "surface"}, {"facets", surface.facets.size()}, {"vertices", surface.points.size()}};
  return mesh_surface(std::move(surface), source, opt, progress);
}

Result<MeshRun> mesh_volume_input(const MeshArgs& a, MeshOptions opt, const std::string& source,
                                  const ProgressFn& progress, nlohmann::json& info) {
  auto t = io::read_tet_mesh(a.input);
  if (!t) return t.error();
  TetMesh tets = std::move(t).value();
  BoundingBox box;
  for (const Vec3& p : tets.points) box.add(p);
  if (Status st = apply_sizes(a, box.diagonal(), false, opt); !st) return st.error();
  info = {{"kind", "tet mesh"}, {"tets", tets.tets.size()}, {"vertices", tets.points.size()}};
  if (named_param_source(a.param, opt.param_source))
    return mesh_tet_mesh(std::move(tets), source, opt, nullptr, progress);
  auto p = io::read_parameterization(a.param, static_cast<long long>(tets.tets.size()));
  if (!p) return p.error();
  return mesh_tet_mesh(std::move(tets), source, opt, &p.value(), progress);
}

// The input read and meshed; `info` describes it for the report.
Result<MeshRun> read_and_mesh(const MeshArgs& a, const MeshOptions& opt, const std::string& source,
                              const ProgressFn& progress, nlohmann::json& info) {
  if (a.input.empty() || io::is_surface_format(a.input)) return mesh_surface_input(a, opt, source, progress, info);
  if (io::is_volume_format(a.input)) return mesh_volume_input(a, opt, source, progress, info);
  return Error{a.input + ": unknown input format '" + io::extension_of(a.input) +
               "' (surfaces: .obj .off .stl .ply; tet meshes: .mesh .msh .vtk .vtu .node .ele)"};
}

// The parameterization (--save-param) and the meshes, each file atomically.
Status write_outputs(const MeshArgs& a, MeshRun& r, const std::vector<std::string>& outputs, bool quiet,
                     const ProgressFn& progress) {
  if (!a.save_param.empty()) {
    if (r.parameterization.size() == 0) return Error{"--save-param: no parameterization was used (--param none)"};
    if (Status st = io::write_parameterization(r.parameterization, a.save_param); !st) return st;
    if (!quiet) std::fprintf(stderr, "[hexgap] wrote %s\n", a.save_param.c_str());
  }
  const auto tw = std::chrono::steady_clock::now();
  const std::vector<io::CellField> fields = quality_fields(r.mesh);
  for (const auto& o : outputs)
    if (Status st = io::write_cell_mesh(r.mesh, o, fields, write_options(a)); !st) return st;
  StageRecord wr{"write output", std::chrono::duration<double>(std::chrono::steady_clock::now() - tw).count(),
                 peak_rss_kib(), 0};
  r.stages.push_back(wr);
  progress(wr);
  return ok_status();
}

// The notes, the cells and shares, and the shape quality per type, so that
// poor cells (the thin layer's flat tets among them) are stated, not only counted.
void print_summary(const MeshRun& r, const std::string& source, const nlohmann::json& summary,
                   const nlohmann::json& quality) {
  for (const auto& n : event_sentences(r.events)) std::fprintf(stderr, "[hexgap] note: %s\n", n.c_str());
  std::fprintf(stderr,
               "[hexgap] %s: %zu tets, %zu pyramids, %zu prisms, %zu hexes; %.1f%% of the volume in hexes, %.1f%% of "
               "the boundary's area in quads, %zu hexes on the boundary\n",
               source.c_str(), r.mesh.block(CellType::Tet).size(), r.mesh.block(CellType::Pyramid).size(),
               r.mesh.block(CellType::Prism).size(), r.mesh.block(CellType::Hex).size(),
               100.0 * summary["hex_volume_share"].get<double>(),
               100.0 * summary["boundary_quad_area_share"].get<double>(),
               summary["hexes_on_boundary"].get<std::size_t>());
  std::string shapes;
  const char* types[4][2] = {{"hex", "hexes"}, {"prism", "prisms"}, {"pyramid", "pyramids"}, {"tet", "tets"}};
  for (const auto& [type, plural] : types) {
    if (!quality.contains(type)) continue;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%s min %.3g / 1st percentile %.3g / median %.3g", shapes.empty() ? "" : "; ",
                  plural, quality[type]["scaled_jacobian_min"].get<double>(),
                  quality[type]["scaled_jacobian_p01"].get<double>(),
                  quality[type]["scaled_jacobian_median"].get<double>());
    shapes += buf;
  }
  if (!shapes.empty()) std::fprintf(stderr, "[hexgap] scaled Jacobian: %s\n", shapes.c_str());
}

// parse (CLI11, mesh_args.h) -> options -> run -> write -> report.
int run_mesh(const MeshArgs& a, const GlobalOptions& g) {
  const auto t0 = std::chrono::steady_clock::now();
  install_progress_line(g.quiet);
  ProgressFn progress = [&](const StageRecord& r) {
    if (!g.quiet)
      print_line("[hexgap] %-28s %8.3f s  (peak %ld MiB)\n", r.name.c_str(), r.seconds, r.peak_rss_kib / 1024);
  };
  const std::vector<std::string> outputs = output_paths(a);
  if (Status st = check_outputs(a, outputs); !st) return bad_input(st.error().message);
  Result<MeshOptions> options = mesh_options(a);
  if (!options) return bad_input(options.error().message);
  const std::string source = a.input.empty() ? std::string("builtin:block_with_hole") : a.input;
  nlohmann::json input_info;
  Result<MeshRun> run = read_and_mesh(a, options.value(), source, progress, input_info);
  if (!run) return failed(run.error());
  MeshRun& r = run.value();
  if (Status st = write_outputs(a, r, outputs, g.quiet, progress); !st) return failed(st.error());
  const nlohmann::json summary = output_summary(r.mesh);
  const bool reported = !a.report.empty() || !a.html.empty();
  const nlohmann::json quality = !reported && g.quiet ? nlohmann::json::object() : quality_summary(r.mesh);
  if (reported) {
    const double total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const nlohmann::json report = mesh_report(a, r, source, input_info, outputs, summary, quality, total_seconds);
    if (!a.report.empty())
      if (Status st = write_json(report, a.report); !st) return bad_input(st.error().message);
    if (!a.html.empty())
      if (Status st = io::write_file_atomically(a.html, html_report(report, view_of(r.mesh))); !st)
        return bad_input(st.error().message);
  }
  if (g.quiet) return kOk;
  print_summary(r, source, summary, quality);
  for (const auto& o : outputs) std::fprintf(stderr, "[hexgap] wrote %s\n", o.c_str());
  if (!a.report.empty()) std::fprintf(stderr, "[hexgap] wrote %s\n", a.report.c_str());
  if (!a.html.empty()) std::fprintf(stderr, "[hexgap] wrote %s\n", a.html.c_str());
  return kOk;
}

}  // namespace

void add_mesh_command(CLI::App& app, GlobalOptions& g, std::function<int()>& run) {
  auto a = std::make_shared<MeshArgs>();
  CLI::App* c = app.add_subcommand("mesh", "Mesh a closed surface or a tet mesh (default input: the built-in part)");
  c->add_option(
      "input", a->input,
      "Surface (.obj .off .stl .ply) or tet mesh (.mesh .msh .vtk .vtu .node/.ele); omit for the built-in part");
  c->add_option(
      "-o,--output", a->outputs,
      "Output file(s); format from the extension: .mesh .msh .vtu .vtk .inp (Abaqus / CalculiX) (repeatable)");
  c->add_option("--encoding", a->encoding,
                "How .vtu and .msh outputs store numbers: auto (default: ASCII below 100,000 cells, binary from "
                "there on), ascii, binary (.vtu base64, .msh Gmsh 4.1 binary) or appended (.vtu raw appended data)");
  c->add_flag("--zlib", a->zlib, "Compress a .vtu output's arrays with zlib (binary or appended; implies binary)");
  c->add_option("--vtu-header", a->vtu_header,
                "The size of a binary .vtu's array headers: uint64 (default) or uint32 (for older VTK readers; arrays "
                "below 4 GiB)");
  c->add_option(
      "--size", a->size,
      "Target hex edge length, in model units or as a percentage of the bounding-box diagonal (e.g. 2%; default: the "
      "edge of 12,000 cubes holding the model's volume, at least 0.5% of the diagonal)");
  c->add_option("--tet-size", a->tet_size,
                "Target tet edge length for surface inputs (default: 4/3 of the hex edge, at most 4% of the "
                "bounding-box diagonal)");
  c->add_option("--hausdorff", a->hausdorff,
                "Certified bound on the distance between the output's boundary and the input's (default a quarter of "
                "the hex edge, at least 0.1% of the bounding-box diagonal; with --param FILE, 0.1% of the diagonal; 0 "
                "keeps the input boundary wherever it would move)");
  c->add_option(
      "--param", a->param,
      "Parameterization: 'auto' (default: runs 'ff' and 'global', keeps the output with the most volume in "
      "hexes plus half the boundary's area in quads), 'ff' or 'cubecover' (frame field, then a CubeCover-style "
      "integer-grid map: seams glued, boundary "
      "on integer isovalues; singular edges not constrained to grid lines), 'pgp' / 'pgp-nocurl' (frame "
      "field, then PGP3D with its turns taken from the 'ff' map's gradients / from the frames alone), 'global' (the "
      "same integer-grid map for one "
      "frame everywhere, the one the boundary is most aligned with: one chart, no singular edge), 'axis' (analytic, "
      "axis-aligned; the built-in part's default), 'none' (tetrahedral baseline), or a file "
      "(docs/formats.md, tet mesh inputs)");
  c->add_option("--ff", a->ff,
                "Frame field: lbfgs (default: the projected field improved by L-BFGS on the frames), sweeps (by local "
                "energy-lowering sweeps) or linear (the projected linear solution)");
  c->add_option("--quad-max-fold", a->quad_max_fold,
                "Section 3.3 filter: a quad chart folding by more than DEG (between the normals of the triangles of "
                "either diagonal) is painted as triangles (default 180: off)");
  c->add_option("--quad-min-angle", a->quad_min_angle,
                "Section 3.3 filter: a quad chart with a corner angle outside [DEG, 180-DEG] is painted as triangles "
                "(default 0: off)");
  c->add_option("--hex-min-dihedral", a->hex_min_dihedral,
                "Section 4 filter: hexes with a dihedral angle outside [DEG, 180-DEG] are dropped (default 0: off)");
  c->add_option(
      "--push", a->push,
      "Section 4: the outer hexes stretched towards the boundary in small steps (the void between them and "
      "the boundary thinner, more of the volume in hexes), or 'off'. A hex at scaled Jacobian 0.95 or more stays "
      "there, except that some may fall to FLOOR (default 0.7) as long as 60% of all the hexes stay at 0.95 or "
      "more; a hex below 0.95 loses at most 0.15, and none falls below 0.5");
  c->add_option("--feature-angle", a->feature_angle,
                "Frame field: boundary normals more than this many degrees apart at a vertex make it a sharp feature "
                "(default 60)");
  c->add_option("--ff-free-spread", a->ff_free_spread,
                "Frame field: a smooth boundary vertex whose triangles' normals spread more than DEG from their mean "
                "is left free instead of aligned to its normal (default 10; 0 aligns every one)");
  c->add_option("--patch-angle", a->patch_angle,
                "Integer-grid maps (ff, global): boundary triangles whose normal is within DEG of a grid axis lie on "
                "one isovalue (default 30)");
  c->add_option("--patch-completion", a->patch_completion,
                "Integer-grid maps (ff, global): a free boundary triangle next to a patch joins it, so that unit "
                "squares the patch covers in part become quads, when its normal is within DEG of the patch's axis "
                "(default 45; 0: off)");
  c->add_option(
      "--patch-inset", a->patch_inset,
      "Integer-grid maps (ff, global): those isovalues lie F cells beyond an integer on the outward side, in "
      "[0, 0.5) (default 0: on integers, so boundary cells may become boundary quads; an inset keeps them whole "
      "and inside, a thin layer of tets between them and the input boundary)");
  c->add_option("--seams", a->seams,
                "Frame-aligned map: 'glue' (default: seams glued by integer grid maps, so hexes cross "
                "them) or 'cut' (seams left cut and invalid)");
  c->add_option("--save-param", a->save_param,
                "Write the parameterization used (docs/formats.md), to read back with --param");
  c->add_option("--report", a->report, "Write a JSON report");
  c->add_option("--html", a->html,
                "Write the report as one self-contained HTML page (summary, stage times, quality histograms, "
                "auto's candidates, a 3D view with a clipping plane)");
  c->add_option("--fill", a->fill,
                "How the void is filled: 'recombine' (default; section 6.1: points on the local hex grid inside the "
                "void, TetGen, then hexes recombined from its tets; with --conforming they get pyramids like the "
                "extracted hexes) or 'tetgen' (TetGen's tets only)");
  c->add_flag("--conforming", a->conforming, "Pyramids on the hex faces of the void, so that every face matches");
  c->add_flag("--no-untangle", a->no_untangle,
              "Integer-grid maps (ff, global): keep the last least-squares fit as it is (default: the tets it "
              "inverts, and those around them, are untangled by a foldover-free energy)");
  c->add_flag("--no-void-optimise", a->no_void_optimise,
              "Keep TetGen's tets of the void as they are (default: flips and smoothing raise their smallest "
              "dihedral angles; the void's boundary stays)");
  c->add_option("--tetgen-timeout", a->tetgen_seconds,
                "Wall-clock limit of each TetGen call, seconds (default 600; the void's fills: 30 s + 0.1 ms per tet, "
                "at most 600)")
      ->check(CLI::PositiveNumber)
      ->each([a](const std::string&) { a->tetgen_seconds_given = true; });
  c->add_option("--tetgen-memory", a->tetgen_memory_gib,
                "Memory limit of each TetGen call beyond what hexgap itself holds, GiB (default 8)")
      ->check(CLI::PositiveNumber);
  c->add_flag("-q,--quiet", g.quiet, "No progress on stderr");
  c->callback([a, &g, &run] { run = [a, &g] { return run_mesh(*a, g); }; });
}

}  // namespace hexgap::cli
