// replan-gui-bench: the GUI's frame time on big grids, measured on the real
// replan::ui::App under OSMesa (the same code the window runs). Each
// iteration is one frame; the counters split it into
//   ui_ms     - the app's work: stepping the runs, panels, building draw lists
//               and updating the grid texture (what a GPU machine also pays)
//   step_ms   - the part of ui_ms spent stepping the planners (the app gives
//               stepping what is left of a 60 Hz frame, StepPacer::budgetMillis)
//   draw_ms   - ui_ms minus step_ms: the cost of showing the grid and panels
//   raster_ms - ImGui::Render + llvmpipe rasterising 1280x800 in software
//               (a GPU does this part in well under a millisecond)
// Run from the repository root:
//   build/app/bench/replan-gui-bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>

#include "app.h"
#include "keys.h"
#include "offscreen.h"
#include "replan/generators.h"

using namespace replan;

namespace {

using Clock = std::chrono::steady_clock;

double millisSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

struct GuiFixture {
  headless::OffscreenContext ctx{1280, 800};
  std::unique_ptr<ui::App> app;

  GuiFixture() {
    ui::key::installKeyMap(ImGui::GetIO());
    ui::AppOptions o;
    o.fonts = ctx.fonts();
    o.largeFonts = ctx.fonts();
    o.persist = false;
    app = std::make_unique<ui::App>(o);
  }
  double stepMs = 0.0;

  // One frame; adds its parts to the running sums.
  void frame(double& uiMs, double& rasterMs) {
    const auto t0 = Clock::now();
    ctx.beginFrame();
    app->frame();
    uiMs += millisSince(t0);
    stepMs += app->lastStepMillis();
    const auto t1 = Clock::now();
    ctx.endFrame(IM_COL32(0, 0, 0, 255));
    rasterMs += millisSince(t1);
  }
};

void report(benchmark::State& state, const GuiFixture& f, double uiMs, double rasterMs, uint64_t frames) {
  const double n = static_cast<double>(std::max<uint64_t>(frames, 1));
  state.counters["ui_ms"] = uiMs / n;
  state.counters["step_ms"] = f.stepMs / n;
  state.counters["draw_ms"] = (uiMs - f.stepMs) / n;
  state.counters["raster_ms"] = rasterMs / n;
}

// The editor showing a 1024x1024 map, nothing running.
void idleFrame(benchmark::State& state) {
  GuiFixture f;
  f.app->newGrid({GeneratorKind::Random, 1024, 1024, 3, 0.2});
  double ui = 0, raster = 0, warm = 0;
  for (int i = 0; i < 3; ++i) f.frame(warm, warm);
  f.stepMs = 0;
  uint64_t frames = 0;
  for (auto _ : state) {
    f.frame(ui, raster);
    ++frames;
  }
  report(state, f, ui, raster, frames);
}

// A run playing at full speed on a 1024x1024 map: every frame steps the
// planner for the app's per-frame budget, then draws. The run restarts when
// it ends, so every measured frame is a frame of a run.
void runningFrame(benchmark::State& state, const std::string& planner, bool knownWorld) {
  GuiFixture f;
  f.app->newGrid({GeneratorKind::Random, 1024, 1024, 3, 0.2});
  f.app->setPanePlanner(0, planner);
  f.app->setKnownWorld(knownWorld);
  f.app->setSpeed(1e7f);
  double ui = 0, raster = 0, warm = 0;
  f.frame(warm, warm);
  f.stepMs = 0;
  uint64_t frames = 0;
  for (auto _ : state) {
    if (!f.app->playing()) {
      state.PauseTiming();
      f.app->resetRun();
      f.app->play();
      state.ResumeTiming();
    }
    f.frame(ui, raster);
    ++frames;
  }
  report(state, f, ui, raster, frames);
}

}  // namespace

BENCHMARK(idleFrame)->Name("guiFrame/idle_1024")->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(runningFrame, dijkstra_1024, "dijkstra", true)
    ->Name("guiFrame/dijkstra_1024")->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(runningFrame, dstar_lite_unknown_1024, "dstar-lite", false)
    ->Name("guiFrame/dstar_lite_unknown_1024")->Unit(benchmark::kMillisecond)->MinTime(3.0);

BENCHMARK_MAIN();
