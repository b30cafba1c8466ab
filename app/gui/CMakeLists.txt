# The GUI: replan_ui (all UI logic, no GLFW: the tests drive it under OSMesa)
# and the thin GLFW host `replan`, written next to replan-cli in build/app/.
file(GLOB REPLAN_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
add_library(replan_ui STATIC ${REPLAN_UI_SOURCES})
target_include_directories(replan_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ui)
# No GL library here: the executable picks libGL (window) or libOSMesa (tests).
target_link_libraries(replan_ui PUBLIC replan_core replan_render replan_frames PkgConfig::IMGUI)

set(OpenGL_GL_PREFERENCE LEGACY)  # libGL.so: GLX and the GL 2.1 entry points the OpenGL2 backend calls
find_package(OpenGL REQUIRED)
add_executable(replan main.cpp glfw_input.cpp)
target_link_libraries(replan PRIVATE replan_ui PkgConfig::GLFW OpenGL::GL)
set_target_properties(replan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/app)
