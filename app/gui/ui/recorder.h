// Recording a run: one frame per step into a frames::FrameSink (a folder of
// frame_NNNNN.png files, or a video file written when the recording stops:
// the formats video::kFormats lists), as `replan-cli render` exports. The
// frames come from a capture function (the App draws the panes).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "notes.h"
#include "frame_sink.h"

namespace replan::ui {

class Recorder {
 public:
  // RGBA pixels of one frame, top row first, and their size. Called with a
  // size of 0 x 0 for the first frame (the capture picks it), then with that
  // size: every frame of a recording has the first one's.
  using Capture = std::function<std::vector<uint8_t>(int& width, int& height)>;

  Recorder(Notes notes, Capture capture);
  ~Recorder();

  // frame_NNNNN.png files a recording into `dir` would overwrite.
  static int framesIn(const std::string& dir);
  // `target` names a video file (by its extension), not an existing folder.
  static bool isVideoFile(const std::string& target);
  // Recording into `target` would replace an existing video file or frames.
  static bool wouldOverwrite(const std::string& target);

  // Starts and takes the first frame; `fps` is a video's frame rate (the speed
  // it was watched at). False + error note when `target` cannot be recorded into.
  bool start(const std::string& target, int fps);
  // One frame (when recording); a failure stops the recording with a note.
  void captureFrame();
  // Ends the recording; a video file is written now.
  void stop();

  bool active() const { return active_; }
  int frames() const { return frames_; }
  // The folder the file dialog should offer next time (the last start's).
  const std::string& folder() const { return folder_; }

 private:
  Notes notes_;
  Capture capture_;
  bool active_ = false;
  std::string target_;  // the folder of PNG frames, or the video file
  std::string folder_;
  int frames_ = 0;
  int width_ = 0, height_ = 0;  // the first frame's size (0 before it)
  std::optional<frames::FrameSink> sink_;
};

}  // namespace replan::ui
