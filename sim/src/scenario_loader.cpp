#include "sim/scenario_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <type_traits>

namespace sim {

// flockid must not know about the loader's Choice vocabulary, so its enum gets its names here,
// from flockid's method table (declared before the visitors so that their unqualified
// `choices(E{})` finds it next to sim's other overloads).
std::span<const Choice<flockid::Method>> choices(flockid::Method);
std::span<const Choice<flockid::GridAlgorithm>> choices(flockid::GridAlgorithm);

std::span<const Choice<flockid::Method>> choices(flockid::Method) {
  static const auto table = [] {
    std::vector<Choice<flockid::Method>> t;
    for (const flockid::MethodInfo& m : flockid::methods()) t.push_back({m.name, m.method});
    return t;
  }();
  return table;
}

std::span<const Choice<flockid::GridAlgorithm>> choices(flockid::GridAlgorithm) {
  static const auto table = [] {
    constexpr flockid::GridAlgorithm kAll[] = {flockid::GridAlgorithm::RunScan, flockid::GridAlgorithm::TwoPass};
    std::array<Choice<flockid::GridAlgorithm>, std::size(kAll)> t{};
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = {flockid::gridAlgorithmName(kAll[i]), kAll[i]};
    return t;
  }();
  return table;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Field kinds: what a describe() member is, as far as YAML is concerned.

template <class T>
concept EnumWithChoices = std::is_enum_v<T> && requires(T e) { choices(e); };

/// A visitor that does nothing; used only to detect describe() members.
struct ProbeVisitor {
  template <class T> void field(std::string_view, T&, std::string_view, std::string_view, Limits = {}) {}
  template <class T> void section(std::string_view, T&, std::string_view) {}
  template <class T> void list(std::string_view, std::vector<T>&, std::string_view) {}
};

template <class T>
concept Described = requires(T& t, ProbeVisitor& v) { t.describe(v); };

template <class T>
concept Checked = requires(const T& t, std::vector<std::string>& errors) { t.check(errors); };

// ---------------------------------------------------------------------------------------------
// Text helpers.

// Shortest text that reads back as the same double; whole numbers without an exponent.
std::string formatNumber(double value) {
  std::array<char, 64> buf{};
  const bool whole = value == std::floor(value) && std::abs(value) < 1e15;
  const auto res = whole ? std::to_chars(buf.data(), buf.data() + buf.size(), value, std::chars_format::fixed)
                         : std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return std::string(buf.data(), res.ptr);
}

std::string formatLimits(const Limits& l) {
  const bool has_min = std::isfinite(l.min), has_max = std::isfinite(l.max);
  if (has_min && has_max) {
    return std::string(l.min_exclusive ? "(" : "[") + formatNumber(l.min) + ", " + formatNumber(l.max) +
           (l.max_exclusive ? ")" : "]");
  }
  if (has_min) return std::string(l.min_exclusive ? "> " : ">= ") + formatNumber(l.min);
  if (has_max) return std::string(l.max_exclusive ? "< " : "<= ") + formatNumber(l.max);
  return "";
}

bool withinLimits(double value, const Limits& l) {
  if (l.min_exclusive ? !(value > l.min) : !(value >= l.min)) return false;
  if (l.max_exclusive ? !(value < l.max) : !(value <= l.max)) return false;
  return true;
}

template <EnumWithChoices E>
std::string choiceList(E) {
  std::string out;
  for (const auto& c : choices(E{})) {
    if (!out.empty()) out += " | ";
    out += c.name;
  }
  return out;
}

template <EnumWithChoices E>
std::string_view choiceName(E value) {
  for (const auto& c : choices(E{})) {
    if (c.value == value) return c.name;
  }
  return "?";
}

std::string nodeKind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

std::optional<double> parseDouble(const std::string& text) {
  if (text == ".inf" || text == ".Inf" || text == "+.inf") return std::numeric_limits<double>::infinity();
  if (text == "-.inf" || text == "-.Inf") return -std::numeric_limits<double>::infinity();
  if (text == ".nan" || text == ".NaN") return std::numeric_limits<double>::quiet_NaN();
  const char* begin = text.data();
  if (!text.empty() && text[0] == '+') ++begin;
  double value = 0.0;
  const auto res = std::from_chars(begin, text.data() + text.size(), value);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size() || begin == text.data() + text.size()) {
    return std::nullopt;
  }
  return value;
}

std::optional<bool> parseBool(const std::string& text) {
  static constexpr std::string_view yes[] = {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"};
  static constexpr std::string_view no[] = {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"};
  if (std::find(std::begin(yes), std::end(yes), text) != std::end(yes)) return true;
  if (std::find(std::begin(no), std::end(no), text) != std::end(no)) return false;
  return std::nullopt;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  // Levenshtein distance with one rolling row.
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// ---------------------------------------------------------------------------------------------
// Diagnostics: collects issues and remembers where each key path is written.

std::pair<int, int> toPosition(const YAML::Mark& mark) {
  if (mark.is_null()) return {0, 0};
  return {mark.line + 1, mark.column + 1};
}

// Collects issues; positions and override origins live in the locator so that the caller can
// keep them for problems found later.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : locator_(std::move(file)) {}

  void remember(const std::string& path, const YAML::Mark& mark) {
    const auto [line, column] = toPosition(mark);
    locator_.remember(path, line, column);
  }
  bool written(const std::string& path) const { return locator_.written(path); }
  void overrideOrigin(std::string path, std::string text) { locator_.overrideOrigin(std::move(path), std::move(text)); }

  /// An issue at `path`, located where the file (or an override) writes it or its nearest
  /// written ancestor.
  void error(const std::string& path, std::string message) {
    failed_.push_back(path);
    issues_.push_back(locator_.locate(path, std::move(message)));
  }

  /// An issue at an explicit position in the file (unknown keys: the key itself).
  void errorAt(const std::string& path, const YAML::Mark& mark, std::string message) {
    ScenarioIssue issue = locator_.locate(path, std::move(message));
    if (issue.line > 0) std::tie(issue.line, issue.column) = toPosition(mark);
    failed_.push_back(path);
    issues_.push_back(std::move(issue));
  }

  /// An issue that belongs to an override as a whole.
  void errorInOverride(const std::string& text, const std::string& path, std::string message) {
    issues_.push_back({"--set " + text, 0, 0, path, std::move(message)});
  }

  void fileError(std::string message, std::pair<int, int> pos = {0, 0}) {
    issues_.push_back({locator_.file(), pos.first, pos.second, "", std::move(message)});
  }

  /// True when an error was reported at `path`, inside it, or at one of `paths`.
  bool failed(std::initializer_list<std::string_view> paths) const {
    for (const std::string& f : failed_) {
      for (std::string_view p : paths) {
        if (f.starts_with(p) && (f.size() == p.size() || f[p.size()] == '.' || f[p.size()] == '[')) return true;
      }
    }
    return false;
  }

  bool empty() const { return issues_.empty(); }
  const ScenarioLocator& locator() const { return locator_; }

  std::vector<ScenarioIssue> take() {
    // File positions in order, overrides after; stable so equal positions keep visit order.
    std::stable_sort(issues_.begin(), issues_.end(), [](const ScenarioIssue& a, const ScenarioIssue& b) {
      const bool a_set = a.file.starts_with("--set "), b_set = b.file.starts_with("--set ");
      if (a_set != b_set) return b_set;
      if (a_set) return false;
      return std::pair(a.line, a.column) < std::pair(b.line, b.column);
    });
    return std::move(issues_);
  }

 private:
  ScenarioLocator locator_;
  std::vector<std::string> failed_;
  std::vector<ScenarioIssue> issues_;
};

std::string join(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

bool isSchemaPath(const std::string& path);

// ---------------------------------------------------------------------------------------------
// Loading: a visitor over one YAML mapping.

class LoadVisitor {
 public:
  LoadVisitor(const YAML::Node& map, std::string prefix, Diagnostics& diag)
      : prefix_(std::move(prefix)), diag_(diag) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      Entry entry{it->first.Scalar(), it->first.Mark(), it->second};
      const std::string path = join(prefix_, entry.key);
      const bool duplicate = std::any_of(entries_.begin(), entries_.end(),
                                         [&](const Entry& e) { return e.key == entry.key; });
      if (duplicate) {
        diag_.errorAt(path, entry.key_mark, "duplicate key");
        continue;
      }
      // Scalars are located at their value, mappings and sequences at their key.
      const bool at_value = (it->second.IsScalar() || it->second.IsNull()) && !it->second.Mark().is_null();
      diag_.remember(path, at_value ? it->second.Mark() : entry.key_mark);
      entries_.push_back(std::move(entry));
    }
  }

  template <class T>
  void field(std::string_view key, T& member, std::string_view, std::string_view, Limits limits = {}) {
    known_.emplace_back(key);
    if (const YAML::Node* node = find(key)) read(*node, join(prefix_, key), member, limits);
  }

  template <class T>
  void section(std::string_view key, T& member, std::string_view) {
    known_.emplace_back(key);
    if (const YAML::Node* node = find(key)) readStruct(*node, join(prefix_, key), member);
  }

  template <class T>
  void list(std::string_view key, std::vector<T>& member, std::string_view) {
    known_.emplace_back(key);
    const YAML::Node* node = find(key);
    if (node == nullptr) return;
    const std::string path = join(prefix_, key);
    if (!node->IsSequence()) {
      diag_.error(path, "expected a sequence, got " + nodeKind(*node));
      return;
    }
    member.clear();
    member.resize(node->size());
    for (std::size_t i = 0; i < node->size(); ++i) {
      const YAML::Node element = (*node)[i];
      const std::string element_path = path + "[" + std::to_string(i) + "]";
      diag_.remember(element_path, element.Mark());
      if constexpr (Described<T>) {
        readStruct(element, element_path, member[i]);
      } else {
        read(element, element_path, member[i], Limits{});
      }
    }
  }

  /// Reports every key of the mapping that describe() did not ask for.
  void finish() {
    for (const Entry& e : entries_) {
      if (e.used) continue;
      std::string message = "unknown key '" + e.key + "'";
      const std::string suggestion = didYouMean(e.key, known_);
      if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
      diag_.errorAt(join(prefix_, e.key), e.key_mark, std::move(message));
    }
  }

  /// Reads a nested struct from `node` (which must be a mapping) and runs its check().
  template <class T>
  void readStruct(const YAML::Node& node, const std::string& path, T& member) {
    if (node.IsNull()) return;  // "key:" with nothing under it keeps the defaults
    if (!node.IsMap()) {
      diag_.error(path, "expected a mapping, got " + nodeKind(node));
      return;
    }
    LoadVisitor child(node, path, diag_);
    member.describe(child);
    child.finish();
    if constexpr (Checked<T>) {
      std::vector<std::string> errors;
      std::as_const(member).check(errors);
      for (std::string& message : errors) reportCheck(path, std::move(message));
    }
  }

 private:
  struct Entry {
    std::string key;
    YAML::Mark key_mark;
    YAML::Node value;
    bool used = false;
  };

  const YAML::Node* find(std::string_view key) {
    for (Entry& e : entries_) {
      if (e.key == key) {
        e.used = true;
        return &e.value;
      }
    }
    return nullptr;
  }

  // A check() message "key: text" names a key relative to the struct or to one of its
  // enclosing sections ("avoidance.critical: ..." from inside `avoidance`): take the innermost
  // reading that is a schema key.
  void reportCheck(const std::string& path, std::string message) {
    const auto colon = message.find(": ");
    const bool keyed = colon != std::string::npos && colon > 0 &&
                       std::all_of(message.begin(), message.begin() + static_cast<std::ptrdiff_t>(colon), [](char c) {
                         return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
                       });
    if (keyed) {
      const std::string key = message.substr(0, colon);
      for (std::string base = path;;) {
        const std::string candidate = join(base, key);
        if (isSchemaPath(candidate)) {
          diag_.error(candidate, message.substr(colon + 2));
          return;
        }
        const auto cut = base.find_last_of('.');
        if (base.empty()) break;
        base.resize(cut == std::string::npos ? 0 : cut);
      }
    }
    diag_.error(path, std::move(message));
  }

  bool scalar(const YAML::Node& node, const std::string& path, std::string_view expected) {
    if (node.IsScalar()) return true;
    diag_.error(path, "expected " + std::string(expected) + ", got " + nodeKind(node));
    return false;
  }

  bool number(const YAML::Node& node, const std::string& path, const Limits& limits, double& out) {
    if (!scalar(node, path, "a number")) return false;
    const auto value = parseDouble(node.Scalar());
    if (!value) {
      diag_.error(path, "expected a number, got " + nodeKind(node));
      return false;
    }
    if (!std::isfinite(*value)) {
      diag_.error(path, "must be finite, got " + node.Scalar());
      return false;
    }
    if (!withinLimits(*value, limits)) {
      diag_.error(path, "must be " + formatLimits(limits) + ", got " + node.Scalar());
      return false;
    }
    out = *value;
    return true;
  }

  void read(const YAML::Node& node, const std::string& path, bool& out, const Limits&) {
    if (!scalar(node, path, "true or false")) return;
    if (const auto value = parseBool(node.Scalar())) {
      out = *value;
    } else {
      diag_.error(path, "expected true or false, got " + nodeKind(node));
    }
  }

  void read(const YAML::Node& node, const std::string& path, std::string& out, const Limits&) {
    if (node.IsNull()) {
      out.clear();
      return;
    }
    if (scalar(node, path, "a string")) out = node.Scalar();
  }

  void read(const YAML::Node& node, const std::string& path, double& out, const Limits& limits) {
    number(node, path, limits, out);
  }

  template <std::integral T>
    requires(!std::same_as<T, bool>)
  void read(const YAML::Node& node, const std::string& path, T& out, const Limits& limits) {
    if (!scalar(node, path, "an integer")) return;
    const std::string& text = node.Scalar();
    T value{};
    const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
    const auto res = std::from_chars(begin, text.data() + text.size(), value);
    if (res.ec == std::errc::result_out_of_range) {
      diag_.error(path, "integer out of range, got " + text);
      return;
    }
    if (res.ec != std::errc() || res.ptr != text.data() + text.size()) {
      // Accept integral floating notation such as 1e6 for counts.
      const auto real = parseDouble(text);
      if (!real || !std::isfinite(*real) || *real != std::floor(*real) ||
          *real < static_cast<double>(std::numeric_limits<T>::min()) ||
          *real > static_cast<double>(std::numeric_limits<T>::max())) {
        diag_.error(path, "expected an integer, got " + nodeKind(node));
        return;
      }
      value = static_cast<T>(*real);
    }
    if (!withinLimits(static_cast<double>(value), limits)) {
      diag_.error(path, "must be " + formatLimits(limits) + ", got " + text);
      return;
    }
    out = value;
  }

  template <EnumWithChoices E>
  void read(const YAML::Node& node, const std::string& path, E& out, const Limits&) {
    if (!scalar(node, path, "one of " + choiceList(E{}))) return;
    const std::string& text = node.Scalar();
    std::vector<std::string> names;
    for (const auto& c : choices(E{})) {
      if (c.name == text) {
        out = c.value;
        return;
      }
      names.emplace_back(c.name);
    }
    std::string message = "unknown value '" + text + "'; expected one of " + choiceList(E{});
    const std::string suggestion = didYouMean(text, names);
    if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
    diag_.error(path, std::move(message));
  }

  // Fixed-length numeric sequences: Vec2 as [x, y], Pose as [x, y, theta].
  bool numbers(const YAML::Node& node, const std::string& path, std::size_t n, std::string_view form,
               const Limits& limits, double* out) {
    if (!node.IsSequence() || node.size() != n) {
      const std::string got = node.IsSequence() ? "a sequence of " + std::to_string(node.size()) : nodeKind(node);
      diag_.error(path, "expected " + std::string(form) + ", got " + got);
      return false;
    }
    bool ok = true;
    std::array<double, 3> values{};
    for (std::size_t i = 0; i < n; ++i) {
      const std::string element_path = path + "[" + std::to_string(i) + "]";
      diag_.remember(element_path, node[i].Mark());
      ok = number(node[i], element_path, limits, values[i]) && ok;
    }
    if (ok) std::copy_n(values.begin(), n, out);
    return ok;
  }

  void read(const YAML::Node& node, const std::string& path, Vec2& out, const Limits& limits) {
    double v[2];
    if (numbers(node, path, 2, "[x, y]", limits, v)) out = {v[0], v[1]};
  }

  void read(const YAML::Node& node, const std::string& path, Pose& out, const Limits& limits) {
    double v[3];
    if (numbers(node, path, 3, "[x, y, theta]", limits, v)) out = {v[0], v[1], v[2]};
  }

  std::string prefix_;
  Diagnostics& diag_;
  std::vector<Entry> entries_;
  std::vector<std::string> known_;
};

// ---------------------------------------------------------------------------------------------
// The schema: a flat list of every key path.

template <class T>
std::string typeName() {
  if constexpr (std::same_as<T, bool>) return "bool";
  else if constexpr (std::same_as<T, std::string>) return "string";
  else if constexpr (std::same_as<T, double>) return "number";
  else if constexpr (std::integral<T>) return "integer";
  else if constexpr (std::same_as<T, Vec2>) return "[x, y]";
  else if constexpr (std::same_as<T, Pose>) return "[x, y, theta]";
  else if constexpr (EnumWithChoices<T>) return choiceList(T{});
  else static_assert(sizeof(T) == 0, "unsupported field type in describe()");
}

std::string formatTuple(std::initializer_list<double> values) {
  std::string out = "[";
  for (const double v : values) {
    if (out.size() > 1) out += ", ";
    out += formatNumber(v);
  }
  out += "]";
  return out;
}

template <class T>
std::string formatValue(const T& value) {
  if constexpr (std::same_as<T, bool>) return value ? "true" : "false";
  else if constexpr (std::same_as<T, std::string>) return value.empty() ? "\"\"" : value;
  else if constexpr (std::same_as<T, double>) return formatNumber(value);
  else if constexpr (std::integral<T>) return std::to_string(value);
  else if constexpr (std::same_as<T, Vec2>) return formatTuple({value.x, value.y});
  else if constexpr (std::same_as<T, Pose>) return formatTuple({value.x, value.y, value.theta});
  else if constexpr (EnumWithChoices<T>) return std::string(choiceName(value));
  else static_assert(sizeof(T) == 0, "unsupported field type in describe()");
}

class SchemaVisitor {
 public:
  SchemaVisitor(std::vector<SchemaEntry>& out, std::string prefix) : out_(out), prefix_(std::move(prefix)) {}

  template <class T>
  void field(std::string_view key, T& member, std::string_view unit, std::string_view doc, Limits limits = {}) {
    std::string range = formatLimits(limits);
    if constexpr (std::same_as<T, Vec2>) {
      if (!range.empty()) range = "each " + range;
    }
    out_.push_back({join(prefix_, key), typeName<T>(), std::string(unit), formatValue(member), range,
                    std::string(doc)});
  }

  template <class T>
  void section(std::string_view key, T& member, std::string_view doc) {
    const std::string path = join(prefix_, key);
    out_.push_back({path, "section", "", "", "", std::string(doc)});
    SchemaVisitor child(out_, path);
    member.describe(child);
  }

  template <class T>
  void list(std::string_view key, std::vector<T>& member, std::string_view doc) {
    const std::string path = join(prefix_, key);
    std::string type = "list";
    std::string default_value = member.empty() ? "[]" : "";
    if constexpr (std::same_as<T, Vec2>) type = "list of [x, y]";
    if constexpr (std::same_as<T, Pose>) type = "list of [x, y, theta]";
    if constexpr (!Described<T>) {
      if (!member.empty()) {
        default_value = "[";
        for (std::size_t i = 0; i < member.size(); ++i) {
          if (i > 0) default_value += ", ";
          default_value += formatValue(member[i]);
        }
        default_value += "]";
      }
    }
    out_.push_back({path, type, "", default_value, "", std::string(doc)});
    if constexpr (Described<T>) {
      T element{};
      SchemaVisitor child(out_, path + "[]");
      element.describe(child);
    }
  }

 private:
  std::vector<SchemaEntry>& out_;
  std::string prefix_;
};

// ---------------------------------------------------------------------------------------------
// Dumping: every key with its effective value.

// Which keys of an obstacle apply to its shape (the others must not be written).
bool obstacleKeyApplies(ObstacleShape shape, std::string_view key) {
  if (key == "type") return true;
  switch (shape) {
    case ObstacleShape::Rectangle: return key == "centre" || key == "size" || key == "angle";
    case ObstacleShape::Circle: return key == "centre" || key == "radius";
    case ObstacleShape::Polygon: return key == "points";
  }
  return false;
}

class DumpVisitor {
 public:
  explicit DumpVisitor(YAML::Emitter& out) : out_(out) {}
  /// Dumps one obstacle: only the keys of its shape.
  DumpVisitor(YAML::Emitter& out, ObstacleShape shape) : out_(out), obstacle_(shape) {}

  template <class T>
  void field(std::string_view key, T& member, std::string_view, std::string_view, Limits = {}) {
    if (obstacle_ && !obstacleKeyApplies(*obstacle_, key)) return;
    out_ << YAML::Key << std::string(key) << YAML::Value;
    value(member);
  }

  template <class T>
  void section(std::string_view key, T& member, std::string_view) {
    out_ << YAML::Key << std::string(key) << YAML::Value << YAML::BeginMap;
    member.describe(*this);
    out_ << YAML::EndMap;
  }

  template <class T>
  void list(std::string_view key, std::vector<T>& member, std::string_view) {
    if (obstacle_ && !obstacleKeyApplies(*obstacle_, key)) return;
    out_ << YAML::Key << std::string(key) << YAML::Value;
    if (member.empty() || !Described<T>) out_ << YAML::Flow;
    out_ << YAML::BeginSeq;
    for (T& element : member) {
      if constexpr (std::same_as<T, ObstacleConfig>) {
        out_ << YAML::BeginMap;
        DumpVisitor filtered(out_, element.type);
        element.describe(filtered);
        out_ << YAML::EndMap;
      } else if constexpr (Described<T>) {
        out_ << YAML::BeginMap;
        element.describe(*this);
        out_ << YAML::EndMap;
      } else {
        value(element);
      }
    }
    out_ << YAML::EndSeq;
  }

 private:
  template <class T>
  void value(const T& member) {
    if constexpr (std::same_as<T, std::string>) {
      out_ << YAML::DoubleQuoted << member;
    } else if constexpr (std::same_as<T, Vec2>) {
      out_ << YAML::Flow << YAML::BeginSeq << formatNumber(member.x) << formatNumber(member.y) << YAML::EndSeq;
    } else if constexpr (std::same_as<T, Pose>) {
      out_ << YAML::Flow << YAML::BeginSeq << formatNumber(member.x) << formatNumber(member.y)
           << formatNumber(member.theta) << YAML::EndSeq;
    } else {
      out_ << formatValue(member);
    }
  }

  YAML::Emitter& out_;
  std::optional<ObstacleShape> obstacle_;
};

// ---------------------------------------------------------------------------------------------
// Overrides: `key.path=value` applied to the YAML tree before loading.

struct PathSegment {
  std::string key;
  std::optional<std::size_t> index;
};

std::optional<std::vector<PathSegment>> splitPath(std::string_view path) {
  std::vector<PathSegment> segments;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    std::string_view part = path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start);
    PathSegment segment;
    if (const auto open = part.find('['); open != std::string_view::npos) {
      if (part.back() != ']') return std::nullopt;
      const std::string_view digits = part.substr(open + 1, part.size() - open - 2);
      std::size_t index = 0;
      const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (digits.empty() || res.ec != std::errc() || res.ptr != digits.data() + digits.size()) return std::nullopt;
      segment.index = index;
      part = part.substr(0, open);
    }
    if (part.empty()) return std::nullopt;
    segment.key = std::string(part);
    segments.push_back(std::move(segment));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return segments;
}

// Checks `segments` against the schema; on failure reports the first bad segment.
bool checkOverridePath(const std::vector<PathSegment>& segments, const std::string& text, Diagnostics& diag) {
  static const std::vector<SchemaEntry> schema = scenarioSchema();
  std::string schema_path, shown_path;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const PathSegment& s = segments[i];
    const std::string parent = schema_path;
    schema_path = join(schema_path, s.key);
    shown_path = join(shown_path, s.key);
    const auto entry = std::find_if(schema.begin(), schema.end(), [&](const SchemaEntry& e) { return e.path == schema_path; });
    if (entry == schema.end()) {
      std::vector<std::string> siblings;
      for (const SchemaEntry& e : schema) {
        if (parent.empty() ? e.path.find_first_of(".[") == std::string::npos
                           : (e.path.starts_with(parent + ".") &&
                              e.path.find_first_of(".[", parent.size() + 1) == std::string::npos)) {
          siblings.push_back(e.path.substr(parent.empty() ? 0 : parent.size() + 1));
        }
      }
      std::string message = "unknown key '" + shown_path + "'";
      const std::string suggestion = didYouMean(s.key, siblings);
      if (!suggestion.empty()) message += "; did you mean '" + join(parent, suggestion) + "'?";
      diag.errorInOverride(text, shown_path, std::move(message));
      return false;
    }
    const bool last = i + 1 == segments.size();
    if (s.index && entry->type != "list") {
      diag.errorInOverride(text, shown_path, "'" + shown_path + "' is not a list");
      return false;
    }
    if (s.index) {
      shown_path += "[" + std::to_string(*s.index) + "]";
      schema_path += "[]";
    } else if (!last && entry->type != "section") {
      diag.errorInOverride(text, shown_path, "'" + shown_path + "' has no sub-keys");
      return false;
    }
  }
  return true;
}

// Applies one `key.path=value` to `root`; records where its values came from.
void applyOverride(YAML::Node& root, const std::string& text, Diagnostics& diag) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    diag.errorInOverride(text, "", "expected key.path=value");
    return;
  }
  const std::string path = text.substr(0, eq);
  const auto segments = splitPath(path);
  if (!segments) {
    diag.errorInOverride(text, path, "malformed key path (expected e.g. sheep.count or world.obstacles[0].radius)");
    return;
  }
  if (!checkOverridePath(*segments, text, diag)) return;
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    diag.errorInOverride(text, path, "cannot parse value: " + e.msg);
    return;
  }
  // Walk down, creating mappings as needed (reset() rebinds; assignment would overwrite).
  YAML::Node current;
  current.reset(root);
  std::string shown;
  for (std::size_t i = 0; i < segments->size(); ++i) {
    const PathSegment& s = (*segments)[i];
    shown = join(shown, s.key);
    const bool last = i + 1 == segments->size();
    if (!current.IsMap() && !current.IsNull()) {
      diag.errorInOverride(text, shown, "cannot set a key inside " + nodeKind(current));
      return;
    }
    if (last && !s.index) {
      current[s.key] = value;
      break;
    }
    YAML::Node next = current[s.key];
    if (!s.index && (!next.IsDefined() || next.IsNull())) {
      current[s.key] = YAML::Node(YAML::NodeType::Map);
      next.reset(current[s.key]);
    }
    if (s.index) {
      if (!next.IsSequence() || *s.index >= next.size()) {
        const std::size_t size = next.IsSequence() ? next.size() : 0;
        diag.errorInOverride(text, shown, "index " + std::to_string(*s.index) + " out of range: the list has " +
                                              std::to_string(size) + " element(s)");
        return;
      }
      if (last) {
        next[*s.index] = value;
        break;
      }
      shown += "[" + std::to_string(*s.index) + "]";
      YAML::Node element = next[*s.index];
      current.reset(element);
    } else {
      current.reset(next);
    }
  }
  std::string origin;
  for (const PathSegment& s : *segments) {
    origin = join(origin, s.key);
    if (s.index) origin += "[" + std::to_string(*s.index) + "]";
  }
  diag.overrideOrigin(origin, text);
}

// A key path with list indices ("world.obstacles[3].radius") names a schema key.
bool isSchemaPath(const std::string& path) {
  static const std::vector<std::string> paths = [] {
    std::vector<std::string> out;
    for (const SchemaEntry& e : scenarioSchema()) out.push_back(e.path);
    std::sort(out.begin(), out.end());
    return out;
  }();
  std::string normal;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '[') {
      while (i < path.size() && path[i] != ']') ++i;
      normal += "[]";
    } else {
      normal += path[i];
    }
  }
  return std::binary_search(paths.begin(), paths.end(), normal);
}

// ---------------------------------------------------------------------------------------------
// Cross-field rules that need the whole scenario.

bool insideArena(Vec2 p, Vec2 size) { return p.x >= 0 && p.y >= 0 && p.x <= size.x && p.y <= size.y; }

std::string point(Vec2 p) { return "(" + formatNumber(p.x) + ", " + formatNumber(p.y) + ")"; }

bool isPng(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 8> sig{};
  in.read(reinterpret_cast<char*>(sig.data()), sig.size());
  static constexpr std::array<unsigned char, 8> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return in.gcount() == 8 && sig == png;
}

void checkPolygon(const std::vector<Vec2>& points, const std::string& path, Diagnostics& diag) {
  if (points.size() < 3 || points.size() > 8) {
    diag.error(path, "a polygon needs 3 to 8 vertices, got " + std::to_string(points.size()));
    return;
  }
  // Convex with non-zero area: every turn has the same sign and none is degenerate.
  int sign = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 a = points[i], b = points[(i + 1) % points.size()], c = points[(i + 2) % points.size()];
    const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    const int s = cross > 1e-12 ? 1 : cross < -1e-12 ? -1 : 0;
    if (s == 0 || (sign != 0 && s != sign)) {
      diag.error(path, "polygon vertices must form a convex polygon with no repeated or collinear vertices");
      return;
    }
    sign = s;
  }
}

void checkObstacles(const WorldConfig& world, Diagnostics& diag) {
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const ObstacleConfig& o = world.obstacles[i];
    const std::string path = "world.obstacles[" + std::to_string(i) + "]";
    if (diag.failed({path})) continue;
    // Keys that belong to another shape are mistakes, not silently ignored values.
    const std::string_view shape = choiceName(o.type);
    for (std::string_view key : {"centre", "size", "angle", "radius", "points"}) {
      const std::string key_path = path + "." + std::string(key);
      if (diag.written(key_path) && !obstacleKeyApplies(o.type, key)) {
        diag.error(key_path, "'" + std::string(key) + "' does not apply to a " + std::string(shape) + " obstacle");
      }
    }
    if (o.type == ObstacleShape::Polygon) {
      if (!diag.written(path + ".points")) diag.error(path, "a polygon obstacle needs 'points'");
      else checkPolygon(o.points, path + ".points", diag);
    } else if (!diag.written(path + ".centre")) {
      diag.error(path, "a " + std::string(shape) + " obstacle needs 'centre'");
    }
  }
}

void checkScenario(Scenario& s, const std::filesystem::path& base_dir, Diagnostics& diag) {
  const Vec2 arena = s.world.size;

  // Rates: an integer number of physics steps per control tick.
  const double ratio = s.world.physics_hz / s.world.control_hz;
  if (!diag.failed({"world.physics_hz", "world.control_hz"}) &&
      (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1)) {
    diag.error("world.physics_hz", "must be an integer multiple of world.control_hz (" +
                                       formatNumber(s.world.control_hz) + " Hz), got " +
                                       formatNumber(s.world.physics_hz) + " Hz");
  }

  checkObstacles(s.world, diag);

  // The floor plan must exist; it is resolved against the scenario file's folder.
  if (!s.world.map.image.empty() && !diag.failed({"world.map"})) {
    std::filesystem::path image(s.world.map.image);
    if (image.is_relative()) image = base_dir / image;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(image, ec)) {
      diag.error("world.map.image", "file not found: " + image.string());
    } else if (!isPng(image)) {
      diag.error("world.map.image", "not a PNG file: " + image.string());
    } else {
      s.world.map.image = std::filesystem::absolute(image).lexically_normal().string();
    }
  }

  // The goal region lies inside the arena.
  if (!diag.failed({"goal", "world.size"})) {
    const GoalConfig& g = s.goal;
    const Vec2 half = g.shape == GoalShape::Circle ? Vec2{g.radius, g.radius} : Vec2{g.size.x / 2, g.size.y / 2};
    if (!insideArena({g.centre.x - half.x, g.centre.y - half.y}, arena) ||
        !insideArena({g.centre.x + half.x, g.centre.y + half.y}, arena)) {
      diag.error(diag.written("goal.centre") ? "goal.centre" : "goal",
                 "the goal region (centre " + point(g.centre) + ") must lie inside the arena [0, " +
                     formatNumber(arena.x) + "] x [0, " + formatNumber(arena.y) + "]");
    }
  }

  // goal_fraction counts sheep inside the goal; the centre-of-mass test has no use for it
  // (its default, 1, is what a dumped scenario writes, and harmless).
  if (s.goal.test == GoalTest::GcmWithin && s.run.goal_fraction != RunConfig{}.goal_fraction &&
      !diag.failed({"goal.test", "run.goal_fraction"})) {
    diag.error("run.goal_fraction", "applies only to goal.test all_inside (goal.test is gcm_within)");
  }

  // Sheep placement.
  const PlacementConfig& p = s.sheep.placement;
  if (!diag.failed({"sheep.placement", "sheep.count", "world.size"})) switch (p.type) {
    case PlacementType::Uniform:
      if (!(p.min.x < p.max.x && p.min.y < p.max.y)) {
        diag.error("sheep.placement.max", "must be above and to the right of sheep.placement.min " + point(p.min));
      }
      if (!insideArena(p.min, arena)) diag.error("sheep.placement.min", "must lie inside the arena");
      if (!insideArena(p.max, arena)) diag.error("sheep.placement.max", "must lie inside the arena");
      break;
    case PlacementType::Clusters: {
      if (p.clusters.empty()) {
        diag.error("sheep.placement.clusters", "placement type 'clusters' needs at least one cluster");
        break;
      }
      long long total = 0;
      for (std::size_t i = 0; i < p.clusters.size(); ++i) {
        total += p.clusters[i].count;
        if (!insideArena(p.clusters[i].centre, arena)) {
          diag.error("sheep.placement.clusters[" + std::to_string(i) + "].centre", "must lie inside the arena");
        }
      }
      if (total != s.sheep.count) {
        diag.error("sheep.placement.clusters", "cluster counts add up to " + std::to_string(total) +
                                                   " but sheep.count is " + std::to_string(s.sheep.count));
      }
      break;
    }
    case PlacementType::List:
      if (p.positions.size() != static_cast<std::size_t>(s.sheep.count)) {
        diag.error("sheep.placement.positions", "has " + std::to_string(p.positions.size()) +
                                                    " positions but sheep.count is " + std::to_string(s.sheep.count));
      }
      for (std::size_t i = 0; i < p.positions.size(); ++i) {
        if (!insideArena(p.positions[i], arena)) {
          diag.error("sheep.placement.positions[" + std::to_string(i) + "]", "must lie inside the arena");
        }
      }
      break;
  }

  // Shepherd start poses.
  if (!diag.failed({"shepherds.start", "shepherds.count"}) &&
      s.shepherds.start.size() > static_cast<std::size_t>(s.shepherds.count)) {
    diag.error("shepherds.start", "has " + std::to_string(s.shepherds.start.size()) +
                                      " poses but shepherds.count is " + std::to_string(s.shepherds.count));
  }
  for (std::size_t i = 0; i < s.shepherds.start.size(); ++i) {
    if (!diag.failed({"world.size"}) && !insideArena(s.shepherds.start[i].position(), arena)) {
      diag.error("shepherds.start[" + std::to_string(i) + "]", "must lie inside the arena");
    }
  }

  if (!diag.failed({"flockid.connectivity"}) && s.flockid.connectivity != 4 && s.flockid.connectivity != 8) {
    diag.error("flockid.connectivity", "must be 4 or 8, got " + std::to_string(s.flockid.connectivity));
  }
}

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

  LoadVisitor visitor(root, "", diag);
  scenario.describe(visitor);
  visitor.finish();
  checkScenario(scenario, base_dir, diag);
  return scenario;
}

}  // namespace

void ScenarioLocator::remember(const std::string& path, int line, int column) {
  positions_.emplace(path, std::pair(line, column));
}

void ScenarioLocator::overrideOrigin(std::string path, std::string text) {
  overrides_.emplace_back(std::move(path), std::move(text));
}

namespace {
bool isUnder(const std::string& path, const std::string& prefix) {
  if (!path.starts_with(prefix)) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[';
}
}  // namespace

const std::string* ScenarioLocator::overrideFor(const std::string& path) const {
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    if (isUnder(path, it->first)) return &it->second;
  }
  return nullptr;
}

bool ScenarioLocator::written(const std::string& path) const {
  return positions_.count(path) != 0 || overrideFor(path) != nullptr;
}

ScenarioIssue ScenarioLocator::locate(const std::string& key, std::string message) const {
  ScenarioIssue issue;
  issue.key = key;
  issue.message = std::move(message);
  if (const std::string* text = overrideFor(key)) {
    issue.file = "--set " + *text;
    return issue;
  }
  issue.file = file_;
  issue.line = 1;
  issue.column = 1;
  for (std::string path = key;;) {
    if (auto it = positions_.find(path); it != positions_.end() && it->second.first > 0) {
      std::tie(issue.line, issue.column) = it->second;
      break;
    }
    const auto cut = path.find_last_of(".[");
    if (cut == std::string::npos) break;
    path.resize(cut);
  }
  return issue;
}

ScenarioIssue ScenarioLocator::locateMessage(std::string_view what) const {
  const auto colon = what.find(": ");
  const std::string_view key = colon == std::string_view::npos ? std::string_view() : what.substr(0, colon);
  const bool is_key = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '[' || c == ']';
  });
  if (!is_key) return {file_, 0, 0, "", std::string(what)};
  return locate(std::string(key), std::string(what.substr(colon + 2)));
}

std::string ScenarioIssue::str() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line) + ":" + std::to_string(column);
  if (!key.empty()) out += ": " + key;
  return out + ": " + message;
}

namespace {
std::string joinIssues(const std::vector<ScenarioIssue>& issues) {
  std::string out;
  for (const ScenarioIssue& issue : issues) {
    if (!out.empty()) out += '\n';
    out += issue.str();
  }
  return out;
}
}  // namespace

ScenarioError::ScenarioError(std::vector<ScenarioIssue> issues)
    : std::runtime_error(joinIssues(issues)), issues_(std::move(issues)) {}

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
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    if (locator != nullptr) *locator = ScenarioLocator(file.string());
    throw ScenarioError({{file.string(), 0, 0, "", "cannot read the scenario file"}});
  }
  std::stringstream text;
  text << in.rdbuf();
  return loadScenarioFromString(text.str(), file.string(), file.parent_path(), overrides, locator);
}

std::string dumpScenario(const Scenario& scenario) {
  YAML::Emitter out;
  out.SetIndent(2);
  DumpVisitor visitor(out);
  out << YAML::BeginMap;
  const_cast<Scenario&>(scenario).describe(visitor);  // describe() takes non-const; DumpVisitor only reads
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::vector<SchemaEntry> scenarioSchema() {
  std::vector<SchemaEntry> out;
  Scenario defaults;
  SchemaVisitor visitor(out, "");
  defaults.describe(visitor);
  return out;
}

std::string schemaMarkdown() {
  std::string md =
      "# Scenario keys\n\n"
      "<!-- Generated from the schema (Scenario::describe()); do not edit by hand.\n"
      "     Regenerate: ./build/app/herdsim schema --markdown > scenarios/README.md -->\n\n"
      "A scenario file is YAML with the sections below; every key is optional and has the default\n"
      "shown. Units are SI (m, s, rad, Hz). Unknown keys, wrong types and out-of-range values are\n"
      "errors reported as `file:line:col: key.path: message`; `herdsim validate FILE` runs only the\n"
      "checks, and `--set key.path=value` overrides any key from the command line (list elements as\n"
      "`world.obstacles[0].radius=2`). `[x, y]` values are written as flow sequences, e.g. `[40, 40]`;\n"
      "list keys ending in `[]` describe the fields of each element.\n";
  const auto escape = [](std::string text) {
    std::string out;
    for (char c : text) {
      if (c == '|') out += "\\|";
      else out += c;
    }
    return out;
  };
  const auto cell = [&](const std::string& text, bool code) {
    if (text.empty()) return std::string();
    return code ? "`" + text + "`" : escape(text);
  };
  std::string current_top;
  for (const SchemaEntry& e : scenarioSchema()) {
    const std::string top = e.path.substr(0, e.path.find_first_of(".["));
    const bool is_top = e.path == top;
    if (is_top && e.type == "section") {
      md += "\n## `" + top + "`: " + e.doc + "\n\n";
      md += "| key | type | unit | default | allowed | description |\n|---|---|---|---|---|---|\n";
      current_top = top;
      continue;
    }
    if (is_top) {
      if (current_top != "(top)") {
        md += "\n## Top-level keys\n\n";
        md += "| key | type | unit | default | allowed | description |\n|---|---|---|---|---|---|\n";
        current_top = "(top)";
      }
    }
    md += "| `" + e.path + "` | " + escape(e.type) + " | " + cell(e.unit, false) + " | " + cell(e.default_value, true) +
          " | " + cell(e.range, false) + " | " + escape(e.doc) + " |\n";
  }
  return md;
}

std::string didYouMean(std::string_view word, std::span<const std::string> candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace sim
