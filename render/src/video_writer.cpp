#include "render/video_writer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <vector>

extern char** environ;

namespace render {

std::optional<std::filesystem::path> findOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::string_view rest(path);
  while (true) {
    const auto colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    if (!dir.empty()) {
      const std::filesystem::path candidate = std::filesystem::path(dir) / name;
      if (::access(candidate.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(candidate)) return candidate;
    }
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return std::nullopt;
}

VideoWriter::VideoWriter(const std::filesystem::path& output, int width, int height, double fps)
    : output_(output), width_(width), height_(height) {
  const auto ffmpeg = findOnPath("ffmpeg");
  if (!ffmpeg)
    throw std::runtime_error("--video needs ffmpeg, which is not on PATH: install it with scripts/setup.sh --video");
  partial_ = output_.parent_path() / (output_.stem().string() + ".partial" + output_.extension().string());
  log_ = output_;
  log_ += ".ffmpeg.log";

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  // yuv420p needs even sizes: pad odd frames by one pixel rather than fail.
  std::vector<std::string> args = {ffmpeg->string(), "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo",
                                   "-pix_fmt", "rgb24", "-s", size, "-r", rate, "-i", "-",
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                   partial_.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    throw std::runtime_error("cannot start " + ffmpeg->string() + ": " + std::strerror(rc));
  }
  pid_ = pid;
  pipe_fd_ = fds[1];
}

VideoWriter::~VideoWriter() {
  if (pid_ < 0) return;
  ::close(pipe_fd_);
  ::kill(pid_, SIGTERM);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  std::error_code ignored;
  std::filesystem::remove(partial_, ignored);
}

void VideoWriter::write(const Image& frame) {
  if (pid_ < 0) throw std::runtime_error("video: write after close");
  if (frame.width != width_ || frame.height != height_) throw std::runtime_error("video: frame size changed");
  // A dead ffmpeg must surface as EPIPE here, not as a SIGPIPE that kills the program.
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  const std::uint8_t* data = frame.rgb.data();
  std::size_t left = frame.rgb.size();
  int error = 0;
  while (left > 0) {
    const ssize_t n = ::write(pipe_fd_, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (error == EPIPE) {
    const timespec zero{0, 0};
    sigtimedwait(&block, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (error != 0)
    throw std::runtime_error("ffmpeg stopped accepting frames (" + std::string(std::strerror(error)) + "); see " +
                             log_.string());
}

void VideoWriter::close() {
  if (pid_ < 0) return;
  ::close(pipe_fd_);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ignored;
    std::filesystem::remove(partial_, ignored);
    throw std::runtime_error("ffmpeg failed writing " + output_.string() + "; see " + log_.string());
  }
  std::error_code ec;
  std::filesystem::rename(partial_, output_, ec);
  if (ec) throw std::runtime_error(output_.string() + ": cannot move the video into place: " + ec.message());
  std::filesystem::remove(log_, ec);
}

}  // namespace render
