// hexgap validate MESH: exact checks of any hex-dominant mesh (basic set; see
// robust/cell_mesh_checks.h). Links kernel, robust and io only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "kernel/exact_volume.h"
#include "robust/cell_mesh_checks.h"
#include "robust/hausdorff.h"
#include "robust/quality_checks.h"
#include "robust/surface_topology.h"
#include "tools/cli/commands.h"
#include "tools/cli/report.h"
#include "tools/io/mesh_io.h"

namespace hexgap::cli {
namespace {

struct ValidateArgs {
  std::string mesh, surface, report;
  double hausdorff = -1;
  bool allow_hybrid = false;
  bool strict = false;  // the quality checks fail the mesh too
  double volume_tolerance = 1e-6;
};

bool verdict(const ValidateArgs& a, const CellMeshValidation& v, const std::vector<CheckResult>& quality) {
  return v.valid() &&
         (!a.strict || std::all_of(quality.begin(), quality.end(), [](const CheckResult& c) { return c.passed; }));
}

// The certified Hausdorff check against the reference surface: pass only
// when proven, fail only when a violation is proven.
CheckResult hausdorff_check(const CellMeshValidation& v, const PolySurface& reference, double eps,
                            std::string& verdict) {
  HausdorffCertificate cert = certify_hausdorff(v.boundary, reference, eps);
  CheckResult h("boundary.hausdorff", "symmetric Hausdorff distance to the reference surface <= " +
                                          std::to_string(eps) + " (certified: pass, fail or inconclusive)");
  if (!cert.certified) {
    h.passed = false;
    h.count = cert.far_facets_a.size() + cert.far_facets_b.size();
    const Vec3& q = cert.violation_point;
    h.examples.push_back(cert.violation_proven
                             ? "fail: point (" + std::to_string(q.x) + ", " + std::to_string(q.y) + ", " +
                                   std::to_string(q.z) + ") is proven farther than eps from the other surface"
                             : "inconclusive: " + std::to_string(h.count) + " facets could not be proven within eps");
  }
  verdict = cert.certified ? "pass" : (cert.violation_proven ? "fail" : "inconclusive");
  return h;
}

// With --surface: the volume equal to the reference's within the stated
// relative tolerance, and (with --hausdorff) the certified distance. An
// Error when the reference cannot be read or bounds no solid.
Status reference_checks(const ValidateArgs& a, CellMeshValidation& v, double& reference_volume,
                        std::string& hausdorff_verdict) {
  auto s = io::read_surface(a.surface);
  if (!s) return s.error();
  SurfaceTopology topo = analyse_surface_topology(s.value(), 1);
  if (!topo.is_solid_boundary())
    return Error{a.surface +
                 ": the reference surface does not bound a solid: " + (topo.problems.empty() ? "" : topo.problems[0])};
  CheckResult volume_check("volume.reference",
                           "total volume equals the reference surface's volume (relative tolerance " +
                               std::to_string(a.volume_tolerance) + ")");
  reference_volume = std::fabs(enclosed_volume(s.value().points, triangulate(s.value())));
  const double rel = std::fabs(v.total_volume - reference_volume) / std::max(reference_volume, 1e-300);
  if (!(rel <= a.volume_tolerance)) {
    volume_check.passed = false;
    volume_check.count = 1;
    volume_check.examples.push_back("mesh volume " + std::to_string(v.total_volume) + ", reference " +
                                    std::to_string(reference_volume));
  }
  v.checks.push_back(volume_check);
  if (a.hausdorff >= 0) v.checks.push_back(hausdorff_check(v, s.value(), a.hausdorff, hausdorff_verdict));
  return ok_status();
}

void print_check(const CheckResult& c, const char* failed) {
  std::printf("  %-28s %s", c.id.c_str(), c.passed ? "pass" : failed);
  if (!c.passed) std::printf(" (%zu): %s", c.count, c.examples.empty() ? "" : c.examples[0].c_str());
  std::printf("\n");
}

void print_validation(const ValidateArgs& a, const CellMesh& mesh, const CellMeshValidation& v,
                      const std::vector<CheckResult>& quality) {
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
  for (const auto& c : quality) print_check(c, a.strict ? "FAIL" : "warn");
  std::printf("verdict: %s\n", verdict(a, v, quality) ? "VALID" : "INVALID");
}

nlohmann::json check_list(const std::vector<CheckResult>& list, const char* failed) {
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& c : list)
    checks.push_back({{"id", c.id},
                      {"description", c.description},
                      {"verdict", c.passed ? "pass" : failed},
                      {"count", c.count},
                      {"examples", c.examples}});
  return checks;
}

nlohmann::json validation_report(const ValidateArgs& a, const CellMesh& mesh, const CellMeshValidation& v,
                                 const std::vector<CheckResult>& quality, double reference_volume,
                                 const std::string& hausdorff_verdict) {
  const nlohmann::json checks = check_list(v.checks, "fail");
  nlohmann::json j = {{"command", "validate"},
                      {"mesh", a.mesh},
                      {"valid", verdict(a, v, quality)},
                      {"strict", a.strict},
                      {"checks", checks},
                      {"quality_checks", check_list(quality, a.strict ? "fail" : "warn")},
                      {"summary", cell_summary(mesh)},
                      {"quality", v.finite_vertices ? quality_summary(mesh) : nlohmann::json::object()},
                      {"boundary",
                       {{"triangles", v.boundary_triangles},
                        {"quads", v.boundary_quads},
                        {"components", v.components},
                        {"euler_characteristic", v.boundary_euler_characteristic},
                        {"area", v.boundary_area},
                        {"quad_area_share", v.boundary_quad_area_share()},
                        {"hexes_on_boundary", v.hexes_on_boundary}}},
                      {"boundary_quad_area_share", v.boundary_quad_area_share()},
                      {"hexes_on_boundary", v.hexes_on_boundary},
                      {"hybrid_interfaces", v.hybrid_interfaces},
                      {"unreferenced_vertices", v.unreferenced_vertices},
                      {"hausdorff", hausdorff_verdict}};
  if (!a.surface.empty()) j["reference_volume"] = reference_volume;
  return j;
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
  ValidationOptions opt;
  opt.allow_hybrid = a.allow_hybrid;
  CellMeshValidation v = validate_cell_mesh(mesh, opt);
  double reference_volume = 0;
  std::string hausdorff_verdict =
      a.surface.empty() || a.hausdorff < 0 ? "not checked (needs --surface and --hausdorff)" : "";
  if (!a.surface.empty() && !v.finite_vertices) hausdorff_verdict = "not checked (a vertex is not finite)";
  if (!a.surface.empty() && v.finite_vertices) {
    if (Status st = reference_checks(a, v, reference_volume, hausdorff_verdict); !st)
      return bad_input(st.error().message);
  }
  const std::vector<CheckResult> quality = v.finite_vertices ? quality_checks(mesh) : std::vector<CheckResult>{};
  if (!g.quiet) print_validation(a, mesh, v, quality);
  if (!a.report.empty()) {
    Status st = write_json(validation_report(a, mesh, v, quality, reference_volume, hausdorff_verdict), a.report);
    if (!st) return bad_input(st.error().message);
  }
  return verdict(a, v, quality) ? kOk : kInvalid;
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
