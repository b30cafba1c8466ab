#include "input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace replan::detail {

namespace {
const char* kindOf(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}
}  // namespace

std::ifstream openInputFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw MapError(path, 0, std::strerror(errno));  // like cat: "FILE: No such file or directory"
  if (S_ISDIR(st.st_mode)) throw MapError(path, 0, "is a directory");
  if (!S_ISREG(st.st_mode))
    throw MapError(path, 0, std::string("is not a regular file (") + kindOf(st.st_mode) + ")");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapError(path, 0, errno ? std::strerror(errno) : "cannot open");
  return in;
}

MapError readError(const std::string& path, const std::ios_base::failure& e) {
  const std::error_code& code = e.code();
  const bool fromErrno = code.value() != 0 &&
                         (code.category() == std::generic_category() || code.category() == std::system_category());
  return MapError(path, 0, "cannot read: " + (fromErrno ? code.message() : std::string("read error")));
}

}  // namespace replan::detail
