// The App: its parts put together (editor, run scheduler, autosave,
// recorder, panels), the run options every pane shares, the theme and
// presentation mode, and where messages go.
#include "app.h"

#include <imgui.h>

#include <algorithm>

#include "panels.h"

namespace replan::ui {

namespace {
constexpr size_t kMaxMessages = 500;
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

std::string App::windowTitle() const {
  if (const session::RunSpec* l = lesson(); l && !l->title.empty()) return "replan - " + l->title;
  return "replan - " + doc_.displayName() + (doc_.dirty ? "*" : "");
}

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
  const bool wasActive = anyActive();
  if (scheduler_.setParam(i, paramId, value) && wasActive) resetRun();  // panes step together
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

session::GridScene App::sceneFor(int i) const {
  const RunController& run = pane(i);
  session::GridScene s;
  if (const session::RunSession* session = run.session()) {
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

}  // namespace replan::ui
