# Render tests (render_*.cpp, one executable each): snapshot comparisons
# against assets/golden/ drawn through OSMesa, view/PNG unit tests, and the
# `replan-cli render` export. REPLAN_UPDATE_GOLDENS=1 rewrites the goldens.
if(TARGET replan_headless)
  file(GLOB REPLAN_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render_*.cpp)
  foreach(src ${REPLAN_RENDER_TESTS})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} $<TARGET_OBJECTS:replan_test_main>)
    target_include_directories(${name} PRIVATE support)
    target_link_libraries(${name} PRIVATE replan_headless Catch2::Catch2)
    replan_use_test_pch(${name})
    target_compile_definitions(${name} PRIVATE
      REPLAN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
      REPLAN_CLI="$<TARGET_FILE:replan-cli>"
      REPLAN_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render_output")
    add_dependencies(${name} replan-cli)
    if(name MATCHES "^render_(video|lesson_export)_test$")  # decodes what it checks with libavformat/libavcodec
      target_link_libraries(${name} PRIVATE replan_video PkgConfig::LIBAV)
    endif()
    catch_discover_tests(${name} EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 600)
  endforeach()
endif()
