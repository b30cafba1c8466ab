#include "export_dir.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>  // renameat2 (glibc 2.28+, with _GNU_SOURCE, which g++ defines)
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "args.h"
#include "output.h"

namespace fs = std::filesystem;

namespace replan::cli {

namespace {

// A fresh empty folder `<parent>/.<name>.<tag>-<pid>-<n>`, with the
// permissions the umask gives any new folder (mkdtemp would make it 0700,
// and the folder becomes the export).
fs::path makeSibling(const fs::path& target, const char* tag) {
  const std::string stem =
      (target.parent_path() / ("." + target.filename().string() + "." + tag + "-" + std::to_string(::getpid()) + "-"))
          .string();
  for (int n = 0;; ++n) {
    const std::string path = stem + std::to_string(n);
    if (::mkdir(path.c_str(), 0777) == 0) return path;
    if (errno != EEXIST || n > 1000) throwOutputError("a folder beside " + target.string(), errno);
  }
}


bool isSameOrInside(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return true;
}

}  // namespace

void removeLeftoversOfGoneProcesses(const fs::path& dir, const std::string& prefix) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code removeError;
      fs::remove_all(e.path(), removeError);
    }
  }
}

ExportDir::ExportDir(fs::path target, fs::path staging) : target_(std::move(target)), staging_(std::move(staging)) {}

ExportDir::ExportDir(ExportDir&& other) noexcept
    : target_(std::move(other.target_)), staging_(std::move(other.staging_)), committed_(other.committed_) {
  other.committed_ = true;  // the moved-from one owns nothing
}

ExportDir::~ExportDir() {
  if (committed_ || staging_.empty()) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

ExportDir ExportDir::prepare(const std::string& option, const std::string& target,
                             const std::function<bool(const std::string&)>& isExportFile) {
  const std::string shown = option + " " + target;
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(target), ec);
  if (ec) throw ArgError(shown + ": " + ec.message());
  if (abs == abs.root_path() || abs.filename().empty()) throw ArgError(shown + ": give a folder below " + abs.string());
  if (const fs::path cwd = fs::current_path(ec); !ec && isSameOrInside(cwd, abs))
    throw ArgError(shown + ": is the current folder or holds it; the export replaces the whole folder, give another one");

  struct stat st {};  // st_mode stays 0 when the target does not exist
  if (::stat(abs.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw ArgError(shown + ": exists and is not a folder");
    struct stat parent {};
    if (::stat(abs.parent_path().c_str(), &parent) == 0 && parent.st_dev != st.st_dev)
      throw ArgError(shown + ": is a mount point; the export replaces the whole folder, give a folder inside it");
    for (const fs::directory_entry& e : fs::directory_iterator(abs, ec)) {
      const std::string name = e.path().filename().string();
      std::error_code typeError;
      if (e.symlink_status(typeError).type() != fs::file_type::regular || !isExportFile(name))
        throw ArgError(shown + ": holds '" + name +
                       "', which is not part of an earlier export; the export replaces the whole folder, so give a "
                       "new or empty folder");
    }
    if (ec) throw ArgError(shown + ": cannot list: " + ec.message());
  } else if (errno != ENOENT) {
    throw ArgError(shown + ": " + std::strerror(errno));
  }
  fs::create_directories(abs.parent_path(), ec);
  if (ec) throw ArgError(shown + ": cannot create " + abs.parent_path().string() + ": " + ec.message());
  // Staging folders `.<name>.partial-PID-N` of killed exports: the target never depended on them.
  removeLeftoversOfGoneProcesses(abs.parent_path(), "." + abs.filename().string() + ".partial-");
  ExportDir out(abs, makeSibling(abs, "partial"));
  if (st.st_mode) ::chmod(out.staging_.c_str(), st.st_mode & 07777);  // the replaced folder's permissions
  return out;
}

void ExportDir::commit() {
  if (committed_) return;
  if (::rename(staging_.c_str(), target_.c_str()) == 0) {  // no earlier export (or an empty folder)
    committed_ = true;
    return;
  }
  if (errno != EEXIST && errno != ENOTEMPTY) throwOutputError(target_.string() + " (moving the export into place)", errno);
  fs::path old;
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    old = staging_;  // now holds the previous export
  } else {
    old = makeSibling(target_, "old");
    if (::rename(target_.c_str(), old.c_str()) != 0) {
      const int err = errno;
      ::rmdir(old.c_str());
      throwOutputError(target_.string() + " (moving the previous export aside)", err);
    }
    if (::rename(staging_.c_str(), target_.c_str()) != 0) {
      const int err = errno;
      ::rename(old.c_str(), target_.c_str());  // the previous export back in its place
      throwOutputError(target_.string() + " (moving the export into place)", err);
    }
  }
  committed_ = true;
  std::error_code ec;
  fs::remove_all(old, ec);
  if (ec) std::cerr << "replan-cli: warning: could not remove the previous export " << old.string() << ": " << ec.message() << "\n";
}

}  // namespace replan::cli
