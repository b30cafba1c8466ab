// The top level shared by replan-cli and replan-cli-render: `PROGRAM COMMAND
// [options]` runs one subcommand; no command, `--help` or an unknown one
// print the command list.
#pragma once

#include <array>
#include <span>

namespace replan::cli {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);  // argv[0] is the command name
};

// Every command in the order --help lists them. Only `bench` and `render`
// differ between the two executables (drawing or handing over).
std::array<Command, 7> commandTable(int (*bench)(int, char**), int (*render)(int, char**));

// Ignores SIGPIPE and runs the command argv[1] names; returns the exit code.
int runMain(int argc, char** argv, std::span<const Command> commands);

}  // namespace replan::cli
