// Video and GIF files from RGBA frames, encoded with FFmpeg's libraries
// (libavcodec, libavformat, libswscale): no intermediate PNG files. GL-free,
// so both `replan-cli render` and the GUI's Record use it.
//
//   VideoWriter w("run.mp4", 800, 800, {30});
//   for (...) w.addFrame(rgba, 800, 800);   // RGBA8, top row first
//   w.finish();                             // run.mp4 appears only now
//
// The file is written under a temporary name beside the target
// (run.mp4.tmp.PID.N) and renamed into place by finish(); a writer
// destroyed without finish() (an error, an exception) removes it, so the
// target is either the complete new file or whatever it was before.
// Formats by extension: .mp4 H.264 (libx264; MPEG-4 part 2 where libavcodec
// has no H.264 encoder, with a note), .webm VP9 (else VP8), .gif 255-colour
// palette without dithering. MP4 and WebM are yuv420p, so odd sizes are padded
// to even by repeating the last column/row. MP4 is "faststart" (the index
// before the frames), so browsers and slide tools play it while it loads.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace replan::video {

enum class Format { Mp4, WebM, Gif };

// The video formats, listed once: the GUI's Record dialog, `render --out`'s
// help and messages, and formatForPath read this table.
struct FormatInfo {
  Format format;
  const char* extension;  // ".mp4"
  const char* name;       // "MP4"
  const char* codec;      // what it holds, for help texts: "H.264"
};
inline constexpr FormatInfo kFormats[] = {
    {Format::Mp4, ".mp4", "MP4", "H.264"},
    {Format::WebM, ".webm", "WebM", "VP9"},
    {Format::Gif, ".gif", "GIF", "255 colours"},
};

// By extension, any case: ".mp4", ".webm", ".gif"; nullopt otherwise.
std::optional<Format> formatForPath(const std::string& path);
const char* formatName(Format f);  // "MP4", "WebM", "GIF"
// ".mp4, .webm or .gif"; with codecs: ".mp4 (H.264), .webm (VP9) or .gif (255 colours)".
std::string videoExtensions(bool withCodecs = false);

// Opening, encoding or writing failed: what() is "PATH: reason".
class VideoError : public std::runtime_error {
 public:
  VideoError(std::string path, std::string reason)
      : std::runtime_error(path + ": " + reason), path_(std::move(path)), reason_(std::move(reason)) {}
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }  // e.g. "No space left on device"

 private:
  std::string path_, reason_;
};

struct VideoOptions {
  int fps = 30;
  // Remarks that are not errors (the MPEG-4 fallback); null = dropped.
  std::function<void(const std::string&)> note;
  // libavcodec encoder names to try in order (empty: the format's own list,
  // e.g. libx264 then mpeg4); any but the first one used gives a note.
  std::vector<std::string> encoders;
};

class VideoWriter {
 public:
  static constexpr int kMinFps = 1, kMaxFps = 120;
  static constexpr int kMaxGifFps = 50;  // GIF delays are 1/100 s; players slow faster ones down
  // A GIF holds back frames up to this many bytes to choose its palette from
  // (all frames of a short run), then fixes it.
  static constexpr size_t kGifPaletteBudget = 256u << 20;

  // Throws std::invalid_argument for an unknown extension or a bad size/fps,
  // VideoError if the encoder or the temporary file cannot be set up.
  VideoWriter(const std::string& path, int width, int height, const VideoOptions& options = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // A frame of any size: one that differs from the writer's is scaled to it.
  // Throws VideoError (the writer is then unusable; the target is untouched).
  void addFrame(const uint8_t* rgba, int width, int height);
  // Flushes the encoder, closes and renames the file into place. VideoError on failure.
  void finish();

  Format format() const;
  const std::string& codecName() const;  // "libx264", "mpeg4", "libvpx-vp9", "gif", ...
  const std::string& path() const;
  uint64_t frames() const;
  int width() const;   // of the stream (even for MP4/WebM)
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace replan::video
