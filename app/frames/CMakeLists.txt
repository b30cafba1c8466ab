# replan_frames: where exported frames go (FrameSink: a folder of PNG files or
# a video through replan_video) and the one PNG encoder (png.h, zlib). GL-free:
# replan-cli-render, the headless tests and the GUI's Record link it.
find_package(ZLIB REQUIRED)
add_library(replan_frames STATIC png.cpp frame_sink.cpp)
target_include_directories(replan_frames PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(replan_frames PUBLIC replan_video replan_core PRIVATE ZLIB::ZLIB Threads::Threads)
