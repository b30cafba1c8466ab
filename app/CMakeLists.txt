add_subdirectory(video)
add_subdirectory(frames)

# replan_headless: OSMesa context + ImGui OpenGL2 backend (+ PNG files through
# replan_frames), for replan-cli-render and the snapshot tests. Links
# libOSMesa (never libGL).
add_library(replan_headless STATIC headless/offscreen.cpp headless/demo_map.cpp)
target_include_directories(replan_headless PUBLIC headless)
target_link_libraries(replan_headless PUBLIC replan_render replan_frames PkgConfig::IMGUI PkgConfig::OSMESA Threads::Threads)

# replan-cli: the headless command line (planners, solve, navigate, bench,
# render). It links no GL library, so it starts in a few milliseconds: the
# commands that draw (render, bench --plot) are in replan-cli-render (cli/gl/,
# OSMesa), which replan-cli execs from its own folder (cli/handover.h).
file(GLOB REPLAN_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
list(REMOVE_ITEM REPLAN_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(replan_cli_common STATIC ${REPLAN_CLI_SOURCES})
target_include_directories(replan_cli_common PUBLIC cli)
target_link_libraries(replan_cli_common PUBLIC replan_session)

file(GLOB REPLAN_CLI_GL_SOURCES CONFIGURE_DEPENDS cli/gl/*.cpp)
add_executable(replan-cli-render ${REPLAN_CLI_GL_SOURCES})
target_link_libraries(replan-cli-render PRIVATE replan_cli_common replan_render replan_headless replan_frames)

add_executable(replan-cli cli/main.cpp)
target_link_libraries(replan-cli PRIVATE replan_cli_common)
# Building replan-cli builds its drawing half too, so every command works.
add_dependencies(replan-cli replan-cli-render)

# The GUI (GLFW + ImGui + libGL) has its own list file, owned with app/gui/.
if(REPLAN_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()

# replan-bench: Google Benchmark over the hot paths (app/bench/).
if(REPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
