#include "csv_points.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "base/files.hpp"

namespace herdsim::app {
namespace {

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::string readWholeFile(const std::filesystem::path& path) {
  // Directories, FIFOs, devices and oversized files are refused before reading.
  return base::readRegularFile(path);
}

}  // namespace

std::optional<std::string> parseFiniteNumber(std::string_view text, double& value) {
  text = trim(text);
  if (text.empty()) return std::string("is empty, not a number");
  std::string_view digits = text;
  if (digits.front() == '+') digits.remove_prefix(1);
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (ptr != end || digits.empty() || (ec != std::errc() && ec != std::errc::result_out_of_range))
    return std::string("is not a number");
  if (ec == std::errc::result_out_of_range || !std::isfinite(value))
    return std::string("is not a finite number");
  return std::nullopt;
}

std::string inQuotes(std::string_view text) {
  constexpr std::size_t kLongest = 40;
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  std::string result(1, '\'');
  result.append(text.substr(0, kLongest));
  if (text.size() > kLongest) result.append("...");
  result.push_back('\'');
  return result;
}

std::vector<flockid::Vec2> readPointsCsv(const std::filesystem::path& path) {
  const std::string contents = readWholeFile(path);
  const std::string name = path.string();
  auto where = [&](std::size_t line) { return name + ":" + std::to_string(line) + ": "; };

  std::vector<std::string_view> lines;
  {
    std::string_view rest = contents;
    if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);
    while (!rest.empty()) {
      const std::size_t newline = rest.find('\n');
      std::string_view line = rest.substr(0, newline);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines.push_back(line);
      if (newline == std::string_view::npos) break;
      rest.remove_prefix(newline + 1);
    }
  }
  // Trailing blank lines are tolerated; blank lines before data are errors below.
  while (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();
  if (lines.empty()) throw std::runtime_error(name + ": empty file (expected a header line 'x,y')");

  const std::vector<std::string_view> header = splitFields(lines[0]);
  if (header.size() != 2 || header[0] != "x" || header[1] != "y")
    throw std::runtime_error(where(1) + "header must be 'x,y', found " + inQuotes(trim(lines[0])));
  if (lines.size() == 1) throw std::runtime_error(name + ": no points after the header line");

  static constexpr const char* kColumns[2] = {"x", "y"};
  std::vector<flockid::Vec2> points;
  points.reserve(lines.size() - 1);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t line_number = i + 1;
    if (trim(lines[i]).empty())
      throw std::runtime_error(where(line_number) + "blank line (only trailing blank lines are allowed)");
    const std::vector<std::string_view> fields = splitFields(lines[i]);
    if (fields.size() != 2)
      throw std::runtime_error(where(line_number) + "expected 2 columns (x,y), found " +
                               std::to_string(fields.size()));
    double values[2] = {0.0, 0.0};
    for (int c = 0; c < 2; ++c) {
      if (auto problem = parseFiniteNumber(fields[static_cast<std::size_t>(c)], values[c]))
        throw std::runtime_error(where(line_number) + "column " + kColumns[c] + ": " +
                                 inQuotes(fields[static_cast<std::size_t>(c)]) + " " + *problem);
    }
    points.push_back({values[0], values[1]});
  }
  return points;
}

}  // namespace herdsim::app
