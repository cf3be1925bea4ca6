#include "common/platform/window.hpp"

#include <algorithm>

// glad first: the GLFW and ImGui backend headers must not pull in a system GL header.
#include "common/platform/gl.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdlib>

#include "common/core/error.hpp"
#include "common/platform/gl_loader.hpp"
#include "common/platform/render_target.hpp"

namespace shadelab {
namespace {

std::string glfw_failure() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description != nullptr ? description : "unknown GLFW error";
}

}  // namespace

bool display_available() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 != nullptr && *x11 != '\0') || (wayland != nullptr && *wayland != '\0');
}

Window::Window(int width, int height, const std::string& title) {
  if (glfwInit() == GLFW_FALSE) {
    throw Error("cannot open a window: " + glfw_failure() +
                " (render offscreen with --render OUT.png, or run under xvfb-run)");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  if (width <= 0 || height <= 0) {
    // 1280x720 shows the scene at a useful size beside the sidebar; a smaller screen gets its
    // work area (the screen without task bars), so the window never opens partly off screen.
    width = 1280;
    height = 720;
    if (GLFWmonitor* monitor = glfwGetPrimaryMonitor(); monitor != nullptr) {
      int x = 0;
      int y = 0;
      int w = 0;
      int h = 0;
      glfwGetMonitorWorkarea(monitor, &x, &y, &w, &h);
      if (w > 0 && h > 0) {
        width = std::min(width, w);
        height = std::min(height, h);
      }
    }
  }
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string failure = glfw_failure();
    glfwTerminate();
    throw Error("cannot open a window with an OpenGL 3.3 core context: " + failure);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  // A key pressed and released between two polls still reads as pressed once: a frame of a
  // slow scene lasts longer than a quick tap, which key_pressed() would otherwise miss.
  glfwSetInputMode(window_, GLFW_STICKY_KEYS, GLFW_TRUE);
  load_gl_functions(glfwGetProcAddress, "window");

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the user's working directory
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  // ImGui's backend installs no drop callback, so this one chains nothing.
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, [](GLFWwindow* handle, int count, const char** paths) {
    auto* self = static_cast<Window*>(glfwGetWindowUserPointer(handle));
    for (int i = 0; i < count; ++i) self->dropped_.emplace_back(paths[i]);
  });
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

Window::~Window() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::should_close() const {
  return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

void Window::close() {
  glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

glm::ivec2 Window::framebuffer_size() const {
  glm::ivec2 size;
  glfwGetFramebufferSize(window_, &size.x, &size.y);
  return size;
}

bool Window::key_pressed(int key) {
  const bool down = glfwGetKey(window_, key) == GLFW_PRESS && !ImGui::GetIO().WantCaptureKeyboard;
  bool& was_down = keys_down_[key & 511];
  const bool pressed = down && !was_down;
  was_down = down;
  return pressed;
}

void Window::begin_frame() {
  glfwPollEvents();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Window::end_frame(Image* capture) {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (capture != nullptr) {
    const glm::ivec2 size = framebuffer_size();
    *capture = read_pixels(0, GL_BACK, size.x, size.y);
  }
  glfwSwapBuffers(window_);
}

glm::vec2 Window::drag() const {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse || !ImGui::IsMouseDown(ImGuiMouseButton_Left)) return glm::vec2(0.0F);
  return {io.MouseDelta.x, io.MouseDelta.y};
}

float Window::wheel() const {
  const ImGuiIO& io = ImGui::GetIO();
  return io.WantCaptureMouse ? 0.0F : io.MouseWheel;
}

}  // namespace shadelab
