// replan-cli: headless entry point; dispatches to one subcommand.
#include <csignal>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string_view>

#include "args.h"
#include "commands.h"
#include "output.h"

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int, char**);
};

constexpr Command kCommands[] = {
    {"planners", "list planner ids, one per line", replan::cli::cmdPlanners},
    {"solve", "solve every query of a MovingAI .scen file, TSV on stdout", replan::cli::cmdSolve},
    {"navigate", "one dynamic navigation in an unknown (or known) world", replan::cli::cmdNavigate},
    {"bench", "the paper's study: time, expansions, trajectory cost per planner and size", replan::cli::cmdBench},
    {"render", "export PNG frames of a run (headless, OSMesa)", replan::cli::cmdRender},
};

void usage(std::ostream& out) {
  out << "usage: replan-cli <command> [options]   (replan-cli <command> --help for details)\n\ncommands:\n";
  for (const Command& c : kCommands) out << "  " << c.name << std::string(10 - std::strlen(c.name), ' ') << c.summary << "\n";
  out << "\n" << replan::cli::kExitCodes << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  // A closed pipe is then an EPIPE write error, reported and exit 1, instead
  // of a silent death by SIGPIPE that looks like success to `a | b`.
  std::signal(SIGPIPE, SIG_IGN);
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    std::ostringstream text;
    usage(text);
    try {
      replan::cli::printText(text.str());
      replan::cli::flushOutput();
    } catch (const replan::cli::OutputError& e) {
      std::cerr << "replan-cli: " << e.what() << '\n';
      return 1;
    }
    return 0;
  }
  for (const Command& c : kCommands)
    if (name == c.name) return c.run(argc - 1, argv + 1);
  std::cerr << "replan-cli: unknown command '" << name << "'\n";
  usage(std::cerr);
  return 2;
}
