// The frame field's and the integer-grid map's quality on one model, at the
// pipeline's default sizes (not a timed test; the figures #19 asks for):
//   hexgap_bench_field_quality MODEL [--solve lbfgs|sweeps|linear] [--sweeps N] [--lbfgs N] [--free-spread DEG]
//   [--feature-angle DEG] [--patch-angle DEG] [--seams-cut]
// (the defaults are the pipeline's: L-BFGS, at most 1,000 iterations).
// MODEL is a closed surface (tetrahedralized as `hexgap mesh` does) or a
// tet mesh. Prints: tets; frame field seconds; singular edges, their length
// in bounding-box diagonals, how many touch the boundary; the p90 rotation
// between the frames of a boundary edge's two vertices; the energy; the map's
// seconds, seam faces glued, tets invalid, the share of the boundary's area
// lying on integer isovalues; the charts and hexes of an
// extraction against the input boundary.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "algorithms/frame_field/frame_field.h"
#include "algorithms/hexes/extract_hexes.h"
#include "algorithms/parameterization/frame_aligned.h"
#include "algorithms/parameterization/transitions.h"
#include "algorithms/pipeline/mesh_options.h"
#include "kernel/cells.h"
#include "kernel/exact_volume.h"
#include "robust/surface_checks.h"
#include "robust/tet_mesh_checks.h"
#include "tools/io/mesh_io.h"

namespace {
using namespace hexgap;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

long peak_mib() {
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

Result<TetMesh> model_tets(const std::string& path) {
  if (io::is_surface_format(path)) {
    auto s = io::read_surface(path);
    if (!s) return s.error();
    PolySurface surface = std::move(s).value();
    auto check = check_and_normalise_surface(surface, path);
    if (!check) return check.error();
    BoundingBox box;
    for (const Vec3& p : surface.points) box.add(p);
    MeshOptions o;
    o.hex_size = default_hex_size(enclosed_volume(surface.points, triangulate(surface)), box.diagonal());
    auto tg = tetrahedralize_surface(surface, tetgen_options(o, surface.points));
    if (!tg) return tg.error();
    return std::move(tg.value().mesh);
  }
  auto t = io::read_tet_mesh(path);
  if (!t) return t.error();
  TetMesh tets = std::move(t).value();
  auto check = check_and_normalise_tet_mesh(tets, path);
  if (!check) return check.error();
  return tets;
}

PolySurface boundary_of(const TetMesh& tets) {
  PolySurface b;
  b.points = tets.points;
  for (const auto& t : tet_boundary_triangles(tets)) b.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
  return b;
}

void report_field(const TetMesh& m, const FrameField& f) {
  // How far each boundary vertex's frame is from having an axis along the
  // normal of an incident triangle (degrees).
  std::vector<double> misalign;
  for (const auto& t : tet_boundary_triangles(m)) {
    const Vec3 n = cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
    const double len = norm(n);
    if (!(len > 0)) continue;
    for (Index v : t) {
      double best = 0;
      for (const Vec3& a : f.vertex_frames[v]) best = std::max(best, std::fabs(dot(a, n)) / len);
      misalign.push_back(std::acos(std::min(1.0, best)) * 180 / M_PI);
    }
  }
  std::sort(misalign.begin(), misalign.end());
  std::printf("normal misalignment p50 %.1f p90 %.1f degrees; free boundary vertices %zu\n",
              misalign.empty() ? 0 : misalign[misalign.size() / 2],
              misalign.empty() ? 0 : misalign[misalign.size() * 9 / 10], f.free_boundary_vertices);
  std::printf(
      "singular edges %zu (%.2f diagonals, %zu touch the boundary); boundary edge rotation p90 %.1f degrees; "
      "energy %.4g\n",
      f.singular_edges.size(), f.singular_length_diagonals, f.singular_edges_on_boundary,
      f.boundary_rotation_p90_degrees, f.energy);
}

// The share of the boundary's area whose triangles lie on one integer
// isovalue of a coordinate (a boundary patch of the map).
double isovalue_area_share(const TetMesh& m, const Parameterization& p) {
  const auto nb = tet_face_neighbors(m);
  const auto& topo = topology(CellType::Tet);
  double all = 0, on = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int face = 0; face < 4; ++face) {
      if (nb[t][face] != kNone) continue;
      const auto& fv = topo.faces[face].v;
      const Vec3 a = m.points[m.tets[t][fv[0]]], b = m.points[m.tets[t][fv[1]]], c = m.points[m.tets[t][fv[2]]];
      const double area = 0.5 * norm(cross(b - a, c - a));
      all += area;
      for (int k = 0; k < 3; ++k) {
        const double x = p.corners[t][fv[0]][k];
        if (x == std::round(x) && p.corners[t][fv[1]][k] == x && p.corners[t][fv[2]][k] == x) {
          on += area;
          break;
        }
      }
    }
  return all > 0 ? on / all : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: %s MODEL [--solve lbfgs|sweeps|linear] [--sweeps N] [--lbfgs N] [--free-spread DEG] "
                 "[--feature-angle DEG] [--patch-angle DEG] [--seams-cut]\n",
                 argv[0]);
    return 2;
  }
  FrameFieldOptions fo;
  FrameAlignedOptions pa;
  fo.lbfgs_iterations = 1000;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--solve") && i + 1 < argc) {
      const std::string solve = argv[++i];
      fo.nonlinear = solve == "sweeps";
      fo.lbfgs_iterations = solve == "lbfgs" ? 1000 : 0;
    } else if (!std::strcmp(argv[i], "--sweeps") && i + 1 < argc)
      fo.nonlinear_sweeps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--feature-angle") && i + 1 < argc)
      fo.feature_angle_degrees = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--seams-cut"))
      pa.glue_seams = false;
    else if (!std::strcmp(argv[i], "--patch-angle") && i + 1 < argc)
      pa.patch_angle_degrees = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--lbfgs") && i + 1 < argc)
      fo.lbfgs_iterations = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--free-spread") && i + 1 < argc)
      fo.free_spread_degrees = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  auto tets = model_tets(argv[1]);
  if (!tets) {
    std::fprintf(stderr, "%s\n", tets.error().message.c_str());
    return 1;
  }
  const TetMesh& m = tets.value();
  BoundingBox box;
  for (const Vec3& p : m.points) box.add(p);
  const double h = default_hex_size(tet_mesh_volume(m), box.diagonal());
  std::printf("%s: %zu tets, hex edge %.4g\n", argv[1], m.tets.size(), h);
  auto t0 = std::chrono::steady_clock::now();
  const FrameField f = compute_frame_field(m, fo);
  std::printf("frame field %.2f s (%zu CG iterations, %zu sweeps, %zu L-BFGS iterations, energy %.1f relaxed): ",
              seconds_since(t0), f.solver_iterations, f.nonlinear_sweeps_done, f.lbfgs_iterations_done,
              f.relaxed_energy);
  report_field(m, f);
  std::printf("peak after the frame field %ld MiB\n", peak_mib());
  t0 = std::chrono::steady_clock::now();
  FrameAlignedStats st;
  const Parameterization p = frame_aligned_parameterization(m, f, h, pa, &st);
  std::printf("map %.2f s: %zu of %zu seam faces glued (%.1f%%), %zu tets invalid (%.2f%%)", seconds_since(t0),
              st.seams_glued, st.seam_faces,
              st.seam_faces ? 100.0 * double(st.seams_glued) / double(st.seam_faces) : 100.0, st.invalid_tets,
              100.0 * double(st.invalid_tets) / double(m.tets.size()));
  std::printf("; %zu matching failures, distortion median %.2f max %.3g, %zu patches\n", st.matching_failures,
              st.distortion_median, st.distortion_max, st.patches);
  std::printf("boundary area on integer isovalues %.1f%%\n", 100 * isovalue_area_share(m, p));
  t0 = std::chrono::steady_clock::now();
  const Transitions tr = compute_transitions(m, p);
  const HexExtraction ex = extract_hexes(m, boundary_of(m), p, {}, {}, &tr);
  CellMesh cells;
  cells.points = ex.points;
  for (const auto& hx : ex.hexes) cells.add_cell(CellType::Hex, hx.data(), 1);
  double hex_volume = 0;
  for (std::size_t i = 0; i < ex.hexes.size(); ++i) hex_volume += cell_volume(cells, CellType::Hex, i);
  std::printf("extraction %.2f s: %zu charts, %zu hexes, %.1f%% of the volume\n", seconds_since(t0), ex.charts,
              ex.hexes.size(), 100 * hex_volume / tet_mesh_volume(m));
  std::printf("peak %ld MiB\n", peak_mib());
  return 0;
}
