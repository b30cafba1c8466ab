// replan: the GUI. A thin GLFW host around replan::ui::App: it opens the
// window, feeds ImGui through the GLFW + OpenGL2 backends, and renders
// through render::renderDrawData (large meshes: no 16-bit index limit).
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app.h"
#include "glfw_input.h"
#include "replan/registry.h"
#include "replan/render/gl_draw_data.h"
#include "settings.h"

namespace {

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: replan [--planner ID[,ID...]] [--known | --unknown] [--config DIR]\n"
               "              [FILE.map | FILE.scen | FILE.lesson]\n"
               "\n"
               "Grid path-planning workbench: paint a map, pick a planner, watch it expand cells,\n"
               "paint while it runs, compare planners side by side. Press F1 in the window for the\n"
               "shortcuts.\n"
               "\n"
               "  FILE.map     a MovingAI map to open (start/goal from FILE.map.scen if present)\n"
               "  FILE.scen    a MovingAI scenario: opens its map at its first start/goal\n"
               "  FILE.lesson  a lesson to play: its map, panes, speed, changes, captions and pauses\n"
               "               (Space continues after a pause; a bad lesson shows FILE:LINE: reason)\n"
               "  --planner IDS  one planner id, or 2 to 4 comma-separated ids for compare mode\n"
               "               (ids: replan-cli planners), e.g. --planner astar,dstar-lite\n"
               "  --known      the agent knows the world (painting tells the planner at once)\n"
               "  --unknown    the agent senses the world as it moves (free-space assumption)\n"
               "  --config DIR where settings.ini and the autosave live\n"
               "               (default: $REPLAN_CONFIG_DIR, else ~/.config/replan)\n"
               "  --help       this text\n");
}

void glfwError(int code, const char* text) { std::fprintf(stderr, "replan: GLFW error %d: %s\n", code, text); }

// SIGTERM / SIGHUP (logout) / SIGINT (Ctrl+C in the terminal): quit through
// the autosave instead of dying with the unsaved changes. A second signal
// before the first was handled (the app is stuck) ends it the default way.
volatile std::sig_atomic_t quitSignal = 0;
void onQuitSignal(int sig) {
  if (quitSignal) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
  quitSignal = 1;
}

}  // namespace

int main(int argc, char** argv) {
  replan::ui::AppOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    }
    if (a == "--config") {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "replan: --config needs a folder\n");
        return 2;
      }
      options.configDir = argv[++i];
    } else if (a == "--planner") {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "replan: --planner needs an id (e.g. astar or astar,dstar-lite)\n");
        return 2;
      }
      std::string list = argv[++i];
      for (size_t pos = 0; pos <= list.size();) {
        const size_t comma = std::min(list.find(',', pos), list.size());
        const std::string id = list.substr(pos, comma - pos);
        if (!replan::findPlanner(id)) {
          std::fprintf(stderr, "replan: unknown planner '%s' (see replan-cli planners)\n", id.c_str());
          return 2;
        }
        options.planners.push_back(id);
        pos = comma + 1;
      }
      if (options.planners.size() > 4) {
        std::fprintf(stderr, "replan: at most 4 planners side by side\n");
        return 2;
      }
    } else if (a == "--known" || a == "--unknown") {
      options.knownWorld = a == "--known";
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "replan: unknown option %s\n", a.c_str());
      usage(stderr);
      return 2;
    } else {
      options.files.push_back(a);
    }
  }
  if (options.configDir.empty()) options.configDir = replan::ui::defaultConfigDir();
  const replan::ui::Settings initial = replan::ui::loadSettings(options.configDir + "/settings.ini");

  glfwSetErrorCallback(glfwError);
  if (!glfwInit()) {
    std::fprintf(stderr, "replan: cannot open a window (no display?); try replan-cli for headless use\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
  // The saved size, but never larger than the screen's work area (a 1400x900
  // default on a 1280x800 projector would hide the status line).
  int width = initial.windowWidth, height = initial.windowHeight;
  if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) {
    int x = 0, y = 0, areaW = 0, areaH = 0;
    glfwGetMonitorWorkarea(monitor, &x, &y, &areaW, &areaH);
    if (areaW > 0 && areaH > 0) {
      width = std::min(width, areaW);
      height = std::min(height, areaH);
    }
  }
  GLFWwindow* window = glfwCreateWindow(width, height, "replan", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "replan: cannot create an OpenGL 2.1 window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is fixed; settings.ini holds what persists
  options.fonts = replan::render::addFonts(*io.Fonts, 15.0f);
  options.largeFonts = replan::render::addFonts(*io.Fonts, 24.0f);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  replan::gui::installKeyQueue(window);
  ImGui_ImplOpenGL2_Init();
  replan::render::enableLargeMeshes();

  int exitCode = 0;
  {
    replan::ui::App app(options);
    for (int sig : {SIGTERM, SIGHUP, SIGINT}) std::signal(sig, onQuitSignal);
    bool eager = true;  // run the next frame without waiting for input
    std::string title;
    while (!app.wantsQuit()) {
      // Idle without a run: wake on input (or 4 times a second) instead of spinning.
      if (app.playing() || eager) glfwPollEvents();
      else glfwWaitEventsTimeout(0.25);
      eager = replan::gui::deliverKeyEvents(window);
      if (glfwWindowShouldClose(window)) {
        // The window's close button: the app asks about unsaved changes first.
        glfwSetWindowShouldClose(window, GLFW_FALSE);
        app.requestQuit();
        eager = true;
      }
      if (quitSignal) {
        quitSignal = 0;
        app.quitToAutosave();
        eager = true;
      }
      int w = 0, h = 0;
      glfwGetWindowSize(window, &w, &h);
      if (w > 0 && h > 0) {  // quitting writes the settings
        app.settings().windowWidth = w;
        app.settings().windowHeight = h;
      }
      ImGui_ImplOpenGL2_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      app.frame();
      ImGui::Render();
      int fbw = 0, fbh = 0;
      glfwGetFramebufferSize(window, &fbw, &fbh);
      glViewport(0, 0, fbw, fbh);
      glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      replan::render::renderDrawData(ImGui::GetDrawData());
      glfwSwapBuffers(window);
      if (const std::string t = app.windowTitle(); t != title) {
        title = t;
        glfwSetWindowTitle(window, title.c_str());
      }
    }
    app.shutdown();
  }
  ImGui_ImplOpenGL2_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exitCode;
}
