cmake_minimum_required(VERSION 3.25)
project(replan VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

option(REPLAN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(REPLAN_BUILD_GUI "Build the GLFW + ImGui GUI" ON)
option(REPLAN_BUILD_TESTS "Build the Catch2 tests" ON)
option(REPLAN_BUILD_BENCH "Build the Google Benchmark binary" ON)
option(REPLAN_FUZZ "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra)
if(REPLAN_FUZZ)
  # Everything is instrumented for coverage; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(REPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

# --- core: planners, grid, map files. No GL, no ImGui. ---------------------
file(GLOB_RECURSE REPLAN_CORE_SOURCES CONFIGURE_DEPENDS core/src/*.cpp)
add_library(replan_core STATIC ${REPLAN_CORE_SOURCES})
target_include_directories(replan_core PUBLIC core/include PRIVATE core/src)
target_link_libraries(replan_core PUBLIC Threads::Threads)
# Lesson files (core/src/lesson.cpp): toml++ 3 (libtomlplusplus-dev), used
# header-only in that one file, so it is built (and sanitized, fuzzed) with core.
find_path(TOMLPLUSPLUS_INCLUDE_DIR toml++/toml.h REQUIRED)
target_include_directories(replan_core SYSTEM PRIVATE ${TOMLPLUSPLUS_INCLUDE_DIR})

# --- session: runs as panes show them (RunSession, lesson player, scene
# model, changed cells). Core only: no GL, no ImGui (tests/session.cmake
# checks the link line). ------------------------------------------------------
file(GLOB_RECURSE REPLAN_SESSION_SOURCES CONFIGURE_DEPENDS session/src/*.cpp)
add_library(replan_session STATIC ${REPLAN_SESSION_SOURCES})
target_include_directories(replan_session PUBLIC session/include PRIVATE session/src)
target_link_libraries(replan_session PUBLIC replan_core)

# --- render: GL drawing + offscreen/PNG helpers; links no GL library itself,
# the executable picks libGL (window) or libOSMesa (headless). -------------
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
find_path(STB_INCLUDE_DIR stb_image_write.h PATHS /usr/include/stb)

file(GLOB REPLAN_RENDER_SOURCES CONFIGURE_DEPENDS render/*.cpp)
if(REPLAN_RENDER_SOURCES)
  add_library(replan_render STATIC ${REPLAN_RENDER_SOURCES})
  target_include_directories(replan_render PUBLIC render/include ${STB_INCLUDE_DIR})
  target_include_directories(replan_render PUBLIC ${IMGUI_INCLUDE_DIRS})
  target_link_libraries(replan_render PUBLIC replan_session PkgConfig::IMGUI)
endif()

if(REPLAN_FUZZ)
  include(tests/fuzz/fuzz.cmake)
  return()
endif()
if(REPLAN_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The fuzz targets also build from the sanitized core (scripts/test.sh fuzzes
  # with these instead of compiling core a third time): the file readers carry
  # libFuzzer's coverage here; the planners, which no fuzz input reaches, and the
  # tests' hot loops stay without it (the ASan runtime has no-op coverage hooks).
  set_source_files_properties(core/src/lesson.cpp core/src/line_reader.cpp core/src/map_io.cpp
    core/src/terrain_costs.cpp core/src/world_changes.cpp PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  include(tests/fuzz/fuzz.cmake)
endif()

add_subdirectory(app)

if(REPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
