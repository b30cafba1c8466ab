// Decodes a video or GIF file with libavformat/libavcodec (for tests): the
// stream's codec, size, frame rate and every frame, optionally as RGBA.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace video_test {

struct Probe {
  std::string codec;         // "h264", "vp9", "gif", ...
  int width = 0, height = 0;
  AVRational rate{0, 1};     // the stream's average frame rate
  double seconds = 0;        // the last frame's end time
  int frames = 0;            // decoded frames
  std::vector<std::vector<uint8_t>> rgba;  // with keepFrames: each decoded frame as RGBA
};

inline Probe probe(const std::string& path, bool keepFrames = false) {
  Probe p;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) throw std::runtime_error("cannot open " + path);
  struct Cleanup {
    AVFormatContext** fmt;
    AVCodecContext* dec = nullptr;
    AVFrame* frame = av_frame_alloc();
    AVPacket* pkt = av_packet_alloc();
    SwsContext* sws = nullptr;
    ~Cleanup() {
      sws_freeContext(sws);
      av_packet_free(&pkt);
      av_frame_free(&frame);
      avcodec_free_context(&dec);
      avformat_close_input(fmt);
    }
  } c{&fmt};
  if (avformat_find_stream_info(fmt, nullptr) < 0) throw std::runtime_error("no stream info in " + path);
  const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (si < 0) throw std::runtime_error("no video stream in " + path);
  AVStream* st = fmt->streams[si];
  const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
  if (!codec) throw std::runtime_error("no decoder for " + path);
  c.dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(c.dec, st->codecpar);
  if (avcodec_open2(c.dec, codec, nullptr) < 0) throw std::runtime_error("cannot open the decoder for " + path);
  p.codec = avcodec_get_name(st->codecpar->codec_id);
  p.width = st->codecpar->width;
  p.height = st->codecpar->height;
  p.rate = st->avg_frame_rate;
  int64_t end = 0;
  auto drain = [&] {
    while (avcodec_receive_frame(c.dec, c.frame) == 0) {
      ++p.frames;
      const int64_t t = c.frame->best_effort_timestamp + c.frame->pkt_duration;
      if (t > end) end = t;
      if (keepFrames) {
        c.sws = sws_getCachedContext(c.sws, c.frame->width, c.frame->height, static_cast<AVPixelFormat>(c.frame->format),
                                     c.frame->width, c.frame->height, AV_PIX_FMT_RGBA, SWS_POINT, nullptr, nullptr,
                                     nullptr);
        std::vector<uint8_t> out(static_cast<size_t>(c.frame->width) * c.frame->height * 4);
        uint8_t* dst[4] = {out.data(), nullptr, nullptr, nullptr};
        const int stride[4] = {c.frame->width * 4, 0, 0, 0};
        sws_scale(c.sws, c.frame->data, c.frame->linesize, 0, c.frame->height, dst, stride);
        p.rgba.push_back(std::move(out));
      }
    }
  };
  while (av_read_frame(fmt, c.pkt) >= 0) {
    if (c.pkt->stream_index == si) {
      if (avcodec_send_packet(c.dec, c.pkt) < 0) throw std::runtime_error("bad packet in " + path);
      drain();
    }
    av_packet_unref(c.pkt);
  }
  avcodec_send_packet(c.dec, nullptr);
  drain();
  p.seconds = static_cast<double>(end) * av_q2d(st->time_base);
  return p;
}

}  // namespace video_test
