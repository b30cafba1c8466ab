// replan-cli render: exports a run as PNG frames or a video, drawn headlessly
// (OSMesa) with the same render/ code as the GUI. The run is a RunSpec (one
// or more planners on a map, the demo, a lesson or a saved .run file) played
// by session::Playback, the GUI's playback; frames go to a frames::FrameSink.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "args.h"
#include "commands.h"
#include "demo_map.h"
#include "export_dir.h"
#include "frame_sink.h"
#include "load.h"
#include "offscreen.h"
#include "output.h"
#include "progress.h"
#include "replan/registry.h"
#include "replan/render/caption.h"
#include "replan/render/draw.h"
#include "replan/render/title_card.h"
#include "replan/session/playback.h"
#include "replan/world_changes.h"
#include "video_out.h"

namespace fs = std::filesystem;

namespace replan::cli {
namespace {

// CPU seconds used by the whole process (all threads: drawing, llvmpipe, PNG).
double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

// The options a lesson (or a saved run) sets itself.
const char* const kLessonSets[] = {"map", "start", "goal", "planner", "changes", "sensor", "known",
                                   "connectivity", "costs", "heuristic", "tie-break", "order"};

// --lesson FILE or --spec FILE: "" if neither.
std::string runFileOf(const Args& args) {
  if (args.given("lesson") && args.given("spec")) throw ArgError("--spec: give --lesson or --spec, not both");
  return args.given("lesson") ? args.str("lesson") : args.given("spec") ? args.str("spec") : "";
}

// --out's default with a run file: "<its name>-frames" in the current folder.
std::string outOf(const Args& args) {
  if (args.given("out")) return args.str("out");
  const std::string file = runFileOf(args);
  if (file.empty()) throw ArgError("--out is required (or --lesson FILE)");
  return fs::path(file).stem().string() + "-frames";
}

void requireFreeCell(const Grid& world, const char* name, Point p) {
  const std::string at = "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
  if (!world.inBounds(p))
    throw ArgError(std::string(name) + ": " + at + " is outside the " + std::to_string(world.width()) + "x" +
                   std::to_string(world.height()) + " map");
  if (world.blocked(p)) throw ArgError(std::string(name) + ": " + at + " is blocked");
}

// The run the options describe: a lesson's or a saved run's, or the planners
// on --map (or on the demo map) with --changes.
session::RunSpec specOf(const Args& args) {
  if (const std::string file = runFileOf(args); !file.empty()) {
    for (const char* name : kLessonSets)
      if (args.given(name)) throw ArgError(std::string("--") + name + ": the lesson sets it (--lesson)");
    return session::loadRunSpec(file);  // a MapError FILE:LINE: exit 2
  }
  const Connectivity conn = connectivityOf(args);
  const bool demo = !args.has("map");
  if (demo && args.has("costs")) throw ArgError("--costs: needs --map (the costs are for a map's letters)");
  const std::vector<std::string> ids = args.list("planner");
  if (ids.size() > 4) throw ArgError("--planner: at most 4 planners side by side");
  std::vector<session::PaneSpec> panes;
  for (const std::string& id : ids) {
    const PlannerInfo& info = plannerById(id);
    requireConnectivity(info, conn);
    // A parameter one planner lacks is refused here (one planner), not mid-export.
    panes.push_back({info.id, searchOptionsOf(args, info, ids.size() == 1)});
  }
  Grid world = demo ? headless::demoMap(conn) : loadMapOf(args, conn);
  if (!demo && (!args.has("start") || !args.has("goal"))) throw ArgError("--start and --goal are required with --map");
  const Point start = args.has("start") ? args.point("start") : headless::kDemoStart;
  const Point goal = args.has("goal") ? args.point("goal") : headless::kDemoGoal;
  requireFreeCell(world, "--start", start);
  requireFreeCell(world, "--goal", goal);
  NavigatorOptions nav;
  nav.sensorRadius = static_cast<int>(args.integer("sensor", 1, 1000));
  nav.knownWorld = args.isSet("known");
  std::vector<WorldChange> changes;
  if (args.has("changes")) changes = loadWorldChanges(args.str("changes"), &world);
  session::RunSpec spec = session::RunSpec::plain(std::move(world), start, goal, panes, nav);
  spec.addChanges(changes);
  if (args.has("changes")) spec.file = args.str("changes");  // where refused changes are
  return spec;
}

// How the frames are made: size, rate, which steps, how long pauses hold.
struct ExportPlan {
  int width = 0, height = 0;
  std::string out;
  std::optional<video::Format> video;
  int fps = 30;
  session::Playback::ExportRule rule;
  bool lesson = false;  // caption strip and title card
};

ExportPlan planOf(const Args& args, const session::RunSpec& spec) {
  ExportPlan p;
  const Args::Dimensions size = args.dimensions("size", 64, 64, 8192);
  p.width = size.width;
  p.height = size.height;
  p.lesson = args.given("lesson") || (args.given("spec") && spec.isLesson());  // a saved plain run has neither
  p.rule.every = static_cast<uint64_t>(args.integer("every", 1, 1'000'000'000));
  p.rule.maxFrames = static_cast<uint64_t>(args.integer("max-frames", 1, 10'000'000));
  for (const char* name : {"pause-frames", "pause-seconds"})
    if (runFileOf(args).empty() && args.given(name)) throw ArgError(std::string("--") + name + ": only with --lesson");
  if (args.given("pause-frames") && args.given("pause-seconds"))
    throw ArgError("--pause-seconds: give --pause-frames or --pause-seconds, not both");
  p.out = outOf(args);
  p.video = videoFormatOfOut("--out", p.out);
  const int most = p.video == video::Format::Gif ? video::VideoWriter::kMaxGifFps : video::VideoWriter::kMaxFps;
  if (args.has("fps")) {
    if (!p.video) throw ArgError("--fps: only for a video file --out (" + video::videoExtensions() + ")");
    p.fps = static_cast<int>(args.integer("fps", video::VideoWriter::kMinFps, video::VideoWriter::kMaxFps));
    if (p.fps > most)
      throw ArgError("--fps " + std::to_string(p.fps) + ": a GIF plays at most " +
                     std::to_string(video::VideoWriter::kMaxGifFps) + " frames/s (its delays are in 1/100 s)");
  } else if (p.lesson) {  // a lesson plays at its speed: one frame per lesson step
    p.fps = static_cast<int>(
        std::clamp(std::lround(spec.speed), static_cast<long>(video::VideoWriter::kMinFps), static_cast<long>(most)));
  }
  // A pause (and the title card) holds --pause-seconds at the rate the frames play at.
  const double seconds = args.number("pause-seconds", 0.0, 3600.0);
  p.rule.pauseFrames = args.given("pause-frames")
                           ? static_cast<uint64_t>(args.integer("pause-frames", 1, 100'000))
                           : std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(seconds * p.fps)));
  p.rule.titleFrames = p.lesson ? p.rule.pauseFrames : 0;
  return p;
}

// Draws a playback's frames into pixels: a lesson's caption strip and title
// card, the panes side by side, the legend.
class FrameDrawer {
 public:
  FrameDrawer(const Args& args, const ExportPlan& plan, size_t panes)
      : plan_(plan), gl_(plan.width, plan.height), renderers_(panes), legend_(!args.isSet("no-legend")) {
    style_.theme = *render::themeByName(args.choice("theme", {"dark", "light"}));
    style_.setFonts(gl_.fonts());
    style_.fillBackground = false;  // endFrame clears to the theme's background
  }

  const std::vector<uint8_t>& draw(const session::Playback& playback, const session::Playback::Frame& frame) {
    std::vector<session::GridScene> scenes;
    for (size_t i = 0; i < playback.paneCount(); ++i) scenes.push_back(playback.session(i)->scene());
    std::vector<render::PaneInput> inputs;
    for (size_t i = 0; i < scenes.size(); ++i) inputs.push_back({&scenes[i], &renderers_[i], {}});
    ImDrawList* dl = gl_.beginFrame();
    render::Rect area{{0, 0}, {static_cast<float>(plan_.width), static_cast<float>(plan_.height)}};
    if (plan_.lesson) {  // the caption strip over the panes
      const float h = render::captionHeight(style_);
      // On the title card the strip has the title (the card holds the first caption).
      render::drawCaption(dl, {area.min, {area.max.x, area.min.y + h}},
                          frame.titleCard ? playback.spec().title : playback.caption(), style_);
      area.min.y += h;
    }
    render::drawFrame(dl, area, inputs, style_, legend_);
    if (frame.titleCard) render::drawTitleCard(dl, area, session::titleCardOf(playback), style_);
    return gl_.endFrame(style_.theme.background);
  }

 private:
  const ExportPlan& plan_;
  // The context outlives the renderers: their textures are freed with it current.
  headless::OffscreenContext gl_;
  std::vector<render::GridRenderer> renderers_;
  render::DrawStyle style_;
  bool legend_;
};

// Per pane on stderr: the changes its navigator refused (FILE:LINE) and the outcome.
void reportPanes(const session::Playback& playback) {
  const std::string file = playback.spec().file;
  for (size_t i = 0; i < playback.paneCount(); ++i) {
    const std::string& id = playback.spec().panes[i].planner;
    const session::RunSession* s = playback.session(i);
    if (!s || playback.failed(i)) {
      std::cerr << "replan-cli render: " << id << ": error: " << playback.error(i) << "\n";
      if (!s) continue;
    }
    std::vector<WorldChange> refused = s->refused();
    std::stable_sort(refused.begin(), refused.end(),
                     [](const WorldChange& a, const WorldChange& b) { return a.line < b.line; });
    for (const WorldChange& c : refused)
      std::cerr << "replan-cli render: " << id << ": change at " << file << ":" << c.line << " refused (" << c.cell.x
                << "," << c.cell.y << ": the agent's cell or the goal)\n";
    const NavigationResult r = s->navigator().result();
    std::cerr << "replan-cli render: " << id << ": " << phaseName(s->navigator().phase()) << ", " << r.moves
              << " moves, cost " << session::formatValue(r.cost) << ", " << r.expanded << " expansions, " << r.searches
              << " searches\n";
  }
}

int run(const Args& args) {
  const session::RunSpec spec = specOf(args);
  const ExportPlan plan = planOf(args, spec);
  // Every option is checked: only now is anything created. PNG frames go to
  // a staging folder that replaces --out once the export is complete (a
  // video to a temporary file renamed into place).
  std::optional<ExportDir> out;
  fs::path outPath;
  if (plan.video) {
    outPath = prepareVideoFile("--out", plan.out);
  } else {
    out.emplace(ExportDir::prepare("--out", plan.out, frames::isFrameName));
    outPath = out->target();
  }
  FrameDrawer drawer(args, plan, spec.panes.size());
  const unsigned cores = std::thread::hardware_concurrency();
  frames::SinkOptions so;
  so.fps = plan.fps;
  so.threads = plan.video ? 1 : cores > 2 ? 2 : 1;  // encode while the next frame is drawn
  so.note = [](const std::string& text) { std::cerr << "replan-cli render: note: " << text << "\n"; };
  frames::FrameSink sink = frames::FrameSink::open(plan.video ? outPath.string() : out->staging().string(), so);
  // A video's frame count up front (a dry run: the planners alone are fast
  // next to drawing and encoding), for the progress bar.
  const uint64_t totalFrames = plan.video ? session::Playback(spec).play(plan.rule, [](const auto&) {}) : 0;
  Progress progress("render", std::chrono::seconds(1));
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = processCpuSeconds();
  session::Playback playback(spec);
  try {
    playback.play(plan.rule, [&](const session::Playback::Frame& frame) {
      const std::vector<uint8_t>& px = drawer.draw(playback, frame);
      std::vector<uint8_t> copy = sink.takeBuffer();
      copy.assign(px.begin(), px.end());
      sink.add(std::move(copy), plan.width, plan.height);
      if (plan.video)
        progress.update(sink.frames(), totalFrames,
                        std::to_string(sink.frames()) + "/" + std::to_string(totalFrames) + " frames");
    });
    sink.finish();
    progress.finish();
  } catch (const frames::FrameError& e) {
    // Stops at the first failed frame: the video's temporary file or the
    // staging folder (`out`) is removed, so the previous export stays as it was.
    progress.interrupt();
    std::error_code ec;
    throw OutputError("writing " + fs::path(e.path()).filename().string() + ": " + e.reason() + " (export stopped; " +
                      outPath.string() + (fs::exists(outPath, ec) ? " is unchanged)" : " was not created)"));
  }
  if (out) out->commit();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpuMs = (processCpuSeconds() - cpu0) * 1000.0;
  reportPanes(playback);
  // CPU per frame as well: on a shared machine the wall-clock rate mostly
  // measures the other processes.
  const uint64_t frames = sink.frames();
  char rate[240];
  std::snprintf(rate, sizeof rate,
                "replan-cli render: %llu frames of %dx%d in %.2f s = %.1f frames/s (%s included; %.1f ms CPU per "
                "frame, all threads)\n",
                static_cast<unsigned long long>(frames), plan.width, plan.height, secs, secs > 0 ? frames / secs : 0.0,
                sink.encoding().c_str(), frames ? cpuMs / static_cast<double>(frames) : 0.0);
  std::cerr << rate << std::flush;
  // Last, on stdout: where the frames are.
  if (plan.video)
    print("wrote %llu frames to %s (%s, %s, %dx%d, %d frames/s)\n", static_cast<unsigned long long>(frames),
          outPath.c_str(), video::formatName(*plan.video), sink.codecName().c_str(), sink.videoWidth(),
          sink.videoHeight(), plan.fps);
  else
    print("wrote %llu frames to %s (%s .. %s)\n", static_cast<unsigned long long>(frames), outPath.c_str(),
          frames::frameName(0).c_str(), frames::frameName(frames - 1).c_str());
  return 0;
}

}  // namespace

int cmdRender(int argc, char** argv) {
  Args args("render", "export a navigation run as PNG frames or a video (MP4, WebM, GIF), drawn headlessly (OSMesa)");
  args.optional("map", "FILE", "MovingAI .map file (default: the built-in 24x16 demo map)")
      .optional("start", "X,Y", "start cell, x = column, y = row (required with --map; demo: 2,8)")
      .optional("goal", "X,Y", "goal cell (required with --map; demo: 21,8)")
      .optional("planner", "ID[,ID...]", "planner id(s); 2 to 4 ids run side by side, stepped together", demoPlanner().id)
      .optional("out", "DIR|FILE", "folder for frame_00000.png, frame_00001.png, ...; replaced as a whole once the "
                                   "export is complete, so it must be new, empty or hold only an earlier export's "
                                   "frames. Or a video file: " + video::videoExtensions(true) +
                                   ", written once complete. Required without --lesson; with it the default is the "
                                   "folder NAME-frames for NAME.lesson")
      .optional("lesson", "FILE", "play a .lesson file: its map, panes, settings and changes, its captions in a line "
                                  "over the panes, a title card first; a bad lesson is exit 2 with FILE:LINE: reason")
      .optional("spec", "FILE", "play a run saved by the GUI (File > Save run, a .run file) as --lesson plays a lesson")
      .optional("pause-seconds", "S", "with --lesson: a pause (and the title card) holds its frame S seconds at the "
                                      "rate the frames play at (--fps, else the lesson's speed)", "3")
      .optional("pause-frames", "N", "with --lesson: a pause holds its frame for N frames instead")
      .optional("fps", "N", "frames per second of a video file (1..120; GIF 1..50; default 30, a lesson's speed "
                            "with --lesson)")
      .optional("size", "WxH", "image size in pixels", "800x800")
      .optional("every", "K", "one frame every K steps (a step = one expansion or one agent move)", "1")
      .optional("max-frames", "N", "at most N frames; the last one is always the final state", "10000")
      .optional("sensor", "R", "sensor radius of the agent", "1")
      .flag("known", "the agent knows the whole map from the start (no sensing)")
      .optional("theme", "dark|light", "colour theme (light: high contrast, for projectors)", "dark")
      .flag("no-legend", "leave out the colour key along the bottom")
      .optional("changes", "FILE", "world changes during the run, lines 'at MOVES block|free X,Y' or "
                                   "'at MOVES cost X,Y C' (C 0..255, 0 = blocked)");
  addConnectivityOption(args);
  addCostsOption(args);
  addSearchOptions(args);
  args.note("With --lesson, one frame per lesson step (every pane that is not held at a pause makes one expansion "
            "step; with the lesson's play_by = \"move\", steps until some agent has moved: one frame per move; see "
            "session/playback.h), every --every lesson steps and at every pause; the title card and every pause "
            "hold --pause-seconds. The map, planner and run options come from the lesson and may not be given.");
  args.note("Without --map, `replan-cli render --out frames` exports the demo: D* Lite walking into two walls it "
            "could not see and repairing its plan; `--out run.mp4` (or another " + video::videoExtensions() +
            " file) makes it one video file.\nPrints "
            "the number of frames and their folder or file on stdout; per planner outcome and frames/s on stderr, and "
            "a progress bar for a video export that takes more than a second.");
  return runCommand(args, argc, argv, [&] { return run(args); });
}

}  // namespace replan::cli
