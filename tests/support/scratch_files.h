// Fresh scratch folders under the test build's output folder, and whole-file
// reads and writes, for the tests that save and open files through the GUI.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace scratch_files {

namespace fs = std::filesystem;

// An empty folder REPLAN_TEST_OUTPUT_DIR/group/name (removed first if it exists).
inline fs::path freshFolder(const std::string& group, const std::string& name) {
  const fs::path dir = fs::path(REPLAN_TEST_OUTPUT_DIR) / group / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeText(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

}  // namespace scratch_files
