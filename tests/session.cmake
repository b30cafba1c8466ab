# Session tests (session_*.cpp, one executable each): the GL-free run layer,
# linked against replan_session alone, so a GL or ImGui dependency creeping
# into it fails the build. session_link_check fails if the link line of the
# library or of replan-cli names GL, OSMesa or ImGui.
file(GLOB REPLAN_SESSION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/session_*.cpp)
foreach(src ${REPLAN_SESSION_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} $<TARGET_OBJECTS:replan_test_main>)
  target_include_directories(${name} PRIVATE support)
  target_link_libraries(${name} PRIVATE replan_session Catch2::Catch2)
  replan_use_test_pch(${name})
  target_compile_definitions(${name} PRIVATE REPLAN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  add_dependencies(replan_core_tests ${name})  # the sanitizer build runs them too (label core)
  catch_discover_tests(${name} EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 600 LABELS "core;session")
endforeach()

if(TARGET replan-cli)
  add_test(NAME session_link_check
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/session_link_check.sh ${PROJECT_BINARY_DIR} $<TARGET_FILE:replan-cli>)
  set_tests_properties(session_link_check PROPERTIES LABELS session)
endif()
