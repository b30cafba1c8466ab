#include "dispatch.h"

#include <csignal>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string_view>

#include "args.h"
#include "commands.h"
#include "output.h"

namespace replan::cli {

namespace {

void usage(std::ostream& out, std::span<const Command> commands) {
  out << "usage: replan-cli <command> [options]   (replan-cli <command> --help for details)\n\ncommands:\n";
  for (const Command& c : commands) {
    const size_t length = std::strlen(c.name);
    out << "  " << c.name << std::string(length < 10 ? 10 - length : 2, ' ') << c.summary << "\n";
  }
  out << "\n" << kExitCodes << "\n";
}

}  // namespace

std::array<Command, 7> commandTable(int (*bench)(int, char**), int (*render)(int, char**)) {
  return {{
      {"planners", "list planner ids, one per line", cmdPlanners},
      {"solve", "solve every query of a MovingAI .scen file, TSV on stdout", cmdSolve},
      {"navigate", "dynamic navigation in an unknown (or known) world: one query or a whole .scen file", cmdNavigate},
      {"bench", "the paper's study: time, expansions, trajectory cost per planner and size", bench},
      {"render", "export PNG frames of a run (headless, OSMesa)", render},
      {"lesson", "check a .lesson file: its summary, and a dry run of every pane (--run)", cmdLesson},
      {"paint-terrain", "paint a map's free cells with seeded blobs of terrain costs: .map + .costs", cmdPaintTerrain},
  }};
}

int runMain(int argc, char** argv, std::span<const Command> commands) {
  // A closed pipe is then an EPIPE write error, reported and exit 1, instead
  // of a silent death by SIGPIPE that looks like success to `a | b`.
  std::signal(SIGPIPE, SIG_IGN);
  if (argc < 2) {
    usage(std::cerr, commands);
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    std::ostringstream text;
    usage(text, commands);
    try {
      printText(text.str());
      flushOutput();
    } catch (const OutputError& e) {
      std::cerr << "replan-cli: " << e.what() << '\n';
      return 1;
    }
    return 0;
  }
  for (const Command& c : commands)
    if (name == c.name) return c.run(argc - 1, argv + 1);
  std::cerr << "replan-cli: unknown command '" << name << "'\n";
  usage(std::cerr, commands);
  return 2;
}

}  // namespace replan::cli
