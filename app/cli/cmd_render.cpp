// replan-cli render: runs one or more planners through a navigation (side by
// side, stepped together) and writes PNG frames drawn headlessly (OSMesa)
// with the same render/ code as the GUI.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "args.h"
#include "commands.h"
#include "demo_map.h"
#include "load.h"
#include "nav_pane.h"
#include "offscreen.h"
#include "png.h"
#include "replan/map_io.h"
#include "replan/registry.h"
#include "replan/render/draw.h"
#include "replan/world_changes.h"

namespace fs = std::filesystem;

namespace replan::cli {
namespace {

void sizeOf(const Args& args, int& w, int& h) {
  const std::string s = args.str("size");
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    throw ArgError("--size: expected WxH, e.g. 800x800, got '" + s + "'");
  if (w < 64 || h < 64 || w > 8192 || h > 8192) throw ArgError("--size: each side must be 64..8192 pixels");
}

std::vector<std::string> splitIds(const std::string& s) {
  std::vector<std::string> out;
  size_t at = 0;
  for (;;) {
    const size_t comma = s.find(',', at);
    out.push_back(s.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return out;
}

// Creates the directory, checks that a file can be written there, and removes
// frames of an earlier export (frame_NNNNN.png) so the folder holds one run.
fs::path prepareOutDir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ArgError("--out: cannot create " + dir + ": " + ec.message());
  const fs::path abs = fs::weakly_canonical(fs::absolute(dir));
  const fs::path probe = abs / ".replan-write-test";
  {
    std::ofstream f(probe);
    if (!f) throw ArgError("--out: cannot write into " + abs.string());
  }
  fs::remove(probe, ec);
  static const std::regex frameName(R"(frame_\d{5,}\.png)");
  for (const fs::directory_entry& e : fs::directory_iterator(abs, ec))
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), frameName)) fs::remove(e.path(), ec);
  return abs;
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

int run(const Args& args) {
  // --- inputs -------------------------------------------------------------------
  const Connectivity conn = connectivityOf(args);
  const bool demo = !args.has("map");
  const Grid world = demo ? headless::demoMap(conn) : loadMap(args.str("map"), conn);
  if (!demo && (!args.has("start") || !args.has("goal"))) throw ArgError("--start and --goal are required with --map");
  const Point start = args.has("start") ? args.point("start") : headless::kDemoStart;
  const Point goal = args.has("goal") ? args.point("goal") : headless::kDemoGoal;
  for (const auto& [name, p] : {std::pair{"--start", start}, std::pair{"--goal", goal}}) {
    if (!world.inBounds(p))
      throw ArgError(std::string(name) + ": (" + std::to_string(p.x) + "," + std::to_string(p.y) +
                     ") is outside the " + std::to_string(world.width()) + "x" + std::to_string(world.height()) + " map");
    if (world.blocked(p))
      throw ArgError(std::string(name) + ": (" + std::to_string(p.x) + "," + std::to_string(p.y) + ") is blocked");
  }
  const std::vector<std::string> ids = splitIds(args.str("planner"));
  if (ids.size() > 4) throw ArgError("--planner: at most 4 planners side by side");
  std::vector<const PlannerInfo*> infos;
  for (const std::string& id : ids) {
    infos.push_back(&plannerById(id));
    requireConnectivity(*infos.back(), conn);
  }
  int width = 0, height = 0;
  sizeOf(args, width, height);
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
  const fs::path outDir = prepareOutDir(args.str("out"));

  // --- run ------------------------------------------------------------------------
  // The context outlives the panes: their textures are freed with it current.
  headless::OffscreenContext gl(width, height);
  style.setFonts(gl.fonts());
  style.fillBackground = false;  // endFrame clears to the theme's background
  std::vector<std::unique_ptr<headless::NavPane>> panes;
  std::vector<render::GridRenderer> renderers(infos.size());
  for (const PlannerInfo* info : infos)
    panes.push_back(std::make_unique<headless::NavPane>(*info, world, start, goal,
                                                        searchOptionsOf(args, *info, infos.size() == 1), navOptions,
                                                        changes));

  const unsigned cores = std::thread::hardware_concurrency();
  headless::PngWriter writer(cores > 2 ? 2 : 1, 1);
  uint64_t frames = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = processCpuSeconds();
  auto writeFrame = [&] {
    std::vector<render::GridScene> scenes;
    for (auto& p : panes) scenes.push_back(p->scene());
    std::vector<render::PaneInput> inputs;
    for (size_t i = 0; i < panes.size(); ++i) inputs.push_back({&scenes[i], &renderers[i], {}});
    ImDrawList* dl = gl.beginFrame();
    render::drawFrame(dl, {{0, 0}, {static_cast<float>(width), static_cast<float>(height)}}, inputs, style, legend);
    const std::vector<uint8_t>& px = gl.endFrame(style.theme.background);
    std::vector<uint8_t> copy = writer.takeBuffer();
    copy.assign(px.begin(), px.end());
    writer.write((outDir / frameName(frames)).string(), std::move(copy), width, height);
    ++frames;
    for (auto& p : panes) p->clearUpdated();
  };
  auto allDone = [&] {
    for (auto& p : panes)
      if (!p->done()) return false;
    return true;
  };

  uint64_t ticks = 0, ticksSinceFrame = 1;
  if (maxFrames > 1) {  // the initial state, unless the one frame allowed is the final one
    writeFrame();
    ticksSinceFrame = 0;
  }
  while (!allDone()) {
    for (auto& p : panes) p->step();
    ++ticks;
    ++ticksSinceFrame;
    if (ticks % every == 0 && frames + 1 < maxFrames && !allDone()) {
      writeFrame();
      ticksSinceFrame = 0;
    }
  }
  if (ticksSinceFrame > 0) {
    // The final state: the whole trajectory, without step highlights, so it
    // is the same picture whatever --every and --max-frames were.
    for (auto& p : panes) p->clearUpdated();
    writeFrame();
  }
  writer.finish();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpuMs = (processCpuSeconds() - cpu0) * 1000.0;

  for (auto& p : panes) {
    for (const WorldChange& c : p->refused())
      std::cerr << "replan-cli render: " << p->info().id << ": change at line " << c.line << " refused ("
                << c.cell.x << "," << c.cell.y << ": the agent's cell or the goal)\n";
    const NavigationResult r = p->navigator().result();
    std::cerr << "replan-cli render: " << p->info().id << ": " << phaseName(p->navigator().phase())
              << ", " << r.moves << " moves, cost " << render::formatValue(r.cost) << ", " << r.expanded
              << " expansions, " << r.searches << " searches\n";
  }
  // CPU per frame as well: on a shared machine the wall-clock rate mostly
  // measures the other processes.
  char rate[200];
  std::snprintf(rate, sizeof rate,
                "replan-cli render: %llu frames of %dx%d in %.2f s = %.1f frames/s (PNG included; %.1f ms CPU per "
                "frame, all threads)\n",
                static_cast<unsigned long long>(frames), width, height, secs, secs > 0 ? frames / secs : 0.0,
                frames ? cpuMs / static_cast<double>(frames) : 0.0);
  std::cerr << rate << std::flush;
  // Last, on stdout: where the frames are.
  std::cout << "wrote " << frames << " frames to " << outDir.string() << " (" << frameName(0) << " .. "
            << frameName(frames - 1) << ")" << std::endl;
  return 0;
}

}  // namespace

int cmdRender(int argc, char** argv) {
  Args args("render", "export PNG frames of a navigation run, drawn headlessly (OSMesa)");
  args.optional("map", "FILE", "MovingAI .map file (default: the built-in 24x16 demo map)")
      .optional("start", "X,Y", "start cell, x = column, y = row (required with --map; demo: 2,8)")
      .optional("goal", "X,Y", "goal cell (required with --map; demo: 21,8)")
      .optional("planner", "ID[,ID...]", "planner id(s); 2 to 4 ids run side by side, stepped together", demoPlanner().id)
      .required("out", "DIR", "folder for frame_00000.png, frame_00001.png, ... (earlier frame_*.png there are removed)")
      .optional("size", "WxH", "image size in pixels", "800x800")
      .optional("every", "K", "one frame every K steps (a step = one expansion or one agent move)", "1")
      .optional("max-frames", "N", "at most N frames; the last one is always the final state", "10000")
      .optional("sensor", "R", "sensor radius of the agent", "1")
      .flag("known", "the agent knows the whole map from the start (no sensing)")
      .optional("theme", "dark|light", "colour theme (light: high contrast, for projectors)", "dark")
      .flag("no-legend", "leave out the colour key along the bottom")
      .optional("changes", "FILE", "world changes during the run, lines 'at MOVES block|free X,Y'");
  addConnectivityOption(args);
  addSearchOptions(args);
  args.note("Without --map, `replan-cli render --out frames` exports the demo: D* Lite walking into two walls it "
            "could not see and repairing its plan.\nPrints the number of frames and their folder on stdout; per "
            "planner outcome and frames/s on stderr. Exit 0 on success, 2 on bad input.");
  return runCommand(args, argc, argv, [&] { return run(args); });
}

}  // namespace replan::cli
