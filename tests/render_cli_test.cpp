// `replan-cli render` as a user runs it: the real binary, frames on disk.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "png.h"
#include "replan/registry.h"
#include "run_cli.h"

namespace fs = std::filesystem;

namespace {

using namespace cli_test;

std::vector<fs::path> frames(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (std::regex_match(e.path().filename().string(), std::regex(R"(frame_\d{5}\.png)"))) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// "wrote N frames to DIR (...)" -> N, and DIR must be `dir` made absolute.
int reportedFrames(const Run& r, const fs::path& dir) {
  std::smatch m;
  const std::regex line(R"(wrote (\d+) frames to (\S+) \()");
  if (!std::regex_search(r.out, m, line)) return -1;
  CHECK(fs::path(m[2].str()) == fs::weakly_canonical(dir));
  return std::stoi(m[1].str());
}

void requireImage(const fs::path& p, int w, int h) {
  int rw = 0, rh = 0;
  const std::vector<uint8_t> px = replan::headless::readPng(p.string(), rw, rh);
  CHECK(rw == w);
  CHECK(rh == h);
  REQUIRE(px.size() == static_cast<size_t>(w) * h * 4);
}

const std::string kAssets = REPLAN_ASSETS_DIR;

}  // namespace

TEST_CASE("render --out DIR alone exports the demo run", "[render][cli]") {
  // Relative --out, as in the README: the report names the absolute folder.
  const Run r = cli({"render", "--out", "frames"}, scratch());
  INFO(r.err);
  REQUIRE(r.code == 0);
  const fs::path dir = scratch() / "frames";
  const auto files = frames(dir);
  REQUIRE(files.size() > 20);
  CHECK(reportedFrames(r, dir) == static_cast<int>(files.size()));
  CHECK(files.front().filename() == "frame_00000.png");
  requireImage(files.front(), 800, 800);
  requireImage(files.back(), 800, 800);
  CHECK(slurp(files.front()) != slurp(files.back()));
  CHECK(r.err.find("dstar-lite: reached") != std::string::npos);
  CHECK(r.err.find("frames/s") != std::string::npos);
}

TEST_CASE("render writes frames for every planner id", "[render][cli]") {
  for (const replan::PlannerInfo& p : replan::plannerRegistry()) {
    const fs::path dir = scratch() / ("one_" + p.id);
    const Run r = cli({"render", "--planner", p.id, "--size", "160x120", "--max-frames", "4", "--out", dir.string()});
    INFO(p.id << ": " << r.err);
    REQUIRE(r.code == 0);
    const auto files = frames(dir);
    REQUIRE(files.size() == 4);
    CHECK(reportedFrames(r, dir) == 4);
    requireImage(files.back(), 160, 120);
    CHECK(r.err.find(p.id + ": reached") != std::string::npos);
  }
}

TEST_CASE("render runs 2 to 4 planners side by side, stepped together", "[render][cli]") {
  const fs::path dir = scratch() / "four";
  const Run r = cli({"render", "--planner", "astar,dstar-lite,lrta,bfs", "--size", "480x320", "--every", "25", "--out",
                     dir.string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  for (const char* id : {"astar", "dstar-lite", "lrta", "bfs"})
    CHECK(r.err.find(std::string(id) + ": reached") != std::string::npos);
  const auto files = frames(dir);
  REQUIRE(files.size() >= 2);
  requireImage(files.back(), 480, 320);
}

TEST_CASE("render --every K and --max-frames bound the frames, the final frame is kept", "[render][cli]") {
  const fs::path all = scratch() / "every1", tenth = scratch() / "every10", capped = scratch() / "capped";
  REQUIRE(cli({"render", "--size", "128x128", "--out", all.string()}).code == 0);
  REQUIRE(cli({"render", "--size", "128x128", "--every", "10", "--out", tenth.string()}).code == 0);
  const size_t n = frames(all).size(), n10 = frames(tenth).size();
  // One frame per step plus the first; every 10th step plus first and final.
  CHECK(n10 == (n - 2) / 10 + 2);
  REQUIRE(cli({"render", "--size", "128x128", "--max-frames", "3", "--out", capped.string()}).code == 0);
  const auto c = frames(capped);
  REQUIRE(c.size() == 3);
  // The capped run's last frame is the same final state as the full run's.
  CHECK(slurp(c.back()) == slurp(frames(all).back()));
  // A second export into the same folder replaces the earlier frames.
  REQUIRE(cli({"render", "--size", "128x128", "--max-frames", "2", "--out", all.string()}).code == 0);
  CHECK(frames(all).size() == 2);
}

TEST_CASE("render --changes applies world changes during the run", "[render][cli]") {
  const fs::path plain = scratch() / "plain", changed = scratch() / "changed";
  const Run a = cli({"render", "--size", "256x256", "--max-frames", "1", "--out", plain.string()});
  const Run b = cli({"render", "--size", "256x256", "--max-frames", "1", "--changes", kAssets + "/maps/demo.changes",
                     "--out", changed.string()});
  INFO(b.err);
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  CHECK(b.err.find("dstar-lite: reached") != std::string::npos);
  REQUIRE(frames(plain).size() == 1);
  REQUIRE(frames(changed).size() == 1);
  CHECK(slurp(frames(plain).back()) != slurp(frames(changed).back()));  // the new wall and the detour show
}

TEST_CASE("render with a map file, light theme, known world, 4-connected", "[render][cli]") {
  const fs::path dir = scratch() / "den";
  const Run r = cli({"render", "--map", kAssets + "/maps/den520d.map", "--start", "60,60", "--goal", "80,90", "--planner",
                     "astar", "--known", "--theme", "light", "--connectivity", "4", "--every", "500", "--size", "300x300",
                     "--out", dir.string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  requireImage(frames(dir).back(), 300, 300);
}

TEST_CASE("render --costs runs on the map's terrain, cost lines of --changes apply",
          "[render][cli]") {
  // A corridor through two cells of cost 5; a move pays the mean of its two cells: 1 + 3 + 5 + 3 + 1 + 1 + 1 = 15.
  const fs::path map = scratch() / "corridor.map", costs = scratch() / "corridor.costs",
                 changes = scratch() / "corridor.changes";
  std::ofstream(map) << "type octile\nheight 3\nwidth 8\nmap\n@@@@@@@@\n..ss....\n@@@@@@@@\n";
  std::ofstream(costs) << ". 1\ns 5\n@ 0\n";
  std::ofstream(changes) << "at 0 cost 3,1 1\n";  // before the first move: 1 + 3 + 3 + 1 + 1 + 1 + 1 = 11
  std::string terrain;
  for (const replan::PlannerInfo& p : replan::plannerRegistry())
    if (p.has(replan::kCapTerrain) && p.kind == replan::PlannerKind::Dynamic && terrain.empty()) terrain = p.id;
  REQUIRE_FALSE(terrain.empty());
  const std::vector<std::string> base = {"render", "--map", map.string(), "--costs", costs.string(), "--start", "0,1",
                                         "--goal", "7,1", "--size", "160x120", "--max-frames", "2", "--planner"};
  std::vector<std::string> args = base;
  args.insert(args.end(), {terrain, "--out", (scratch() / "terrain").string()});
  const Run r = cli(args);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.find(terrain + ": reached, 7 moves, cost 15,") != std::string::npos);
  args = base;
  args.insert(args.end(), {terrain, "--changes", changes.string(), "--out", (scratch() / "changed").string()});
  const Run c = cli(args);
  INFO(c.err);
  REQUIRE(c.code == 0);
  CHECK(c.err.find(terrain + ": reached, 7 moves, cost 11,") != std::string::npos);
  const Run d = cli({"render", "--costs", costs.string(), "--out", (scratch() / "demo").string()});
  CHECK(d.code == 2);
  CHECK(d.err.find("--costs: needs --map") != std::string::npos);
}

TEST_CASE("render rejects bad input with exit code 2 and a message", "[render][cli]") {
  const std::string out = (scratch() / "bad").string();
  const fs::path file = scratch() / "a_file";
  std::ofstream(file) << "x";
  struct Case {
    std::vector<std::string> args;
    const char* mentions;
  };
  const std::vector<Case> cases = {
      {{"render", "--planner", "nope", "--out", out}, "nope"},
      {{"render", "--planner", "astar,astar,astar,astar,astar", "--out", out}, "at most 4"},
      {{"render", "--map", "/no/such.map", "--start", "1,1", "--goal", "2,2", "--out", out}, "such.map"},
      {{"render", "--map", kAssets + "/maps/demo.map", "--out", out}, "--start"},
      {{"render", "--start", "7,8", "--out", out}, "blocked"},
      {{"render", "--goal", "99,0", "--out", out}, "outside"},
      {{"render", "--size", "800", "--out", out}, "--size"},
      {{"render", "--theme", "neon", "--out", out}, "theme"},
      {{"render", "--every", "0", "--out", out}, "every"},
      {{"render", "--changes", "/no/such.changes", "--out", out}, "such.changes"},
      {{"render", "--out", (file / "sub").string()}, "--out"},
      {{"render"}, "--out"},
  };
  for (const Case& c : cases) {
    const Run r = cli(c.args);
    std::string joined;
    for (const auto& a : c.args) joined += a + " ";
    INFO(joined << "-> " << r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find(c.mentions) != std::string::npos);
  }
}

TEST_CASE("render --help documents the options", "[render][cli]") {
  const Run r = cli({"render", "--help"});
  REQUIRE(r.code == 0);
  for (const char* opt : {"--map", "--start", "--goal", "--planner", "--out", "--size", "--every", "--max-frames",
                          "--sensor", "--known", "--theme", "--changes", "--connectivity"})
    CHECK(r.out.find(opt) != std::string::npos);
}

TEST_CASE("render and bench --plot through replan-cli run in replan-cli-render, the only one loading OSMesa",
          "[render][cli]") {
  // The counterpart of core_cli_startup_test: replan-cli itself loads no GL
  // library; these two commands are handed over and still write their files.
  auto withLoaderLog = [](const std::vector<std::string>& args) {
    const fs::path err = scratch() / "stderr";
    const std::string cmd = "LD_DEBUG=libs " + cliCommand(args) + " >/dev/null 2>" + shellQuote(err.string());
    Run r;
    r.code = exitCodeOf(std::system(cmd.c_str()));
    r.err = slurp(err);
    return r;
  };
  const fs::path dir = scratch() / "handover";
  const Run render = withLoaderLog({"render", "--max-frames", "3", "--size", "64x64", "--out", dir.string()});
  REQUIRE(render.code == 0);
  CHECK(frames(dir).size() == 3);
  CHECK_THAT(render.err, Catch::Contains("calling init:") && Catch::Contains("libOSMesa"));

  const fs::path plot = scratch() / "handover_plot.png";
  const Run bench = withLoaderLog({"bench", "--sizes", "10", "--seeds", "1", "--planners", "astar", "--plot",
                                   plot.string(), "--plot-size", "300x200"});
  REQUIRE(bench.code == 0);
  requireImage(plot, 300, 200);
  CHECK_THAT(bench.err, Catch::Contains("libOSMesa"));
}

TEST_CASE("render without an OpenGL context it can use is exit 1 'cannot draw', not a crash or an internal error",
          "[render][cli]") {
  // A GALLIUM_DRIVER that OSMesa lacks used to crash Mesa inside OSMesaCreateContextExt.
  const fs::path dir = scratch() / "no_gl";
  fs::remove_all(dir);
  const fs::path err = scratch() / "no_gl_stderr";
  const std::string cmd = "GALLIUM_DRIVER=bogus " + cliCommand({"render", "--max-frames", "2", "--out", dir.string()}) +
                          " >/dev/null 2>" + shellQuote(err.string());
  const int code = exitCodeOf(std::system(cmd.c_str()));
  const std::string text = slurp(err);
  CHECK(code == 1);
  CHECK_THAT(text, Catch::Contains("replan-cli render: cannot draw: GALLIUM_DRIVER=bogus is not a driver OSMesa"));
  CHECK_THAT(text, !Catch::Contains("internal error"));
  CHECK(!fs::exists(dir));
  // The software rasterisers it does have still draw.
  const std::string ok = "GALLIUM_DRIVER=softpipe " +
                         cliCommand({"render", "--max-frames", "2", "--size", "64x64", "--out", dir.string()}) +
                         " >/dev/null 2>&1";
  CHECK(exitCodeOf(std::system(ok.c_str())) == 0);
  CHECK(frames(dir).size() == 2);
}
