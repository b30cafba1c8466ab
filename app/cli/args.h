// Command-line options of one replan-cli subcommand.
//
// Declare the options, parse, then read them with typed getters:
//
//   Args args("solve", "solve every query of a MovingAI .scen file");
//   args.required("map", "FILE", "MovingAI .map file")
//       .optional("connectivity", "4|8", "neighbours per cell", "8")
//       .flag("known", "the agent knows the whole map")
//       .note("Output: TSV on stdout, one row per query.");
//   return runCommand(args, argc, argv, [&] {
//     const int c = args.integer("connectivity", 4, 8);
//     ...
//     return 0;
//   });
//
// Accepted forms: `--name value` and `--name=value` for options, `--name` for
// flags, `--help`/`-h` anywhere (prints the help generated from the
// declarations to stdout, exit 0). Every mistake (unknown option, missing
// value or required option, an option given twice, a positional argument, a
// value a getter cannot convert) is an ArgError whose message names the
// option; runCommand prints it on stderr and returns 2.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "replan/grid.h"

namespace replan::cli {

// Bad input on the command line (or in a file it names): exit code 2.
class ArgError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  Args(std::string command, std::string summary);

  // An option that must be given; `valueName` is shown in the help (FILE, N, X,Y).
  Args& required(const std::string& name, const std::string& valueName, const std::string& help);
  // An option that may be omitted; getters then return `defaultValue` ("" = no default: use has()).
  Args& optional(const std::string& name, const std::string& valueName, const std::string& help,
                 const std::string& defaultValue = "");
  // A switch without a value.
  Args& flag(const std::string& name, const std::string& help);
  // A paragraph appended to the help (output format, exit codes, examples).
  Args& note(const std::string& text);

  // Parses argv[1..argc) (argv[0] is the subcommand name). Returns false if
  // help was asked for (the caller prints help() and exits 0). Throws ArgError.
  bool parse(int argc, char** argv);

  // True if the option was given (or, for optional ones, has a default).
  bool has(const std::string& name) const;
  // True only if the option was given on the command line (not by its default).
  bool given(const std::string& name) const;
  // The raw value (the default if not given). ArgError if absent without default.
  std::string str(const std::string& name) const;
  // Whole number in [min, max]: optional '-' and digits only, no '+', blanks
  // or other characters, nothing that overflows.
  long long integer(const std::string& name, long long min, long long max) const;
  // Finite number in [min, max].
  double number(const std::string& name, double min, double max) const;
  // One of `choices`, returned as given.
  std::string choice(const std::string& name, const std::vector<std::string>& choices) const;
  // "X,Y" with two whole numbers, e.g. --start 3,4.
  Point point(const std::string& name) const;
  // The items of "a,b,c"; an empty item (",a", "a,,b", "a,") is an ArgError.
  std::vector<std::string> list(const std::string& name) const;
  // "N,N,..." with every item a whole number in [min, max].
  std::vector<long long> integerList(const std::string& name, long long min, long long max) const;
  // "WxH" (or "WXH"), two whole numbers: W in [minWidth, max], H in [minHeight, max].
  struct Dimensions {
    int width, height;
  };
  Dimensions dimensions(const std::string& name, int minWidth, int minHeight, int max) const;
  // Was the switch given?
  bool isSet(const std::string& name) const;

  std::string help() const;
  const std::string& command() const { return command_; }

 private:
  enum class Kind { Required, Optional, Flag };
  struct Spec {
    std::string name, valueName, help, defaultValue;
    Kind kind;
  };
  const Spec& spec(const std::string& name) const;  // std::logic_error if never declared
  Args& add(Spec s);
  [[noreturn]] void fail(const std::string& name, const std::string& message) const;

  std::string command_, summary_;
  std::vector<Spec> specs_;
  std::vector<std::string> notes_;
  std::map<std::string, std::string> values_;
};

// The paragraph on exit codes that ends every subcommand's --help.
extern const char* const kExitCodes;

// Parses, runs `body` and turns every outcome into an exit code:
//   --help            -> help on stdout, 0
//   OutputError (stdout or a file could not be written) -> "replan-cli CMD: writing ...: reason" on stderr, 1
//   ArgError, MapError, std::invalid_argument (bad input) -> "replan-cli CMD: message" on stderr, 2
//   any other exception (a bug) -> "replan-cli CMD: internal error: ..." on stderr, 1
// Otherwise the body's return value, once stdout is flushed (a failed flush is an OutputError).
int runCommand(Args& args, int argc, char** argv, const std::function<int()>& body);

}  // namespace replan::cli
