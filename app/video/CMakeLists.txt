# replan_video: MP4 / WebM / GIF files from RGBA frames through FFmpeg's
# libraries (Debian 12: FFmpeg 5.1). GL-free: used by replan-cli-render and the GUI's Record.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libswscale libavutil)
add_library(replan_video STATIC video_writer.cpp async_video_writer.cpp gif_palette.cpp)
target_include_directories(replan_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(replan_video PRIVATE PkgConfig::LIBAV PUBLIC Threads::Threads)
