// hexgap surface-check SURFACE: is it a valid solid boundary? Exact.
#include <cstdio>

#include "robust/self_intersection.h"
#include "robust/surface_topology.h"
#include "tools/cli/commands.h"
#include "tools/cli/report.h"
#include "tools/io/mesh_io.h"

namespace hexgap::cli {
namespace {

struct SurfaceCheckArgs {
  std::string surface, report;
};

int run_surface_check(const SurfaceCheckArgs& a, const GlobalOptions& g) {
  auto s = io::read_surface(a.surface);
  if (!s) return bad_input(s.error().message);
  PolySurface& surf = s.value();
  SurfaceTopology topo = analyse_surface_topology(surf, 10);
  // The exact intersection test needs no topological precondition.
  std::vector<std::pair<Index, Index>> pairs, all = intersecting_facet_pairs(surf);
  std::vector<Index> unsound;
  for (auto [f, h] : all) {
    if (f == h)
      unsound.push_back(f);
    else
      pairs.emplace_back(f, h);
  }
  const bool valid = topo.is_solid_boundary() && all.empty();
  if (!g.quiet) {
    std::printf("%s: %zu facets (%zu triangles, %zu quads), %zu vertices\n", a.surface.c_str(), surf.facets.size(),
                surf.triangle_count(), surf.quad_count(), surf.points.size());
    std::printf("  closed: %s, 2-manifold: %s, consistently oriented: %s, components: %zu, Euler characteristic: %ld\n",
                topo.closed() ? "yes" : "no", topo.manifold() ? "yes" : "no", topo.oriented() ? "yes" : "no",
                topo.components, topo.euler_characteristic);
    std::printf("  intersecting facet pairs: %zu", pairs.size());
    if (!pairs.empty()) std::printf(" (e.g. facets %d and %d)", pairs[0].first, pairs[0].second);
    std::printf("\n");
    if (!unsound.empty())
      std::printf("  unsound facets (degenerate, or a quad folding onto itself): %zu (e.g. facet %d)\n", unsound.size(),
                  unsound[0]);
    for (const auto& p : topo.problems) std::printf("  problem: %s\n", p.c_str());
    std::printf("verdict: %s\n", valid ? "valid solid boundary" : "NOT a valid solid boundary");
  }
  if (!a.report.empty()) {
    nlohmann::json jp = nlohmann::json::array();
    for (auto [f, h] : pairs) jp.push_back({f, h});
    nlohmann::json j = {{"surface", a.surface},
                        {"valid", valid},
                        {"closed", topo.closed()},
                        {"manifold", topo.manifold()},
                        {"oriented", topo.oriented()},
                        {"components", topo.components},
                        {"euler_characteristic", topo.euler_characteristic},
                        {"degenerate_facets", topo.degenerate_facets},
                        {"duplicated_facets", topo.duplicated_facets},
                        {"unsound_facets", unsound},
                        {"intersecting_pairs", pairs.size()},
                        {"pairs", jp},
                        {"problems", topo.problems}};
    Status st = write_json(j, a.report);
    if (!st) return bad_input(st.error().message);
  }
  return valid ? kOk : kInvalid;
}

}  // namespace

void add_surface_check_command(CLI::App& app, GlobalOptions& g, std::function<int()>& run) {
  auto a = std::make_shared<SurfaceCheckArgs>();
  CLI::App* c = app.add_subcommand("surface-check",
                                   "Check that a surface is a closed, oriented, self-intersection-free 2-manifold");
  c->add_option("surface", a->surface, "Surface (.obj .off .stl .ply)")->required();
  c->add_option("--report", a->report, "Write a JSON report");
  c->add_flag("-q,--quiet", g.quiet, "Print nothing");
  c->callback([a, &g, &run] { run = [a, &g] { return run_surface_check(*a, g); }; });
}

}  // namespace hexgap::cli
