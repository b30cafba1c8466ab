// libFuzzer target: the .lesson reader (TOML through toml++, then validation).
// Map and costs files are refused (allowFiles false), so inputs touch no files.
#include <sstream>
#include <string>

#include "replan/lesson.h"
#include "replan/map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const replan::Lesson lesson = replan::readLesson(in, "fuzz.lesson", "", false);
    (void)replan::lessonSummary(lesson);
  } catch (const replan::MapError&) {
  }
  return 0;
}
