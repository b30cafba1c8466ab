#include "frame_sink.h"

#include <cstdio>
#include <filesystem>
#include <regex>

#include "async_video_writer.h"
#include "png.h"

namespace fs = std::filesystem;

namespace replan::frames {

std::string frameName(uint64_t index) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "frame_%05llu.png", static_cast<unsigned long long>(index));
  return buf;
}

bool isFrameName(const std::string& fileName) {
  static const std::regex frame(R"(frame_\d{5,}\.png)");
  return std::regex_match(fileName, frame);
}

int framesIn(const std::string& dir) {
  int n = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    n += isFrameName(it->path().filename().string());
  return n;
}

bool isVideoTarget(const std::string& target) {
  std::error_code ec;
  return video::formatForPath(target) && !fs::is_directory(target, ec);
}

struct FrameSink::Impl {
  std::string target;
  SinkOptions options;
  std::optional<video::Format> format;
  uint64_t frames = 0;
  bool failed = false;
  std::string failure;
  // PNG frames: a writer pool with threads, else written here.
  std::unique_ptr<PngWriter> png;
  // A video, made at the first frame (its size).
  std::unique_ptr<video::VideoWriter> video;
  std::unique_ptr<video::AsyncVideoWriter> asyncVideo;

  const video::VideoWriter* writer() const { return asyncVideo ? &asyncVideo->writer() : video.get(); }

  // Runs `f`, turning the writers' errors into FrameError (and remembering it).
  template <class F>
  void guarded(F&& f) {
    if (failed) throw FrameError(target, failure);
    try {
      f();
    } catch (const video::VideoError& e) {
      fail(e.path(), e.reason());
    } catch (const PngFileError& e) {
      fail(e.path(), e.reason());
    } catch (const std::invalid_argument& e) {  // a video's size or rate
      fail(target, e.what());
    }
  }
  [[noreturn]] void fail(const std::string& path, const std::string& reason) {
    failed = true;
    failure = reason;
    asyncVideo.reset();  // removes the unfinished file
    video.reset();
    throw FrameError(path, reason);
  }

  void openVideo(int width, int height) {
    video::VideoOptions vo;
    vo.fps = options.fps;
    vo.note = options.note;
    if (options.threads > 0) asyncVideo = std::make_unique<video::AsyncVideoWriter>(target, width, height, vo);
    else video = std::make_unique<video::VideoWriter>(target, width, height, vo);
  }
};

FrameSink::FrameSink(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FrameSink::FrameSink(FrameSink&&) noexcept = default;
FrameSink& FrameSink::operator=(FrameSink&&) noexcept = default;
FrameSink::~FrameSink() = default;

FrameSink FrameSink::open(const std::string& target, const SinkOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->target = target;
  impl->options = options;
  if (isVideoTarget(target)) impl->format = video::formatForPath(target);
  else if (options.threads > 0) impl->png = std::make_unique<PngWriter>(options.threads, 1, 8, options.atomicFiles);
  return FrameSink(std::move(impl));
}

void FrameSink::add(std::vector<uint8_t> rgba, int width, int height) {
  Impl& m = *impl_;
  m.guarded([&] {
    if (m.format) {
      if (!m.writer()) m.openVideo(width, height);
      if (m.asyncVideo) m.asyncVideo->addFrame(std::move(rgba), width, height);
      else m.video->addFrame(rgba.data(), width, height);
    } else {
      const std::string path = (fs::path(m.target) / frameName(m.frames)).string();
      if (width <= 0 || height <= 0 || rgba.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 4)
        throw PngFileError(path, "no image to write (" + std::to_string(width) + "x" + std::to_string(height) + ")");
      if (m.png) m.png->write(path, std::move(rgba), width, height);
      else writePng(path, rgba.data(), width, height, 1, m.options.atomicFiles);
    }
  });
  ++m.frames;
}

std::vector<uint8_t> FrameSink::takeBuffer() {
  if (impl_->png) return impl_->png->takeBuffer();
  if (impl_->asyncVideo) return impl_->asyncVideo->takeBuffer();
  return {};
}

void FrameSink::finish() {
  Impl& m = *impl_;
  m.guarded([&] {
    if (m.png) m.png->finish();
    if (m.asyncVideo) m.asyncVideo->finish();
    if (m.video) m.video->finish();
  });
}

const std::string& FrameSink::target() const { return impl_->target; }
std::optional<video::Format> FrameSink::videoFormat() const { return impl_->format; }
uint64_t FrameSink::frames() const { return impl_->frames; }

std::string FrameSink::encoding() const {
  if (!impl_->format) return "PNG";
  const std::string name = video::formatName(*impl_->format);
  return impl_->writer() ? name + " " + impl_->writer()->codecName() : name;
}

int FrameSink::videoWidth() const { return impl_->writer() ? impl_->writer()->width() : 0; }
int FrameSink::videoHeight() const { return impl_->writer() ? impl_->writer()->height() : 0; }

const std::string& FrameSink::codecName() const {
  static const std::string none;
  return impl_->writer() ? impl_->writer()->codecName() : none;
}

}  // namespace replan::frames
