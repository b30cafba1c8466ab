#include "replan/session/run_spec.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "replan/heuristic.h"
#include "replan/map_io.h"

namespace replan::session {

// --- PaneSpec ----------------------------------------------------------------

std::optional<double> PaneSpec::param(const std::string& id) const {
  if (const PlannerInfo* i = info())
    for (const ParamSpec& spec : i->params)
      if (spec.id == id) return spec.get(search);
  return std::nullopt;
}

bool PaneSpec::setParam(const std::string& id, double value) {
  if (const PlannerInfo* i = info())
    for (const ParamSpec& spec : i->params)
      if (spec.id == id) {
        spec.set(search, value);
        return true;
      }
  return false;
}

std::vector<std::pair<std::string, double>> PaneSpec::params() const {
  std::vector<std::pair<std::string, double>> out;
  if (const PlannerInfo* i = info())
    for (const ParamSpec& spec : i->params) out.emplace_back(spec.id, spec.get(search));
  return out;
}

bool operator==(const PaneSpec& a, const PaneSpec& b) {
  return a.planner == b.planner && a.search.tieBreak == b.search.tieBreak && a.search.heuristic == b.search.heuristic &&
         a.search.order.cardinal == b.search.order.cardinal && a.params() == b.params();
}

// --- RunSpec -----------------------------------------------------------------

bool RunSpec::isLesson() const {
  return !title.empty() || std::any_of(timeline.begin(), timeline.end(), [](const LessonEvent& e) {
           return e.kind != LessonEvent::Kind::Change;
         });
}

void RunSpec::addChanges(const std::vector<WorldChange>& changes) {
  std::vector<WorldChange> sorted = changes;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const WorldChange& a, const WorldChange& b) { return a.atMove < b.atMove; });
  for (size_t i = 0; i < sorted.size();) {
    LessonEvent e;
    e.kind = LessonEvent::Kind::Change;
    e.moment = LessonMoment::Move;
    e.at = sorted[i].atMove;
    e.line = sorted[i].line;
    for (; i < sorted.size() && sorted[i].atMove == e.at; ++i) e.changes.push_back(sorted[i]);
    timeline.push_back(std::move(e));
  }
  std::stable_sort(timeline.begin(), timeline.end(), [](const LessonEvent& a, const LessonEvent& b) {
    return a.moment != b.moment ? a.moment < b.moment : a.at < b.at;
  });
}

RunSpec RunSpec::fromLesson(const Lesson& lesson) {
  RunSpec s;
  s.title = lesson.title;
  s.world = lesson.world;
  s.letters = lesson.costs;
  s.start = lesson.start;
  s.goal = lesson.goal;
  s.navigation = lesson.navigation;
  for (const LessonPane& p : lesson.panes) s.panes.push_back({p.planner, p.search});
  s.timeline = lesson.timeline;
  s.speed = lesson.speed;
  s.playBy = lesson.playBy;
  s.file = lesson.file;
  s.mapPath = lesson.mapPath;
  return s;
}

RunSpec RunSpec::plain(Grid world, Point start, Point goal, const std::vector<PaneSpec>& panes,
                       const NavigatorOptions& navigation) {
  RunSpec s;
  s.world = std::move(world);
  s.start = start;
  s.goal = goal;
  s.panes = panes;
  s.navigation = navigation;
  return s;
}

std::vector<size_t> timelineFileOrder(const std::vector<LessonEvent>& timeline) {
  std::vector<size_t> order(timeline.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return timeline[a].line < timeline[b].line; });
  return order;
}

namespace {

bool sameEvents(const std::vector<LessonEvent>& a, const std::vector<LessonEvent>& b) {
  if (a.size() != b.size() || timelineFileOrder(a) != timelineFileOrder(b)) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const LessonEvent &x = a[i], &y = b[i];
    if (x.kind != y.kind || x.moment != y.moment || x.at != y.at || x.text != y.text ||
        x.changes.size() != y.changes.size())
      return false;
    for (size_t k = 0; k < x.changes.size(); ++k) {
      WorldChange c = x.changes[k];
      c.line = y.changes[k].line;
      if (!(c == y.changes[k])) return false;
    }
  }
  return true;
}

bool sameNavigation(const NavigatorOptions& a, const NavigatorOptions& b) {
  return a.sensorRadius == b.sensorRadius && a.knownWorld == b.knownWorld && a.maxMoves == b.maxMoves &&
         a.replan == b.replan;
}

}  // namespace

bool sameSpec(const RunSpec& a, const RunSpec& b) {
  return a.title == b.title && a.world == b.world && a.letters == b.letters && a.start == b.start &&
         a.goal == b.goal && sameNavigation(a.navigation, b.navigation) && a.panes == b.panes &&
         sameEvents(a.timeline, b.timeline) && a.speed == b.speed && a.playBy == b.playBy;
}

// --- the text form -------------------------------------------------------------

namespace {

// A TOML basic string: "..." with \" \\ and control characters escaped.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// A multi-line TOML string whose first line of text is the line after the
// key: a literal ''' string unless the text holds ''' (a map letter), then a
// basic one with its escapes.
std::string multiline(const std::string& text) {
  if (text.find("'''") == std::string::npos) return "'''\n" + text + "'''";
  std::string body;
  for (const char c : text) {
    if (c == '"' || c == '\\') body += '\\';
    body += c;
  }
  return "\"\"\"\n" + body + "\"\"\"";
}

// The shortest text that reads back as the same double, with a fraction or
// an exponent so TOML reads it as a float.
std::string number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eE") == std::string::npos && s.find_first_of("ni") == std::string::npos) s += ".0";
  return s;
}

std::string pointText(Point p) { return "[" + std::to_string(p.x) + ", " + std::to_string(p.y) + "]"; }

std::string changeText(const WorldChange& c) {
  const std::string cell = std::to_string(c.cell.x) + "," + std::to_string(c.cell.y);
  if (c.cost) return "cost " + cell + " " + std::to_string(static_cast<unsigned>(*c.cost));
  return (c.blocked ? "block " : "free ") + cell;
}

void writeSearchOptions(std::ostream& out, const PaneSpec& p) {
  out << "planner = " << quoted(p.planner) << '\n';
  if (const PlannerInfo* info = p.info())
    for (const ParamSpec& spec : info->params) {
      const double v = spec.get(p.search);
      out << spec.id << " = " << (spec.integer ? std::to_string(std::llround(v)) : number(v)) << '\n';
    }
  out << "tie_break = " << quoted(p.search.tieBreak == TieBreak::LargerG ? "larger-g" : "smaller-g") << '\n';
  if (p.search.heuristic) out << "heuristic = " << quoted(std::string(heuristicName(*p.search.heuristic))) << '\n';
  out << "order = " << quoted(p.search.order.str()) << '\n';
}

void writeEvent(std::ostream& out, const LessonEvent& e) {
  const char* table = e.kind == LessonEvent::Kind::Change ? "change" : e.kind == LessonEvent::Kind::Caption ? "caption" : "pause";
  out << "\n[[" << table << "]]\n" << (e.moment == LessonMoment::Move ? "at_move = " : "at_step = ") << e.at << '\n';
  if (e.kind == LessonEvent::Kind::Change) {
    out << "do = [";
    for (size_t i = 0; i < e.changes.size(); ++i) out << (i ? ", " : "") << quoted(changeText(e.changes[i]));
    out << "]\n";
  } else if (e.kind == LessonEvent::Kind::Caption || !e.text.empty()) {
    out << "text = " << quoted(e.text) << '\n';
  }
}

}  // namespace

std::string runSpecText(const RunSpec& spec) {
  const Grid& w = spec.world;
  const bool terrain = !w.unitCosts() || !spec.letters.letters().empty();
  const TerrainCosts letters = terrain ? lettersForGrid(w, spec.letters) : TerrainCosts{};
  std::ostringstream map;
  if (terrain) writeMap(map, w, letters);
  else writeMap(map, w);
  std::string rows = map.str();
  rows.erase(0, rows.find("map\n") + 4);  // the rows only: map_ascii has no header
  if (w.width() > 4000 || rows.size() > kMaxLessonBytes / 2 || w.height() > kMaxLessonLines / 2)
    throw GridError("a " + std::to_string(w.width()) + "x" + std::to_string(w.height()) +
                    " map is too large for a run file (at most 4000 cells a row, " +
                    std::to_string(kMaxLessonLines / 2) + " rows, " + std::to_string(kMaxLessonBytes / 2) + " bytes)");

  std::ostringstream out;
  out << "# A replan run (replan/session/run_spec.h): the lesson format with the map inline.\n";
  if (!spec.title.empty()) out << "title = " << quoted(spec.title) << '\n';
  out << "connectivity = " << (w.connectivity() == Connectivity::Four ? 4 : 8) << '\n';
  if (terrain) out << "costs_ascii = " << multiline(terrainCostsText(letters)) << '\n';
  out << "map_ascii = " << multiline(rows) << '\n';
  out << "start = " << pointText(spec.start) << "\ngoal = " << pointText(spec.goal) << '\n';
  const NavigatorOptions& nav = spec.navigation;
  out << "world = " << quoted(nav.knownWorld ? "known" : "unknown") << "\nsensor = " << nav.sensorRadius << '\n';
  out << "replan = " << quoted(nav.replan == NavigatorOptions::Replan::EveryChange ? "every-change" : "when-invalidated")
      << '\n';
  if (nav.maxMoves) out << "max_moves = " << nav.maxMoves << '\n';
  out << "speed = " << number(spec.speed) << "\nplay_by = " << quoted(spec.playBy == LessonMoment::Move ? "move" : "step")
      << '\n';
  for (const PaneSpec& p : spec.panes) {
    out << "\n[[pane]]\n";
    writeSearchOptions(out, p);
  }
  for (size_t i : timelineFileOrder(spec.timeline)) writeEvent(out, spec.timeline[i]);
  return out.str();
}

RunSpec readRunSpec(std::istream& in, const std::string& name, const std::string& baseDir) {
  return RunSpec::fromLesson(readLesson(in, name, baseDir));
}

RunSpec loadRunSpec(const std::string& path) { return RunSpec::fromLesson(loadLesson(path)); }

void saveRunSpec(const std::string& path, const RunSpec& spec) { writeFileAtomically(path, runSpecText(spec)); }

}  // namespace replan::session
