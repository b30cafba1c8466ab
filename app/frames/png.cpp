// PNG with zlib: filter "Up" on every row (grid images repeat rows inside a
// cell, so most filtered bytes are zero) and a fast deflate level; this is
// several times faster than stb_image_write's encoder at similar sizes.
#include "png.h"

#include "replan/map_io.h"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <stb_image.h>  // decoder only, from libstb (also linked by imgui)

namespace replan::frames {
namespace {

void put32(std::vector<uint8_t>& out, uint32_t v) {
  out.push_back(static_cast<uint8_t>(v >> 24));
  out.push_back(static_cast<uint8_t>(v >> 16));
  out.push_back(static_cast<uint8_t>(v >> 8));
  out.push_back(static_cast<uint8_t>(v));
}

void chunk(std::vector<uint8_t>& out, const char type[4], const uint8_t* data, size_t len) {
  put32(out, static_cast<uint32_t>(len));
  const size_t at = out.size();
  out.insert(out.end(), type, type + 4);
  if (len) out.insert(out.end(), data, data + len);
  put32(out, static_cast<uint32_t>(crc32(0, out.data() + at, static_cast<uInt>(len + 4))));
}

}  // namespace

namespace {

// Per-thread deflate state and scratch: no allocation (nor page faults, nor
// zeroing of megabytes) per frame once the first frame of a size is done.
struct Scratch {
  z_stream z{};
  int level = -100;
  bool ready = false;
  std::vector<uint8_t> row;
  std::vector<uint8_t> out;
  ~Scratch() {
    if (ready) deflateEnd(&z);
  }
  void begin(int lvl) {
    if (ready && lvl == level) {
      deflateReset(&z);
      return;
    }
    if (ready) deflateEnd(&z);
    z = z_stream{};
    if (deflateInit(&z, lvl) != Z_OK) throw std::runtime_error("PNG: zlib init failed");
    ready = true;
    level = lvl;
  }
};

}  // namespace

std::vector<uint8_t> encodePng(const uint8_t* rgba, int width, int height, int level) {
  const size_t px = static_cast<size_t>(width) * static_cast<size_t>(height);
  bool opaque = true;
  for (size_t i = 0; i < px && opaque; ++i) opaque = rgba[i * 4 + 3] == 255;
  const int channels = opaque ? 3 : 4;
  const size_t rowBytes = static_cast<size_t>(width) * channels;
  const size_t stride = static_cast<size_t>(width) * 4;

  thread_local Scratch sc;
  sc.begin(level);
  sc.row.resize(rowBytes + 1);
  const uLong total = static_cast<uLong>(static_cast<size_t>(height) * (rowBytes + 1));
  const size_t bound = deflateBound(&sc.z, total);
  if (sc.out.size() < bound) sc.out.resize(bound);
  sc.z.next_out = sc.out.data();
  sc.z.avail_out = static_cast<uInt>(sc.out.size());

  // Each scanline: filter byte 2 ("Up") then the row minus the row above.
  for (int y = 0; y < height; ++y) {
    const uint8_t* src = rgba + static_cast<size_t>(y) * stride;
    const uint8_t* up = y > 0 ? src - stride : nullptr;
    uint8_t* dst = sc.row.data();
    *dst++ = 2;
    if (opaque) {
      if (up) {
        for (int x = 0; x < width; ++x, src += 4, up += 4, dst += 3) {
          dst[0] = static_cast<uint8_t>(src[0] - up[0]);
          dst[1] = static_cast<uint8_t>(src[1] - up[1]);
          dst[2] = static_cast<uint8_t>(src[2] - up[2]);
        }
      } else {
        for (int x = 0; x < width; ++x, src += 4, dst += 3) std::memcpy(dst, src, 3);
      }
    } else {
      for (size_t i = 0; i < rowBytes; ++i) dst[i] = static_cast<uint8_t>(src[i] - (up ? up[i] : 0));
    }
    sc.z.next_in = sc.row.data();
    sc.z.avail_in = static_cast<uInt>(sc.row.size());
    const int rc = deflate(&sc.z, y + 1 == height ? Z_FINISH : Z_NO_FLUSH);
    if (rc == Z_STREAM_ERROR || sc.z.avail_in != 0) throw std::runtime_error("PNG: zlib compression failed");
  }
  if (sc.z.avail_out == 0) throw std::runtime_error("PNG: zlib output overflow");
  const size_t zlen = sc.z.total_out;

  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  out.reserve(zlen + 64);
  std::vector<uint8_t> ihdr;
  put32(ihdr, static_cast<uint32_t>(width));
  put32(ihdr, static_cast<uint32_t>(height));
  ihdr.insert(ihdr.end(), {8, static_cast<uint8_t>(opaque ? 2 : 6), 0, 0, 0});
  chunk(out, "IHDR", ihdr.data(), ihdr.size());
  chunk(out, "IDAT", sc.out.data(), zlen);
  chunk(out, "IEND", nullptr, 0);
  return out;
}

void writePng(const std::string& path, const uint8_t* rgba, int width, int height, int level, bool atomic) {
  const std::vector<uint8_t> png = encodePng(rgba, width, height, level);
  if (atomic) {
    try {
      writeFileAtomically(path, std::string(png.begin(), png.end()));
    } catch (const std::runtime_error& e) {  // "PATH: reason"
      const std::string what = e.what();
      throw PngFileError(path, what.rfind(path + ": ", 0) == 0 ? what.substr(path.size() + 2) : what);
    }
    return;
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw PngFileError(path, std::strerror(errno));
  errno = 0;
  int err = std::fwrite(png.data(), 1, png.size(), f) == png.size() ? 0 : (errno ? errno : EIO);
  // fclose flushes what stdio still buffers: its failure is a failed write too.
  if (std::fclose(f) != 0 && err == 0) err = errno ? errno : EIO;
  if (err) {
    std::remove(path.c_str());  // no torn or empty file left behind
    throw PngFileError(path, std::strerror(err));
  }
}

std::vector<uint8_t> readPng(const std::string& path, int& width, int& height) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::vector<uint8_t> bytes;
  uint8_t buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) bytes.insert(bytes.end(), buf, buf + n);
  std::fclose(f);
  int channels = 0;
  stbi_uc* px = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width, &height, &channels, 4);
  if (!px) throw std::runtime_error("cannot decode " + path + ": " + stbi_failure_reason());
  std::vector<uint8_t> out(px, px + static_cast<size_t>(width) * height * 4);
  stbi_image_free(px);
  return out;
}

PngWriter::PngWriter(int threads, int level, size_t maxQueued, bool atomic)
    : level_(level), maxQueued_(maxQueued ? maxQueued : 1), atomic_(atomic) {
  for (int i = 0; i < (threads < 1 ? 1 : threads); ++i) workers_.emplace_back([this] { work(); });
}

PngWriter::~PngWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.clear();  // finish() was not called: an abandoned export
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void PngWriter::write(std::string path, std::vector<uint8_t> rgba, int width, int height) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return error_ || queue_.size() < maxQueued_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back({std::move(path), std::move(rgba), width, height});
  changed_.notify_all();
}

std::vector<uint8_t> PngWriter::takeBuffer() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pool_.empty()) return {};
  std::vector<uint8_t> b = std::move(pool_.back());
  pool_.pop_back();
  return b;
}

void PngWriter::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty() && busy_ == 0; });
  if (error_) std::rethrow_exception(error_);
}

uint64_t PngWriter::written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

void PngWriter::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping and drained
    Job job = std::move(queue_.front());
    queue_.pop_front();
    ++busy_;
    changed_.notify_all();
    lock.unlock();
    std::exception_ptr err;
    try {
      writePng(job.path, job.rgba.data(), job.width, job.height, level_, atomic_);
    } catch (...) {
      err = std::current_exception();
    }
    lock.lock();
    if (pool_.size() < maxQueued_ + 2) pool_.push_back(std::move(job.rgba));  // bounded: a few frames
    --busy_;
    if (!err) {
      ++written_;
    } else if (!error_) {
      error_ = err;
      queue_.clear();  // the export stops at its first failed frame
    }
    changed_.notify_all();
  }
}

}  // namespace replan::frames
