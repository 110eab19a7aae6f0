#include "render/frame_exporter.hpp"

#include <time.h>

#include <cstdio>
#include <stdexcept>

namespace render {

namespace {
// CPU time of the calling thread: what a stage costs, independent of how busy the machine is.
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

FrameExporter::FrameExporter(FrameExportOptions options)
    : options_(std::move(options)), renderer_(options_.render) {
  if (options_.queue_capacity < 1) options_.queue_capacity = 1;
  if (options_.write_frames) {
    std::error_code ec;
    std::filesystem::create_directories(options_.dir / "frames", ec);
    if (ec) throw std::runtime_error((options_.dir / "frames").string() + ": cannot create: " + ec.message());
  }
  if (options_.trail_length >= 2) trails_ = std::make_unique<Trails>(options_.trail_length);
  if (!options_.video.empty())
    video_ = std::make_unique<VideoWriter>(options_.video, options_.render.width, options_.render.height,
                                           options_.video_fps);
  encoder_ = std::thread([this] { encodeLoop(); });
}

FrameExporter::~FrameExporter() {
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "herdsim: frames: %s\n", e.what());
  }
}

std::filesystem::path FrameExporter::framePath(std::int64_t index) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(index));
  return options_.dir / "frames" / name;
}

double FrameExporter::encodeSeconds() const {
  std::lock_guard lock(mutex_);
  return encode_seconds_;
}

void FrameExporter::add(const sim::Snapshot& snapshot) {
  if (closed_) throw std::logic_error("FrameExporter::add after close");
  Job job;
  job.index = next_index_;
  {
    std::lock_guard lock(mutex_);
    if (error_) std::rethrow_exception(error_);
    if (!spare_.empty()) {
      job.image = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  const double start = threadSeconds();
  if (trails_) trails_->record(snapshot);
  renderer_.render(snapshot, job.image, trails_.get());
  render_seconds_ += threadSeconds() - start;
  {
    std::unique_lock lock(mutex_);
    // Back-pressure: wait for room rather than drop the frame.
    changed_.wait(lock, [this] { return queue_.size() < options_.queue_capacity || error_; });
    if (error_) std::rethrow_exception(error_);
    queue_.push_back(std::move(job));
  }
  changed_.notify_all();
  ++next_index_;
}

void FrameExporter::encodeLoop() {
  std::vector<std::uint8_t> bytes;
  while (true) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    const double start = threadSeconds();
    try {
      if (options_.write_frames) {
        encodePng(job.image, options_.png, bytes);
        writeFileReplacing(framePath(job.index), bytes);
      }
      if (video_) video_->write(job.image);
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
    std::lock_guard lock(mutex_);
    encode_seconds_ += threadSeconds() - start;
    spare_.push_back(std::move(job.image));
  }
}

void FrameExporter::close() {
  if (closed_) return;
  closed_ = true;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (encoder_.joinable()) encoder_.join();
  if (error_) {
    video_.reset();
    std::rethrow_exception(error_);
  }
  if (video_) {
    video_->close();
    video_.reset();
  }
  if (options_.write_frames && options_.overview && next_index_ > 0) {
    std::vector<std::filesystem::path> files;
    for (std::int64_t i = 0; i < next_index_; ++i) files.push_back(framePath(i));
    const double start = threadSeconds();
    writeContactSheet(files, overviewPath(), options_.overview_layout);
    overview_seconds_ = threadSeconds() - start;
  }
}

}  // namespace render
