// A tmpfs of a few KiB mounted on a folder while the object lives, for tests
// of full disks. Needs root and mount rights; `mounted` says whether it
// worked and `why` what to print when a test is skipped without it.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace test_disk {

struct TinyTmpfs {
  std::filesystem::path dir;
  bool mounted = false;
  std::string why;

  TinyTmpfs(std::filesystem::path d, int kib) : dir(std::move(d)) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const std::string cmd =
        "mount -t tmpfs -o size=" + std::to_string(kib) + "k tmpfs '" + dir.string() + "' 2>/dev/null";
    mounted = std::system(cmd.c_str()) == 0;
    if (!mounted) why = "mount -t tmpfs failed (needs root and mount rights)";
  }
  ~TinyTmpfs() {
    if (mounted && std::system(("umount '" + dir.string() + "'").c_str()) != 0) return;  // leave a busy mount alone
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  TinyTmpfs(const TinyTmpfs&) = delete;
  TinyTmpfs& operator=(const TinyTmpfs&) = delete;
};

}  // namespace test_disk
