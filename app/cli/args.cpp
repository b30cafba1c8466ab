#include "args.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "../headless/graphics_error.h"
#include "output.h"
#include "replan/map_io.h"

namespace replan::cli {

const char* const kExitCodes =
    "Exit codes: 0 success; 1 an output could not be written (standard output or a file: full disk, closed\n"
    "pipe, no permission) or no OpenGL context could be made to draw, the reason on stderr; 2 bad input: an\n"
    "option, or a file it names (file:line: reason on stderr). Nothing is written before the options are checked.";

Args::Args(std::string command, std::string summary) : command_(std::move(command)), summary_(std::move(summary)) {}

Args& Args::add(Spec s) {
  for (const Spec& o : specs_)
    if (o.name == s.name) throw std::logic_error("option --" + s.name + " declared twice");
  specs_.push_back(std::move(s));
  return *this;
}

Args& Args::required(const std::string& name, const std::string& valueName, const std::string& help) {
  return add({name, valueName, help, "", Kind::Required});
}

Args& Args::optional(const std::string& name, const std::string& valueName, const std::string& help,
                     const std::string& defaultValue) {
  return add({name, valueName, help, defaultValue, Kind::Optional});
}

Args& Args::flag(const std::string& name, const std::string& help) { return add({name, "", help, "", Kind::Flag}); }

Args& Args::note(const std::string& text) {
  notes_.push_back(text);
  return *this;
}

const Args::Spec& Args::spec(const std::string& name) const {
  for (const Spec& s : specs_)
    if (s.name == name) return s;
  throw std::logic_error("option --" + name + " was never declared");
}

void Args::fail(const std::string& name, const std::string& message) const {
  throw ArgError("--" + name + ": " + message);
}

bool Args::parse(int argc, char** argv) {
  values_.clear();
  // --help wins over any mistake elsewhere on the line.
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return false;
  }
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() < 3 || a.compare(0, 2, "--") != 0)
      throw ArgError("unexpected argument '" + a + "' (options start with --; see --help)");
    const size_t eq = a.find('=');
    const std::string name = a.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
    const Spec* s = nullptr;
    for (const Spec& o : specs_)
      if (o.name == name) s = &o;
    if (!s) throw ArgError("unknown option --" + name + " (see replan-cli " + command_ + " --help)");
    if (values_.count(name)) fail(name, "given more than once");
    std::string value;
    if (s->kind == Kind::Flag) {
      if (eq != std::string::npos) fail(name, "is a switch and takes no value");
    } else if (eq != std::string::npos) {
      value = a.substr(eq + 1);
      if (value.empty()) fail(name, "needs a value (" + s->valueName + ")");
    } else {
      if (i + 1 >= argc) fail(name, "needs a value (" + s->valueName + ")");
      value = argv[++i];
      if (value.compare(0, 2, "--") == 0) fail(name, "needs a value (" + s->valueName + "), got option " + value);
    }
    values_[name] = value;
  }
  for (const Spec& s : specs_)
    if (s.kind == Kind::Required && !values_.count(s.name))
      throw ArgError("missing required option --" + s.name + " " + s.valueName + " (see replan-cli " + command_ +
                     " --help)");
  return true;
}

bool Args::has(const std::string& name) const {
  const Spec& s = spec(name);
  return values_.count(name) || !s.defaultValue.empty();
}

bool Args::given(const std::string& name) const {
  spec(name);
  return values_.count(name) > 0;
}

bool Args::isSet(const std::string& name) const {
  if (spec(name).kind != Kind::Flag) throw std::logic_error("--" + name + " is not a switch");
  return values_.count(name) != 0;
}

std::string Args::str(const std::string& name) const {
  const Spec& s = spec(name);
  if (const auto it = values_.find(name); it != values_.end()) return it->second;
  if (!s.defaultValue.empty()) return s.defaultValue;
  fail(name, "was not given");
}

namespace {

enum class Whole { Ok, NotANumber, OutOfRange };

// std::from_chars takes an optional '-' and digits: no '+', no blanks, no
// base prefix. The whole text must be consumed.
Whole parseWhole(std::string_view text, long long& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  if (ec == std::errc::result_out_of_range) return Whole::OutOfRange;
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return Whole::NotANumber;
  return Whole::Ok;
}

// `text` (one item of `value`, or all of it) as a whole number in [min, max].
long long wholeIn(std::string_view text, long long min, long long max, const std::function<void(std::string)>& fail) {
  long long out = 0;
  const std::string quoted = "'" + std::string(text) + "'";
  switch (parseWhole(text, out)) {
    case Whole::OutOfRange: fail(quoted + " is out of range (must be between " + std::to_string(min) + " and " +
                                 std::to_string(max) + ")");
      break;
    case Whole::NotANumber: fail("expected a whole number, got " + quoted); break;
    case Whole::Ok: break;
  }
  if (out < min || out > max)
    fail("must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " + std::string(text));
  return out;
}

}  // namespace

long long Args::integer(const std::string& name, long long min, long long max) const {
  return wholeIn(str(name), min, max, [&](const std::string& m) { fail(name, m); });
}

std::vector<std::string> Args::list(const std::string& name) const {
  const std::string v = str(name);
  std::vector<std::string> out;
  for (size_t at = 0;;) {
    const size_t comma = v.find(',', at);
    out.push_back(v.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (out.back().empty())
      fail(name, "item " + std::to_string(out.size()) + " of '" + v + "' is empty (give items separated by single commas)");
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return out;
}

std::vector<long long> Args::integerList(const std::string& name, long long min, long long max) const {
  std::vector<long long> out;
  for (const std::string& item : list(name))
    out.push_back(wholeIn(item, min, max, [&](const std::string& m) { fail(name, m); }));
  return out;
}

Args::Dimensions Args::dimensions(const std::string& name, int minWidth, int minHeight, int max) const {
  const std::string v = str(name);
  const size_t x = v.find_first_of("xX");
  auto malformed = [&] { fail(name, "expected WxH (two whole numbers, e.g. 800x600), got '" + v + "'"); };
  if (x == std::string::npos) malformed();
  long long w = 0, h = 0;
  if (parseWhole(std::string_view(v).substr(0, x), w) == Whole::NotANumber ||
      parseWhole(std::string_view(v).substr(x + 1), h) == Whole::NotANumber)
    malformed();
  auto side = [&](std::string_view text, const char* what, int min) {
    return static_cast<int>(wholeIn(text, min, max, [&](const std::string& m) { fail(name, std::string(what) + " " + m); }));
  };
  return {side(std::string_view(v).substr(0, x), "width", minWidth), side(std::string_view(v).substr(x + 1), "height", minHeight)};
}

double Args::number(const std::string& name, double min, double max) const {
  const std::string v = str(name);
  double out = 0;
  // from_chars: optional '-', no '+' or blanks; it reads "nan" and "inf",
  // which are refused here like an overflowing "1e999".
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec == std::errc::result_out_of_range && end == v.data() + v.size())
    fail(name, "'" + v + "' is out of range");
  if (ec != std::errc() || end != v.data() + v.size()) fail(name, "expected a number, got '" + v + "'");
  if (!std::isfinite(out)) fail(name, "must be a finite number, got '" + v + "'");
  if (out < min || out > max) {
    std::ostringstream s;
    s << "must be between " << min << " and " << max << ", got " << v;
    fail(name, s.str());
  }
  return out;
}

std::string Args::choice(const std::string& name, const std::vector<std::string>& choices) const {
  const std::string v = str(name);
  std::string list;
  for (const std::string& c : choices) {
    if (c == v) return v;
    list += (list.empty() ? "" : ", ") + c;
  }
  fail(name, "must be one of " + list + ", got '" + v + "'");
}

Point Args::point(const std::string& name) const {
  const std::string v = str(name);
  const size_t comma = v.find(',');
  Point p;
  auto whole = [](std::string_view s, int& out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && ec == std::errc() && end == s.data() + s.size();
  };
  if (comma == std::string::npos || !whole(std::string_view(v).substr(0, comma), p.x) ||
      !whole(std::string_view(v).substr(comma + 1), p.y))
    fail(name, "expected X,Y (two whole numbers, e.g. 3,4), got '" + v + "'");
  return p;
}

std::string Args::help() const {
  std::ostringstream out;
  out << "usage: replan-cli " << command_;
  for (const Spec& s : specs_)
    if (s.kind == Kind::Required) out << " --" << s.name << ' ' << s.valueName;
  bool anyOptional = false;
  for (const Spec& s : specs_) anyOptional = anyOptional || s.kind != Kind::Required;
  if (anyOptional) out << " [options]";
  out << "\n\n" << summary_ << "\n\noptions:\n";
  // "  --name VALUE          help text", the text word-wrapped in its column.
  constexpr size_t kIndent = 26, kWidth = 116;
  auto line = [&](const std::string& left, const std::string& text) {
    std::string row = "  " + left;
    row += left.size() + 2 < kIndent ? std::string(kIndent - 2 - left.size(), ' ') : "\n" + std::string(kIndent, ' ');
    size_t col = kIndent;
    std::istringstream words(text);
    std::string word;
    bool first = true;
    while (words >> word) {
      if (!first && col + 1 + word.size() > kWidth) {
        row += "\n" + std::string(kIndent, ' ');
        col = kIndent;
      } else if (!first) {
        row += ' ';
        ++col;
      }
      row += word;
      col += word.size();
      first = false;
    }
    out << row << '\n';
  };
  for (const Spec& s : specs_) {
    std::string text = s.help;
    if (s.kind == Kind::Required) text += " (required)";
    if (s.kind == Kind::Optional && !s.defaultValue.empty()) text += " (default " + s.defaultValue + ")";
    line("--" + s.name + (s.valueName.empty() ? "" : " " + s.valueName), text);
  }
  line("--help", "show this help");
  for (const std::string& n : notes_) out << '\n' << n << '\n';
  out << '\n' << kExitCodes << '\n';
  return out.str();
}

int runCommand(Args& args, int argc, char** argv, const std::function<int()>& body) {
  const std::string prefix = "replan-cli " + args.command() + ": ";
  try {
    if (!args.parse(argc, argv)) {
      printText(args.help());
      flushOutput();
      return 0;
    }
    const int code = body();
    flushOutput();  // what is still buffered must get out too, or the exit code says it did not
    return code;
  } catch (const OutputError& e) {
    std::cerr << prefix << e.what() << '\n';
    return 1;
  } catch (const headless::GraphicsError& e) {
    std::cerr << prefix << "cannot draw: " << e.what() << '\n';
    return 1;
  } catch (const MapError& e) {
    // "file:line: reason" first on the line, so editors can jump to it.
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const ArgError& e) {
    std::cerr << prefix << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << prefix << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << prefix << "internal error: " << e.what() << '\n';
    return 1;
  } catch (...) {
    std::cerr << prefix << "internal error: unknown exception\n";
    return 1;
  }
}

}  // namespace replan::cli
