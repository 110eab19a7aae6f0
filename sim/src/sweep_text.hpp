#pragma once
// Small text helpers shared by the sweep sources: number parsing and formatting, edit
// distance, collect-field syntax, file hashing.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace sim::sweep_text {

/// Levenshtein distance.
inline std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// A finite decimal number (YAML-style: also "+1", "1e3", ".5"); false otherwise.
inline bool parseNumber(std::string_view text, double& out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() && res.ptr == text.data() + text.size() && std::isfinite(out);
}

/// A non-negative integer that fits 64 bits.
inline bool parseUnsigned(std::string_view text, std::uint64_t& out) {
  if (text.empty()) return false;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

/// The fewest decimals (0..12) that represent `x` to within 1e-9 of its magnitude.
inline int decimalsOf(double x) {
  double scale = 1.0;
  for (int d = 0; d <= 12; ++d, scale *= 10.0) {
    if (std::fabs(std::round(x * scale) / scale - x) <= 1e-9 * std::max(1.0, std::fabs(x))) return d;
  }
  return 12;
}

/// `x` with exactly `decimals` decimals, then trailing zeros (and a bare point) removed.
inline std::string formatFixed(double x, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  std::string s = buffer;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

/// Shortest text that reads back as exactly `x`.
inline std::string formatShortest(double x) {
  char buffer[64];
  const auto res = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, res.ptr);
}

/// "" when `field` is a valid collect field (summary.<a.b.c> or metrics.<column>[:mean|last|min|max]),
/// else why not.
inline std::string checkCollectField(std::string_view field) {
  const auto fail = [&] {
    return "bad field '" + std::string(field) +
           "': expected summary.<key path> or metrics.<column>[:mean|last|min|max]";
  };
  if (field.starts_with("summary.")) {
    const std::string_view rest = field.substr(8);
    if (rest.empty() || rest.front() == '.' || rest.back() == '.' || rest.find("..") != std::string_view::npos ||
        rest.find(':') != std::string_view::npos)
      return fail();
    return {};
  }
  if (field.starts_with("metrics.")) {
    std::string_view rest = field.substr(8);
    const auto colon = rest.find(':');
    if (colon != std::string_view::npos) {
      const std::string_view how = rest.substr(colon + 1);
      if (how != "mean" && how != "last" && how != "min" && how != "max") return fail();
      rest = rest.substr(0, colon);
    }
    if (rest.empty()) return fail();
    return {};
  }
  return fail();
}

/// 64-bit FNV-1a of a file's bytes, as 16 hex digits ("" when unreadable).
inline std::string fileHash(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::uint64_t h = 0xcbf29ce484222325ull;
  char c;
  while (in.get(c)) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

}  // namespace sim::sweep_text
