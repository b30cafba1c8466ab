// Runs the real replan-cli (REPLAN_CLI) with arguments, capturing its exit
// code, stdout and stderr, for tests of the command line.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cli_test {

namespace fs = std::filesystem;

struct Run {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A scratch directory for this test process, removed at exit.
struct ScratchDir {
  fs::path path;
  ScratchDir() : path(fs::temp_directory_path() / ("replan_test_" + std::to_string(::getpid()))) {
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};
inline fs::path scratch() {
  static const ScratchDir dir;
  return dir.path;
}

inline std::string cliCommand(const std::vector<std::string>& args) {
  std::string cmd = shellQuote(REPLAN_CLI);
  for (const std::string& a : args) cmd += " " + shellQuote(a);
  return cmd;
}

inline int exitCodeOf(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

// Runs replan-cli with `args` (in `cwd` if given), stdin from /dev/null.
inline Run cli(const std::vector<std::string>& args, const fs::path& cwd = {}) {
  const fs::path out = scratch() / "stdout", err = scratch() / "stderr";
  std::string cmd = cwd.empty() ? "" : "cd " + shellQuote(cwd.string()) + " && ";
  cmd += cliCommand(args);
  cmd += " >" + shellQuote(out.string()) + " 2>" + shellQuote(err.string()) + " </dev/null";
  const int status = std::system(cmd.c_str());
  Run r;
  r.code = exitCodeOf(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// Runs replan-cli with its stdout sent to `stdoutTo` (a shell redirection or
// pipe such as ">/dev/full" or "| head -c 1"); out is empty, code is
// replan-cli's own exit code (not the pipe reader's).
inline Run cliStdoutTo(const std::vector<std::string>& args, const std::string& stdoutTo) {
  const fs::path err = scratch() / "stderr", code = scratch() / "code";
  const std::string cmd = "{ " + cliCommand(args) + " 2>" + shellQuote(err.string()) + " </dev/null; echo $? >" +
                          shellQuote(code.string()) + "; } " + stdoutTo;
  std::system(cmd.c_str());
  Run r;
  r.err = slurp(err);
  const std::string c = slurp(code);
  r.code = c.empty() ? -1 : std::stoi(c);
  return r;
}

}  // namespace cli_test
