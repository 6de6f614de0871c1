#include "tools/cli/validation.h"

#include <algorithm>
#include <cmath>

#include "kernel/exact_volume.h"
#include "robust/hausdorff.h"
#include "robust/quality_checks.h"
#include "robust/surface_topology.h"
#include "tools/cli/report.h"
#include "tools/io/mesh_io.h"

namespace hexgap::cli {
namespace {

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

}  // namespace

bool verdict(const ValidateArgs& a, const ValidationRun& run) {
  return run.v.valid() && (!a.strict || std::all_of(run.quality.begin(), run.quality.end(),
                                                    [](const CheckResult& c) { return c.passed; }));
}

Result<ValidationRun> run_validation(const ValidateArgs& a, const CellMesh& mesh) {
  ValidationOptions opt;
  opt.allow_hybrid = a.allow_hybrid;
  ValidationRun run;
  run.v = validate_cell_mesh(mesh, opt);
  run.hausdorff_verdict = a.surface.empty() || a.hausdorff < 0 ? "not checked (needs --surface and --hausdorff)" : "";
  if (!a.surface.empty() && !run.v.finite_vertices) run.hausdorff_verdict = "not checked (a vertex is not finite)";
  if (!a.surface.empty() && run.v.finite_vertices) {
    if (Status st = reference_checks(a, run.v, run.reference_volume, run.hausdorff_verdict); !st) return st.error();
  }
  if (run.v.finite_vertices) run.quality = quality_checks(mesh);
  return run;
}

nlohmann::json validation_report(const ValidateArgs& a, const CellMesh& mesh, const ValidationRun& run) {
  const CellMeshValidation& v = run.v;
  const std::vector<CheckResult>& quality = run.quality;
  const nlohmann::json checks = check_list(v.checks, "fail");
  nlohmann::json j = {{"command", "validate"},
                      {"mesh", a.mesh},
                      {"valid", verdict(a, run)},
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
                      {"hausdorff", run.hausdorff_verdict}};
  if (!a.surface.empty()) j["reference_volume"] = run.reference_volume;
  return j;
}

}  // namespace hexgap::cli
