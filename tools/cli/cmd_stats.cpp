// hexgap stats MESH: counts, volumes and shape quality of a volume mesh.
#include <algorithm>
#include <cstdio>

#include "kernel/quality.h"
#include "tools/cli/commands.h"
#include "tools/cli/report.h"
#include "tools/io/mesh_io.h"

namespace hexgap::cli {
namespace {

struct StatsArgs {
  std::string mesh, report;
};

int run_stats(const StatsArgs& a, const GlobalOptions& g) {
  auto m = io::read_cell_mesh(a.mesh);
  if (!m) return bad_input(m.error().message);
  const CellMesh& mesh = m.value();
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    CellType t = static_cast<CellType>(ti);
    for (std::size_t i = 0; i < mesh.block(t).size(); ++i)
      for (int k = 0; k < vertex_count(t); ++k) {
        Index v = mesh.cell(t, i)[k];
        if (v < 0 || v >= static_cast<Index>(mesh.points.size()))
          return bad_input(a.mesh + ": " + cell_type_name(t) + " " + std::to_string(i) +
                           " refers to a vertex out of range");
      }
  }
  nlohmann::json j = cell_summary(mesh);
  j["quality"] = quality_summary(mesh);
  BoundingBox box;
  for (const Vec3& p : mesh.points) box.add(p);
  if (!box.empty())
    j["bounding_box"] = {{"min", {box.min.x, box.min.y, box.min.z}}, {"max", {box.max.x, box.max.y, box.max.z}}};
  if (!g.quiet) std::printf("%s\n", j.dump(2).c_str());
  if (!a.report.empty()) {
    Status st = write_json(j, a.report);
    if (!st) return bad_input(st.error().message);
  }
  return kOk;
}

}  // namespace

void add_stats_command(CLI::App& app, GlobalOptions& g, std::function<int()>& run) {
  auto a = std::make_shared<StatsArgs>();
  CLI::App* c = app.add_subcommand("stats", "Print counts, volumes and quality of a volume mesh (JSON)");
  c->add_option("mesh", a->mesh, "Mesh (.mesh .msh .vtk .vtu .node/.ele)")->required();
  c->add_option("--report", a->report, "Also write the JSON to this file");
  c->add_flag("-q,--quiet", g.quiet, "Print nothing");
  c->callback([a, &g, &run] { run = [a, &g] { return run_stats(*a, g); }; });
}

}  // namespace hexgap::cli
