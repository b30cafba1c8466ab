#include "video_out.h"

#include <system_error>

#include "args.h"
#include "export_dir.h"

namespace fs = std::filesystem;

namespace replan::cli {

std::optional<video::Format> videoFormatOfOut(const std::string& option, const std::string& target) {
  std::error_code ec;
  if (fs::is_directory(target, ec)) return std::nullopt;  // an earlier export, whatever its name
  if (const auto f = video::formatForPath(target)) return f;
  if (fs::exists(fs::symlink_status(target, ec))) return std::nullopt;  // ExportDir says what is wrong with it
  const std::string ext = fs::path(target).extension().string();
  if (ext.empty() || ext == ".png" || ext == ".PNG") return std::nullopt;
  throw ArgError(option + " " + target + ": unknown output type '" + ext + "'; give a folder for PNG frames or a " +
                 video::videoExtensions() + " file");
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
  // Temporary files `<name>.tmp.PID.N` of killed exports.
  removeLeftoversOfGoneProcesses(abs.parent_path(), abs.filename().string() + ".tmp.");
  return abs;
}

}  // namespace replan::cli
