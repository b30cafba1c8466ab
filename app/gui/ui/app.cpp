#include "app.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "capture.h"
#include "panels.h"
#include "replan/render/caption.h"
#include "replan/map_io.h"

namespace fs = std::filesystem;

namespace replan::ui {

namespace {
constexpr size_t kMaxMessages = 500;

std::string pointText(Point p) { return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")"; }
}  // namespace

App::App(AppOptions options)
    : options_(std::move(options)),
      configDir_(options_.configDir.empty() ? defaultConfigDir() : options_.configDir),
      autosave_(configDir_, notes()),
      editor_(doc_,
              {[this](Point p) {
                 for (int i = 0; i < paneCount(); ++i)
                   if (pane(i).wouldRefuse(p)) return true;
                 return false;
               },
               [this](Point p, uint8_t cost) {
                 for (int i = 0; i < paneCount(); ++i) pane(i).setTrueCost(p, cost);
               }},
              notes()),
      scheduler_(doc_, notes(),
                 {[this] {  // the runs (re)started: a new run summary, and the recording's first frame
                    panels_.summaryShownForRun = false;
                    panels_.showSummary = false;
                    captureRecordingFrame();
                  },
                  [this] { captureRecordingFrame(); }}),
      recorder_(notes(), [this](int& w, int& h) { return capturePanes(w, h); }) {
  std::string settingsProblem;
  if (options_.persist) settings_ = loadSettings(settingsPath(), &settingsProblem);
  RunConfig cfg;
  cfg.plannerId = findPlanner(settings_.plannerId) ? settings_.plannerId : defaultPlanner().id;
  cfg.knownWorld = settings_.knownWorld;
  cfg.sensorRadius = settings_.sensorRadius;
  pane(0).setConfig(cfg);
  syncPaneViews();
  panels_.genParams.width = doc_.grid.width();
  panels_.genParams.height = doc_.grid.height();

  if (options_.knownWorld) setKnownWorld(*options_.knownWorld);
  if (!options_.planners.empty()) {
    setPaneCount(static_cast<int>(options_.planners.size()));
    for (int i = 0; i < paneCount() && i < static_cast<int>(options_.planners.size()); ++i)
      setPanePlanner(i, options_.planners[static_cast<size_t>(i)]);
  }
  if (!options_.files.empty()) {
    openFile(options_.files.front());
    if (options_.files.size() > 1) setMessage(message_ + " (only the first file is opened)");
  }
  if (options_.persist) autosave_.removeLeftovers();  // of saves that were killed: never needed again
  if (options_.persist && autosave_.exists()) {
    offerAutosave_ = true;
    panels_.openAutosavePopup = true;
  }
  if (!settingsProblem.empty()) reportError(settingsProblem);
}

App::~App() { shutdown(); }

Notes App::notes() {
  return {[this](std::string m) { setMessage(std::move(m)); }, [this](std::string m) { inform(std::move(m)); },
          [this](std::string m) { reportError(std::move(m)); }};
}

std::string App::windowTitle() const { return "replan - " + doc_.displayName() + (doc_.dirty ? "*" : ""); }

// --- runs -------------------------------------------------------------------

void App::syncPaneViews() {
  while (views_.size() > static_cast<size_t>(paneCount())) {
    views_.back()->renderer.releaseTexture();
    views_.pop_back();
  }
  while (views_.size() < static_cast<size_t>(paneCount())) views_.push_back(std::make_unique<PaneView>());
  selected_ = std::min(selected_, paneCount() - 1);
}

void App::resetRun() {
  scheduler_.reset();
  panels_.showSummary = false;
  setMessage("run reset");
}

void App::setSpeed(float stepsPerSecond) {
  if (scheduler_.lessonSpeed()) scheduler_.setLessonSpeed(stepsPerSecond);
  else settings_.speed = stepsPerSecond;
}

// --- editing ----------------------------------------------------------------

void App::endStroke() {
  const bool erase = drag_ == Drag::Erase;
  if (!doc_.history.inStroke()) return;
  if (!doc_.history.commit()) return;
  noteDroppedHistory();
  const size_t n = doc_.history.peekUndo()->cells.size();
  std::string line = std::string(erase ? "erased " : "painted ") + std::to_string(n) + (n == 1 ? " cell" : " cells");
  if (!erase && strokeCost_ > 1) {
    const char letter = doc_.costs.letterFor(strokeCost_);
    line += " with terrain " + (letter ? std::string("'") + letter + "' " : std::string()) + "(cost " +
            std::to_string(strokeCost_) + ")";
  }
  if (anyActive()) {
    const bool known = pane(0).config().knownWorld;
    line += known ? ": the planner is told at once" : ": the agent notices when it senses them";
  }
  noteAll(line);
  setMessage(line);
}

bool App::setTerrainLetter(char letter) {
  const int cost = doc_.costs.costOf(letter);
  if (cost == TerrainCosts::kNone || cost == 0) {
    setMessage(std::string("terrain brush: '") + letter + "' is not a passable letter of the costs table");
    return false;
  }
  terrainLetter_ = letter;
  tool_ = Tool::Terrain;
  setMessage(std::string("terrain brush: '") + letter + "' cost " + std::to_string(cost));
  return true;
}

void App::cycleTerrainLetter() {
  std::string passable;
  for (char l : doc_.costs.letters())
    if (doc_.costs.costOf(l) > 0) passable += l;
  if (passable.empty()) return;
  const size_t at = passable.find(terrainLetter_);
  if (tool_ != Tool::Terrain && at != std::string::npos) setTerrainLetter(terrainLetter_);
  else setTerrainLetter(passable[at == std::string::npos ? 0 : (at + 1) % passable.size()]);
}

void App::moveEndpoint(bool isStart, Point to) {
  Point& target = isStart ? doc_.start : doc_.goal;
  const Point other = isStart ? doc_.goal : doc_.start;
  if (to == target) return;
  if (!doc_.grid.passable(to.x, to.y) || to == other) {
    setMessage(std::string("cannot put the ") + (isStart ? "start" : "goal") + " on " + pointText(to));
    return;
  }
  Edit e;
  e.label = isStart ? "move start" : "move goal";
  (isStart ? e.startBefore : e.goalBefore) = target;
  (isStart ? e.startAfter : e.goalAfter) = to;
  doc_.history.push(e);
  noteDroppedHistory();
  target = to;
  markEdited();
  const bool active = anyActive();
  endpointsMoved(isStart, !isStart);
  setMessage(std::string(isStart ? "start" : "goal") + " moved to " + pointText(to) +
             (!active   ? ""
              : isStart ? "; the agent is put there and the runs go on from it"
                        : "; the runs go on toward it"));
}

void App::endpointsMoved(bool startMoved, bool goalMoved) {
  scheduler_.endpointsMoved(startMoved, goalMoved);
  panels_.showSummary = false;
}

void App::applyHistory(const Edit& e, EditSide side) {
  const bool after = side == EditSide::After;
  if (const auto& costs = after ? e.costsAfter : e.costsBefore) doc_.costs = *costs;
  if (e.gridBefore || e.gridAfter) {
    applyEdit(e, side, doc_.grid);
    if (const auto& s = after ? e.startAfter : e.startBefore) doc_.start = *s;
    if (const auto& g = after ? e.goalAfter : e.goalBefore) doc_.goal = *g;
    placeEndpoints(doc_.grid, doc_.start, doc_.goal);
    resetRun();
    view_ = {};
    markEdited();
    return;
  }
  const size_t skipped = editor_.applyCells(e, side);
  bool endpointMoved = false;
  if (const auto& s = after ? e.startAfter : e.startBefore; s && doc_.grid.passable(s->x, s->y)) {
    endpointMoved = endpointMoved || !(doc_.start == *s);
    doc_.start = *s;
  }
  if (const auto& g = after ? e.goalAfter : e.goalBefore; g && doc_.grid.passable(g->x, g->y)) {
    endpointMoved = endpointMoved || !(doc_.goal == *g);
    doc_.goal = *g;
  }
  markEdited();
  if (endpointMoved) {
    const bool startMoved = e.startAfter.has_value() || e.startBefore.has_value();
    const bool goalMoved = e.goalAfter.has_value() || e.goalBefore.has_value();
    endpointsMoved(startMoved, goalMoved);
  }
  std::string line = std::string(after ? "redo " : "undo ") + e.label;
  if (skipped) line += " (" + std::to_string(skipped) + " cells kept free: the agent or goal is there)";
  if (!e.cells.empty()) noteAll(line);
  setMessage(line);
}

void App::undo() {
  if (doc_.history.inStroke()) return;
  if (auto e = doc_.history.undo()) applyHistory(*e, EditSide::Before);
  else setMessage("nothing to undo");
}

void App::redo() {
  if (doc_.history.inStroke()) return;
  if (auto e = doc_.history.redo()) applyHistory(*e, EditSide::After);
  else setMessage("nothing to redo");
}

void App::replaceGrid(Grid g, Point start, Point goal, const std::string& label,
                      const std::optional<TerrainCosts>& costs) {
  closeLesson("the map was replaced (" + label + ")");
  placeEndpoints(g, start, goal);
  Edit e;
  e.label = label;
  if (costs) {
    e.costsBefore = doc_.costs;
    e.costsAfter = *costs;
  }
  e.gridBefore = doc_.grid;
  e.gridAfter = g;
  e.startBefore = doc_.start;
  e.startAfter = start;
  e.goalBefore = doc_.goal;
  e.goalAfter = goal;
  doc_.history.push(e);
  noteDroppedHistory();
  doc_.grid = std::move(g);
  if (costs) doc_.costs = *costs;
  doc_.start = start;
  doc_.goal = goal;
  resetRun();
  view_ = {};
  markEdited();
}

void App::newGrid(const GeneratorParams& p) {
  try {
    Grid g = generate(p);
    Point start, goal;
    placeConnectedEndpoints(g, start, goal);
    replaceGrid(std::move(g), start, goal, "new grid");
    doc_.path.clear();  // a new map: Save asks for a name instead of writing over the file opened before
    setMessage("new " + std::to_string(p.width) + "x" + std::to_string(p.height) + " grid: " +
               std::string(generatorLabel(p.kind)) +
               (p.kind == GeneratorKind::Empty ? std::string() : ", seed " + std::to_string(p.seed)));
  } catch (const std::exception& e) {
    reportError(std::string("cannot create the grid: ") + e.what());
  }
}

void App::clearWalls() {
  Grid g(doc_.grid.width(), doc_.grid.height(), doc_.grid.connectivity());
  replaceGrid(std::move(g), doc_.start, doc_.goal, "clear");
}

void App::setConnectivity(Connectivity c) {
  if (doc_.grid.connectivity() == c) return;
  Grid g = doc_.grid;
  g.setConnectivity(c);
  replaceGrid(std::move(g), doc_.start, doc_.goal, c == Connectivity::Four ? "4-connected" : "8-connected");
}

// --- run options --------------------------------------------------------------

void App::applyRunConfig(const std::function<void(RunConfig&)>& change) {
  scheduler_.applyConfig(change);
  const RunConfig& first = pane(0).config();
  settings_.plannerId = first.plannerId;
  settings_.knownWorld = first.knownWorld;
  settings_.sensorRadius = first.sensorRadius;
}

void App::setKnownWorld(bool known) { applyRunConfig([&](RunConfig& c) { c.knownWorld = known; }); }
void App::setSensorRadius(int r) { applyRunConfig([&](RunConfig& c) { c.sensorRadius = std::clamp(r, 1, 50); }); }
void App::setHeuristic(std::optional<Heuristic> h) { applyRunConfig([&](RunConfig& c) { c.heuristic = h; }); }
void App::setTieBreak(TieBreak t) { applyRunConfig([&](RunConfig& c) { c.tieBreak = t; }); }

void App::setPanePlanner(int i, const std::string& plannerId) {
  if (scheduler_.setPlanner(i, plannerId) && i == 0) settings_.plannerId = plannerId;
}

void App::setPaneParam(int i, const std::string& paramId, double value) {
  if (i < 0 || i >= paneCount()) return;
  RunConfig c = pane(i).config();
  c.setParam(paramId, value);
  if (c == pane(i).config()) return;
  const bool wasActive = anyActive();
  pane(i).setConfig(c);
  if (wasActive) resetRun();  // panes step together
}

void App::setPaneCount(int n) {
  scheduler_.setPaneCount(n);
  syncPaneViews();
}

void App::setBrush(int size) { settings_.brush = std::clamp(size, 1, 15); }

void App::setPresentation(bool on) {
  if (on == settings_.presentation) return;
  settings_.presentation = on;
  // The projected view is the grid: the controls make room (Tab brings them back).
  settings_.showControls = !on;
  // Projectors wash dark themes out: presentation starts in the light theme
  // (T still switches), and leaving it brings the theme from before back.
  if (on) {
    themeBeforePresentation_ = settings_.theme;
    settings_.theme = "light";
  } else if (!themeBeforePresentation_.empty()) {
    settings_.theme = themeBeforePresentation_;
    themeBeforePresentation_.clear();
  }
}
void App::setTheme(const std::string& name) {
  if (render::themeByName(name)) settings_.theme = name;
}

void App::setMessage(std::string m) { message_ = std::move(m); }

void App::inform(std::string m) {
  messages_.push_back({m, false});
  while (messages_.size() > kMaxMessages) messages_.pop_front();
  setMessage(std::move(m));
}

void App::reportError(std::string m) {
  std::fprintf(stderr, "replan: %s\n", m.c_str());
  messages_.push_back({m, true});
  while (messages_.size() > kMaxMessages) messages_.pop_front();
  setMessage(std::move(m));
}

// --- drawing helpers ---------------------------------------------------------

void App::applyStyle() {
  const bool light = settings_.theme == "light";
  const std::string theme = light ? "light" : "dark";
  if (styleApplied_ && appliedTheme_ == theme && appliedPresentation_ == settings_.presentation) return;
  if (light) ImGui::StyleColorsLight();
  else ImGui::StyleColorsDark();
  ImGuiStyle& st = ImGui::GetStyle();
  st.WindowRounding = 0.0f;
  st.FrameRounding = 3.0f;
  const render::Fonts& f = settings_.presentation ? options_.largeFonts : options_.fonts;
  if (f.ui) ImGui::GetIO().FontDefault = f.ui;
  appliedTheme_ = theme;
  appliedPresentation_ = settings_.presentation;
  styleApplied_ = true;
}


render::DrawStyle App::drawStyle() const {
  render::DrawStyle s;
  s.theme = settings_.theme == "light" ? render::Theme::light() : render::Theme::dark();
  const render::Fonts& f = settings_.presentation ? options_.largeFonts : options_.fonts;
  s.setFonts(f);
  if (settings_.presentation) s.scale = kPresentationScale;  // cell numbers, markers and lines grow too
  s.showCellText = settings_.showNumbers;
  return s;
}

render::GridScene App::sceneFor(int i) const {
  const RunController& run = pane(i);
  render::GridScene s;
  if (const render::RunSession* session = run.session()) {
    s = session->scene();  // the same scene `replan-cli render` draws
  } else {
    s.world = &doc_.grid;
    s.revision = doc_.revision;
    s.start = doc_.start;
    s.goal = doc_.goal;
  }
  s.title = run.displayName();
  s.terrainLetters = &doc_.costs;
  s.status = run.statusText();
  if (run.failed()) s.status = "error: " + run.error();
  return s;
}

void App::writePanesPng(const std::string& path) {
  int w = 0, h = 0;
  const std::vector<uint8_t> rgba = capturePanes(w, h);
  writePngFile(path, rgba, w, h);
}

std::vector<uint8_t> App::capturePanes(int& width, int& height) {
  // The panes as laid out on screen (or 800x600 before the first frame), with the legend below.
  const render::DrawStyle style = drawStyle();
  render::Rect area = panesArea_;
  if (area.width() < 16 || area.height() < 16) area = {{0, 0}, {800, 600}};
  render::LegendKeys legendKeys;
  for (int i = 0; i < paneCount(); ++i)  // the selected planners, also before a run starts
    if (const PlannerInfo* info = pane(i).info()) legendKeys.add(*info);
  const float pad = 6.0f;
  const int w = std::max(64, static_cast<int>(area.width() + 2 * pad));
  const float legendH = render::drawLegend(nullptr, ImVec2(0, 0), static_cast<float>(w) - 2 * pad, style, legendKeys).y;
  const render::LessonPlayer* player = lessonPlayer();
  const float captionH = lesson() ? render::captionHeight(style) : 0.0f;  // a lesson's caption on top
  const int h = std::max(64, static_cast<int>(captionH + area.height() + legendH + 3 * pad));
  while (captureRenderers_.size() < views_.size()) captureRenderers_.push_back(std::make_unique<render::GridRenderer>());
  std::vector<render::Rect> rects;
  if (views_[0]->rect.width() > 16) {
    for (const auto& v : views_) rects.push_back(v->rect);
  } else {
    rects = render::layoutPanes(area, paneCount());
  }
  const ImVec2 shift(pad - area.min.x, captionH + pad - area.min.y);
  const auto rgba = captureDrawing(w, h, style.theme.background, [&](ImDrawList* dl) {
    dl->AddRectFilled(ImVec2(0, 0), ImVec2(static_cast<float>(w), static_cast<float>(h)), style.theme.background);
    if (lesson())
      render::drawCaption(dl, {{0, 0}, {static_cast<float>(w), captionH}}, player ? player->caption() : "", style);
    for (size_t i = 0; i < views_.size(); ++i) {
      const render::GridScene scene = sceneFor(static_cast<int>(i));
      const render::Rect r{{rects[i].min.x + shift.x, rects[i].min.y + shift.y},
                           {rects[i].max.x + shift.x, rects[i].max.y + shift.y}};
      render::drawPane(dl, r, scene, view_, *captureRenderers_[i], style);
    }
    render::drawLegend(dl, ImVec2(pad, captionH + area.height() + 2 * pad), static_cast<float>(w) - 2 * pad, style,
                       legendKeys);
  });
  width = w;
  height = h;
  return rgba;
}

void App::captureRecordingFrame() {
  if (recorder_.active() && !views_.empty()) recorder_.captureFrame();
}

void App::startRecording(const std::string& dir) {
  const int fps = std::clamp(static_cast<int>(std::lround(speed())), video::VideoWriter::kMinFps,
                             video::VideoWriter::kMaxGifFps);  // a video plays at the speed it was watched
  if (recorder_.start(dir, fps)) settings_.recordDir = recorder_.folder();
}

void App::stopRecording() { recorder_.stop(); }

std::string App::screenshot(const std::string& pathIn) {
  std::string path = pathIn;
  if (path.empty()) {
    char stamp[64];
    const std::time_t t = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "replan-%Y%m%d-%H%M%S", std::localtime(&t));
    // Two screenshots in one second get their own files.
    std::error_code ec;
    for (int i = 1; i == 1 || fs::exists(path, ec); ++i)
      path = (fs::path(settings_.screenshotDir) / (stamp + (i > 1 ? "-" + std::to_string(i) : "") + ".png")).string();
  }
  try {
    writePanesPng(path);
    inform("screenshot: " + path);
    return path;
  } catch (const std::exception& e) {
    reportError(std::string("screenshot failed: ") + e.what());
    return "";
  }
}

}  // namespace replan::ui
