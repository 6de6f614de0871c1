// hexgap: robustness-first hex-dominant meshing. Exceptions stop here and
// become exit codes (tier 3 of the error model).
#include <iostream>

#include "tools/cli/commands.h"

#ifndef HEXGAP_VERSION
#define HEXGAP_VERSION "dev"
#endif

namespace hexgap::cli {
int bad_input(const std::string& message) {
  std::cerr << "hexgap: error: " << message << "\n";
  return kBadInput;
}

int failed(const Error& error) {
  std::cerr << "hexgap: error: " << error.message << "\n";
  return error.kind == Error::Kind::Internal ? kInternal : kBadInput;
}
}  // namespace hexgap::cli

int main(int argc, char** argv) {
  using namespace hexgap::cli;
  CLI::App app{"hexgap " HEXGAP_VERSION
               " - robustness-first hex-dominant meshing (Ray, Sokolov et al., 'Mind the gap!', 2018).\n"
               "Licensed AGPL-3.0-or-later.\n\n"
               "Examples:\n"
               "  hexgap mesh                         mesh the built-in part, write builtin_part.mesh\n"
               "  hexgap mesh part.obj -o part.vtu    mesh a closed surface (OBJ/OFF/STL/PLY)\n"
               "  hexgap mesh tets.vtk -o out.mesh --param p.txt --report r.json\n"
               "  hexgap validate out.mesh --report v.json\n"
               "  hexgap stats out.msh\n"
               "  hexgap surface-check part.stl\n"
               "  hexgap report r.json -o r.html --mesh out.mesh\n\n"
               "Exit codes: 0 success/valid, 1 internal failure, 2 bad input or arguments, 3 invalid mesh.",
               "hexgap"};
  app.set_version_flag("--version", std::string("hexgap ") + HEXGAP_VERSION);
  app.require_subcommand(1);
  GlobalOptions global;
  std::function<int()> run;
  add_mesh_command(app, global, run);
  add_validate_command(app, global, run);
  add_stats_command(app, global, run);
  add_surface_check_command(app, global, run);
  add_report_command(app, global, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return bad_input(std::string(e.what()) + " (see hexgap --help)");
  }
  return run_command(run, "hexgap");
}
