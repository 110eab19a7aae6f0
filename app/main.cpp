// herdsim: command-line entry point. Each subcommand lives in its own cmd_<name>.cpp and
// registers itself here; a subcommand's callback sets the process exit code.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"herdsim: physics-based multi-robot shepherding simulator"};
  app.set_version_flag("--version", std::string("herdsim ") + HERDSIM_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;
  herdsim::app::registerCommands(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "herdsim: %s\n", e.what());
    return 1;
  }
  return exit_code;
}
