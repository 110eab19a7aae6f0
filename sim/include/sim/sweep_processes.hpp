#pragma once
// Child processes of a sweep: each run is a separate process (fork + exec), so a crash in one
// run cannot take the sweep down, and a run's results depend only on its scenario and seed.
//
// Children get their own process group (a terminal's Ctrl-C reaches only the sweep, which
// forwards it once), die with the sweep (PR_SET_PDEATHSIG: SIGKILL, so an orphan can never
// write into a directory that a later --resume is redoing), and write stdout and stderr
// to one log file.

#include <chrono>
#include <csignal>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sim {

/// How a child process ended.
struct ChildExit {
  int exit_code = -1;   ///< exit status when it exited, else -1
  int signal = 0;       ///< the signal that killed it, else 0
  double wall_s = 0.0;  ///< s of wall-clock time from start to exit
  /// True when it exited with status 0.
  bool ok() const { return signal == 0 && exit_code == 0; }
  /// "exit status 3", "killed by signal 11 (Segmentation fault)".
  std::string describe() const;
};

/// SIGINT / SIGTERM handling for the duration of a sweep: the handlers only record the
/// signal; the sweep loop polls stopSignal(). Restores the previous handlers on destruction.
class SweepSignals {
 public:
  SweepSignals();
  ~SweepSignals();
  SweepSignals(const SweepSignals&) = delete;
  SweepSignals& operator=(const SweepSignals&) = delete;
  /// The first SIGINT/SIGTERM received since construction, or 0.
  static int stopSignal();
  /// Clears the recorded signal (tests).
  static void reset();

 private:
  struct sigaction old_int_{}, old_term_{}, old_chld_{};
};

/// A bounded set of running child processes, identified by caller-chosen tags.
class ChildPool {
 public:
  /// A pool that runs at most `slots` (>= 1) children at a time.
  explicit ChildPool(std::size_t slots);
  ~ChildPool();
  ChildPool(const ChildPool&) = delete;
  ChildPool& operator=(const ChildPool&) = delete;

  /// True when no more child can start now.
  bool full() const { return running_.size() >= slots_; }
  /// True when no child runs.
  bool empty() const { return running_.empty(); }
  /// How many children run.
  std::size_t size() const { return running_.size(); }

  /// Starts argv[0] (a path, not searched in PATH) with `argv`, stdout and stderr appended
  /// to `log`. Throws std::runtime_error when fork fails; an exec failure shows as exit
  /// status 127 with the reason in the log.
  void start(std::size_t tag, const std::vector<std::string>& argv, const std::filesystem::path& log);

  /// Waits until at least one child has exited or `timeout` has passed (or a signal
  /// arrived) and returns the children that exited, with their tags.
  std::vector<std::pair<std::size_t, ChildExit>> wait(std::chrono::milliseconds timeout);

  /// Sends `signal` to every running child.
  void signalAll(int signal);

 private:
  struct Child {
    std::size_t tag;
    int pid;
    std::chrono::steady_clock::time_point started;
  };
  std::size_t slots_;
  std::vector<Child> running_;
};

/// The path of the running executable (/proc/self/exe resolved).
std::filesystem::path currentExecutable();

}  // namespace sim
