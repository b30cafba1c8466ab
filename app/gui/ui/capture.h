// PNG frames of the grid panes: whatever `draw` puts into a draw list (the
// GUI uses render::drawPane / drawLegend, the drawing path of `replan-cli
// render`) is rendered with the ImGui OpenGL2 backend into the current GL
// framebuffer and read back. Works in the GLFW window (before the UI is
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
// Encodes in memory and writes with writeFileAtomically: the file is the whole
// PNG or stays as it was. Throws std::runtime_error with the path on failure.
void writePngFile(const std::string& path, const std::vector<uint8_t>& rgba, int width, int height);

}  // namespace replan::ui
