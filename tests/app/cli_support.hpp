#pragma once
// Test helpers for CLI tests: run the real herdsim binary (HERDSIM_BIN) and capture its output.

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/files.hpp"

namespace herdsim::test {

using herdsim_test::slurp;

/// What a finished command did.
struct CliResult {
  int status = -1;  ///< exit status, or 128 + signal when it was killed
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

inline std::string herdsimBin() {
  const char* bin = std::getenv("HERDSIM_BIN");
  return bin != nullptr ? bin : "herdsim";
}

/// Starts herdsim with `args`, stdout/stderr to files under `dir`; returns the child's pid.
inline pid_t startHerdsim(const std::vector<std::string>& args, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, STDOUT_FILENO);
    ::dup2(e, STDERR_FILENO);
    std::vector<std::string> argv_s = {herdsimBin()};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Waits for `pid` and collects what it wrote under `dir`.
inline CliResult waitHerdsim(pid_t pid, const std::filesystem::path& dir) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  CliResult r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(dir / "stdout");
  r.err = slurp(dir / "stderr");
  return r;
}

/// Runs herdsim with `args` to completion.
inline CliResult runHerdsim(const std::vector<std::string>& args, const std::filesystem::path& dir) {
  return waitHerdsim(startHerdsim(args, dir), dir);
}

/// A fresh temporary folder named after the current test.
inline std::filesystem::path freshDir(const std::string& prefix, const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace herdsim::test
