// Time and memory of the frame field and the frame-aligned parameterization
// against the number of tets (not a timed test): one size per process, so
// the peak memory is this size's. Usage:
//   hexgap_bench_frame_field TET_EDGE_FRACTION
// meshes the built-in part with TetGen at that fraction of its bounding-box
// diagonal and prints: tets, frame field s, parameterization s, peak MiB.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "algorithms/frame_field/frame_field.h"
#include "algorithms/models/builtin_part.h"
#include "algorithms/parameterization/frame_aligned.h"
#include "algorithms/tetrahedralize/tetgen_contained.h"

int main(int argc, char** argv) {
  using namespace hexgap;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s TET_EDGE_FRACTION\n", argv[0]);
    return 2;
  }
  const double fraction = std::atof(argv[1]);
  if (!(fraction > 0)) return 2;
  const PolySurface part = make_block_with_hole();
  BoundingBox box;
  for (const Vec3& p : part.points) box.add(p);
  TetgenOptions to;
  to.max_edge = fraction * box.diagonal();
  to.limits.seconds = 3600;
  auto tg = tetrahedralize_surface(part, to);
  if (!tg) {
    std::fprintf(stderr, "%s\n", tg.error().message.c_str());
    return 1;
  }
  const TetMesh& m = tg.value().mesh;
  auto t0 = std::chrono::steady_clock::now();
  const FrameField f = compute_frame_field(m);
  auto t1 = std::chrono::steady_clock::now();
  FrameAlignedStats st;
  const Parameterization p = frame_aligned_parameterization(m, f, 2 * fraction * box.diagonal(), {}, &st);
  auto t2 = std::chrono::steady_clock::now();
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);
  std::printf(
      "%zu tets  frame field %.2f s (CG %zu iterations)  parameterization %.2f s (CG %zu iterations, %zu fits capped)  "
      "peak %ld MiB  (%zu singular edges, %zu seam faces)\n",
      m.tets.size(), std::chrono::duration<double>(t1 - t0).count(), f.solver_iterations,
      std::chrono::duration<double>(t2 - t1).count(), st.solver_iterations, st.unconverged_fits, u.ru_maxrss / 1024,
      f.singular_edges.size(), st.seam_faces);
  return p.size() == m.tets.size() ? 0 : 1;
}
