#pragma once
// Writing outputs so that a crash or Ctrl-C never leaves a half-written file in place of a
// good one: write to `<path>.tmp-<pid>` in the same directory, flush, fsync, rename.

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace sim {

/// An output file that appears at `path` only when commit() succeeds. Destroying it
/// uncommitted removes the temporary file and leaves any previous `path` untouched.
class AtomicFile {
 public:
  /// Opens the temporary file; throws std::runtime_error naming the path on failure.
  explicit AtomicFile(std::filesystem::path path, std::ios::openmode mode = std::ios::out);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The stream to write to.
  std::ofstream& stream() { return out_; }
  /// Flushes, fsyncs and renames over `path`; throws std::runtime_error on failure.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `contents` to `path` atomically (see AtomicFile).
void writeFileAtomic(const std::filesystem::path& path, std::string_view contents);

}  // namespace sim
