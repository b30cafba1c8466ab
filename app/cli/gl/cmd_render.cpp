// replan-cli render: runs one or more planners through a navigation (side by
// side, stepped together) and writes PNG frames drawn headlessly (OSMesa)
// with the same render/ code as the GUI. With --lesson the lesson sets up
// the run and session::LessonPlayer steps it, as the GUI plays it.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <iostream>
#include <memory>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "args.h"
#include "commands.h"
#include "demo_map.h"
#include "export_dir.h"
#include "load.h"
#include "nav_pane.h"
#include "offscreen.h"
#include "output.h"
#include "png.h"
#include "progress.h"
#include "replan/lesson.h"
#include "replan/map_io.h"
#include "replan/registry.h"
#include "replan/render/caption.h"
#include "replan/render/draw.h"
#include "replan/session/lesson_player.h"
#include "replan/world_changes.h"
#include "video_out.h"
#include "async_video_writer.h"

namespace fs = std::filesystem;

namespace replan::cli {
namespace {

// The files an export folder holds: frame_00000.png, frame_00001.png, ...
bool isFrameName(const std::string& name) {
  static const std::regex frame(R"(frame_\d{5,}\.png)");
  return std::regex_match(name, frame);
}

// CPU seconds used by the whole process (all threads: drawing, llvmpipe, PNG).
double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

std::string frameName(uint64_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05llu.png", static_cast<unsigned long long>(i));
  return buf;
}

// The options a lesson sets itself.
const char* const kLessonSets[] = {"map", "start", "goal", "planner", "changes", "sensor", "known",
                                   "connectivity", "costs", "heuristic", "tie-break", "order"};

// --out's default with --lesson: "<lesson name>-frames" in the current folder.
std::string outOf(const Args& args) {
  if (args.given("out")) return args.str("out");
  if (!args.given("lesson")) throw ArgError("--out is required (or --lesson FILE)");
  return fs::path(args.str("lesson")).stem().string() + "-frames";
}

int run(const Args& args) {
  // --- inputs -------------------------------------------------------------------
  std::optional<Lesson> lesson;
  if (args.given("lesson")) {
    for (const char* name : kLessonSets)
      if (args.given(name)) throw ArgError(std::string("--") + name + ": the lesson sets it (--lesson)");
    lesson = loadLesson(args.str("lesson"));  // a MapError FILE:LINE: exit 2
  }
  const Connectivity conn = lesson ? lesson->world.connectivity() : connectivityOf(args);
  const bool demo = !lesson && !args.has("map");
  if (demo && args.has("costs")) throw ArgError("--costs: needs --map (the costs are for a map's letters)");
  std::vector<std::string> ids;
  if (lesson)
    for (const LessonPane& p : lesson->panes) ids.push_back(p.planner);
  else
    ids = args.list("planner");
  if (ids.size() > 4) throw ArgError("--planner: at most 4 planners side by side");
  std::vector<const PlannerInfo*> infos;
  for (const std::string& id : ids) {
    infos.push_back(&plannerById(id));
    requireConnectivity(*infos.back(), conn);
  }
  const Grid world = lesson ? lesson->world : demo ? headless::demoMap(conn) : loadMapOf(args, conn);
  if (!lesson && !demo && (!args.has("start") || !args.has("goal")))
    throw ArgError("--start and --goal are required with --map");
  const Point start = lesson ? lesson->start : args.has("start") ? args.point("start") : headless::kDemoStart;
  const Point goal = lesson ? lesson->goal : args.has("goal") ? args.point("goal") : headless::kDemoGoal;
  for (const auto& [name, p] : {std::pair{"--start", start}, std::pair{"--goal", goal}}) {
    if (!world.inBounds(p))
      throw ArgError(std::string(name) + ": (" + std::to_string(p.x) + "," + std::to_string(p.y) +
                     ") is outside the " + std::to_string(world.width()) + "x" + std::to_string(world.height()) + " map");
    if (world.blocked(p))
      throw ArgError(std::string(name) + ": (" + std::to_string(p.x) + "," + std::to_string(p.y) + ") is blocked");
  }
  const Args::Dimensions size = args.dimensions("size", 64, 64, 8192);
  const int width = size.width, height = size.height;
  const uint64_t every = static_cast<uint64_t>(args.integer("every", 1, 1'000'000'000));
  const uint64_t maxFrames = static_cast<uint64_t>(args.integer("max-frames", 1, 10'000'000));
  NavigatorOptions navOptions;
  navOptions.sensorRadius = static_cast<int>(args.integer("sensor", 1, 1000));
  navOptions.knownWorld = args.isSet("known");
  render::DrawStyle style;
  style.theme = *render::themeByName(args.choice("theme", {"dark", "light"}));
  const bool legend = !args.isSet("no-legend");
  std::vector<WorldChange> changes;
  if (args.has("changes")) changes = loadWorldChanges(args.str("changes"), &world);
  std::vector<SearchOptions> searches;  // per planner: a parameter one planner lacks is refused here, not mid-export
  if (!lesson)
    for (const PlannerInfo* info : infos) searches.push_back(searchOptionsOf(args, *info, infos.size() == 1));
  if (!lesson && args.given("pause-frames")) throw ArgError("--pause-frames: only with --lesson");
  const std::string outArg = outOf(args);
  const std::optional<video::Format> videoFormat = videoFormatOfOut("--out", outArg);
  int fps = 30;
  if (args.has("fps")) {
    if (!videoFormat) throw ArgError(std::string("--fps: only for a video file --out (") + video::kVideoExtensions + ")");
    fps = static_cast<int>(args.integer("fps", video::VideoWriter::kMinFps, video::VideoWriter::kMaxFps));
    if (*videoFormat == video::Format::Gif && fps > video::VideoWriter::kMaxGifFps)
      throw ArgError("--fps " + std::to_string(fps) + ": a GIF plays at most " +
                     std::to_string(video::VideoWriter::kMaxGifFps) + " frames/s (its delays are in 1/100 s)");
  } else if (lesson && videoFormat) {  // a lesson's video plays at the lesson's speed (one frame per lesson step)
    const int most = *videoFormat == video::Format::Gif ? video::VideoWriter::kMaxGifFps : video::VideoWriter::kMaxFps;
    fps = static_cast<int>(std::clamp(std::lround(lesson->speed), static_cast<long>(video::VideoWriter::kMinFps),
                                      static_cast<long>(most)));
  }
  // A pause holds its frame about a second: --fps frames in a video, 30 PNG frames.
  const uint64_t pauseFrames = args.given("pause-frames")
                                   ? static_cast<uint64_t>(args.integer("pause-frames", 1, 100'000))
                                   : static_cast<uint64_t>(videoFormat ? fps : 30);
  // Every option is checked: only now is anything created. Frames go to a
  // staging folder that replaces --out once the export is complete (a video
  // to a temporary file renamed into place).
  std::optional<ExportDir> out;
  fs::path outPath;
  if (videoFormat) {
    outPath = prepareVideoFile("--out", outArg);
  } else {
    out.emplace(ExportDir::prepare("--out", outArg, isFrameName));
    outPath = out->target();
  }
  const fs::path& outDir = outPath;

  // --- run ------------------------------------------------------------------------
  // The context outlives the panes: their textures are freed with it current.
  headless::OffscreenContext gl(width, height);
  style.setFonts(gl.fonts());
  style.fillBackground = false;  // endFrame clears to the theme's background
  std::vector<std::unique_ptr<headless::NavPane>> panes;
  std::vector<render::GridRenderer> renderers(infos.size());
  auto makePanes = [&] {
    std::vector<std::unique_ptr<headless::NavPane>> made;
    for (size_t i = 0; i < infos.size(); ++i)
      made.push_back(lesson ? session::LessonPlayer::makeSession(*lesson, i)
                            : std::make_unique<headless::NavPane>(*infos[i], world, start, goal, searches[i],
                                                                  navOptions, changes));
    return made;
  };
  panes = makePanes();

  const unsigned cores = std::thread::hardware_concurrency();
  headless::PngWriter writer(videoFormat ? 0 : cores > 2 ? 2 : 1, 1);
  std::unique_ptr<video::AsyncVideoWriter> videoOut;  // encodes while the next frame is drawn
  uint64_t totalFrames = 0;  // known up front for a video (a dry run), for the progress bar
  Progress progress("render", std::chrono::seconds(1));
  uint64_t frames = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = processCpuSeconds();
  const session::LessonPlayer* shownLesson = nullptr;  // whose caption the frames show
  // Per pane, the lesson's at_step changes its navigator refused (the at_move
  // ones are the pane's own refused()).
  std::vector<std::vector<WorldChange>> refusedAtStep(infos.size());
  // keepUpdated: the next frame shows this step's highlights again (a pause held).
  auto writeFrame = [&](bool keepUpdated) {
    std::vector<session::GridScene> scenes;
    for (auto& p : panes) scenes.push_back(p->scene());
    std::vector<render::PaneInput> inputs;
    for (size_t i = 0; i < panes.size(); ++i) inputs.push_back({&scenes[i], &renderers[i], {}});
    ImDrawList* dl = gl.beginFrame();
    render::Rect area{{0, 0}, {static_cast<float>(width), static_cast<float>(height)}};
    if (lesson) {  // the caption strip over the panes
      const float h = render::captionHeight(style);
      render::drawCaption(dl, {area.min, {area.max.x, area.min.y + h}}, shownLesson ? shownLesson->caption() : "",
                          style);
      area.min.y += h;
    }
    render::drawFrame(dl, area, inputs, style, legend);
    const std::vector<uint8_t>& px = gl.endFrame(style.theme.background);
    if (videoOut) {
      std::vector<uint8_t> copy = videoOut->takeBuffer();
      copy.assign(px.begin(), px.end());
      videoOut->addFrame(std::move(copy), width, height);
      ++frames;
      progress.update(frames, totalFrames, std::to_string(frames) + "/" + std::to_string(totalFrames) + " frames");
    } else {
      std::vector<uint8_t> copy = writer.takeBuffer();
      copy.assign(px.begin(), px.end());
      writer.write((out->staging() / frameName(frames)).string(), std::move(copy), width, height);
      ++frames;
    }
    if (!keepUpdated)
      for (auto& p : panes) p->clearUpdated();
  };
  // Steps `ps` through the run, calling `frame` for every frame exported.
  using FrameFn = std::function<void(bool keepUpdated)>;
  auto play = [&](std::vector<std::unique_ptr<headless::NavPane>>& ps, const FrameFn& frame) {
    auto allDone = [&] {
      for (auto& p : ps)
        if (!p->done()) return false;
      return true;
    };
    uint64_t ticks = 0, ticksSinceFrame = 1, emitted = 0;
    auto emit = [&] {
      frame(false);
      ++emitted;
      ticksSinceFrame = 0;
    };
    if (maxFrames > 1) emit();  // the initial state, unless the one frame allowed is the final one
    while (!allDone()) {
      for (auto& p : ps) p->step();
      ++ticks;
      ++ticksSinceFrame;
      if (ticks % every == 0 && emitted + 1 < maxFrames && !allDone()) emit();
    }
    if (ticksSinceFrame > 0) {
      // The final state: the whole trajectory, without step highlights, so it
      // is the same picture whatever --every and --max-frames were.
      for (auto& p : ps) p->clearUpdated();
      emit();
    }
  };
  // A lesson: one tick = one LessonPlayer::advance() over `ps` (an expansion
  // step or, with play_by = "move", an agent move); a frame every
  // --every ticks and at every pause, held for --pause-frames frames (the
  // pause's own frame included), then the export resumes.
  auto playLesson = [&](std::vector<std::unique_ptr<headless::NavPane>>& ps, const FrameFn& frame) {
    std::vector<session::RunSession*> sessions;
    for (auto& p : ps) sessions.push_back(p.get());
    session::LessonPlayer player(*lesson, std::move(sessions));
    shownLesson = &player;
    uint64_t ticks = 0, ticksSinceFrame = 1, emitted = 0;
    auto emit = [&](bool keepUpdated) {
      frame(keepUpdated);
      ++emitted;
      ticksSinceFrame = 0;
    };
    auto holdPause = [&] {
      if (!player.paused()) return;
      for (uint64_t k = 1; k < pauseFrames && emitted + 1 < maxFrames; ++k) emit(true);
      for (auto& p : ps) p->clearUpdated();
      player.resume();
    };
    if (maxFrames > 1) emit(player.paused());
    holdPause();
    while (!player.finished()) {
      player.advance();
      ++ticks;
      ++ticksSinceFrame;
      const bool atPause = player.paused();
      if ((ticks % every == 0 || atPause) && emitted + 1 < maxFrames && !player.finished()) emit(atPause);
      holdPause();
    }
    if (ticksSinceFrame > 0) {  // the final state, as without a lesson
      for (auto& p : ps) p->clearUpdated();
      emit(false);
    }
    for (size_t i = 0; i < ps.size(); ++i) refusedAtStep[i] = player.refusedAtStep(i);
    shownLesson = nullptr;
  };

  try {
    if (videoFormat) {
      {
        auto dry = makePanes();  // the planners alone are fast next to drawing and encoding
        const FrameFn count = [&](bool) { ++totalFrames; };
        if (lesson) playLesson(dry, count);
        else play(dry, count);
      }
      video::VideoOptions vo;
      vo.fps = fps;
      vo.note = [](const std::string& text) { std::cerr << "replan-cli render: note: " << text << "\n"; };
      videoOut = std::make_unique<video::AsyncVideoWriter>(outPath.string(), width, height, vo);
    }
    if (lesson) playLesson(panes, writeFrame);
    else play(panes, writeFrame);
    if (videoOut) videoOut->finish();
    writer.finish();
    progress.finish();
  } catch (const video::VideoError& e) {
    progress.interrupt();
    videoOut.reset();  // removes the temporary file
    std::error_code ec;
    throw OutputError("writing " + outPath.filename().string() + ": " + e.reason() + " (export stopped; " +
                      outPath.string() + (fs::exists(outPath, ec) ? " is unchanged)" : " was not created)"));
  } catch (const headless::PngFileError& e) {
    // Stops at the first failed frame; `out` removes the staging folder, so
    // the previous export stays as it was.
    std::error_code ec;
    throw OutputError("writing " + fs::path(e.path()).filename().string() + ": " + e.reason() + " (export stopped; " +
                      outDir.string() + (fs::exists(outDir, ec) ? " is unchanged)" : " was not created)"));
  }
  if (out) out->commit();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpuMs = (processCpuSeconds() - cpu0) * 1000.0;

  const std::string changesFile = lesson ? lesson->file : args.has("changes") ? args.str("changes") : "";
  for (size_t i = 0; i < panes.size(); ++i) {
    const auto& p = panes[i];
    std::vector<WorldChange> refused = p->refused();  // at_move (or --changes)
    refused.insert(refused.end(), refusedAtStep[i].begin(), refusedAtStep[i].end());
    std::stable_sort(refused.begin(), refused.end(),
                     [](const WorldChange& a, const WorldChange& b) { return a.line < b.line; });
    for (const WorldChange& c : refused)
      std::cerr << "replan-cli render: " << p->info().id << ": change at " << changesFile << ":" << c.line
                << " refused (" << c.cell.x << "," << c.cell.y << ": the agent's cell or the goal)\n";
    const NavigationResult r = p->navigator().result();
    std::cerr << "replan-cli render: " << p->info().id << ": " << phaseName(p->navigator().phase())
              << ", " << r.moves << " moves, cost " << session::formatValue(r.cost) << ", " << r.expanded
              << " expansions, " << r.searches << " searches\n";
  }
  // CPU per frame as well: on a shared machine the wall-clock rate mostly
  // measures the other processes.
  const std::string encoding =
      videoOut ? std::string(video::formatName(*videoFormat)) + " " + videoOut->writer().codecName() : std::string("PNG");
  char rate[240];
  std::snprintf(rate, sizeof rate,
                "replan-cli render: %llu frames of %dx%d in %.2f s = %.1f frames/s (%s included; %.1f ms CPU per "
                "frame, all threads)\n",
                static_cast<unsigned long long>(frames), width, height, secs, secs > 0 ? frames / secs : 0.0,
                encoding.c_str(), frames ? cpuMs / static_cast<double>(frames) : 0.0);
  std::cerr << rate << std::flush;
  // Last, on stdout: where the frames are.
  if (videoOut)
    print("wrote %llu frames to %s (%s, %s, %dx%d, %d frames/s)\n", static_cast<unsigned long long>(frames),
          outDir.c_str(), video::formatName(*videoFormat), videoOut->writer().codecName().c_str(),
          videoOut->writer().width(), videoOut->writer().height(), fps);
  else
    print("wrote %llu frames to %s (%s .. %s)\n", static_cast<unsigned long long>(frames), outDir.c_str(),
          frameName(0).c_str(), frameName(frames - 1).c_str());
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
                                   "frames. Or a video file: .mp4 (H.264), .webm (VP9) or .gif, written once complete. "
                                   "Required without --lesson; with it the default is the folder NAME-frames for "
                                   "NAME.lesson")
      .optional("lesson", "FILE", "play a .lesson file: its map, panes, settings and changes, its captions in a line "
                                  "over the panes; a bad lesson is exit 2 with FILE:LINE: reason")
      .optional("pause-frames", "N", "with --lesson: a pause holds its frame for N frames (default: one second, 30 "
                                     "PNG frames or --fps frames of a video)")
      .optional("fps", "N", "frames per second of a video file (1..120; GIF 1..50; default 30)")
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
            "render/lesson_player.h), every --every lesson steps and at every pause; the map, planner and run "
            "options come from the lesson and may not be given. A lesson's video plays at the lesson's speed "
            "(--fps = speed lesson steps/s, within the format's range) unless --fps is given.");
  args.note("Without --map, `replan-cli render --out frames` exports the demo: D* Lite walking into two walls it "
            "could not see and repairing its plan; `--out run.mp4` (or .webm, .gif) makes it one video file.\nPrints "
            "the number of frames and their folder or file on stdout; per planner outcome and frames/s on stderr, and "
            "a progress bar for a video export that takes more than a second.");
  return runCommand(args, argc, argv, [&] { return run(args); });
}

}  // namespace replan::cli
