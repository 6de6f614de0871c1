#include "algorithms/pipeline/mesh_pipeline.h"

#include <cmath>
#include <utility>

#include "algorithms/pipeline/auto_parameterization.h"
#include "algorithms/pipeline/hex_dominant.h"
#include "algorithms/pipeline/parameterization_sources.h"
#include "algorithms/tetrahedralize/tetgen_contained.h"
#include "kernel/exact_volume.h"
#include "robust/surface_checks.h"
#include "robust/tet_mesh_checks.h"

namespace hexgap {
namespace {

// The guaranteed output: the checked tet mesh. The hex stages replace it only
// with a mesh that passed their own validation.
void finish_baseline(MeshRun& run, const TetMesh& tets) {
  run.mesh = cell_mesh_from_tets(tets, true);
  run.output_volume = tet_mesh_volume(tets);
  run.boundary_volume = run.output_volume;
  run.hausdorff_used = 0;
  run.shares = {};  // no hex, and a boundary of triangles
}

// The report's feature-curve measure, within the output boundary's certified
// bound (or a millionth of the diagonal when the boundary is the input's).
void measure_feature_alignment(MeshRun& run, const TetMesh& tets, const MeshOptions& options) {
  BoundingBox box;
  for (const Vec3& p : tets.points) box.add(p);
  const double tolerance = std::max(run.hausdorff_used, 1e-6 * box.diagonal());
  run.feature_alignment = feature_alignment(tets, run.mesh, options.feature_angle_degrees, tolerance);
  const FeatureAlignment& f = run.feature_alignment;
  if (f.curves == 0) return;
  run.events.push_back({EventKind::FeatureCurves,
                        {{"tagged", f.tagged ? 1.0 : 0.0},
                         {"curves_followed", double(f.curves_followed)},
                         {"curves", double(f.curves)},
                         {"length_followed_percent", f.length > 0 ? 100 * f.length_followed / f.length : 0.0}}});
}

// `options` with the default hex edge filled in (and an event saying so)
// when none was given.
MeshOptions with_hex_size(const MeshOptions& options, double volume, double diagonal, MeshRun& run) {
  MeshOptions o = options;
  if (o.hex_size > 0) return o;
  o.hex_size = default_hex_size(volume, diagonal);
  run.hex_size_used = o.hex_size;
  if (o.hex_size > kMinDefaultHexSize * diagonal)
    run.events.push_back(
        {EventKind::DefaultHexSize,
         {{"hex_size", o.hex_size}, {"cubes", kDefaultCells}, {"percent_of_diagonal", 100 * o.hex_size / diagonal}}});
  else
    run.events.push_back(
        {EventKind::DefaultHexSizeFloor,
         {{"hex_size", o.hex_size}, {"floor_percent", 100 * kMinDefaultHexSize}, {"cubes", kDefaultCells}}});
  return o;
}

void input_warnings(MeshRun& run, const std::string& source, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) run.events.push_back({EventKind::InputWarning, {}, {source, w}});
}

// A given parameterization, its corners re-ordered when the input check
// flipped every tet (swapping corners 2 and 3: the map follows, corner k and
// the facet opposite it).
Parameterization given_parameterization(MeshRun& run, const Parameterization& param, bool reoriented) {
  if (!reoriented) return param;
  Parameterization flipped = param;
  for (std::size_t t = 0; t < flipped.size(); ++t) {
    std::swap(flipped.corners[t][2], flipped.corners[t][3]);
    std::swap(flipped.facet_valid[t][2], flipped.facet_valid[t][3]);
  }
  run.events.push_back({EventKind::ParameterizationReordered});
  return flipped;
}

// After the baseline: the hex stages the options ask for, then the measures.
void hex_stages(MeshRun& run, const TetMesh& tets, const MeshOptions& options, const ProgressFn& progress,
                StageClock& clock) {
  if (options.param_source != MeshOptions::ParamSource::None) {
    computed_hex_dominant(run, tets, options, progress, clock);
  } else {
    run.events.push_back({EventKind::NoParameterization});
  }
  measure_feature_alignment(run, tets, options);
  clock.finish("assemble");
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
  input_warnings(run, source, check.value().warnings);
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
  // Our own tets only: a given tet mesh is used as it is (its maps, read or
  // saved, belong to it).
  run.bridge_split = split_boundary_bridges(tets);
  clock.finish("split the edges bridging the boundary");

  auto tcheck = check_and_normalise_tet_mesh(tets, source + " (tetrahedralized)");
  if (!tcheck)
    return Error{"internal: TetGen's output failed the tet-mesh checks: " + tcheck.error().message,
                 Error::Kind::Internal};
  clock.finish("check tet mesh");
  finish_baseline(run, tets);
  hex_stages(run, tets, options, progress, clock);
  return run;
}

Result<MeshRun> mesh_tet_mesh(TetMesh tets, const std::string& source, const MeshOptions& given,
                              const Parameterization* param, const ProgressFn& progress) {
  MeshRun run;
  StageClock clock(run, progress);
  clock.start();
  auto check = check_and_normalise_tet_mesh(tets, source);
  if (!check) return check.error();
  input_warnings(run, source, check.value().warnings);
  run.input_volume = tet_mesh_volume(tets);
  BoundingBox box;
  for (const Vec3& p : tets.points) box.add(p);
  const MeshOptions options = param ? given : with_hex_size(given, run.input_volume, box.diagonal(), run);
  clock.finish("check input tet mesh");
  finish_baseline(run, tets);
  if (!param) {
    hex_stages(run, tets, options, progress, clock);
    return run;
  }
  if (param->size() != tets.tets.size())
    return Error{"the parameterization has " + std::to_string(param->size()) + " tets, the mesh " +
                 std::to_string(tets.tets.size())};
  run.parameterization_used = true;
  run.parameterization = given_parameterization(run, *param, check.value().reoriented);
  if (options.fill == MeshOptions::Fill::Recombine) frame_field_for_lattice(run, tets, options, clock);
  hex_dominant(run, tets, run.parameterization, options, clock);
  measure_feature_alignment(run, tets, options);
  clock.finish("assemble");
  return run;
}

}  // namespace hexgap
