// hexgap validate MESH: exact checks of any hex-dominant mesh (basic set; see
// robust/cell_mesh_checks.h). Links kernel, robust and io only.
#include <cstdio>

#include "tools/cli/commands.h"
#include "tools/cli/report.h"
#include "tools/cli/validation.h"
#include "tools/io/mesh_io.h"

namespace hexgap::cli {
namespace {

void print_check(const CheckResult& c, const char* failed) {
  std::printf("  %-28s %s", c.id.c_str(), c.passed ? "pass" : failed);
  if (!c.passed) std::printf(" (%zu): %s", c.count, c.examples.empty() ? "" : c.examples[0].c_str());
  std::printf("\n");
}

void print_validation(const ValidateArgs& a, const CellMesh& mesh, const ValidationRun& run) {
  const CellMeshValidation& v = run.v;
  std::printf("%s: %zu tets, %zu pyramids, %zu prisms, %zu hexes, %zu vertices; volume %.9g\n", a.mesh.c_str(),
              v.cells_by_type[0], v.cells_by_type[1], v.cells_by_type[2], v.cells_by_type[3], mesh.points.size(),
              v.total_volume);
  std::printf("boundary: %zu triangles, %zu quads, %zu components, Euler characteristic %ld; %zu hybrid interfaces\n",
              v.boundary_triangles, v.boundary_quads, v.components, v.boundary_euler_characteristic,
              v.hybrid_interfaces);
  std::printf("boundary area in quads: %.1f%%; hexes with a face on the boundary: %zu\n",
              100.0 * v.boundary_quad_area_share(), v.hexes_on_boundary);
  if (v.unreferenced_vertices) std::printf("warning: %zu unreferenced vertices\n", v.unreferenced_vertices);
  for (const auto& c : v.checks) print_check(c, "FAIL");
  for (const auto& c : run.quality) print_check(c, a.strict ? "FAIL" : "warn");
  std::printf("verdict: %s\n", verdict(a, run) ? "VALID" : "INVALID");
}

int run_validate(const ValidateArgs& a, const GlobalOptions& g) {
  if (a.hausdorff >= 0 && a.surface.empty()) return bad_input("--hausdorff needs --surface (the reference surface)");
  // A syntactically fine file with a non-finite vertex is an invalid mesh
  // (vertices.finite, exit 3), not an unreadable one.
  io::CellMeshReadOptions read;
  read.allow_non_finite_points = true;
  auto m = io::read_cell_mesh(a.mesh, read);
  if (!m) return bad_input(m.error().message);
  const CellMesh& mesh = m.value();
  Result<ValidationRun> run = run_validation(a, mesh);
  if (!run) return bad_input(run.error().message);
  if (!g.quiet) print_validation(a, mesh, run.value());
  if (!a.report.empty()) {
    Status st = write_json(validation_report(a, mesh, run.value()), a.report);
    if (!st) return bad_input(st.error().message);
  }
  return verdict(a, run.value()) ? kOk : kInvalid;
}

}  // namespace

void add_validate_command(CLI::App& app, GlobalOptions& g, std::function<int()>& run) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* c = app.add_subcommand(
      "validate", "Check a volume mesh exactly: positive cells, matching faces, closed manifold boundary");
  c->add_option("mesh", a->mesh, "Mesh to check (.mesh .msh .vtk .vtu .node/.ele)")->required();
  c->add_option("--surface", a->surface, "Reference surface: the mesh volume must equal its volume");
  c->add_option("--hausdorff", a->hausdorff,
                "With --surface: certify the boundary's Hausdorff distance to it is <= EPS")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--volume-tolerance", a->volume_tolerance,
                "Relative tolerance of the volume comparison (default 1e-6)");
  c->add_option("--report", a->report, "Write a JSON report");
  c->add_flag("--allow-hybrid", a->allow_hybrid, "Accept hex quads matched by two tet triangles");
  c->add_flag("--strict", a->strict,
              "The quality checks (quality.*: what a solver would reject in a valid mesh) fail the mesh too");
  c->add_flag("-q,--quiet", g.quiet, "Print nothing; the exit code is the verdict");
  c->callback([a, &g, &run] { run = [a, &g] { return run_validate(*a, g); }; });
}

}  // namespace hexgap::cli
