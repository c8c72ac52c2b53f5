#pragma once
// The studio in a desktop window: GLFW with a GL 3.3 core context (GLX), input through
// libimgui's GLFW backend (imgui_impl_glfw), GL entry points through glfwGetProcAddress.
#include <memory>
#include <string>

#include "app/studio/platform/platform.h"

struct GLFWwindow;

namespace avt {

class WindowPlatform : public Platform {
 public:
  // Needs ImGui's context. Throws std::runtime_error when no window can be opened (no display).
  WindowPlatform(cv::Size size_px, const std::string& title);
  ~WindowPlatform() override;

  const UiGl& gl() const override { return gl_; }
  bool begin_frame(FrameInput& input) override;
  void present() override;
  cv::Size framebuffer_size() const override;
  bool offscreen() const override { return false; }

 private:
  struct GlfwLibrary;  // glfwInit/glfwTerminate
  struct WindowDeleter {
    void operator()(GLFWwindow* window) const;
  };
  struct ImGuiBackend;  // ImGui_ImplGlfw_Init/Shutdown

  static void on_key(GLFWwindow* window, int key, int scancode, int action, int mods);

  std::unique_ptr<GlfwLibrary> library_;
  std::unique_ptr<GLFWwindow, WindowDeleter> window_;
  std::unique_ptr<ImGuiBackend> backend_;
  UiGl gl_;
  std::vector<KeyEvent> pending_keys_;  // transitions since the last begin_frame
};

}  // namespace avt
