#include "offscreen.h"

#include <GL/osmesa.h>
#include <backends/imgui_impl_opengl2.h>

#include "replan/render/gl_draw_data.h"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

namespace replan::headless {

OffscreenContext::OffscreenContext(int width, int height, const char* fontPath) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw std::runtime_error("offscreen size must be 1..8192 pixels per side");
  pixels_.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  // llvmpipe's rasteriser threads: one overlaps rendering with our own work;
  // the default (one per core) competes with the PNG encoder and other
  // processes and measured 2x slower on a busy 2-core machine. The user's
  // setting wins.
  setenv("LP_NUM_THREADS", "1", 0);
  // OSMesa renders with Mesa's software rasterisers only; naming another
  // driver makes OSMesaCreateContextExt itself crash (SIGSEGV, Mesa 22.3).
  if (const char* d = std::getenv("GALLIUM_DRIVER"); d && *d && std::string_view(d) != "llvmpipe" &&
                                                     std::string_view(d) != "softpipe")
    throw GraphicsError(std::string("GALLIUM_DRIVER=") + d +
                        " is not a driver OSMesa renders with (llvmpipe or softpipe; unset it for the default)");
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!ctx) throw GraphicsError("OSMesa cannot create an OpenGL context");
  if (!OSMesaMakeCurrent(ctx, pixels_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx);
    throw GraphicsError("OSMesa cannot make its OpenGL context current");
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top row, like a PNG
  osmesa_ = ctx;

  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  imgui_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  fonts_ = render::addFonts(*io.Fonts, 15.0f, fontPath);
  if (!ImGui_ImplOpenGL2_Init()) {
    ImGui::DestroyContext(imgui_);
    OSMesaDestroyContext(ctx);
    ImGui::SetCurrentContext(previous);
    throw GraphicsError("the ImGui OpenGL2 backend failed to start");
  }
  render::enableLargeMeshes();
}

OffscreenContext::~OffscreenContext() {
  OSMesaMakeCurrent(static_cast<OSMesaContext>(osmesa_), pixels_.data(), GL_UNSIGNED_BYTE, width_, height_);
  ImGui::SetCurrentContext(imgui_);
  ImGui_ImplOpenGL2_Shutdown();
  ImGui::DestroyContext(imgui_);
  OSMesaDestroyContext(static_cast<OSMesaContext>(osmesa_));
}

ImDrawList* OffscreenContext::beginFrame() {
  OSMesaMakeCurrent(static_cast<OSMesaContext>(osmesa_), pixels_.data(), GL_UNSIGNED_BYTE, width_, height_);
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL2_NewFrame();
  ImGui::NewFrame();
  return ImGui::GetBackgroundDrawList();
}

const std::vector<uint8_t>& OffscreenContext::endFrame(ImU32 clear) {
  ImGui::Render();
  glViewport(0, 0, width_, height_);
  const ImVec4 c = ImGui::ColorConvertU32ToFloat4(clear);
  glClearColor(c.x, c.y, c.z, c.w);
  glClear(GL_COLOR_BUFFER_BIT);
  // Blending would also blend destination alpha below 1 under text edges;
  // keep the image opaque.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  render::renderDrawData(ImGui::GetDrawData());
  glFinish();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  return pixels_;
}

}  // namespace replan::headless
