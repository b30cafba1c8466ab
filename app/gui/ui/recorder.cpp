#include "recorder.h"

#include <cstdio>
#include <filesystem>

#include "capture.h"

namespace fs = std::filesystem;

namespace replan::ui {

Recorder::Recorder(Notes notes, Capture capture) : notes_(std::move(notes)), capture_(std::move(capture)) {}
Recorder::~Recorder() = default;

int Recorder::framesIn(const std::string& dir) {
  int n = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    n += name.rfind("frame_", 0) == 0 && it->path().extension() == ".png";
  }
  return n;
}

bool Recorder::isVideoFile(const std::string& target) {
  std::error_code ec;
  return video::formatForPath(target) && !fs::is_directory(target, ec);
}

bool Recorder::wouldOverwrite(const std::string& target) {
  std::error_code ec;
  return isVideoFile(target) ? fs::exists(target, ec) : framesIn(target) > 0;
}

bool Recorder::start(const std::string& dir, int fps) {
  std::error_code ec;
  if (isVideoFile(dir)) {
    const fs::path parent = fs::absolute(dir, ec).parent_path();
    if (!fs::is_directory(parent, ec)) {
      notes_.error("cannot record into " + dir + ": " + parent.string() + " is not a folder");
      return false;
    }
    target_ = dir;
    folder_ = parent.string();
    active_ = true;
    video_ = true;
    writer_.reset();
    frames_ = 0;
    width_ = height_ = 0;
    fps_ = fps;
    notes_.status("recording into " + dir + " (one frame per step; written when the recording stops)");
    captureFrame();
    return true;
  }
  video_ = false;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) {
    notes_.error("cannot record into " + dir + (ec ? ": " + ec.message() : ": not a folder"));
    return false;
  }
  target_ = dir;
  folder_ = dir;
  active_ = true;
  frames_ = 0;
  width_ = height_ = 0;
  notes_.status("recording frames into " + dir + " (one per step)");
  captureFrame();  // a folder that cannot be written stops the recording here, with the reason
  return true;
}

void Recorder::captureFrame() {
  if (!active_) return;
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", frames_);
  try {
    int w = width_, h = height_;
    const std::vector<uint8_t> rgba = capture_(w, h);
    width_ = w;
    height_ = h;
    if (video_) {
      if (!writer_) {  // the first frame's size is the video's
        video::VideoOptions options;
        options.fps = fps_;
        writer_ = std::make_unique<video::VideoWriter>(target_, w, h, options);
      }
      writer_->addFrame(rgba.data(), w, h);
    } else {
      writePngFile((fs::path(target_) / name).string(), rgba, w, h);
    }
    ++frames_;
  } catch (const std::exception& e) {
    active_ = false;
    writer_.reset();  // removes its unfinished file
    notes_.error("recording stopped after " + std::to_string(frames_) + " frames: " + e.what());
  }
}

void Recorder::stop() {
  if (!active_) return;
  active_ = false;
  if (video_) {
    try {
      if (writer_) writer_->finish();
      writer_.reset();
    } catch (const std::exception& e) {
      writer_.reset();
      notes_.error("recording failed: " + std::string(e.what()) + " (" + target_ + " not written)");
      return;
    }
  }
  notes_.inform("recorded " + std::to_string(frames_) + " frames into " + target_);
}

}  // namespace replan::ui
