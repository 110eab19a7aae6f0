#pragma once
// Ctrl-C handling for long commands: the first SIGINT/SIGTERM sets a flag that the run loop
// polls at the end of each tick (so every output stays valid); a second is acknowledged; a
// third exits at once.

#include <atomic>

namespace sim {

/// Installs the stop handler for SIGINT and SIGTERM while it lives; restores the previous
/// handlers on destruction. One at a time.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The signal number that asked to stop, or 0.
  const std::atomic<int>& flag() const;
};

}  // namespace sim
