#pragma once
// Test helpers for CLI tests: run the real herdsim binary (HERDSIM_BIN) and capture its output.

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/files.hpp"
#include "base/process.hpp"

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
  std::vector<std::string> argv = {herdsimBin()};
  argv.insert(argv.end(), args.begin(), args.end());
  base::SpawnOptions options;
  options.stdout_file = dir / "stdout";
  options.stderr_file = dir / "stderr";
  return base::spawn(argv, options);
}

/// Waits for `pid` and collects what it wrote under `dir`.
inline CliResult waitHerdsim(pid_t pid, const std::filesystem::path& dir) {
  CliResult r;
  r.status = base::waitFor(pid).shellStatus();
  r.out = slurp(dir / "stdout");
  r.err = slurp(dir / "stderr");
  return r;
}

/// Waits for `pid` at most `limit_s` seconds of wall time: its shell status, or -1 when it
/// was still running (it is SIGKILLed and reaped then), so a hang shows as a failure.
inline int waitWithin(pid_t pid, double limit_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  for (;;) {
    if (const auto exit = base::tryWait(pid)) return exit->shellStatus();
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      base::waitFor(pid);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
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
