// Pictures of the grid panes: whatever `draw` puts into a draw list (the
// GUI uses render::drawPane / drawLegend, the drawing path of `replan-cli
// render`) is rendered with the ImGui OpenGL2 backend into the current GL
// framebuffer and read back (the PNG files are frames/png.h's). Works in the GLFW window (before the UI is
// rendered into the back buffer) and under OSMesa; the image must fit the
// framebuffer.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "replan/render/draw.h"

namespace replan::ui {

// RGBA pixels, top row first; `draw` works in image coordinates (0,0 top-left).
// Clobbers the framebuffer contents. Throws std::runtime_error if GL reports an error.
std::vector<uint8_t> captureDrawing(int width, int height, ImU32 clear, const std::function<void(ImDrawList*)>& draw);

}  // namespace replan::ui
