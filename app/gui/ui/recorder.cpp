#include "recorder.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace replan::ui {

Recorder::Recorder(Notes notes, Capture capture) : notes_(std::move(notes)), capture_(std::move(capture)) {}
Recorder::~Recorder() = default;

int Recorder::framesIn(const std::string& dir) { return frames::framesIn(dir); }

bool Recorder::isVideoFile(const std::string& target) { return frames::isVideoTarget(target); }

bool Recorder::wouldOverwrite(const std::string& target) {
  std::error_code ec;
  return isVideoFile(target) ? fs::exists(target, ec) : framesIn(target) > 0;
}

bool Recorder::start(const std::string& dir, int fps) {
  std::error_code ec;
  const bool video = isVideoFile(dir);
  if (video) {
    const fs::path parent = fs::absolute(dir, ec).parent_path();
    if (!fs::is_directory(parent, ec)) {
      notes_.error("cannot record into " + dir + ": " + parent.string() + " is not a folder");
      return false;
    }
    folder_ = parent.string();
  } else {
    fs::create_directories(dir, ec);
    if (!fs::is_directory(dir)) {
      notes_.error("cannot record into " + dir + (ec ? ": " + ec.message() : ": not a folder"));
      return false;
    }
    folder_ = dir;
  }
  target_ = dir;
  frames::SinkOptions options;
  options.fps = fps;
  options.atomicFiles = true;  // frames of an earlier recording are replaced whole (the user was asked)
  sink_.emplace(frames::FrameSink::open(dir, options));
  active_ = true;
  frames_ = 0;
  width_ = height_ = 0;
  notes_.status(video ? "recording into " + dir + " (one frame per step; written when the recording stops)"
                      : "recording frames into " + dir + " (one per step)");
  captureFrame();  // a folder that cannot be written stops the recording here, with the reason
  return true;
}

void Recorder::captureFrame() {
  if (!active_) return;
  try {
    int w = width_, h = height_;
    std::vector<uint8_t> rgba = capture_(w, h);
    width_ = w;
    height_ = h;
    sink_->add(std::move(rgba), w, h);  // the first frame's size is a video's
    ++frames_;
  } catch (const std::exception& e) {
    active_ = false;
    sink_.reset();  // removes a video's unfinished file
    notes_.error("recording stopped after " + std::to_string(frames_) + " frames: " + e.what());
  }
}

void Recorder::stop() {
  if (!active_) return;
  active_ = false;
  try {
    sink_->finish();
    sink_.reset();
  } catch (const std::exception& e) {
    sink_.reset();
    notes_.error("recording failed: " + std::string(e.what()) + " (" + target_ + " not written)");
    return;
  }
  notes_.inform("recorded " + std::to_string(frames_) + " frames into " + target_);
}

}  // namespace replan::ui
