// Draws ImGui's draw data with OpenGL 2 (fixed function), as libimgui's
// OpenGL2 backend does, but honouring ImDrawCmd::VtxOffset. With
// enableLargeMeshes() ImGui then splits a draw list that passes 65,536
// vertices (its 16-bit indices) into commands of its own instead of aborting,
// so no map size, zoom, plan or count of numbers can end a frame. The window,
// the offscreen exporter and GUI captures all draw through it.
#pragma once

#include <imgui.h>

namespace replan::render {

// Tells the current ImGui context that the renderer handles VtxOffset (call
// once after the platform/renderer backends' Init).
void enableLargeMeshes();

// Renders `data` into the current GL context's framebuffer (viewport from
// DisplaySize * FramebufferScale); GL state is restored afterwards.
void renderDrawData(const ImDrawData* data);

}  // namespace replan::render
