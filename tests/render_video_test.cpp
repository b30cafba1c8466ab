// `replan-cli render --out run.mp4|run.webm|run.gif` and the VideoWriter
// behind it (also the GUI's Record): the files decode with libavcodec, hold
// the same frames as the PNG export of the same run, honour --fps, and a
// failed export leaves no file, temporary or partial, behind.
#include <catch2/catch.hpp>

#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "async_video_writer.h"
#include "gif_palette.h"
#include "png.h"
#include "run_cli.h"
#include "tiny_tmpfs.h"
#include "video_probe.h"
#include "video_writer.h"

namespace fs = std::filesystem;
namespace headless = replan::headless;
namespace video = replan::video;
using namespace cli_test;

namespace {

// A small run of the demo: fast, and still a few dozen frames.
const std::vector<std::string> kSmall = {"render", "--size", "160x128", "--every", "4"};

Run render(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = kSmall;
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back("--out");
  args.push_back(out.string());
  return cli(args);
}

size_t pngFrames(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  return n;
}

// Files whose name holds ".tmp." (the writers' temporary files) under `dir`.
size_t tempFiles(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    n += e.path().filename().string().find(".tmp.") != std::string::npos;
  return n;
}

video::VideoOptions atFps(int fps) {
  video::VideoOptions o;
  o.fps = fps;
  return o;
}

// The top-level boxes of an MP4 file in file order: type and size. A box is
// a 4-byte big-endian size and a 4-character type; size 1 means a 64-bit
// size follows, size 0 that the box runs to the end of the file.
std::vector<std::pair<std::string, uint64_t>> topLevelBoxes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const uint64_t length = fs::file_size(path);
  auto be = [&](int bytes) {
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v = v << 8 | static_cast<uint8_t>(in.get());
    return v;
  };
  std::vector<std::pair<std::string, uint64_t>> boxes;
  for (uint64_t at = 0; at + 8 <= length;) {
    in.seekg(static_cast<std::streamoff>(at));
    uint64_t size = be(4);
    std::string type(4, ' ');
    in.read(type.data(), 4);
    if (size == 1) size = be(8);
    else if (size == 0) size = length - at;
    if (!in || size < 8 || size > length - at) throw std::runtime_error(path.string() + ": bad box at " + std::to_string(at));
    boxes.emplace_back(type, size);
    at += size;
  }
  return boxes;
}

// Whether the MP4's index (moov) comes before its frames (mdat): "faststart".
bool moovBeforeMdat(const fs::path& path) {
  const auto boxes = topLevelBoxes(path);
  const auto first = [&](const char* type) {
    return std::find_if(boxes.begin(), boxes.end(), [&](const auto& b) { return b.first == type; });
  };
  return first("moov") != boxes.end() && first("mdat") != boxes.end() && first("moov") < first("mdat");
}

double rate(const video_test::Probe& p) { return p.rate.den ? static_cast<double>(p.rate.num) / p.rate.den : 0; }

// A frame of `colours` vertical stripes, each its own colour.
std::vector<uint8_t> stripes(int w, int h, int colours, int shift = 0) {
  std::vector<uint8_t> px(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int c = (x * colours / w + shift) % colours;
      uint8_t* p = &px[(static_cast<size_t>(y) * w + x) * 4];
      p[0] = static_cast<uint8_t>(c * 37);
      p[1] = static_cast<uint8_t>(c * 11 + y % 2);
      p[2] = static_cast<uint8_t>(255 - c * 5);
      p[3] = 255;
    }
  return px;
}

}  // namespace

TEST_CASE("render to MP4, WebM and GIF: decodable, the PNG export's frame count and size", "[render][video]") {
  const fs::path dir = scratch() / "formats";
  const Run png = render(dir / "frames");
  INFO(png.err);
  REQUIRE(png.code == 0);
  const size_t frames = pngFrames(dir / "frames");
  REQUIRE(frames > 10);

  const std::map<std::string, std::string> codecs = {{"run.mp4", "h264"}, {"run.webm", "vp9"}, {"run.gif", "gif"}};
  for (const auto& [name, codec] : codecs) {
    INFO(name);
    const Run r = render(dir / name);
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("wrote " + std::to_string(frames) + " frames to"));
    CHECK_THAT(r.err, Catch::Contains("frames/s"));
    const video_test::Probe p = video_test::probe((dir / name).string());
    CHECK(p.codec == codec);
    CHECK(p.frames == static_cast<int>(frames));
    CHECK(p.width == 160);
    CHECK(p.height == 128);
    CHECK(rate(p) == Approx(30).margin(0.5));  // the default
    if (name == "run.mp4") CHECK(moovBeforeMdat(dir / name));  // plays while loading
  }
  CHECK(tempFiles(dir) == 0);

  // A killed export's temporary file (its process is gone) goes with the next export; a live one's stays.
  std::ofstream(dir / "run.mp4.tmp.999999999.0") << "partial";
  const std::string live = "run.mp4.tmp." + std::to_string(::getpid()) + ".0";
  std::ofstream(dir / live) << "partial";
  REQUIRE(render(dir / "run.mp4").code == 0);
  CHECK(!fs::exists(dir / "run.mp4.tmp.999999999.0"));
  CHECK(fs::exists(dir / live));
  fs::remove(dir / live);
}

TEST_CASE("render GIF frames are the PNG frames: exact colours on all but anti-aliased pixels", "[render][video]") {
  const fs::path dir = scratch() / "gif_pixels";
  REQUIRE(render(dir / "frames").code == 0);
  REQUIRE(render(dir / "run.gif").code == 0);
  const video_test::Probe p = video_test::probe((dir / "run.gif").string(), true);
  REQUIRE(p.rgba.size() == pngFrames(dir / "frames"));
  for (size_t i : {size_t{0}, p.rgba.size() / 2, p.rgba.size() - 1}) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", i);
    int w = 0, h = 0;
    const std::vector<uint8_t> ref = headless::readPng((dir / "frames" / name).string(), w, h);
    REQUIRE(ref.size() == p.rgba[i].size());
    size_t same = 0;
    for (size_t k = 0; k < ref.size(); k += 4)
      same += ref[k] == p.rgba[i][k] && ref[k + 1] == p.rgba[i][k + 1] && ref[k + 2] == p.rgba[i][k + 2];
    INFO("frame " << i << ": " << same << " of " << ref.size() / 4 << " pixels exact");
    CHECK(same >= ref.size() / 4 * 97 / 100);
  }
}

TEST_CASE("render --fps sets the stream's rate", "[render][video]") {
  const fs::path dir = scratch() / "fps";
  for (const std::string name : {"run.mp4", "run.webm"}) {
    INFO(name);
    const Run r = render(dir / name, {"--fps", "12"});
    INFO(r.err);
    REQUIRE(r.code == 0);
    const video_test::Probe p = video_test::probe((dir / name).string());
    CHECK(rate(p) == Approx(12).margin(0.01));
    CHECK(p.seconds == Approx(p.frames / 12.0).epsilon(0.02));
  }
  // GIF delays are in 1/100 s: 1/12 s is 8 or 9 of them, so the length is close, not exact.
  REQUIRE(render(dir / "run.gif", {"--fps", "12"}).code == 0);
  const video_test::Probe gif = video_test::probe((dir / "run.gif").string());
  CHECK(gif.seconds == Approx(gif.frames / 12.0).epsilon(0.05));
  REQUIRE(render(dir / "slow.gif", {"--fps", "5"}).code == 0);
  const video_test::Probe slow = video_test::probe((dir / "slow.gif").string());
  CHECK(slow.seconds == Approx(slow.frames / 5.0).epsilon(0.02));
}

TEST_CASE("render pads an odd size to even for MP4 and keeps it for GIF", "[render][video]") {
  const fs::path dir = scratch() / "odd";
  const std::vector<std::string> odd = {"render", "--size", "161x127", "--max-frames", "3"};
  auto args = odd;
  args.insert(args.end(), {"--out", (dir / "odd.mp4").string()});
  REQUIRE(cli(args).code == 0);
  const video_test::Probe mp4 = video_test::probe((dir / "odd.mp4").string());
  CHECK(mp4.width == 162);
  CHECK(mp4.height == 128);
  CHECK(mp4.frames == 3);
  args = odd;
  args.insert(args.end(), {"--out", (dir / "odd.gif").string()});
  REQUIRE(cli(args).code == 0);
  const video_test::Probe gif = video_test::probe((dir / "odd.gif").string());
  CHECK(gif.width == 161);
  CHECK(gif.height == 127);
}

TEST_CASE("render refuses an unknown --out extension and a bad --fps with exit 2, creating nothing",
          "[render][video]") {
  const fs::path dir = scratch() / "bad";
  fs::create_directories(dir);
  Run r = render(dir / "run.avi");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown output type '.avi'") && Catch::Contains(".mp4, .webm or .gif"));
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {"--fps", "0"}, {"--fps", "121"}, {"--fps", "x"}}) {
    r = render(dir / "run.mp4", bad);
    CHECK(r.code == 2);
  }
  r = render(dir / "run.gif", {"--fps", "60"});  // GIF: at most 50
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("--fps 60: a GIF plays at most 50 frames/s"));
  r = render(dir / "frames", {"--fps", "10"});  // PNG frames have no rate
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("only for a video file"));
  CHECK(fs::is_empty(dir));
}

TEST_CASE("render to a video on a full disk: exit 1, the earlier file unchanged, no temporary file",
          "[render][video][io]") {
  test_disk::TinyTmpfs disk(scratch() / "tiny_video", 64);
  if (!disk.mounted) {
    WARN("skipped the full-disk case: " << disk.why);
    return;
  }
  for (const std::string name : {"run.mp4", "run.gif", "run.webm"}) {
    INFO(name);
    const fs::path target = disk.dir / name;
    REQUIRE(cli({"render", "--size", "64x64", "--max-frames", "2", "--out", target.string()}).code == 0);
    const std::string before = slurp(target);
    REQUIRE(!before.empty());
    // The whole demo run at 240x240 (about 100 KiB in each format) does not fit in 64 KiB.
    const std::vector<std::string> big = {"render", "--size", "240x240", "--out", target.string()};
    const Run r = cli(big);
    INFO(r.err);
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::Contains("writing " + name + ": ") && Catch::Contains("No space left on device") &&
                          Catch::Contains("is unchanged)"));
    CHECK(r.out.empty());
    CHECK(slurp(target) == before);
    CHECK(tempFiles(disk.dir) == 0);
    fs::remove(target);
    const Run fresh = cli(big);
    CHECK(fresh.code == 1);
    CHECK_THAT(fresh.err, Catch::Contains("was not created)"));
    CHECK(!fs::exists(target));
    CHECK(tempFiles(disk.dir) == 0);
  }
}

TEST_CASE("VideoWriter: the file appears only at finish(), a writer dropped unfinished leaves nothing",
          "[render][video]") {
  const fs::path dir = scratch() / "writer";
  fs::create_directories(dir);
  const fs::path path = dir / "w.mp4";
  {
    video::VideoWriter w(path.string(), 64, 48, atFps(10));
    const auto px = stripes(64, 48, 4);
    w.addFrame(px.data(), 64, 48);
    CHECK(!fs::exists(path));
    CHECK(tempFiles(dir) == 1);
  }
  CHECK(tempFiles(dir) == 0);
  CHECK(!fs::exists(path));

  // Frames of another size are scaled to the first one's.
  video::VideoWriter w(path.string(), 64, 48, atFps(10));
  for (int i = 0; i < 5; ++i) {
    const auto px = stripes(i % 2 ? 100 : 64, i % 2 ? 30 : 48, 4, i);
    w.addFrame(px.data(), i % 2 ? 100 : 64, i % 2 ? 30 : 48);
  }
  w.finish();
  CHECK(w.frames() == 5);
  const video_test::Probe p = video_test::probe(path.string());
  CHECK(p.frames == 5);
  CHECK(p.width == 64);
  CHECK(p.height == 48);
  CHECK(rate(p) == Approx(10));
  CHECK(tempFiles(dir) == 0);

  CHECK_THROWS_AS(video::VideoWriter((dir / "w.mkv").string(), 64, 48), std::invalid_argument);
  CHECK_THROWS_AS(video::VideoWriter((dir / "w.gif").string(), 64, 48, atFps(51)), std::invalid_argument);
  CHECK_THROWS_AS(video::VideoWriter((dir / "missing" / "w.gif").string(), 64, 48), video::VideoError);
  video::VideoWriter empty((dir / "e.gif").string(), 8, 8);
  CHECK_THROWS_AS(empty.finish(), video::VideoError);
}

TEST_CASE("VideoWriter falls back to the next encoder with a note (MPEG-4 part 2 where there is no H.264)",
          "[render][video]") {
  const fs::path dir = scratch() / "fallback";
  fs::create_directories(dir);
  std::string note;
  video::VideoOptions o;
  o.encoders = {"no-such-encoder", "mpeg4"};
  o.note = [&](const std::string& text) { note = text; };
  video::VideoWriter w((dir / "f.mp4").string(), 64, 48, o);
  CHECK(w.codecName() == "mpeg4");
  CHECK_THAT(note, Catch::Contains("no no-such-encoder encoder") && Catch::Contains("mpeg4 instead"));
  for (int i = 0; i < 4; ++i) w.addFrame(stripes(64, 48, 4, i).data(), 64, 48);
  w.finish();
  const video_test::Probe p = video_test::probe((dir / "f.mp4").string());
  CHECK(p.codec == "mpeg4");
  CHECK(p.frames == 4);

  o.encoders = {"no-such-encoder"};
  CHECK_THROWS_WITH(video::VideoWriter((dir / "g.mp4").string(), 64, 48, o), Catch::Contains("no usable encoder"));
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  CHECK(left == std::vector<std::string>{"f.mp4"});  // no temporary file of the failed one
}

TEST_CASE("AsyncVideoWriter encodes every queued frame in order, dropped unfinished it leaves nothing",
          "[render][video]") {
  const fs::path dir = scratch() / "async";
  fs::create_directories(dir);
  {
    video::AsyncVideoWriter w((dir / "dropped.gif").string(), 40, 30, atFps(10), 2);
    for (int i = 0; i < 6; ++i) w.addFrame(stripes(40, 30, 3, i), 40, 30);
  }
  CHECK(fs::is_empty(dir));
  video::AsyncVideoWriter w((dir / "a.gif").string(), 40, 30, atFps(10), 2);
  for (int i = 0; i < 9; ++i) {
    std::vector<uint8_t> buffer = w.takeBuffer();
    const auto px = stripes(40, 30, 3, i);
    buffer.assign(px.begin(), px.end());
    w.addFrame(std::move(buffer), 40, 30);
  }
  w.finish();
  const video_test::Probe p = video_test::probe((dir / "a.gif").string(), true);
  REQUIRE(p.frames == 9);
  for (int i = 0; i < 9; ++i) CHECK(p.rgba[static_cast<size_t>(i)] == stripes(40, 30, 3, i));  // 6 colours: exact
}

TEST_CASE("GifPalette keeps every colour when they fit, and the frequent ones exactly when not", "[render][video]") {
  video::GifPalette few;
  const auto px = stripes(200, 10, 40);
  few.count(px.data(), px.size() / 4);
  few.build();
  CHECK(few.size() == 80);  // 40 stripes x 2 row parities
  std::vector<uint8_t> idx(200 * 10);
  few.map(px.data(), 200, 10, idx.data(), 200);
  for (size_t i = 0; i < idx.size(); ++i) {
    const uint32_t c = few.table()[idx[i]];
    REQUIRE((c >> 16 & 255) == px[i * 4]);
    REQUIRE((c >> 8 & 255) == px[i * 4 + 1]);
    REQUIRE((c & 255) == px[i * 4 + 2]);
  }

  // 1000 rare colours (one pixel each) and 3 flat ones covering the rest.
  const int w = 1000, h = 20;
  std::vector<uint8_t> many(static_cast<size_t>(w) * h * 4, 255);
  const uint8_t flat[3][3] = {{10, 20, 30}, {200, 40, 40}, {40, 200, 90}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &many[(static_cast<size_t>(y) * w + x) * 4];
      if (y == 0) {
        p[0] = static_cast<uint8_t>(x);
        p[1] = static_cast<uint8_t>(x >> 8);
        p[2] = 77;
      } else {
        const uint8_t* f = flat[x * 3 / w];
        p[0] = f[0];
        p[1] = f[1];
        p[2] = f[2];
      }
    }
  video::GifPalette quantized;
  quantized.count(many.data(), many.size() / 4);
  CHECK(quantized.distinctCounted() == 1003);
  quantized.build();
  CHECK(quantized.size() == video::GifPalette::kMaxColours);
  std::vector<uint8_t> out(static_cast<size_t>(w) * h);
  quantized.map(many.data(), w, h, out.data(), w);
  for (size_t i = w; i < out.size(); ++i) {  // every flat pixel exact
    const uint32_t c = quantized.table()[out[i]];
    REQUIRE((c >> 16 & 255) == many[i * 4]);
    REQUIRE((c >> 8 & 255) == many[i * 4 + 1]);
    REQUIRE((c & 255) == many[i * 4 + 2]);
  }
}

TEST_CASE("topLevelBoxes reads 32-bit, 64-bit and to-the-end box sizes", "[render][video]") {
  const fs::path path = scratch() / "boxes.mp4";
  {
    std::ofstream out(path, std::ios::binary);
    const unsigned char bytes[] = {0, 0, 0, 12, 'f', 't', 'y', 'p', 'i', 's', 'o', 'm',          // 12 bytes
                                   0, 0, 0, 1,  'm', 'd', 'a', 't', 0, 0, 0, 0, 0, 0, 0, 20,  // 64-bit: 20
                                   1, 2, 3, 4,                                                 // its payload
                                   0, 0, 0, 0,  'm', 'o', 'o', 'v', 9, 9};                   // to the end
    out.write(reinterpret_cast<const char*>(bytes), sizeof bytes);
  }
  using Boxes = std::vector<std::pair<std::string, uint64_t>>;
  CHECK(topLevelBoxes(path) == Boxes{{"ftyp", 12}, {"mdat", 20}, {"moov", 10}});
  CHECK_FALSE(moovBeforeMdat(path));
}

TEST_CASE("VideoWriter writes MP4 faststart (moov before mdat) with either encoder", "[render][video]") {
  const fs::path dir = scratch() / "faststart";
  fs::create_directories(dir);
  for (const std::string encoder : {"libx264", "mpeg4"}) {
    INFO(encoder);
    video::VideoOptions o = atFps(10);
    o.encoders = {encoder};
    const fs::path path = dir / (encoder + ".mp4");
    video::VideoWriter w(path.string(), 64, 48, o);
    for (int i = 0; i < 12; ++i) w.addFrame(stripes(64, 48, 4, i).data(), 64, 48);
    w.finish();
    const auto boxes = topLevelBoxes(path);
    INFO(boxes.size() << " boxes, first " << boxes.front().first);
    CHECK(boxes.front().first == "ftyp");
    CHECK(moovBeforeMdat(path));
    CHECK(video_test::probe(path.string()).frames == 12);
  }
  CHECK(tempFiles(dir) == 0);
}

TEST_CASE("VideoWriter: a disk that fills up in the MP4's faststart pass fails finish(), the earlier file unchanged",
          "[render][video][io]") {
  // Many small frames make a large index (moov, several bytes per frame), so
  // the frames, written as they come, fit where the file with its index in
  // front of them (moved there by the trailer's second pass) does not.
  const int frames = 1500;
  const auto write = [&](const fs::path& path) {
    video::VideoWriter w(path.string(), 32, 32, atFps(30));
    for (int i = 0; i < frames; ++i) w.addFrame(stripes(32, 32, 4, i / 100).data(), 32, 32);
    w.finish();
  };
  const fs::path reference = scratch() / "faststart_reference.mp4";
  write(reference);
  REQUIRE(moovBeforeMdat(reference));
  uint64_t moov = 0;
  for (const auto& [type, size] : topLevelBoxes(reference)) moov += type == "moov" ? size : 0;
  const uint64_t whole = fs::file_size(reference), page = 4096;
  const auto pages = [&](uint64_t bytes) { return (bytes + page - 1) / page; };
  INFO("the file " << whole << " bytes, its index " << moov);
  REQUIRE(pages(whole) >= pages(whole - moov) + 2);  // room for the frames alone, not for the index too

  test_disk::TinyTmpfs disk(scratch() / "tiny_faststart", static_cast<int>(pages(whole) * 4 + 64));
  if (!disk.mounted) {
    WARN("skipped the full-disk case: " << disk.why);
    return;
  }
  const fs::path target = disk.dir / "lesson.mp4", filler = disk.dir / "filler";
  std::ofstream(target) << "the earlier video";
  const auto freeBytes = [&] {
    struct statvfs v {};
    REQUIRE(::statvfs(disk.dir.c_str(), &v) == 0);
    return static_cast<uint64_t>(v.f_bavail) * v.f_frsize;
  };
  const auto leaveFree = [&](uint64_t freePages) {  // fills the disk up to that many free pages
    const uint64_t now = freeBytes() + (fs::exists(filler) ? fs::file_size(filler) : 0);
    REQUIRE(now >= freePages * page);
    std::ofstream(filler, std::ios::binary) << std::string(now - freePages * page, 'x');
    REQUIRE(freeBytes() == freePages * page);
  };

  leaveFree(pages(whole - moov) + 1);
  {
    video::VideoWriter w(target.string(), 32, 32, atFps(30));
    REQUIRE_NOTHROW([&] {  // the frames fit
      for (int i = 0; i < frames; ++i) w.addFrame(stripes(32, 32, 4, i / 100).data(), 32, 32);
    }());
    CHECK_THROWS_WITH(w.finish(), Catch::Contains("writing: No space left on device"));
    CHECK_THROWS_WITH(w.finish(), Catch::Contains("an earlier frame failed"));  // and stays failed
  }
  CHECK(slurp(target) == "the earlier video");
  CHECK(tempFiles(disk.dir) == 0);

  leaveFree(pages(whole) + 1);  // room for the whole file: the same frames make it
  write(target);
  CHECK(moovBeforeMdat(target));
  CHECK(fs::file_size(target) == whole);
  CHECK(tempFiles(disk.dir) == 0);
}
