// A folder of exported files (render's PNG frames) that replaces the previous
// export only once the new one is complete:
//
//   ExportDir out = ExportDir::prepare("--out", "frames", isFrameName);  // checks, makes .frames.partial-PID-N
//   ... write every file into out.staging() ...
//   out.commit();  // the staging folder takes the target's place, the old export is removed
//
// Until commit() the target is untouched; an ExportDir destroyed without
// commit() (a failed write, any exception) removes its staging folder, so a
// failed export leaves the previous one exactly as it was and no partial
// frames anywhere. commit() swaps the two folders in one step
// (renameat2 RENAME_EXCHANGE) where the filesystem can, else it renames the old
// folder aside, the new one into place and then removes the old one. Staging
// folders left by a killed export are removed by the next prepare().
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace replan::cli {

class ExportDir {
 public:
  // `option` names the option in messages ("--out"). A target that exists
  // must be a folder holding only files `isExportFile` accepts (an earlier
  // export), so replacing it destroys nothing else; it must not be the
  // current folder (or hold it) nor a mount point. Bad targets are an
  // ArgError (exit 2); a staging folder that cannot be created is an
  // OutputError (exit 1). Missing parent folders are created.
  static ExportDir prepare(const std::string& option, const std::string& target,
                           const std::function<bool(const std::string& fileName)>& isExportFile);

  ExportDir(ExportDir&& other) noexcept;
  ExportDir& operator=(ExportDir&&) = delete;
  ~ExportDir();  // removes the staging folder unless committed

  const std::filesystem::path& target() const { return target_; }    // absolute, symlinks resolved
  const std::filesystem::path& staging() const { return staging_; }  // write the export here

  // Puts the staging folder in the target's place. OutputError if that fails
  // (the previous export is then still in place). A leftover old folder that
  // cannot be removed is only a warning on stderr.
  void commit();

 private:
  ExportDir(std::filesystem::path target, std::filesystem::path staging);
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

// Removes the entries of `dir` named PREFIX + PID + ... whose process PID is
// gone (files or folders a killed export left behind); errors are ignored.
void removeLeftoversOfGoneProcesses(const std::filesystem::path& dir, const std::string& prefix);

}  // namespace replan::cli
