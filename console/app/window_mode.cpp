// The window: GLFW + OpenGL 3.3 core + ImGui's GLFW/OpenGL3 backends, throttled to 60 frames/s (20
// while a trial loads; swap intervals do nothing under Xvfb). A script runs on the wall clock.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

#include "console/app/actions.hpp"
#include "console/app/gl_render.hpp"
#include "console/app/live_actions.hpp"
#include "console/app/run_modes.hpp"

namespace s2d::console {
namespace {

// The e-stop key is taken from GLFW's key callback, not from ImGui's key state: ImGui 1.86 reads keys
// as down/up per frame, so a press and release inside one frame (a quick tap, or xdotool's) would be
// lost. ImGui's own callback is chained after this one, so text fields still see Escape.
std::atomic<int> g_estop_presses{0};
GLFWkeyfun g_previous_key_callback = nullptr;

void on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) g_estop_presses.fetch_add(1);
  if (g_previous_key_callback) g_previous_key_callback(w, key, scancode, action, mods);
}

}  // namespace

int run_window(AppState& s, const ConsoleOptions& o, std::optional<ScriptRunner> script) {
  if (!glfwInit())
    throw std::runtime_error("cannot open a window (no display?); use --headless --screenshot OUT.png");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* win = glfwCreateWindow(o.width, o.height, "s2d-console", nullptr, nullptr);
  if (!win) {
    glfwTerminate();
    throw std::runtime_error("cannot create a GL 3.3 core window");
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  apply_console_style();
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  g_previous_key_callback = glfwSetKeyCallback(win, on_key);  // ImGui's, called from ours
  s.live.estop_key_from_window = true;
  ImGui_ImplOpenGL3_Init("#version 330 core");
  {
    RoiTexture roi, video;
    UiServices services{[&](const RoiImage& img) { return roi.get(img); },
                        [&](const RoiImage& img) { return video.get(img); }};
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto next = t0;
    bool shot_pending = false;
    std::string shot_path;
    while (!glfwWindowShouldClose(win) && !s.quit) {
      glfwPollEvents();
      if (g_estop_presses.exchange(0) > 0 && on_domain(s)) {
        try {
          estop(s);
        } catch (const std::exception& e) {
          s.status = e.what();
          s.status_error = true;
        }
      }
      if (script) {
        const double now = std::chrono::duration<double>(Clock::now() - t0).count();
        script->run_due(s, now, [&](const std::string& path) {
          shot_pending = true;  // taken after this frame is drawn
          shot_path = path;
        });
      }
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      draw_frame(s, services);
      ImGui::Render();
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(win, &fw, &fh);
      glViewport(0, 0, fw, fh);
      glClearColor(kClearColor[0], kClearColor[1], kClearColor[2], kClearColor[3]);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (shot_pending) {
        write_png(read_pixels(fw, fh), shot_path);
        std::cout << "s2d-console: wrote " << shot_path << "\n";
        shot_pending = false;
      }
      glfwSwapBuffers(win);
      next += std::chrono::microseconds(static_cast<long>(frame_period_s(s) * 1e6));
      const auto now = Clock::now();
      if (next > now)
        std::this_thread::sleep_until(next);
      else
        next = now;
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(win);
  glfwTerminate();
  return 0;
}

}  // namespace s2d::console
