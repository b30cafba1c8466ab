#include "capture.h"

#include "replan/render/gl_draw_data.h"

#include <GL/gl.h>

#include <cstring>
#include <stdexcept>

namespace replan::ui {

std::vector<uint8_t> captureDrawing(int width, int height, ImU32 clear, const std::function<void(ImDrawList*)>& draw) {
  ImDrawList dl(ImGui::GetDrawListSharedData());
  dl._ResetForNewFrame();
  dl.Flags |= ImDrawListFlags_AllowVtxOffset;  // render::renderDrawData splits it past 65,536 vertices
  dl.PushTextureID(ImGui::GetIO().Fonts->TexID);
  dl.PushClipRect(ImVec2(0, 0), ImVec2(static_cast<float>(width), static_cast<float>(height)));
  draw(&dl);
  ImDrawList* lists[] = {&dl};
  ImDrawData data;
  data.Valid = true;
  data.CmdLists = lists;
  data.CmdListsCount = 1;
  data.TotalVtxCount = dl.VtxBuffer.Size;
  data.TotalIdxCount = dl.IdxBuffer.Size;
  data.DisplayPos = ImVec2(0, 0);
  data.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  data.FramebufferScale = ImVec2(1, 1);

  const ImVec4 bg = ImGui::ColorConvertU32ToFloat4(clear);
  glViewport(0, 0, width, height);
  glClearColor(bg.x, bg.y, bg.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  render::renderDrawData(&data);
  glFinish();

  std::vector<uint8_t> rows(static_cast<size_t>(width) * height * 4);
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {  // errors of earlier drawing are not ours
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  if (const GLenum err = glGetError(); err != GL_NO_ERROR)
    throw std::runtime_error("cannot read the frame back (GL error " + std::to_string(err) + ")");
  // GL's first row is the bottom one.
  std::vector<uint8_t> out(rows.size());
  const size_t stride = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::memcpy(out.data() + static_cast<size_t>(y) * stride, rows.data() + static_cast<size_t>(height - 1 - y) * stride,
                stride);
  for (size_t i = 3; i < out.size(); i += 4) out[i] = 255;
  return out;
}

}  // namespace replan::ui
