// The palette of an animated GIF: one fixed table of at most 255 colours for
// the whole file (the 256th entry stays free for the GIF encoder's
// "unchanged pixel" trick), chosen from the colours the frames use, and the
// mapping of RGBA pixels onto it without dithering: a pixel takes its exact
// colour if the palette has it, else the nearest entry, so flat areas stay
// flat. The renderer's pictures have few flat colours plus anti-aliased
// edges; the flat colours are the frequent ones and are always kept exactly.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace replan::video {

class GifPalette {
 public:
  static constexpr size_t kMaxColours = 255;

  // Counts the colours of a frame (RGBA, alpha ignored) before build().
  void count(const uint8_t* rgba, size_t pixels);
  // Fixes the palette: every colour if they fit, else the most frequent ones,
  // spread out so near-duplicates of a kept colour do not take slots first.
  void build();
  bool built() const { return built_; }
  size_t size() const { return colours_.size(); }
  size_t distinctCounted() const { return histogram_.size(); }
  // AV_PIX_FMT_PAL8 layout: 256 native-endian 0xAARRGGBB words.
  const std::array<uint32_t, 256>& table() const { return table_; }
  // RGBA rows -> palette indices (`stride` bytes per output row).
  void map(const uint8_t* rgba, int width, int height, uint8_t* out, int stride);

 private:
  uint8_t nearest(uint32_t rgb);

  std::unordered_map<uint32_t, uint64_t> histogram_;  // 0xRRGGBB -> pixels
  std::vector<uint32_t> colours_;                     // 0xRRGGBB, the palette
  std::array<uint32_t, 256> table_{};
  std::unordered_map<uint32_t, uint8_t> index_;  // every colour met while mapping
  bool built_ = false;
};

}  // namespace replan::video
