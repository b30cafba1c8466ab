// A VideoWriter fed from another thread: addFrame() queues the frame and
// returns, a worker encodes it, so drawing the next frame overlaps encoding
// this one (replan-cli render). At most `maxQueued` frames wait.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "video_writer.h"

namespace replan::video {

class AsyncVideoWriter {
 public:
  // Opens the writer on the calling thread: its errors are thrown here.
  AsyncVideoWriter(const std::string& path, int width, int height, const VideoOptions& options, size_t maxQueued = 4);
  ~AsyncVideoWriter();  // drops what is queued; the unfinished file is removed
  AsyncVideoWriter(const AsyncVideoWriter&) = delete;
  AsyncVideoWriter& operator=(const AsyncVideoWriter&) = delete;

  // A buffer of an encoded frame to refill (saves megabytes of allocation per frame); may be empty.
  std::vector<uint8_t> takeBuffer();
  // Queues a frame (blocks while the queue is full). After a frame failed,
  // throws its VideoError instead.
  void addFrame(std::vector<uint8_t> rgba, int width, int height);
  // Waits for the queue, then VideoWriter::finish(). Throws the first error.
  void finish();

  const VideoWriter& writer() const { return writer_; }

 private:
  struct Job {
    std::vector<uint8_t> rgba;
    int width, height;
  };
  void work();
  void rethrow();  // with mutex_ held

  VideoWriter writer_;
  size_t maxQueued_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::vector<std::vector<uint8_t>> pool_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace replan::video
