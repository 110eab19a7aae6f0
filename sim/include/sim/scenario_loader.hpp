#pragma once
// Loading scenario files: YAML -> sim::Scenario, with every error reported at once.
//
// The schema is Scenario::describe() (see behaviors/describe.hpp): the loader walks it, so a
// field added to any config struct is loadable, overridable with `--set`, dumped, and listed in
// scenarios/README.md without touching this file. Nothing here exposes YAML: callers pass
// files, strings and `key.path=value` overrides, and get plain structs or a ScenarioError.
//
// Errors read `file:line:col: key.path: message` (line and column 1-based, from yaml-cpp's
// marks). A key the file does not set (a default that breaks a cross-field rule) points at the
// nearest enclosing key the file does set. An error in a value given by `--set k=v` reads
// `--set k=v: key.path: message`.

#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scenario.hpp"

namespace sim {

/// One problem found in a scenario.
struct ScenarioIssue {
  std::string file;     ///< file name, or "--set k=v" for an override
  int line = 0;         ///< 1-based; 0 when there is no position (missing file, override)
  int column = 0;       ///< 1-based; 0 when there is no position
  std::string key;      ///< full key path, e.g. "world.obstacles[2].radius"; may be empty
  std::string message;  ///< what is wrong, and what would be right
  /// `file:line:col: key: message` (parts without a value are left out).
  std::string str() const;
};

/// Thrown by the loader with every issue it found; what() is one issue per line.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<ScenarioIssue> issues);
  /// The issues, in file order as far as the loader could tell.
  const std::vector<ScenarioIssue>& issues() const { return issues_; }

 private:
  std::vector<ScenarioIssue> issues_;
};

/// Where each key of a loaded scenario is written, so that problems found after loading (the
/// World's "key.path: message" exceptions about placement) are reported like loader errors.
class ScenarioLocator {
 public:
  ScenarioLocator() = default;
  /// A locator for `file` that knows no positions yet.
  explicit ScenarioLocator(std::string file) : file_(std::move(file)) {}

  /// Records that `path` is written at `line`:`column` (1-based) of the file.
  void remember(const std::string& path, int line, int column);
  /// Records that the values under `path` were set by the override `text` ("k=v").
  void overrideOrigin(std::string path, std::string text);
  /// True when the file or an override writes `path`.
  bool written(const std::string& path) const;

  /// An issue for `key`: at the --set that set it, else at the key's position in the file,
  /// else at its nearest written ancestor, else at 1:1.
  ScenarioIssue locate(const std::string& key, std::string message) const;
  /// Splits "key.path: message" (the form of World's exceptions) and locates it; text that
  /// does not start with a key path is reported against the file as a whole.
  ScenarioIssue locateMessage(std::string_view what) const;
  /// The file name used in issues.
  const std::string& file() const { return file_; }

 private:
  const std::string* overrideFor(const std::string& path) const;
  std::string file_;
  std::map<std::string, std::pair<int, int>> positions_;
  std::vector<std::pair<std::string, std::string>> overrides_;
};

/// Loads and validates `file`, then applies `overrides` ("key.path=value", value parsed as a
/// YAML scalar or flow sequence/map, e.g. "world.size=[20, 20]"; list elements as
/// "world.obstacles[0].radius=2"). Later overrides win. Relative paths inside the file
/// (world.map.image) are resolved against the file's folder: the returned Scenario holds the
/// resolved path. Throws ScenarioError listing every problem. When `locator` is given it is
/// filled with the key positions (also when loading fails).
Scenario loadScenario(const std::filesystem::path& file,
                      std::span<const std::string> overrides = {},
                      ScenarioLocator* locator = nullptr);

/// As loadScenario, from YAML text: `file_label` names it in messages and gives the default
/// scenario name (its stem), `base_dir` resolves relative paths.
Scenario loadScenarioFromString(std::string_view yaml, std::string_view file_label,
                                const std::filesystem::path& base_dir,
                                std::span<const std::string> overrides = {},
                                ScenarioLocator* locator = nullptr);

/// The fully resolved scenario as YAML, every key written with its effective value (shortest
/// round-trip number formatting). Loading the result gives back an identical Scenario; its
/// hash identifies a run's configuration.
std::string dumpScenario(const Scenario& scenario);

/// 64-bit FNV-1a hash of `bytes` (used for the scenario hash in summary.json).
std::uint64_t fnv1a64(std::string_view bytes);

/// One key of the scenario schema.
struct SchemaEntry {
  std::string path;           ///< e.g. "sheep.count"; list elements as "world.obstacles[].type"
  std::string type;           ///< "number", "integer", "bool", "string", "[x, y]", "[x, y, theta]",
                              ///< "a | b | c" (enum names), "section" or "list"
  std::string unit;           ///< SI unit, "" when dimensionless
  std::string default_value;  ///< default as written in YAML ("" for sections and lists)
  std::string range;          ///< allowed values, e.g. "> 0", "[0, 1]" ("" when unrestricted)
  std::string doc;            ///< one-line description
};

/// Every key path of the schema, in describe() order (sections and lists included).
std::vector<SchemaEntry> scenarioSchema();

/// scenarios/README.md, generated from the schema (`herdsim schema --markdown`).
std::string schemaMarkdown();

/// The closest of `candidates` to `word` by edit distance, or "" when none is close enough
/// to be a plausible typo.
std::string didYouMean(std::string_view word, std::span<const std::string> candidates);

}  // namespace sim
