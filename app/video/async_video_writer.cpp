#include "async_video_writer.h"

namespace replan::video {

AsyncVideoWriter::AsyncVideoWriter(const std::string& path, int width, int height, const VideoOptions& options,
                                   size_t maxQueued)
    : writer_(path, width, height, options), maxQueued_(maxQueued ? maxQueued : 1), worker_([this] { work(); }) {}

AsyncVideoWriter::~AsyncVideoWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  worker_.join();
}

void AsyncVideoWriter::rethrow() {
  if (error_) std::rethrow_exception(error_);
}

std::vector<uint8_t> AsyncVideoWriter::takeBuffer() {
  std::lock_guard lock(mutex_);
  if (pool_.empty()) return {};
  std::vector<uint8_t> b = std::move(pool_.back());
  pool_.pop_back();
  return b;
}

void AsyncVideoWriter::addFrame(std::vector<uint8_t> rgba, int width, int height) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < maxQueued_ || error_; });
  rethrow();
  queue_.push_back({std::move(rgba), width, height});
  lock.unlock();
  changed_.notify_all();
}

void AsyncVideoWriter::finish() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
    rethrow();
  }
  writer_.finish();  // the worker is idle and stays so: nothing is queued any more
}

void AsyncVideoWriter::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || (!queue_.empty() && !error_); });
    if (stopping_) return;
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr failed;
    try {
      writer_.addFrame(job.rgba.data(), job.width, job.height);
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (failed) {
      error_ = failed;
      queue_.clear();
    } else if (pool_.size() < maxQueued_ + 1) {
      pool_.push_back(std::move(job.rgba));
    }
    changed_.notify_all();
  }
}

}  // namespace replan::video
