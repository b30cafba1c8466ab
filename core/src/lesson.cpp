// Lesson files: TOML (toml++, header-only in this file alone) read with the
// project's bounded line reader, then checked key by key against the
// registry and the map. The format is described in replan/lesson.h.
#include "replan/lesson.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>

#include <toml++/toml.h>

#include "replan/caption_fields.h"
#include "replan/heuristic.h"
#include "replan/line_reader.h"
#include "replan/registry.h"
#include "replan/terrain_costs.h"

namespace replan {

namespace {

constexpr uint64_t kMaxMoment = uint64_t{1} << 62;

std::string typeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number with a fraction";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string pointText(Point p) { return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")"; }

// The file's text, read through LineReader's bounds; lines kept for messages.
struct Source {
  std::string text;
  std::vector<std::string> lines;
};

Source readSource(std::istream& in, const std::string& name) {
  LineReader r(in, name, {.maxLineLength = 4096, .asciiOnly = true, .maxLines = kMaxLessonLines, .what = "lines"});
  Source s;
  while (r.next()) {
    if (s.text.size() + r.line().size() + 1 > kMaxLessonBytes)
      r.fail("lesson larger than " + std::to_string(kMaxLessonBytes) + " bytes");
    s.text += r.line();
    s.text += '\n';
    s.lines.push_back(r.line());
  }
  if (in.bad()) throw MapError(name, r.lineNo(), "read error");
  return s;
}

class Parser {
 public:
  Parser(std::string name, std::string baseDir, bool allowFiles, const Source& source)
      : name_(std::move(name)), baseDir_(std::move(baseDir)), allowFiles_(allowFiles), source_(source) {}

  Lesson parse(const toml::table& root);

 private:
  [[noreturn]] void fail(int line, const std::string& reason) const { throw MapError(name_, line, reason); }
  static int lineOf(const toml::node& n) { return static_cast<int>(n.source().begin.line); }
  [[noreturn]] void fail(const toml::node& n, const std::string& reason) const { fail(lineOf(n), reason); }
  [[noreturn]] void wrongType(const toml::node& n, const std::string& key, const std::string& expected) const {
    fail(n, "'" + key + "' must be " + expected + ", got " + typeName(n));
  }

  // Refuses keys not in `known` (the first one, at its line).
  void onlyKeys(const toml::table& t, const std::set<std::string>& known, const std::string& where) const;
  std::string str(const toml::node& n, const std::string& key) const;
  std::string oneLine(const toml::node& n, const std::string& key) const;
  int64_t integer(const toml::node& n, const std::string& key, int64_t min, int64_t max) const;
  double number(const toml::node& n, const std::string& key, double min, double max) const;
  std::string choice(const toml::node& n, const std::string& key, const std::vector<std::string>& choices) const;
  Point point(const toml::node& n, const std::string& key) const;
  std::string resolve(const std::string& path) const;

  SearchOptions searchOptions(const toml::table& t, SearchOptions base) const;
  void readMapKeys(const toml::table& root, Connectivity connectivity, Lesson& lesson) const;
  // The file line of a multi-line string's first line of text.
  int firstTextLine(const toml::node& n) const;
  Grid inlineMap(const toml::node& n, Connectivity connectivity, const TerrainCosts* costs,
                 const std::string& costsName) const;
  TerrainCosts inlineCosts(const toml::node& n) const;
  void readEndpoints(const toml::table& root, Lesson& lesson) const;
  void readPanes(const toml::table& root, const SearchOptions& base, Lesson& lesson) const;
  void readEvents(const toml::table& root, Lesson& lesson) const;
  LessonEvent readEvent(const toml::table& t, LessonEvent::Kind kind, const Lesson& lesson) const;
  std::vector<WorldChange> readChanges(const toml::node& n, const LessonEvent& event, const Lesson& lesson) const;

  std::string name_;
  std::string baseDir_;
  bool allowFiles_;
  const Source& source_;
};

void Parser::onlyKeys(const toml::table& t, const std::set<std::string>& known, const std::string& where) const {
  for (auto&& [key, node] : t) {
    (void)node;
    const std::string k(key.str());
    if (!known.count(k))
      fail(static_cast<int>(key.source().begin.line),
           "unknown key " + quoteForMessage(k) + where + " (known: " + joined({known.begin(), known.end()}) + ")");
  }
}

std::string Parser::str(const toml::node& n, const std::string& key) const {
  if (const auto* s = n.as_string()) return s->get();
  wrongType(n, key, "a string");
}

std::string Parser::oneLine(const toml::node& n, const std::string& key) const {
  const std::string s = str(n, key);
  if (s.find_first_of("\n\r") != std::string::npos) fail(n, "'" + key + "' must be one line of text");
  if (s.size() > kMaxCaptionLength)
    fail(n, "'" + key + "' is longer than " + std::to_string(kMaxCaptionLength) + " characters");
  return s;
}

int64_t Parser::integer(const toml::node& n, const std::string& key, int64_t min, int64_t max) const {
  const auto* v = n.as_integer();
  if (!v) wrongType(n, key, "a whole number");
  if (v->get() < min || v->get() > max)
    fail(n, "'" + key + "' = " + std::to_string(v->get()) + " is outside " + std::to_string(min) + ".." +
                std::to_string(max));
  return v->get();
}

double Parser::number(const toml::node& n, const std::string& key, double min, double max) const {
  double x = 0;
  if (const auto* i = n.as_integer()) x = static_cast<double>(i->get());
  else if (const auto* f = n.as_floating_point()) x = f->get();
  else wrongType(n, key, "a number");
  if (!std::isfinite(x) || x < min || x > max) {
    std::ostringstream m;
    m << "'" << key << "' = " << x << " is outside " << min << ".." << max;
    fail(n, m.str());
  }
  return x;
}

std::string Parser::choice(const toml::node& n, const std::string& key, const std::vector<std::string>& choices) const {
  const std::string s = str(n, key);
  if (std::find(choices.begin(), choices.end(), s) == choices.end())
    fail(n, "'" + key + "' = " + quoteForMessage(s) + " is not one of " + joined(choices));
  return s;
}

Point Parser::point(const toml::node& n, const std::string& key) const {
  const auto* a = n.as_array();
  if (!a || a->size() != 2) fail(n, "'" + key + "' must be [X, Y] (two whole numbers), got " + typeName(n));
  const auto x = integer((*a)[0], key + " x", 0, Grid::kMaxSide);
  const auto y = integer((*a)[1], key + " y", 0, Grid::kMaxSide);
  return {static_cast<int>(x), static_cast<int>(y)};
}

std::string Parser::resolve(const std::string& path) const {
  const std::filesystem::path p(path);
  if (p.is_absolute() || baseDir_.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(baseDir_) / p).lexically_normal().string();
}

SearchOptions Parser::searchOptions(const toml::table& t, SearchOptions base) const {
  if (const toml::node* n = t.get("tie_break"))
    base.tieBreak = choice(*n, "tie_break", {"larger-g", "smaller-g"}) == "larger-g" ? TieBreak::LargerG
                                                                                    : TieBreak::SmallerG;
  if (const toml::node* n = t.get("heuristic")) {
    std::vector<std::string> names;
    for (Heuristic h : {Heuristic::Manhattan, Heuristic::Octile, Heuristic::Euclidean, Heuristic::Chebyshev,
                        Heuristic::Zero})
      names.emplace_back(heuristicName(h));
    base.heuristic = parseHeuristic(choice(*n, "heuristic", names));
  }
  if (const toml::node* n = t.get("order")) {
    try {
      base.order = NeighborOrder::parse(str(*n, "order"));
    } catch (const std::invalid_argument& e) {
      fail(*n, std::string("'order': ") + e.what());
    }
  }
  return base;
}

int Parser::firstTextLine(const toml::node& n) const {
  // A ''' or """ followed by the end of its line starts the string on the
  // next line (TOML drops that newline).
  const int keyLine = lineOf(n);
  int firstLine = keyLine;
  if (keyLine >= 1 && static_cast<size_t>(keyLine) <= source_.lines.size()) {
    const std::string& raw = source_.lines[static_cast<size_t>(keyLine) - 1];
    const size_t col = n.source().begin.column > 0 ? n.source().begin.column - 1 : 0;
    if (raw.compare(col, 3, "'''") == 0 || raw.compare(col, 3, "\"\"\"") == 0)
      if (raw.find_first_not_of(" \t", col + 3) == std::string::npos) ++firstLine;
  }
  return firstLine;
}

TerrainCosts Parser::inlineCosts(const toml::node& n) const {
  std::istringstream in(str(n, "costs_ascii"));
  try {
    return readTerrainCosts(in, name_);
  } catch (const MapError& e) {
    fail(firstTextLine(n) + std::max(0, e.line() - 1), "costs_ascii: " + e.reason());
  }
}

Grid Parser::inlineMap(const toml::node& n, Connectivity connectivity, const TerrainCosts* costs,
                       const std::string& costsName) const {
  const std::string text = str(n, "map_ascii");
  const int keyLine = lineOf(n);
  const int firstLine = firstTextLine(n);  // of the rows
  std::vector<std::string> rows;
  std::vector<int> rowLines;
  std::istringstream lines(text);
  std::string row;
  int blankRun = 0;
  for (int i = 0; std::getline(lines, row); ++i) {
    const size_t b = row.find_first_not_of(" \t");
    row = b == std::string::npos ? "" : row.substr(b, row.find_last_not_of(" \t") - b + 1);
    if (row.empty()) {
      if (!rows.empty()) ++blankRun;
      continue;
    }
    if (blankRun) fail(firstLine + i - blankRun, "blank line inside map_ascii (every row needs its cells)");
    rows.push_back(row);
    rowLines.push_back(firstLine + i);
  }
  if (rows.empty()) fail(n, "map_ascii has no rows");
  std::string mapText = "type octile\nheight " + std::to_string(rows.size()) + "\nwidth " +
                        std::to_string(rows.front().size()) + "\nmap\n";
  for (const std::string& r : rows) mapText += r + '\n';
  std::istringstream in(mapText);
  try {
    if (!costs) return readMap(in, name_, connectivity);
    return readMap(in, name_, *costs, costsName, connectivity);
  } catch (const MapError& e) {
    if (e.file() != name_) throw MapError(name_, keyLine, e.what());  // the costs file's own error
    const int row = e.line() - 5;
    throw MapError(name_, row >= 0 && row < static_cast<int>(rowLines.size()) ? rowLines[static_cast<size_t>(row)] : keyLine,
                   "map_ascii: " + e.reason());
  } catch (const GridError& e) {
    fail(n, std::string("map_ascii: ") + e.what());
  }
}

void Parser::readMapKeys(const toml::table& root, Connectivity connectivity, Lesson& lesson) const {
  const toml::node* file = root.get("map");
  const toml::node* ascii = root.get("map_ascii");
  if (file && ascii) fail(*ascii, "give either 'map' (a .map file) or 'map_ascii' (the rows inline), not both");
  if (!file && !ascii) fail(1, "missing the map: 'map = \"FILE.map\"' or 'map_ascii = '''...''''");
  const toml::node* costsText = root.get("costs_ascii");
  if (const toml::node* costs = root.get("costs")) {
    if (costsText) fail(*costsText, "give either 'costs' (a costs file) or 'costs_ascii' (its lines inline), not both");
    if (!allowFiles_) fail(*costs, "'costs' files are not read here");
    lesson.costsPath = resolve(str(*costs, "costs"));
  }
  if (costsText) {
    if (!ascii) fail(*costsText, "'costs_ascii' goes with 'map_ascii' (a map file takes 'costs = \"FILE\"')");
    lesson.costs = inlineCosts(*costsText);
  } else if (!lesson.costsPath.empty()) {
    try {
      lesson.costs = loadTerrainCosts(lesson.costsPath);
    } catch (const MapError& e) {
      fail(*root.get("costs"), e.what());  // the costs file's own FILE:LINE: reason
    }
  }
  const bool hasCosts = costsText || !lesson.costsPath.empty();
  if (ascii) {
    lesson.world = inlineMap(*ascii, connectivity, hasCosts ? &lesson.costs : nullptr,
                             lesson.costsPath.empty() ? name_ : lesson.costsPath);
    return;
  }
  if (!allowFiles_) fail(*file, "'map' files are not read here");
  lesson.mapPath = resolve(str(*file, "map"));
  try {
    lesson.world = lesson.costsPath.empty() ? loadMap(lesson.mapPath, connectivity)
                                            : loadMap(lesson.mapPath, lesson.costsPath, connectivity);
  } catch (const MapError& e) {
    fail(*file, e.what());
  }
}

void Parser::readEndpoints(const toml::table& root, Lesson& lesson) const {
  for (const char* key : {"start", "goal"}) {
    const toml::node* n = root.get(key);
    if (!n) fail(1, std::string("missing '") + key + " = [X, Y]'");
    const Point p = point(*n, key);
    if (!lesson.world.inBounds(p))
      fail(*n, std::string(key) + " " + pointText(p) + " is outside the " + std::to_string(lesson.world.width()) + "x" +
                   std::to_string(lesson.world.height()) + " map");
    if (lesson.world.blocked(p)) fail(*n, std::string(key) + " " + pointText(p) + " is blocked in the map");
    (std::string_view(key) == "start" ? lesson.start : lesson.goal) = p;
  }
}

void Parser::readPanes(const toml::table& root, const SearchOptions& base, Lesson& lesson) const {
  const toml::node* node = root.get("pane");
  if (!node) fail(1, "no [[pane]]: give 1 to " + std::to_string(kMaxLessonPanes) + " panes, each with a planner");
  const toml::array* panes = node->as_array();
  if (!panes) fail(*node, "'pane' must be [[pane]] tables, got " + typeName(*node));
  if (panes->empty() || panes->size() > kMaxLessonPanes)
    fail(*node, std::to_string(panes->size()) + " panes: a lesson has 1 to " + std::to_string(kMaxLessonPanes));
  std::vector<std::string> ids;
  for (const PlannerInfo& p : plannerRegistry()) ids.push_back(p.id);
  for (const toml::node& item : *panes) {
    const toml::table* t = item.as_table();
    if (!t) fail(item, "'pane' must be [[pane]] tables, got " + typeName(item));
    const toml::node* plannerNode = t->get("planner");
    if (!plannerNode) fail(item, "[[pane]] without 'planner = \"ID\"' (planners: " + joined(ids) + ")");
    const std::string id = str(*plannerNode, "planner");
    const PlannerInfo* info = findPlanner(id);
    if (!info) fail(*plannerNode, "unknown planner " + quoteForMessage(id) + " (planners: " + joined(ids) + ")");
    if (!info->supports(lesson.world.connectivity()))
      fail(*plannerNode, id + " needs 8-connected grids (connectivity = 8)");
    std::set<std::string> known = {"planner", "tie_break", "heuristic", "order"};
    for (const ParamSpec& spec : info->params) known.insert(spec.id);
    for (auto&& [key, value] : *t) {
      (void)value;
      const std::string k(key.str());
      if (known.count(k)) continue;
      const int line = static_cast<int>(key.source().begin.line);
      std::vector<std::string> own;
      for (const ParamSpec& spec : info->params) own.push_back(spec.id);
      for (const PlannerInfo& p : plannerRegistry())
        for (const ParamSpec& spec : p.params)
          if (spec.id == k)
            fail(line, "planner " + id + " has no parameter " + quoteForMessage(k) + " (its parameters: " +
                           (own.empty() ? "none" : joined(own)) + ")");
      fail(line, "unknown key " + quoteForMessage(k) + " in [[pane]] (known: " + joined({known.begin(), known.end()}) + ")");
    }
    LessonPane pane{id, searchOptions(*t, base), lineOf(item)};
    for (const ParamSpec& spec : info->params)
      if (const toml::node* v = t->get(spec.id)) {
        const double x = spec.integer ? static_cast<double>(integer(*v, spec.id, std::llround(spec.min),
                                                                    std::llround(spec.max)))
                                      : number(*v, spec.id, spec.min, spec.max);
        spec.set(pane.search, x);
      }
    lesson.panes.push_back(std::move(pane));
  }
}

std::vector<WorldChange> Parser::readChanges(const toml::node& n, const LessonEvent& event, const Lesson& lesson) const {
  std::vector<const toml::node*> items;
  if (n.is_string()) items.push_back(&n);
  else if (const toml::array* a = n.as_array()) {
    if (a->empty()) fail(n, "'do' is empty: give changes like \"block X,Y\"");
    for (const toml::node& item : *a) items.push_back(&item);
  } else {
    wrongType(n, "do", "a change like \"block X,Y\" or an array of them");
  }
  std::vector<WorldChange> out;
  for (const toml::node* item : items) {
    const std::string text = str(*item, "do");
    const int line = lineOf(*item);
    if (text.find_first_of("\n\r") != std::string::npos) fail(line, "one change per string in 'do'");
    if (text.find_first_not_of(" \t") == std::string::npos)
      fail(line, "empty change in 'do' (expected e.g. \"block X,Y\" or \"free X,Y\")");
    // The action part is a --changes line without its 'at STEP': that reader checks it.
    std::istringstream in("at 0 " + text);
    std::vector<WorldChange> parsed;
    try {
      parsed = readWorldChanges(in, name_, &lesson.world);
    } catch (const MapError& e) {
      fail(line, "'do' " + quoteForMessage(text) + ": " + e.reason());
    }
    if (parsed.empty()) fail(line, "empty change in 'do' (expected e.g. \"block X,Y\" or \"free X,Y\")");
    for (WorldChange& c : parsed) {
      c.atMove = event.moment == LessonMoment::Move ? event.at : 0;
      c.line = line;
      if (c.blocked && c.cell == lesson.goal)
        fail(line, "'do' blocks the goal " + pointText(c.cell) + ", which the navigator refuses");
      if (c.blocked && c.cell == lesson.start && event.at == 0)
        fail(line, "'do' blocks the start " + pointText(c.cell) + " where the agent stands, which the navigator refuses");
      out.push_back(c);
    }
  }
  return out;
}

LessonEvent Parser::readEvent(const toml::table& t, LessonEvent::Kind kind, const Lesson& lesson) const {
  const char* header = kind == LessonEvent::Kind::Change ? "[[change]]" : kind == LessonEvent::Kind::Caption ? "[[caption]]" : "[[pause]]";
  std::set<std::string> known = {"at_move", "at_step"};
  known.insert(kind == LessonEvent::Kind::Change ? "do" : "text");
  onlyKeys(t, known, std::string(" in ") + header);
  LessonEvent e;
  e.kind = kind;
  e.line = lineOf(t);
  const toml::node* byMove = t.get("at_move");
  const toml::node* byStep = t.get("at_step");
  if (byMove && byStep) fail(*byStep, std::string(header) + " has both 'at_move' and 'at_step'; give one");
  if (!byMove && !byStep) fail(t, std::string(header) + " needs 'at_move = N' (after N moves) or 'at_step = N'");
  e.moment = byMove ? LessonMoment::Move : LessonMoment::Step;
  e.at = static_cast<uint64_t>(integer(byMove ? *byMove : *byStep, byMove ? "at_move" : "at_step", 0,
                                       static_cast<int64_t>(kMaxMoment)));
  if (kind == LessonEvent::Kind::Change) {
    const toml::node* d = t.get("do");
    if (!d) fail(t, "[[change]] needs 'do = \"block X,Y\"' (or an array of such changes)");
    e.changes = readChanges(*d, e, lesson);
  } else if (const toml::node* text = t.get("text")) {
    e.text = oneLine(*text, "text");
    if (const std::string bad = captionPlaceholderError(e.text, lesson.panes.size()); !bad.empty())
      fail(*text, "'text': " + bad);
  } else if (kind == LessonEvent::Kind::Caption) {
    fail(t, "[[caption]] needs 'text = \"...\"'");
  }
  return e;
}

void Parser::readEvents(const toml::table& root, Lesson& lesson) const {
  const std::pair<const char*, LessonEvent::Kind> kinds[] = {
      {"change", LessonEvent::Kind::Change}, {"caption", LessonEvent::Kind::Caption}, {"pause", LessonEvent::Kind::Pause}};
  size_t changes = 0;
  for (const auto& [key, kind] : kinds) {
    const toml::node* node = root.get(key);
    if (!node) continue;
    const toml::array* items = node->as_array();
    if (!items) fail(*node, std::string("'") + key + "' must be [[" + key + "]] tables, got " + typeName(*node));
    for (const toml::node& item : *items) {
      const toml::table* t = item.as_table();
      if (!t) fail(item, std::string("'") + key + "' must be [[" + key + "]] tables, got " + typeName(item));
      if (lesson.timeline.size() >= kMaxLessonEvents)
        fail(item, "more than " + std::to_string(kMaxLessonEvents) + " changes, captions and pauses");
      lesson.timeline.push_back(readEvent(*t, kind, lesson));
      changes += lesson.timeline.back().changes.size();
      if (changes > kMaxWorldChanges) fail(item, "more than " + std::to_string(kMaxWorldChanges) + " world changes");
    }
  }
  std::stable_sort(lesson.timeline.begin(), lesson.timeline.end(), [](const LessonEvent& a, const LessonEvent& b) {
    if (a.moment != b.moment) return a.moment < b.moment;
    if (a.at != b.at) return a.at < b.at;
    return a.line < b.line;
  });
}

Lesson Parser::parse(const toml::table& root) {
  std::set<std::string> known = {"title", "map", "map_ascii", "costs", "costs_ascii", "start", "goal", "world", "sensor",
                                 "connectivity", "tie_break", "heuristic", "order", "replan", "max_moves", "speed",
                                 "play_by", "pane", "change", "caption", "pause"};
  onlyKeys(root, known, "");
  Lesson lesson;
  lesson.file = name_;
  if (const toml::node* n = root.get("title")) lesson.title = oneLine(*n, "title");
  Connectivity connectivity = Connectivity::Eight;
  if (const toml::node* n = root.get("connectivity")) {
    const int64_t c = integer(*n, "connectivity", 4, 8);
    if (c != 4 && c != 8) fail(*n, "'connectivity' must be 4 or 8");
    connectivity = c == 4 ? Connectivity::Four : Connectivity::Eight;
  }
  readMapKeys(root, connectivity, lesson);
  readEndpoints(root, lesson);
  if (const toml::node* n = root.get("world")) lesson.navigation.knownWorld = choice(*n, "world", {"known", "unknown"}) == "known";
  if (const toml::node* n = root.get("sensor")) lesson.navigation.sensorRadius = static_cast<int>(integer(*n, "sensor", 1, Grid::kMaxSide));
  if (const toml::node* n = root.get("replan"))
    lesson.navigation.replan = choice(*n, "replan", {"when-invalidated", "every-change"}) == "every-change"
                                   ? NavigatorOptions::Replan::EveryChange
                                   : NavigatorOptions::Replan::WhenInvalidated;
  if (const toml::node* n = root.get("max_moves"))
    lesson.navigation.maxMoves = static_cast<uint64_t>(integer(*n, "max_moves", 1, static_cast<int64_t>(kMaxMoment)));
  if (const toml::node* n = root.get("speed")) lesson.speed = number(*n, "speed", kMinLessonSpeed, kMaxLessonSpeed);
  if (const toml::node* n = root.get("play_by"))
    lesson.playBy = choice(*n, "play_by", {"step", "move"}) == "move" ? LessonMoment::Move : LessonMoment::Step;
  readPanes(root, searchOptions(root, SearchOptions{}), lesson);
  readEvents(root, lesson);
  return lesson;
}

}  // namespace

std::vector<WorldChange> Lesson::changesByMove() const {
  std::vector<WorldChange> out;
  for (const LessonEvent& e : timeline)
    if (e.kind == LessonEvent::Kind::Change && e.moment == LessonMoment::Move)
      out.insert(out.end(), e.changes.begin(), e.changes.end());
  return out;
}

Lesson readLesson(std::istream& in, const std::string& name, const std::string& baseDir, bool allowFiles) {
  const Source source = readSource(in, name);
  toml::table root;
  try {
    root = toml::parse(source.text, name);
  } catch (const toml::parse_error& e) {
    throw MapError(name, std::max(1, static_cast<int>(e.source().begin.line)), std::string(e.description()));
  }
  return Parser(name, baseDir, allowFiles, source).parse(root);
}

Lesson loadLesson(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return readTextFile(path, [&](std::istream& in) { return readLesson(in, path, dir); });
}

std::vector<const LessonEvent*> LessonCursor::due(uint64_t moves, uint64_t steps) {
  handed_.resize(timeline_->size(), false);
  std::vector<const LessonEvent*> out;
  for (size_t i = 0; i < timeline_->size(); ++i) {
    const LessonEvent& e = (*timeline_)[i];
    if (handed_[i] || e.at > (e.moment == LessonMoment::Move ? moves : steps)) continue;
    handed_[i] = true;
    out.push_back(&e);
  }
  return out;
}

AppliedChanges applyLessonChanges(Navigator& navigator, const LessonEvent& change) {
  if (change.changes.empty()) return {};
  return applyWorldChanges(navigator, change.changes, change.changes.front().atMove);  // one atMove for all
}

std::string lessonSummary(const Lesson& lesson) {
  std::ostringstream out;
  if (!lesson.title.empty()) out << "title: " << lesson.title << '\n';
  out << "map: " << (lesson.mapPath.empty() ? std::string("inline") : lesson.mapPath) << ", " << lesson.world.width()
      << "x" << lesson.world.height() << ", " << static_cast<int>(lesson.world.connectivity()) << "-connected";
  if (!lesson.costsPath.empty()) out << ", costs " << lesson.costsPath;
  out << "\nstart " << pointText(lesson.start) << ", goal " << pointText(lesson.goal) << '\n';
  out << "world: " << (lesson.navigation.knownWorld ? "known" : "unknown") << ", sensor "
      << lesson.navigation.sensorRadius << ", played by "
      << (lesson.playBy == LessonMoment::Move ? "move, speed " : "step, speed ") << lesson.speed
      << (lesson.playBy == LessonMoment::Move ? " moves/s\n" : " steps/s\n");
  for (size_t i = 0; i < lesson.panes.size(); ++i) {
    const LessonPane& p = lesson.panes[i];
    out << "pane " << i + 1 << ": " << p.planner << " (tie-break "
        << (p.search.tieBreak == TieBreak::LargerG ? "larger-g" : "smaller-g");
    if (p.search.heuristic) out << ", heuristic " << heuristicName(*p.search.heuristic);
    if (const PlannerInfo* info = findPlanner(p.planner))
      for (const ParamSpec& spec : info->params) out << ", " << spec.id << " " << spec.get(p.search);
    out << ")\n";
  }
  for (const LessonEvent& e : lesson.timeline) {
    out << (e.moment == LessonMoment::Move ? "move " : "step ") << e.at << ": ";
    if (e.kind == LessonEvent::Kind::Change) {
      std::ostringstream lines;
      writeWorldChanges(lines, e.changes);
      std::string text, line;
      std::istringstream in(lines.str());
      while (std::getline(in, line)) {
        // "at N block X,Y" -> "block X,Y"
        const size_t verb = line.find(' ', line.find(' ') + 1);
        text += (text.empty() ? "" : "; ") + line.substr(verb == std::string::npos ? 0 : verb + 1);
      }
      out << "change " << text;
    } else {
      out << (e.kind == LessonEvent::Kind::Caption ? "caption" : "pause");
      if (!e.text.empty()) out << " \"" << e.text << '"';
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace replan
