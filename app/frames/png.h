// PNG files, the one encoder of the project (zlib, fast settings): frames of
// exports and recordings, screenshots, plots; an asynchronous writer so an
// export overlaps drawing with compression; a decoder for tests. GL-free.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace replan::frames {

// RGBA8 pixels, top row first -> PNG file bytes (RGB when every alpha is 255).
// level: zlib level 0..9.
std::vector<uint8_t> encodePng(const uint8_t* rgba, int width, int height, int level = 1);
// A PNG file could not be written: what() is "PATH: reason".
class PngFileError : public std::runtime_error {
 public:
  PngFileError(std::string path, std::string reason)
      : std::runtime_error(path + ": " + reason), path_(std::move(path)), reason_(std::move(reason)) {}
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }  // strerror text, e.g. "No space left on device"

 private:
  std::string path_, reason_;
};

// Writes the file, checking every write and the close; on failure removes
// what it wrote and throws PngFileError. `atomic`: through a temporary file
// and a rename (writeFileAtomically), for a file that may replace another.
void writePng(const std::string& path, const uint8_t* rgba, int width, int height, int level = 1, bool atomic = false);
// Reads a PNG as RGBA8 (for tests); throws std::runtime_error on failure.
std::vector<uint8_t> readPng(const std::string& path, int& width, int& height);

// Encodes and writes on worker threads; at most `maxQueued` frames wait.
class PngWriter {
 public:
  // `atomic`: every file through a temporary file and a rename (writePng).
  explicit PngWriter(int threads = 1, int level = 1, size_t maxQueued = 8, bool atomic = false);
  ~PngWriter();  // finishes the queue
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;

  // Queues a frame (blocks while the queue is full). Once a frame failed to
  // write, throws that frame's PngFileError instead (and every call after),
  // and the frames still queued are dropped: an export stops at its first
  // failed frame.
  void write(std::string path, std::vector<uint8_t> rgba, int width, int height);
  // A pixel buffer of an already written frame, to fill and pass to write()
  // (saves allocating megabytes per frame); empty if none is free yet.
  std::vector<uint8_t> takeBuffer();
  // Waits for every queued frame; throws the first write error, if any.
  // Destroying the writer without finish() drops the frames still queued.
  void finish();
  uint64_t written() const;

 private:
  struct Job {
    std::string path;
    std::vector<uint8_t> rgba;
    int width, height;
  };
  void work();

  int level_;
  size_t maxQueued_;
  bool atomic_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::vector<std::vector<uint8_t>> pool_;
  size_t busy_ = 0;
  bool stopping_ = false;
  uint64_t written_ = 0;
  std::exception_ptr error_;  // the first failed frame's PngFileError
  std::vector<std::thread> workers_;
};

}  // namespace replan::frames

// The names the exporter and the tests used while this lived in app/headless.
namespace replan::headless {
using frames::encodePng;
using frames::PngFileError;
using frames::PngWriter;
using frames::readPng;
using frames::writePng;
}  // namespace replan::headless
