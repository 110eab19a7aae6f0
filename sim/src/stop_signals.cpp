#include "sim/stop_signals.hpp"

#include <unistd.h>

#include <csignal>

namespace sim {
namespace {

std::atomic<int> g_stop{0};
std::atomic<int> g_signals{0};
struct sigaction g_old_int {};
struct sigaction g_old_term {};

void onStopSignal(int signal) {
  const int count = ++g_signals;
  if (count == 1) {
    g_stop.store(signal);
    return;
  }
  if (count == 2) {
    static const char msg[] = "\nherdsim: stopping at the end of this tick; signal again to abort\n";
    (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
    return;
  }
  ::_exit(128 + signal);
}

}  // namespace

StopSignals::StopSignals() {
  g_stop.store(0);
  g_signals.store(0);
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_old_int);
  sigaction(SIGTERM, &action, &g_old_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

const std::atomic<int>& StopSignals::flag() const { return g_stop; }

}  // namespace sim
