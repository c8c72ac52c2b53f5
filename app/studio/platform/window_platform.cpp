#include "app/studio/platform/window_platform.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <stdexcept>

namespace avt {

struct WindowPlatform::GlfwLibrary {
  GlfwLibrary() {
    if (!glfwInit())
      throw std::runtime_error("cannot open a window (no display?): run `avt studio --offscreen`, or under xvfb-run");
  }
  ~GlfwLibrary() { glfwTerminate(); }
};

void WindowPlatform::WindowDeleter::operator()(GLFWwindow* window) const { glfwDestroyWindow(window); }

struct WindowPlatform::ImGuiBackend {
  // install_callbacks = true: the backend chains to the key callback installed before it.
  explicit ImGuiBackend(GLFWwindow* window) {
    if (!ImGui_ImplGlfw_InitForOther(window, true)) throw std::runtime_error("ImGui GLFW backend failed to start");
  }
  ~ImGuiBackend() { ImGui_ImplGlfw_Shutdown(); }
};

WindowPlatform::WindowPlatform(cv::Size size_px, const std::string& title) : library_(std::make_unique<GlfwLibrary>()) {
  // GL 3.3 core, the same profile the offscreen (OSMesa) UI context uses.
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_.reset(glfwCreateWindow(size_px.width, size_px.height, title.c_str(), nullptr, nullptr));
  if (!window_) throw std::runtime_error("cannot create a GL 3.3 core window");
  glfwMakeContextCurrent(window_.get());
  glfwSwapInterval(1);
  gl_ = load_ui_gl([](const char* name) { return reinterpret_cast<GlProc>(glfwGetProcAddress(name)); });
  // Our key callback first, so that ImGui's backend (installed next) chains to it.
  glfwSetWindowUserPointer(window_.get(), this);
  glfwSetKeyCallback(window_.get(), &WindowPlatform::on_key);
  backend_ = std::make_unique<ImGuiBackend>(window_.get());
}

WindowPlatform::~WindowPlatform() = default;

void WindowPlatform::on_key(GLFWwindow* window, int key, int, int action, int mods) {
  // Auto-repeat is not a transition: a held key stays one press.
  if (action == GLFW_REPEAT) return;
  auto* self = static_cast<WindowPlatform*>(glfwGetWindowUserPointer(window));
  self->pending_keys_.push_back(
      {key, action == GLFW_PRESS, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0});
}

bool WindowPlatform::begin_frame(FrameInput& input) {
  glfwPollEvents();
  input.keys.swap(pending_keys_);
  pending_keys_.clear();
  if (glfwWindowShouldClose(window_.get())) return false;
  ImGui_ImplGlfw_NewFrame();
  return true;
}

void WindowPlatform::present() { glfwSwapBuffers(window_.get()); }

cv::Size WindowPlatform::framebuffer_size() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_.get(), &width, &height);
  return {width, height};
}

}  // namespace avt
