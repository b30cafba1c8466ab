#include "video_out.h"

#include <signal.h>

#include <cerrno>
#include <cstdlib>
#include <system_error>

#include "args.h"

namespace fs = std::filesystem;

namespace replan::cli {

namespace {

// Temporary files `<name>.tmp.PID.N` of exports whose process is gone (killed mid-export).
void removeStaleTemps(const fs::path& target) {
  const std::string prefix = target.filename().string() + ".tmp.";
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code removeError;
      fs::remove(e.path(), removeError);
    }
  }
}

}  // namespace

std::optional<video::Format> videoFormatOfOut(const std::string& option, const std::string& target) {
  std::error_code ec;
  if (fs::is_directory(target, ec)) return std::nullopt;  // an earlier export, whatever its name
  if (const auto f = video::formatForPath(target)) return f;
  if (fs::exists(fs::symlink_status(target, ec))) return std::nullopt;  // ExportDir says what is wrong with it
  const std::string ext = fs::path(target).extension().string();
  if (ext.empty() || ext == ".png" || ext == ".PNG") return std::nullopt;
  throw ArgError(option + " " + target + ": unknown output type '" + ext + "'; give a folder for PNG frames or a " +
                 video::kVideoExtensions + " file");
}

fs::path prepareVideoFile(const std::string& option, const std::string& target) {
  const std::string shown = option + " " + target;
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(target), ec);
  if (ec) throw ArgError(shown + ": " + ec.message());
  const fs::file_status st = fs::status(abs, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) throw ArgError(shown + ": exists and is not a regular file");
  fs::create_directories(abs.parent_path(), ec);
  if (ec) throw ArgError(shown + ": cannot create " + abs.parent_path().string() + ": " + ec.message());
  removeStaleTemps(abs);
  return abs;
}

}  // namespace replan::cli
