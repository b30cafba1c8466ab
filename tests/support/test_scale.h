// How many random cases a test runs. The Release suite runs every case; the
// sanitizer suite (scripts/test-sanitize.sh) sets REPLAN_TEST_SCALE to a
// fraction so its ~3x slower binaries run fewer random cases of the same kind.
// Only counts of seeded random cases go through this, never limits or fixed cases.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace test_scale {

// REPLAN_TEST_SCALE in (0, 1], default 1; anything unparsable or out of range is 1.
inline double factor() {
  static const double f = [] {
    const char* s = std::getenv("REPLAN_TEST_SCALE");
    if (!s || !*s) return 1.0;
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    return *end == '\0' && v > 0 && v <= 1 ? v : 1.0;
  }();
  return f;
}

// `full` scaled down, rounded up, at least 1.
template <class T>
T scaled(T full) {
  return std::max<T>(T{1}, static_cast<T>(std::ceil(static_cast<double>(full) * factor())));
}

}  // namespace test_scale
