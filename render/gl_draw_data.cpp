#include "replan/render/gl_draw_data.h"

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>

namespace replan::render {
namespace {

void setupState(const ImDrawData* d, int fbWidth, int fbHeight) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_COLOR_MATERIAL);
  glEnable(GL_SCISSOR_TEST);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glEnable(GL_TEXTURE_2D);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glShadeModel(GL_SMOOTH);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glViewport(0, 0, fbWidth, fbHeight);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(d->DisplayPos.x, d->DisplayPos.x + d->DisplaySize.x, d->DisplayPos.y + d->DisplaySize.y, d->DisplayPos.y,
          -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// The vertex arrays start at `first`: indices of a command count from its VtxOffset.
void pointArraysAt(const ImDrawVert* first) {
  const char* base = reinterpret_cast<const char*>(first);
  glVertexPointer(2, GL_FLOAT, sizeof(ImDrawVert), base + offsetof(ImDrawVert, pos));
  glTexCoordPointer(2, GL_FLOAT, sizeof(ImDrawVert), base + offsetof(ImDrawVert, uv));
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(ImDrawVert), base + offsetof(ImDrawVert, col));
}

}  // namespace

void enableLargeMeshes() { ImGui::GetIO().BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset; }

void renderDrawData(const ImDrawData* d) {
  const int fbWidth = static_cast<int>(d->DisplaySize.x * d->FramebufferScale.x);
  const int fbHeight = static_cast<int>(d->DisplaySize.y * d->FramebufferScale.y);
  if (fbWidth <= 0 || fbHeight <= 0) return;

  GLint lastTexture = 0, lastPolygonMode[2] = {}, lastViewport[4] = {}, lastScissor[4] = {}, lastShadeModel = 0,
        lastTexEnvMode = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &lastTexture);
  glGetIntegerv(GL_POLYGON_MODE, lastPolygonMode);
  glGetIntegerv(GL_VIEWPORT, lastViewport);
  glGetIntegerv(GL_SCISSOR_BOX, lastScissor);
  glGetIntegerv(GL_SHADE_MODEL, &lastShadeModel);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &lastTexEnvMode);
  glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_TRANSFORM_BIT);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  setupState(d, fbWidth, fbHeight);

  const ImVec2 clipOff = d->DisplayPos, clipScale = d->FramebufferScale;
  constexpr GLenum kIndexType = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
  for (int n = 0; n < d->CmdListsCount; ++n) {
    const ImDrawList* list = d->CmdLists[n];
    const ImDrawVert* vtx = list->VtxBuffer.Data;
    const ImDrawIdx* idx = list->IdxBuffer.Data;
    unsigned int arraysAt = 0;
    pointArraysAt(vtx);
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      if (cmd.UserCallback) {
        if (cmd.UserCallback == ImDrawCallback_ResetRenderState) setupState(d, fbWidth, fbHeight);
        else cmd.UserCallback(list, &cmd);
        continue;
      }
      const float x0 = (cmd.ClipRect.x - clipOff.x) * clipScale.x, y0 = (cmd.ClipRect.y - clipOff.y) * clipScale.y;
      const float x1 = (cmd.ClipRect.z - clipOff.x) * clipScale.x, y1 = (cmd.ClipRect.w - clipOff.y) * clipScale.y;
      if (x1 <= x0 || y1 <= y0 || cmd.ElemCount == 0) continue;
      if (cmd.VtxOffset != arraysAt) {
        arraysAt = cmd.VtxOffset;
        pointArraysAt(vtx + arraysAt);
      }
      glScissor(static_cast<GLint>(x0), static_cast<GLint>(static_cast<float>(fbHeight) - y1),
                static_cast<GLsizei>(x1 - x0), static_cast<GLsizei>(y1 - y0));
      glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<intptr_t>(cmd.GetTexID())));
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), kIndexType, idx + cmd.IdxOffset);
    }
  }

  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(lastTexture));
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glPopAttrib();
  glPolygonMode(GL_FRONT, static_cast<GLenum>(lastPolygonMode[0]));
  glPolygonMode(GL_BACK, static_cast<GLenum>(lastPolygonMode[1]));
  glViewport(lastViewport[0], lastViewport[1], lastViewport[2], lastViewport[3]);
  glScissor(lastScissor[0], lastScissor[1], lastScissor[2], lastScissor[3]);
  glShadeModel(static_cast<GLenum>(lastShadeModel));
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, lastTexEnvMode);
}

}  // namespace replan::render
