// The loader's entry points: text -> YAML tree -> overrides -> reading -> map -> validation.

#include "scenario/loader.hpp"

#include <exception>

#include "base/files.hpp"
#include "reading.hpp"

namespace sim {

namespace {

using namespace detail;

Scenario loadTree(YAML::Node root, std::string_view file_label, const std::filesystem::path& base_dir,
                  std::span<const std::string> overrides, Diagnostics& diag) {
  Scenario scenario;
  scenario.name = std::filesystem::path(file_label).stem().string();
  scenario.source_path = std::string(file_label);
  if (!root.IsNull() && !root.IsMap()) {
    diag.fileError("a scenario must be a mapping of sections (world:, sheep:, ...), got " + nodeKind(root),
                   toPosition(root.Mark()));
    return scenario;
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const std::string& text : overrides) applyOverride(root, text, diag);
  readScenario(root, scenario, diag);
  resolveMap(scenario, base_dir, diag);
  for (Problem& p : validateScenario(scenario, &diag)) diag.error(p.key, std::move(p.message));
  return scenario;
}

}  // namespace

Scenario loadScenarioFromString(std::string_view yaml, std::string_view file_label,
                                const std::filesystem::path& base_dir, std::span<const std::string> overrides,
                                ScenarioLocator* locator) {
  Diagnostics diag{std::string(file_label)};
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& e) {
    diag.fileError("YAML syntax error: " + e.msg, toPosition(e.mark));
    if (locator != nullptr) *locator = diag.locator();
    throw ScenarioError(diag.take());
  }
  Scenario scenario = loadTree(root, file_label, base_dir, overrides, diag);
  if (locator != nullptr) *locator = diag.locator();
  if (!diag.empty()) throw ScenarioError(diag.take());
  return scenario;
}

Scenario loadScenario(const std::filesystem::path& file, std::span<const std::string> overrides,
                      ScenarioLocator* locator) {
  // Only a regular file of bounded size is read: a FIFO would block, /dev/zero never end.
  std::string text;
  try {
    text = base::readRegularFile(file);
  } catch (const std::exception& e) {
    if (locator != nullptr) *locator = ScenarioLocator(file.string());
    std::error_code ec;
    const bool missing = !std::filesystem::exists(file, ec);
    throw ScenarioError({{file.string(), 0, 0, "", missing ? "cannot read the scenario file" : e.what()}});
  }
  return loadScenarioFromString(text, file.string(), file.parent_path(), overrides, locator);
}

}  // namespace sim
