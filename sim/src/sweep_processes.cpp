#include "sim/sweep_processes.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace sim {
namespace {

// Self-pipe: signal handlers write a byte so that ChildPool::wait() wakes at once.
int g_wake[2] = {-1, -1};
volatile std::sig_atomic_t g_stop_signal = 0;

void ensureWakePipe() {
  if (g_wake[0] >= 0) return;
  if (::pipe2(g_wake, O_NONBLOCK | O_CLOEXEC) != 0) throw std::runtime_error("sweep: cannot create a pipe");
}

void wake() {
  if (g_wake[1] < 0) return;
  const int saved = errno;
  const char byte = 1;
  [[maybe_unused]] const ssize_t n = ::write(g_wake[1], &byte, 1);
  errno = saved;
}

extern "C" void onStopSignal(int signal) {
  if (g_stop_signal == 0) g_stop_signal = signal;
  wake();
}

extern "C" void onChildSignal(int) { wake(); }

void drainWakePipe() {
  char buffer[64];
  while (::read(g_wake[0], buffer, sizeof buffer) > 0) {
  }
}

struct sigaction install(int signal, void (*handler)(int), int flags) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  action.sa_flags = flags;
  struct sigaction old {};
  ::sigaction(signal, &action, &old);
  return old;
}

}  // namespace

std::string ChildExit::describe() const {
  if (signal != 0) {
    const char* name = ::strsignal(signal);
    return "killed by signal " + std::to_string(signal) + (name ? std::string(" (") + name + ")" : std::string());
  }
  return "exit status " + std::to_string(exit_code);
}

SweepSignals::SweepSignals() {
  ensureWakePipe();
  g_stop_signal = 0;
  // No SA_RESTART: a blocking call in the sweep loop returns early and the loop sees the flag.
  old_int_ = install(SIGINT, onStopSignal, 0);
  old_term_ = install(SIGTERM, onStopSignal, 0);
}

SweepSignals::~SweepSignals() {
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
}

int SweepSignals::stopSignal() { return g_stop_signal; }

void SweepSignals::reset() { g_stop_signal = 0; }

ChildPool::ChildPool(std::size_t slots) : slots_(slots < 1 ? 1 : slots) {
  ensureWakePipe();
  install(SIGCHLD, onChildSignal, SA_RESTART | SA_NOCLDSTOP);
}

ChildPool::~ChildPool() {
  // Children must not outlive the pool: kill and reap whatever still runs.
  for (const Child& child : running_) ::kill(child.pid, SIGKILL);
  for (const Child& child : running_) {
    int status = 0;
    while (::waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  install(SIGCHLD, SIG_DFL, 0);
}

void ChildPool::start(std::size_t tag, const std::vector<std::string>& argv, const std::filesystem::path& log) {
  if (argv.empty()) throw std::logic_error("ChildPool::start: empty argv");
  // Everything the child needs is prepared before fork: after it, only async-signal-safe calls.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string log_path = log.string();
  const pid_t parent = ::getpid();

  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("sweep: fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(128 + SIGKILL);
    for (const int s : {SIGINT, SIGTERM, SIGCHLD, SIGPIPE, SIGHUP}) ::signal(s, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    const int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0) ::dup2(in, 0);
    const int out = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (out >= 0) {
      ::dup2(out, 1);
      ::dup2(out, 2);
    }
    ::execv(args[0], args.data());
    const char* reason = std::strerror(errno);
    const char prefix[] = "sweep: cannot execute ";
    [[maybe_unused]] ssize_t n = ::write(2, prefix, sizeof prefix - 1);
    n = ::write(2, args[0], std::strlen(args[0]));
    n = ::write(2, ": ", 2);
    n = ::write(2, reason, std::strlen(reason));
    n = ::write(2, "\n", 1);
    ::_exit(127);
  }
  running_.push_back({tag, pid, std::chrono::steady_clock::now()});
}

std::vector<std::pair<std::size_t, ChildExit>> ChildPool::wait(std::chrono::milliseconds timeout) {
  std::vector<std::pair<std::size_t, ChildExit>> done;
  auto reap = [&] {
    for (std::size_t i = 0; i < running_.size();) {
      int status = 0;
      const pid_t r = ::waitpid(running_[i].pid, &status, WNOHANG);
      if (r == running_[i].pid) {
        ChildExit exit;
        if (WIFEXITED(status)) exit.exit_code = WEXITSTATUS(status);
        if (WIFSIGNALED(status)) exit.signal = WTERMSIG(status);
        exit.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - running_[i].started).count();
        done.push_back({running_[i].tag, exit});
        running_.erase(running_.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
  };
  reap();
  if (!done.empty()) return done;
  pollfd fd{g_wake[0], POLLIN, 0};
  const int ms = static_cast<int>(timeout.count());
  if (::poll(&fd, 1, ms) > 0) drainWakePipe();
  reap();
  return done;
}

void ChildPool::signalAll(int signal) {
  for (const Child& child : running_) ::kill(child.pid, signal);
}

std::filesystem::path currentExecutable() {
  std::error_code ec;
  auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("sweep: cannot resolve /proc/self/exe: " + ec.message());
  return path;
}

}  // namespace sim
