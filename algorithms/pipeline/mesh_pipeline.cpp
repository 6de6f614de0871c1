#include "algorithms/pipeline/mesh_pipeline.h"

#include <sys/resource.h>

#include <chrono>

#include "algorithms/tetrahedralize/tetgen_contained.h"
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

void finish_baseline(MeshRun& run, const TetMesh& tets) {
  run.mesh = cell_mesh_from_tets(tets, true);
  run.output_volume = tet_mesh_volume(tets);
  run.notes.push_back("hex extraction (paper sections 3-6) is not implemented yet: the output is the guaranteed "
                      "tetrahedral baseline, 0% of the volume in hexes");
}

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
  TetgenOptions to;
  to.max_edge = options.tet_size > 0 ? options.tet_size : box.diagonal() / 25.0;
  to.radius_edge = options.radius_edge;
  to.limits = options.limits;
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
  clock.finish("assemble");
  return run;
}

Result<MeshRun> mesh_tet_mesh(TetMesh tets, const std::string& source, const MeshOptions& options,
                              const Parameterization* param, const ProgressFn& progress) {
  (void)options;
  MeshRun run;
  StageClock clock(run, progress);
  clock.start();
  const std::size_t points_before = tets.points.size();
  auto check = check_and_normalise_tet_mesh(tets, source);
  if (!check) return check.error();
  for (const auto& w : check.value().warnings) run.notes.push_back(source + ": " + w);
  run.input_volume = tet_mesh_volume(tets);
  clock.finish("check input tet mesh");
  if (param) {
    if (param->size() != tets.tets.size())
      return Error{"the parameterization has " + std::to_string(param->size()) + " tets, the mesh " +
                   std::to_string(tets.tets.size())};
    if (check.value().reoriented || tets.points.size() != points_before)
      run.notes.push_back("the mesh was normalised (re-oriented or compacted): the parameterization still refers to tets by index");
    run.parameterization_used = true;
    run.notes.push_back("parameterization read and matched to the " + std::to_string(param->size()) + " tets");
  }
  finish_baseline(run, tets);
  clock.finish("assemble");
  return run;
}

}  // namespace hexgap
