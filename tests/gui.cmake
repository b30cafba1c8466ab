# GUI tests: the UI library driven under OSMesa with synthetic input
# (gui_*.cpp, one executable each), and a smoke test of the real `replan`
# binary under Xvfb with xdotool.
if(TARGET replan_ui AND TARGET replan_headless)
  file(GLOB REPLAN_GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui_*.cpp)
  foreach(src ${REPLAN_GUI_TESTS})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} $<TARGET_OBJECTS:replan_test_main>)
    target_include_directories(${name} PRIVATE support ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE replan_ui replan_headless Catch2::Catch2)
    replan_use_test_pch(${name})
    target_compile_definitions(${name} PRIVATE
      REPLAN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
      REPLAN_CLI="$<TARGET_FILE:replan-cli>"
      REPLAN_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/gui_output")
    add_dependencies(${name} replan-cli)  # gui_render_parity_test compares with `lesson --run`
    if(name STREQUAL "gui_record_video_test")  # decodes the recording with libavformat/libavcodec
      target_link_libraries(${name} PRIVATE PkgConfig::LIBAV)
    endif()
    catch_discover_tests(${name} EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 600)
  endforeach()
endif()

if(TARGET replan)
  find_program(REPLAN_XVFB Xvfb)
  find_program(REPLAN_XDOTOOL xdotool)
  find_program(REPLAN_IMPORT import)
  if(REPLAN_XVFB AND REPLAN_XDOTOOL AND REPLAN_IMPORT)
    add_test(NAME gui_smoke
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_smoke_test.sh $<TARGET_FILE:replan>
                     ${CMAKE_CURRENT_BINARY_DIR}/gui_smoke ${PROJECT_SOURCE_DIR}/assets/maps/demo.map)
    set_tests_properties(gui_smoke PROPERTIES TIMEOUT 180)
    add_test(NAME gui_large_mesh
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_large_mesh_test.sh $<TARGET_FILE:replan>
                     ${CMAKE_CURRENT_BINARY_DIR}/gui_large_mesh ${PROJECT_SOURCE_DIR}/assets)
    set_tests_properties(gui_large_mesh PROPERTIES TIMEOUT 300)
  else()
    message(STATUS "gui_smoke test skipped: needs Xvfb, xdotool and ImageMagick import")
  endif()
endif()
