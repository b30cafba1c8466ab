#include "gif_palette.h"

#include <algorithm>
#include <climits>

namespace replan::video {

namespace {

uint32_t rgbAt(const uint8_t* p) { return uint32_t{p[0]} << 16 | uint32_t{p[1]} << 8 | p[2]; }

int distance2(uint32_t a, uint32_t b) {
  const int dr = static_cast<int>(a >> 16 & 255) - static_cast<int>(b >> 16 & 255);
  const int dg = static_cast<int>(a >> 8 & 255) - static_cast<int>(b >> 8 & 255);
  const int db = static_cast<int>(a & 255) - static_cast<int>(b & 255);
  return dr * dr + dg * dg + db * db;
}

}  // namespace

void GifPalette::count(const uint8_t* rgba, size_t pixels) {
  // Runs of one colour are counted once per run: flat areas cost little.
  size_t i = 0;
  while (i < pixels) {
    const uint32_t c = rgbAt(rgba + i * 4);
    size_t j = i + 1;
    while (j < pixels && rgbAt(rgba + j * 4) == c) ++j;
    histogram_[c] += j - i;
    i = j;
  }
}

void GifPalette::build() {
  std::vector<std::pair<uint32_t, uint64_t>> byCount(histogram_.begin(), histogram_.end());
  std::sort(byCount.begin(), byCount.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  colours_.clear();
  if (byCount.size() <= kMaxColours) {
    for (const auto& [c, n] : byCount) colours_.push_back(c);
  } else {
    // Most frequent first; a colour close to one already kept waits for a
    // later round with a smaller minimum distance (the last round takes any).
    std::vector<bool> taken(byCount.size(), false);
    for (int minDistance2 : {24 * 24, 12 * 12, 6 * 6, 0}) {
      for (size_t i = 0; i < byCount.size() && colours_.size() < kMaxColours; ++i) {
        if (taken[i]) continue;
        bool far = true;
        for (uint32_t kept : colours_)
          if (distance2(kept, byCount[i].first) < minDistance2) {
            far = false;
            break;
          }
        if (far) {
          colours_.push_back(byCount[i].first);
          taken[i] = true;
        }
      }
    }
  }
  if (colours_.empty()) colours_.push_back(0);
  table_.fill(0xFF000000u);
  index_.clear();
  for (size_t i = 0; i < colours_.size(); ++i) {
    table_[i] = 0xFF000000u | colours_[i];
    index_.emplace(colours_[i], static_cast<uint8_t>(i));
  }
  histogram_.clear();
  built_ = true;
}

uint8_t GifPalette::nearest(uint32_t rgb) {
  const auto found = index_.find(rgb);
  if (found != index_.end()) return found->second;
  int best = INT_MAX;
  uint8_t bestIndex = 0;
  for (size_t i = 0; i < colours_.size(); ++i)
    if (const int d = distance2(colours_[i], rgb); d < best) {
      best = d;
      bestIndex = static_cast<uint8_t>(i);
    }
  index_.emplace(rgb, bestIndex);
  return bestIndex;
}

void GifPalette::map(const uint8_t* rgba, int width, int height, uint8_t* out, int stride) {
  if (!built_) build();
  for (int y = 0; y < height; ++y) {
    const uint8_t* row = rgba + static_cast<size_t>(y) * static_cast<size_t>(width) * 4;
    uint8_t* dst = out + static_cast<size_t>(y) * static_cast<size_t>(stride);
    uint32_t last = rgbAt(row);
    uint8_t lastIndex = nearest(last);
    for (int x = 0; x < width; ++x) {
      const uint32_t c = rgbAt(row + static_cast<size_t>(x) * 4);
      if (c != last) {
        last = c;
        lastIndex = nearest(c);
      }
      dst[x] = lastIndex;
    }
  }
}

}  // namespace replan::video
