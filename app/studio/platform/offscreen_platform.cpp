#include "app/studio/platform/offscreen_platform.h"

#include <GL/osmesa.h>
#include <imgui.h>

#include <stdexcept>

#include "app/studio/platform/key_names.h"

namespace avt {

struct OffscreenPlatform::Context {
  OSMesaContext handle = nullptr;
  ~Context() {
    if (handle) OSMesaDestroyContext(handle);
  }
};

OffscreenPlatform::OffscreenPlatform(cv::Size size_px, double frame_period_s)
    : size_(size_px),
      frame_period_s_(frame_period_s),
      color_(static_cast<std::size_t>(size_px.area()) * 4),
      context_(std::make_unique<Context>()) {
  // Scripted keys arrive as GLFW codes, as they do in the window.
  map_imgui_keys_to_glfw(ImGui::GetIO());
  // The same GL 3.3 core profile the window asks GLFW for.
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  context_->handle = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_->handle) throw std::runtime_error("OSMesa could not create the UI's GL 3.3 core context");
  if (!OSMesaMakeCurrent(context_->handle, color_.data(), GL_UNSIGNED_BYTE, size_.width, size_.height))
    throw std::runtime_error("OSMesaMakeCurrent failed for the UI context");
  gl_ = load_ui_gl([](const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); });
}

OffscreenPlatform::~OffscreenPlatform() = default;

bool OffscreenPlatform::begin_frame(FrameInput& input) {
  input.keys.clear();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(size_.width), static_cast<float>(size_.height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = static_cast<float>(frame_period_s_);
  return true;
}

void OffscreenPlatform::present() {}

}  // namespace avt
