#include "scenario_input.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "base/files.hpp"
#include "scenario/loader.hpp"

namespace herdsim::app {

std::optional<LoadedScenario> loadScenarioOrReport(const std::string& file,
                                                   const std::vector<std::string>& overrides) {
  sim::ScenarioLocator locator;
  try {
    // A FIFO would block the loader for ever, /dev/zero fill memory, a directory read as an
    // empty scenario (all defaults): refuse anything but a regular file of sane size. (A
    // missing file is the loader's to report.)
    std::error_code ec;
    if (std::filesystem::exists(file, ec)) base::checkRegularFile(file);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return std::nullopt;
  }
  try {
    LoadedScenario loaded;
    loaded.scenario = sim::loadScenario(file, overrides, &locator);
    loaded.world = std::make_unique<sim::World>(loaded.scenario);
    return loaded;
  } catch (const sim::ScenarioError& e) {
    for (const sim::ScenarioIssue& issue : e.issues()) std::fprintf(stderr, "%s\n", issue.str().c_str());
  } catch (const sim::ProblemError& e) {
    // Placement and map problems carry their key: locate them like the loader's own.
    for (const sim::ScenarioIssue& issue : locator.locate(e.problems())) std::fprintf(stderr, "%s\n", issue.str().c_str());
  }
  return std::nullopt;
}

}  // namespace herdsim::app
