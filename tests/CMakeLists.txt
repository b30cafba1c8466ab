find_package(Catch2 REQUIRED)
include(Catch)

add_library(replan_test_main OBJECT support/catch_main.cpp)
target_link_libraries(replan_test_main PUBLIC Catch2::Catch2)
if(REPLAN_SANITIZE)
  # Catch2's runner is not what the sanitizers are for; uninstrumented and
  # without debug info the largest file of the build compiles in half the time.
  target_compile_options(replan_test_main PRIVATE -fno-sanitize=all -g0)
endif()

# One precompiled header for every test executable: Catch2's header and what
# most test files include cost each file ~1.3 s to parse, about a third of a
# small test's compile. Built once here, reused by each test target below
# (and in render.cmake, gui.cmake, bench.cmake); same flags as the tests.
add_library(replan_test_pch OBJECT support/test_pch.cpp)
target_link_libraries(replan_test_pch PRIVATE replan_core Catch2::Catch2)
target_precompile_headers(replan_test_pch PRIVATE
  <catch2/catch.hpp> <algorithm> <cmath> <filesystem> <fstream> <map> <memory> <set> <sstream> <string> <vector>
  <replan/registry.h> <replan/generators.h> <replan/map_io.h> <replan/navigator.h>)
# GCC 12 loses the system-header status of headers read back from a PCH, so the
# -Warray-bounds/-Wstringop-overflow false positives inside libstdc++ (std::string's operator+) that a
# plain compile keeps quiet would be printed for test code.
function(replan_use_test_pch target)
  target_precompile_headers(${target} REUSE_FROM replan_test_pch)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
  endif()
endfunction()

# One executable per test file so a failing build in one area does not hide
# the others; every TEST_CASE becomes its own ctest test.
file(GLOB REPLAN_CORE_TESTS CONFIGURE_DEPENDS core_*.cpp)
# All of them as one target (scripts/test-sanitize.sh): make builds a list of
# --target goals one goal at a time, i.e. each test file on one core.
add_custom_target(replan_core_tests)
foreach(src ${REPLAN_CORE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} $<TARGET_OBJECTS:replan_test_main>)
  target_include_directories(${name} PRIVATE support)
  target_link_libraries(${name} PRIVATE replan_core Catch2::Catch2)
  replan_use_test_pch(${name})
  target_compile_definitions(${name} PRIVATE
    REPLAN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
    REPLAN_CLI="$<TARGET_FILE:replan-cli>")
  add_dependencies(${name} replan-cli)
  add_dependencies(replan_core_tests ${name})
  catch_discover_tests(${name} EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 600 LABELS core)
endforeach()

# Area-specific test lists (render snapshots, GUI), each owned with its area.
foreach(area session render gui bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
  endif()
endforeach()

# Slowest tests first under ctest -j (COST); after the discovery files above.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/cost.cmake)
if(TEST gui_smoke)
  set_tests_properties(gui_smoke PROPERTIES COST 11)
endif()

# Every replan-cli command in README.md's code blocks runs as written.
if(TARGET replan-cli)
  add_test(NAME readme_commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(readme_commands PROPERTIES TIMEOUT 600 LABELS readme COST 20)
endif()
