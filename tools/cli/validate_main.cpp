// hexgap-validate: the validator alone, linked against kernel, robust and io
// only (never the algorithms it judges). Same options and exit codes as
// `hexgap validate`.
#include <algorithm>
#include <iostream>

#include "tools/cli/commands.h"

namespace hexgap::cli {
int bad_input(const std::string& message) {
  std::cerr << "hexgap-validate: error: " << message << "\n";
  return kBadInput;
}
}  // namespace hexgap::cli

int main(int argc, char** argv) {
  using namespace hexgap::cli;
  CLI::App app{"hexgap-validate: exact checks of a hex-dominant mesh (see hexgap validate --help)", "hexgap-validate"};
  app.require_subcommand(0, 1);
  GlobalOptions global;
  std::function<int()> run;
  add_validate_command(app, global, run);
  // Accept both "hexgap-validate validate MESH ..." and "hexgap-validate MESH ...".
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || (args[0] != "validate" && args[0] != "--help" && args[0] != "-h"))
    args.insert(args.begin(), "validate");
  std::reverse(args.begin(), args.end());
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return bad_input(std::string(e.what()) + " (see hexgap-validate --help)");
  }
  return run_command(run, "hexgap-validate");
}
