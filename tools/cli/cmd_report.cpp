// hexgap report RUN.json -o PAGE.html [--mesh MESH]: the HTML page of an
// existing `hexgap mesh --report` (with the 3D view when the mesh is given).
#include <fstream>
#include <sstream>

#include "tools/cli/commands.h"
#include "tools/cli/html_report.h"
#include "tools/io/mesh_io.h"

namespace hexgap::cli {
namespace {

struct ReportArgs {
  std::string report, output, mesh;
};

int run_report(const ReportArgs& a, const GlobalOptions& g) {
  std::ifstream in(a.report);
  if (!in) return bad_input(a.report + ": cannot open the file for reading");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json report = nlohmann::json::parse(text.str(), nullptr, false);
  if (report.is_discarded() || !report.is_object() || !report.contains("summary"))
    return bad_input(a.report + ": not a report of hexgap mesh (JSON with a summary expected)");
  nlohmann::json view;  // null: no 3D view
  if (!a.mesh.empty()) {
    auto m = io::read_cell_mesh(a.mesh);
    if (!m) return bad_input(m.error().message);
    view = view_of(m.value());
  }
  if (Status st = io::write_file_atomically(a.output, html_report(report, view)); !st)
    return bad_input(st.error().message);
  if (!g.quiet) std::fprintf(stderr, "[hexgap] wrote %s\n", a.output.c_str());
  return kOk;
}

}  // namespace

void add_report_command(CLI::App& app, GlobalOptions& g, std::function<int()>& run) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* c = app.add_subcommand("report", "Turn a `hexgap mesh --report` JSON into a self-contained HTML page");
  c->add_option("report", a->report, "The JSON report")->required();
  c->add_option("-o,--output", a->output, "The HTML page to write")->required();
  c->add_option("--mesh", a->mesh, "The run's output mesh, for the 3D view");
  c->add_flag("-q,--quiet", g.quiet, "Print nothing");
  c->callback([a, &g, &run] { run = [a, &g] { return run_report(*a, g); }; });
}

}  // namespace hexgap::cli
