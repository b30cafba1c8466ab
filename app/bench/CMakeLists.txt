find_package(benchmark REQUIRED)
add_executable(replan-bench hot_paths.cpp)
target_link_libraries(replan-bench PRIVATE replan_core benchmark::benchmark)
target_compile_definitions(replan-bench PRIVATE REPLAN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# replan-gui-bench: the GUI's frame time (the real App under OSMesa).
if(TARGET replan_ui AND TARGET replan_headless)
  add_executable(replan-gui-bench gui_frames.cpp)
  target_link_libraries(replan-gui-bench PRIVATE replan_ui replan_headless benchmark::benchmark)
endif()
