#include "algorithms/pipeline/mesh_pipeline.h"

#include <sys/resource.h>

#include <chrono>
#include <cmath>

#include "algorithms/fill/pyramids.h"
#include "algorithms/fill/tetgen_fill.h"
#include "algorithms/hexes/extract_hexes.h"
#include "algorithms/parameterization/axis_aligned.h"
#include "algorithms/tetrahedralize/tetgen_contained.h"
#include "algorithms/void/void_boundary.h"
#include "robust/cell_mesh_checks.h"
#include "kernel/exact_volume.h"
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
    struct rusage self{}, children{};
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

// TetGen settings from the options; the default target edge is 4% of the
// bounding-box diagonal of `points`.
TetgenOptions tetgen_options(const MeshOptions& options, const std::vector<Vec3>& points) {
  BoundingBox box;
  for (const Vec3& p : points) box.add(p);
  TetgenOptions to;
  to.max_edge = options.tet_size > 0 ? options.tet_size : box.diagonal() / 25.0;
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

// §4-§6 from a parameterization: hexes inside, the void filled by TetGen, the
// result checked by the validator; on any failure the baseline stays, with
// the reason in the notes (never a lost volume, never an invalid mesh).
void hex_dominant(MeshRun& run, const TetMesh& tets, const Parameterization& param, const MeshOptions& options,
                  StageClock& clock) {
  const PolySurface boundary = boundary_of(tets);
  HexExtraction ex = extract_hexes(tets, boundary, param);
  run.hex_stats = {ex.usable_tets, ex.charts, ex.candidates, ex.dropped_inverted, ex.dropped_shape, ex.dropped_boundary,
                   ex.dropped_conflict, ex.hexes.size(), ex.rounds, ex.round_bound};
  clock.finish("extract hexes (section 4)");
  auto baseline = [&](const std::string& why) {
    run.notes.push_back(why + ": the output is the tetrahedral baseline, 0% of the volume in hexes");
  };
  if (ex.hexes.empty()) return baseline("the parameterization yields no valid hex strictly inside the boundary");
  VoidBoundary v = void_boundary(boundary, ex);
  clock.finish("void boundary (section 5)");
  const TetgenOptions to = tetgen_options(options, boundary.points);
  PyramidLayer layer;
  if (options.conforming) {
    layer = add_pyramids(v);
    v = layer.void_surface;
    clock.finish("pyramids (--conforming)");
  }
  auto filled = fill_void(v, ex, boundary, to, options.conforming ? &layer.pyramids : nullptr);
  clock.finish("fill the void (TetGen, section 6)");
  if (!filled) return baseline(filled.error().message);
  ValidationOptions vo;
  vo.allow_hybrid = filled.value().hybrid_interfaces > 0;  // the documented interface, and only if present
  CellMeshValidation check = validate_cell_mesh(filled.value().mesh, vo);
  // Volume invariant: void tets + hexes (as polyhedra with the interface
  // triangles TetGen kept) = the input volume, up to floating summation.
  const double total = filled.value().void_volume + filled.value().hex_volume;
  const double rel = std::fabs(total - run.input_volume) / std::max(std::fabs(run.input_volume), 1e-300);
  if (!check.valid() || !(rel <= 1e-9)) {
    std::string failed;
    for (const auto& c : check.checks)
      if (!c.passed) failed += " " + c.id;
    return baseline("internal: the hex-dominant mesh failed its own validation (" + (failed.empty() ? "volume" : failed) + ")");
  }
  run.mesh = std::move(filled.value().mesh);
  run.output_volume = total;
  run.hybrid_interfaces = filled.value().hybrid_interfaces;
  run.interface_warp_volume = filled.value().interface_warp_volume;
  if (options.conforming)
    run.notes.push_back("--conforming: " + std::to_string(filled.value().pyramids) + " pyramids on the hex faces of the void; " +
                        std::to_string(filled.value().hybrid_interfaces) + " quads left hybrid (no safe pyramid)");
  run.notes.push_back("hexes from the parameterization (charts glued across grid-map transitions; hexes touching the "
                      "input boundary are dropped until the quad-dominant boundary of section 3 exists); " +
                      std::to_string(filled.value().hybrid_interfaces) + " hex quads face two void triangles (hybrid interface; "
                      "volume between their two triangulations " + std::to_string(run.interface_warp_volume) + ")");
  clock.finish("validate");
}

// The guaranteed output: the checked tet mesh. The hex stages replace it only
// with a mesh that passed their own validation.
void finish_baseline(MeshRun& run, const TetMesh& tets) {
  run.mesh = cell_mesh_from_tets(tets, true);
  run.output_volume = tet_mesh_volume(tets);
}

const char* kNoParameterization =
    "no parameterization (--param FILE for a tet mesh, or --param axis): the output is the guaranteed tetrahedral "
    "baseline, 0% of the volume in hexes";

}  // namespace

Result<MeshRun> mesh_surface(PolySurface surface, const std::string& source, const MeshOptions& options,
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
  const TetgenOptions to = tetgen_options(options, surface.points);
  run.tet_size_used = to.max_edge;
  auto tg = tetrahedralize_surface(surface, to);
  if (!tg) return Error{source + ": tetrahedralization failed: " + tg.error().message};
  run.tetgen_switches = tg.value().switches;
  TetMesh tets = std::move(tg.value().mesh);
  clock.finish("tetrahedralize (TetGen)");

  auto tcheck = check_and_normalise_tet_mesh(tets, source + " (tetrahedralized)");
  if (!tcheck) return Error{"internal: TetGen's output failed the tet-mesh checks: " + tcheck.error().message};
  clock.finish("check tet mesh");
  finish_baseline(run, tets);
  if (options.axis_parameterization) {
    const double h = options.hex_size > 0 ? options.hex_size : box.diagonal() / 20.0;  // the surface's box
    run.hex_size_used = h;
    run.parameterization_used = true;
    run.notes.push_back("parameterization: axis-aligned, hex edge " + std::to_string(h) +
                        " (analytic; the frame-field parameterization is not implemented yet)");
    Parameterization p = axis_aligned_parameterization(tets, h);
    hex_dominant(run, tets, p, options, clock);
  } else {
    run.notes.push_back(kNoParameterization);
  }
  clock.finish("assemble");
  return run;
}

Result<MeshRun> mesh_tet_mesh(TetMesh tets, const std::string& source, const MeshOptions& options,
                              const Parameterization* param, const ProgressFn& progress) {
  MeshRun run;
  StageClock clock(run, progress);
  clock.start();
  auto check = check_and_normalise_tet_mesh(tets, source);
  if (!check) return check.error();
  for (const auto& w : check.value().warnings) run.notes.push_back(source + ": " + w);
  run.input_volume = tet_mesh_volume(tets);
  clock.finish("check input tet mesh");
  finish_baseline(run, tets);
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
      hex_dominant(run, tets, flipped, options, clock);
    } else {
      hex_dominant(run, tets, *param, options, clock);
    }
  } else {
    run.notes.push_back(kNoParameterization);
  }
  clock.finish("assemble");
  return run;
}

}  // namespace hexgap
