// `herdsim validate FILE [--set k=v]...`: every check a run would make, without running.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "scenario_input.hpp"
#include "scenario/loader.hpp"
#include "sim/world.hpp"

namespace herdsim::app {

void registerValidate(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("validate", "Check a scenario file (and overrides) without running it");
  struct Args {
    std::string file;
    std::vector<std::string> sets;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FILE", args->file, "Scenario YAML file")->required();
  cmd->add_option("--set", args->sets, "Override a key: --set sheep.count=200 (repeatable)")->allow_extra_args(false);
  cmd->callback([args, &exit_code] {
    // Placement (robots inside obstacles, more sheep than fit) and the map image are
    // checked by building the world; nothing is stepped.
    if (!loadScenarioOrReport(args->file, args->sets)) {
      exit_code = 1;
      return;
    }
    std::printf("ok\n");
    exit_code = 0;
  });
}

}  // namespace herdsim::app
