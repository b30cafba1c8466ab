#include "video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <deque>
#include <filesystem>
#include <iterator>
#include <vector>

#include "gif_palette.h"

namespace fs = std::filesystem;

namespace replan::video {

namespace {

std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Encoders in order of preference per format; the first one that opens is used.
std::vector<std::string> encodersFor(Format f) {
  switch (f) {
    case Format::Mp4: return {"libx264", "mpeg4"};
    case Format::WebM: return {"libvpx-vp9", "libvpx"};
    case Format::Gif: return {"gif"};
  }
  return {};
}

const char* muxerFor(Format f) {
  switch (f) {
    case Format::Mp4: return "mp4";
    case Format::WebM: return "webm";
    case Format::Gif: return "gif";
  }
  return "";
}

// Settings for screen content: fast, sharp enough for thin lines and text.
void configure(AVCodecContext* c, const std::string& name, AVDictionary** opts) {
  if (name == "libx264") {
    av_dict_set(opts, "preset", "veryfast", 0);
    av_dict_set(opts, "crf", "20", 0);
  } else if (name == "mpeg4") {
    c->flags |= AV_CODEC_FLAG_QSCALE;
    c->global_quality = FF_QP2LAMBDA * 3;
  } else if (name == "libvpx-vp9") {
    c->bit_rate = 0;  // constant quality
    av_dict_set(opts, "crf", "32", 0);
    av_dict_set(opts, "deadline", "realtime", 0);
    av_dict_set(opts, "cpu-used", "8", 0);
    av_dict_set(opts, "row-mt", "1", 0);
  } else if (name == "libvpx") {
    c->bit_rate = 4'000'000;  // VP8's crf is a cap under this rate
    av_dict_set(opts, "crf", "10", 0);
    av_dict_set(opts, "deadline", "realtime", 0);
    av_dict_set(opts, "cpu-used", "8", 0);
  }
}

std::atomic<unsigned> tempCounter{0};

}  // namespace

std::optional<Format> formatForPath(const std::string& path) {
  const std::string ext = lowerExtension(path);
  for (const FormatInfo& f : kFormats)
    if (ext == f.extension) return f.format;
  return std::nullopt;
}

const char* formatName(Format f) {
  for (const FormatInfo& i : kFormats)
    if (i.format == f) return i.name;
  return "";
}

std::string videoExtensions(bool withCodecs) {
  std::string s;
  const size_t n = std::size(kFormats);
  for (size_t i = 0; i < n; ++i) {
    s += i == 0 ? "" : i + 1 == n ? " or " : ", ";
    s += kFormats[i].extension;
    if (withCodecs) s += std::string(" (") + kFormats[i].codec + ")";
  }
  return s;
}

struct VideoWriter::Impl {
  std::string path, temp, codec;
  Format format = Format::Mp4;
  int fps = 30;
  int width = 0, height = 0;  // of the stream
  int padFromW = 0, padFromH = 0;  // the odd size padded to width x height (0: none)
  uint64_t frames = 0;
  bool finished = false, failed = false;

  AVFormatContext* mux = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  int swsW = 0, swsH = 0;
  AVPixelFormat swsOut = AV_PIX_FMT_NONE;

  std::vector<uint8_t> staged;  // a padded or scaled RGBA frame
  GifPalette palette;
  std::deque<std::vector<uint8_t>> held;  // GIF frames waiting for the palette
  size_t heldBytes = 0;

  ~Impl() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&enc);
    if (mux) {
      if (mux->pb) avio_closep(&mux->pb);
      avformat_free_context(mux);
    }
    if (!finished && !temp.empty()) ::unlink(temp.c_str());
  }

  [[noreturn]] void fail(const std::string& reason) {
    failed = true;
    throw VideoError(path, reason);
  }
  void check(int code, const char* what) {
    if (code < 0) fail(std::string(what) + ": " + avError(code));
  }

  // The frame scaled (or padded) to the stream's size, as RGBA.
  const uint8_t* rgbaAtStreamSize(const uint8_t* rgba, int w, int h) {
    if (w == width && h == height) return rgba;
    staged.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
    if (w == padFromW && h == padFromH) {  // repeat the last column and row
      for (int y = 0; y < height; ++y) {
        const uint8_t* src = rgba + static_cast<size_t>(std::min(y, h - 1)) * static_cast<size_t>(w) * 4;
        uint8_t* dst = staged.data() + static_cast<size_t>(y) * static_cast<size_t>(width) * 4;
        std::memcpy(dst, src, static_cast<size_t>(w) * 4);
        for (int x = w; x < width; ++x) std::memcpy(dst + x * 4, src + (w - 1) * 4, 4);
      }
    } else {
      convert(rgba, w, h, AV_PIX_FMT_RGBA);
      uint8_t* dst[4] = {staged.data(), nullptr, nullptr, nullptr};
      const int dstStride[4] = {width * 4, 0, 0, 0};
      const uint8_t* src[4] = {rgba, nullptr, nullptr, nullptr};
      const int srcStride[4] = {w * 4, 0, 0, 0};
      sws_scale(sws, src, srcStride, 0, h, dst, dstStride);
    }
    return staged.data();
  }

  // Prepares `sws` for w x h RGBA -> the stream's size in `out`.
  void convert(const uint8_t*, int w, int h, AVPixelFormat out) {
    if (sws && swsW == w && swsH == h && swsOut == out) return;
    sws_freeContext(sws);
    sws = sws_getContext(w, h, AV_PIX_FMT_RGBA, width, height, out, SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (!sws) fail("cannot convert " + std::to_string(w) + "x" + std::to_string(h) + " frames");
    swsW = w;
    swsH = h;
    swsOut = out;
  }

  void send(AVFrame* f) {
    check(avcodec_send_frame(enc, f), "encoding");
    for (;;) {
      const int r = avcodec_receive_packet(enc, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "encoding");
      av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(mux, packet), "writing");
    }
  }

  void encodeGif(const uint8_t* rgba) {
    check(av_frame_make_writable(frame), "encoding");
    palette.map(rgba, width, height, frame->data[0], frame->linesize[0]);
    std::memcpy(frame->data[1], palette.table().data(), AVPALETTE_SIZE);
    frame->pts = static_cast<int64_t>(frames++);
    send(frame);
  }

  void releaseHeld() {
    palette.build();
    while (!held.empty()) {
      encodeGif(held.front().data());
      held.pop_front();
    }
    heldBytes = 0;
  }

  void open(const VideoOptions& options) {
    const std::vector<std::string> names = options.encoders.empty() ? encodersFor(format) : options.encoders;
    std::string tried;
    for (const std::string& name : names) {
      const AVCodec* found = avcodec_find_encoder_by_name(name.c_str());
      if (!found) {
        tried += (tried.empty() ? "" : ", ") + name + " (not in this libavcodec)";
        continue;
      }
      AVCodecContext* c = avcodec_alloc_context3(found);
      if (!c) fail("out of memory");
      c->width = width;
      c->height = height;
      c->time_base = AVRational{1, fps};
      c->framerate = AVRational{fps, 1};
      c->pix_fmt = format == Format::Gif ? AV_PIX_FMT_PAL8 : AV_PIX_FMT_YUV420P;
      c->gop_size = 10 * fps;
      c->thread_count = 0;  // as many as the encoder likes
      if (format != Format::Gif) {
        c->colorspace = AVCOL_SPC_SMPTE170M;  // what swscale's default RGB -> YUV matrix is
        c->color_range = AVCOL_RANGE_MPEG;
      }
      if (mux->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
      AVDictionary* opts = nullptr;
      configure(c, name, &opts);
      const int r = avcodec_open2(c, found, &opts);
      av_dict_free(&opts);
      if (r < 0) {
        avcodec_free_context(&c);
        tried += (tried.empty() ? "" : ", ") + name + " (" + avError(r) + ")";
        continue;
      }
      enc = c;
      codec = name;
      if (name != names.front() && options.note)
        options.note("no " + names.front() + " encoder, " + formatName(format) + " written with " + name + " instead");
      return;
    }
    fail("no usable encoder: " + tried);
  }
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, const VideoOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  av_log_set_level(AV_LOG_ERROR);  // no encoder banners and statistics on stderr
  const std::optional<Format> format = formatForPath(path);
  if (!format) throw std::invalid_argument(path + ": not a video file name (use " + videoExtensions() + ")");
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument(path + ": bad frame size " + std::to_string(width) + "x" + std::to_string(height));
  const int maxFps = *format == Format::Gif ? kMaxGifFps : kMaxFps;
  if (options.fps < kMinFps || options.fps > maxFps)
    throw std::invalid_argument(path + ": " + std::to_string(options.fps) + " frames/s; " + formatName(*format) +
                                " takes " + std::to_string(kMinFps) + " to " + std::to_string(maxFps));
  m.path = path;
  m.format = *format;
  m.fps = options.fps;
  m.width = width;
  m.height = height;
  if (m.format != Format::Gif && (width % 2 || height % 2)) {  // yuv420p: even sizes only
    m.padFromW = width;
    m.padFromH = height;
    m.width += width % 2;
    m.height += height % 2;
  }

  // The temporary file beside the target, created here so its name is ours.
  for (;;) {
    m.temp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(tempCounter++);
    const int fd = ::open(m.temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      break;
    }
    if (errno != EEXIST) {
      const int err = errno;
      m.temp.clear();
      m.fail(std::strerror(err));
    }
  }

  m.check(avformat_alloc_output_context2(&m.mux, nullptr, muxerFor(m.format), m.temp.c_str()), "setting up");
  m.open(options);
  m.stream = avformat_new_stream(m.mux, nullptr);
  if (!m.stream) m.fail("out of memory");
  m.check(avcodec_parameters_from_context(m.stream->codecpar, m.enc), "setting up");
  m.stream->time_base = m.enc->time_base;
  m.stream->avg_frame_rate = AVRational{m.fps, 1};
  m.check(avio_open(&m.mux->pb, m.temp.c_str(), AVIO_FLAG_WRITE), "opening");
  // MP4: the index (moov) before the frames (mdat), so a browser or slide
  // tool plays the file while it is still loading. The muxer moves it there
  // in av_write_trailer, rewriting the temporary file in place (it reopens
  // it by name for reading); a full disk then fails finish() like any write.
  AVDictionary* muxOpts = nullptr;
  if (m.format == Format::Mp4) av_dict_set(&muxOpts, "movflags", "+faststart", 0);
  const int header = avformat_write_header(m.mux, &muxOpts);
  const bool unused = av_dict_count(muxOpts) > 0;  // left in the dictionary: the muxer does not know it
  av_dict_free(&muxOpts);
  m.check(header, "writing");
  if (unused) m.fail("this libavformat's mp4 muxer has no movflags=+faststart");

  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  if (!m.frame || !m.packet) m.fail("out of memory");
  m.frame->format = m.enc->pix_fmt;
  m.frame->width = m.width;
  m.frame->height = m.height;
  m.check(av_frame_get_buffer(m.frame, 0), "setting up");
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::addFrame(const uint8_t* rgba, int width, int height) {
  Impl& m = *impl_;
  if (m.failed || m.finished) throw VideoError(m.path, m.failed ? "an earlier frame failed" : "already finished");
  if (!rgba || width < 1 || height < 1) m.fail("empty frame");
  if (m.format == Format::Gif) {
    const uint8_t* px = m.rgbaAtStreamSize(rgba, width, height);
    const size_t bytes = static_cast<size_t>(m.width) * static_cast<size_t>(m.height) * 4;
    if (m.palette.built()) {
      m.encodeGif(px);
      return;
    }
    m.palette.count(px, bytes / 4);
    m.held.emplace_back(px, px + bytes);
    m.heldBytes += bytes;
    if (m.heldBytes >= kGifPaletteBudget) m.releaseHeld();
    return;
  }
  const uint8_t* src = rgba;
  int w = width, h = height;
  if (w == m.padFromW && h == m.padFromH) {
    src = m.rgbaAtStreamSize(rgba, w, h);
    w = m.width;
    h = m.height;
  }
  m.convert(src, w, h, AV_PIX_FMT_YUV420P);
  m.check(av_frame_make_writable(m.frame), "encoding");
  const uint8_t* in[4] = {src, nullptr, nullptr, nullptr};
  const int inStride[4] = {w * 4, 0, 0, 0};
  sws_scale(m.sws, in, inStride, 0, h, m.frame->data, m.frame->linesize);
  m.frame->pts = static_cast<int64_t>(m.frames++);
  m.send(m.frame);
}

void VideoWriter::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  if (m.failed) throw VideoError(m.path, "an earlier frame failed");
  if (m.frames == 0 && m.held.empty()) m.fail("no frames");
  if (m.format == Format::Gif && !m.palette.built()) m.releaseHeld();
  m.send(nullptr);
  m.check(av_write_trailer(m.mux), "writing");
  m.check(avio_closep(&m.mux->pb), "writing");
  // Durable before it replaces the target.
  const int fd = ::open(m.temp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    m.fail(std::strerror(err));
  }
  ::close(fd);
  if (::rename(m.temp.c_str(), m.path.c_str()) != 0) m.fail(std::strerror(errno));
  m.finished = true;
}

Format VideoWriter::format() const { return impl_->format; }
const std::string& VideoWriter::codecName() const { return impl_->codec; }
const std::string& VideoWriter::path() const { return impl_->path; }
uint64_t VideoWriter::frames() const { return impl_->frames + impl_->held.size(); }
int VideoWriter::width() const { return impl_->width; }
int VideoWriter::height() const { return impl_->height; }

}  // namespace replan::video
