// Where a run's frames go: a folder of PNG files (frame_00000.png,
// frame_00001.png, ...) or one video file (.mp4, .webm, .gif: the formats
// video::kFormats lists), whichever the target names. `replan-cli render`
// and the GUI's Record both write through a FrameSink, so the frame names,
// the PNG encoder (png.h) and the video writers are chosen in one place.
//
//   FrameSink out = FrameSink::open("run.mp4", {.fps = 12});
//   for (...) out.add(std::move(rgba), w, h);  // RGBA8, top row first
//   out.finish();                              // run.mp4 appears only now
//
// A video is written under a temporary name and renamed into place by
// finish(); a sink destroyed without finish() removes it. PNG frames are
// written as they come (atomicFiles: each through a temporary file and a
// rename, for a folder that may hold an earlier recording's frames).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "video_writer.h"

namespace replan::frames {

// frame_00000.png, frame_00001.png, ... (at least five digits).
std::string frameName(uint64_t index);
// A name frameName gives: the files an export folder holds.
bool isFrameName(const std::string& fileName);
// The frame files in `dir` (0 if it is not a folder or cannot be read).
int framesIn(const std::string& dir);
// `target` is a video file (its extension is a video format's and it is not
// a folder); otherwise it is a folder of PNG frames.
bool isVideoTarget(const std::string& target);

// A frame could not be written: what() is "PATH: reason".
class FrameError : public std::runtime_error {
 public:
  FrameError(std::string path, std::string reason)
      : std::runtime_error(path + ": " + reason), path_(std::move(path)), reason_(std::move(reason)) {}
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }  // errno text, an encoder's message

 private:
  std::string path_, reason_;
};

struct SinkOptions {
  int fps = 30;  // a video's frame rate
  // Work on other threads: PNG encoding threads, or (any > 0) a video
  // encoded on a thread of its own, so drawing the next frame overlaps it.
  // 0: everything on the caller's thread.
  int threads = 0;
  bool atomicFiles = false;  // PNG frames through a temporary file and a rename each
  // A video's remarks that are not errors (an encoder fallback); null = dropped.
  std::function<void(const std::string&)> note;
};

class FrameSink {
 public:
  // A video file or a folder of PNG frames (which must exist) by
  // isVideoTarget(target). Nothing is created before the first frame.
  static FrameSink open(const std::string& target, const SinkOptions& options = {});
  FrameSink(FrameSink&&) noexcept;
  FrameSink& operator=(FrameSink&&) noexcept;
  ~FrameSink();  // what finish() did not finish is dropped (a video's temporary file removed)

  // A frame: the first one's size is a video's; a later frame of another
  // size is scaled to it. Throws FrameError; after one, every call does.
  void add(std::vector<uint8_t> rgba, int width, int height);
  // A pixel buffer of a frame already written, to fill for add() (saves
  // allocating megabytes a frame); may be empty.
  std::vector<uint8_t> takeBuffer();
  // Waits for what is queued; a video is closed and renamed into place.
  // Throws FrameError.
  void finish();

  const std::string& target() const;
  std::optional<video::Format> videoFormat() const;  // nullopt: PNG frames
  uint64_t frames() const;                           // added so far
  // "PNG", or a video's format and encoder, "MP4 libx264" (after the first frame).
  std::string encoding() const;
  // A video stream's size (even sizes for MP4 and WebM); 0 before the first frame or for PNG frames.
  int videoWidth() const;
  int videoHeight() const;
  const std::string& codecName() const;  // a video's encoder, "" before its first frame or for PNG frames

 private:
  struct Impl;
  explicit FrameSink(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace replan::frames
